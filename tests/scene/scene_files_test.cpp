// The scene library (scenes/*.toml) reads, round-trips through write_scene_toml, and the bad
// examples (tests/scene/bad/*.toml) are refused as their "# expect-..." header says.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <filesystem>
#include <fstream>

#include "engines/box2d/box2d_settings.h"
#include "engines/dem/dem_settings.h"
#include "scene/scene_io.h"
#include "scene/scene_keys.h"
#include "scene_compare.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

const std::string kScenes = std::string(GRANBOX_SOURCE_DIR) + "/scenes";
const std::string kBad = std::string(GRANBOX_SOURCE_DIR) + "/tests/scene/bad";

TEST(SceneFiles, LibraryHasThePaperScenes) {
  for (const char* name :
       {"single_velocity", "duo_velocity", "duo_thrust", "trio_thrust", "small"}) {
    EXPECT_TRUE(fs::exists(kScenes + "/" + name + ".toml")) << name;
  }
}

TEST(SceneFiles, EveryLibrarySceneReadsAndRoundTrips) {
  const auto files = files_in(kScenes);
  ASSERT_GE(files.size(), 5u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const Scene first = read_scene_file(path);
    EXPECT_EQ(first.source_path, path);
    const std::string text = write_scene_toml(first);
    const Scene second = read_scene_string(text, path);
    testing::expect_same_scene(first, second);
    EXPECT_EQ(write_scene_toml(second), text);
  }
}

// "# expect-key: k", "# expect-line: n", "# expect-message: text" from a bad file's header.
std::map<std::string, std::string> expectations(const std::string& path) {
  std::map<std::string, std::string> found;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line) && line.rfind("#", 0) == 0;) {
    const std::size_t colon = line.find(':');
    if (line.rfind("# expect-", 0) != 0 || colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    found[line.substr(9, colon - 9)] = value;
  }
  return found;
}

TEST(SceneFiles, EveryBadExampleIsRefusedAsExpected) {
  const auto files = files_in(kBad);
  ASSERT_GE(files.size(), 5u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    auto expected = expectations(path);
    ASSERT_EQ(expected.size(), 3u) << "header needs expect-key, expect-line, expect-message";
    try {
      read_scene_file(path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.key(), expected["key"]);
      EXPECT_EQ(e.line(), std::stoi(expected["line"]));
      EXPECT_THAT(e.what(), HasSubstr(expected["message"]));
    }
  }
}

// A scene with every field away from its default survives write + read.
Scene everything_changed() {
  Scene s;
  s.name = "all_changed+1";
  s.cell = {0.8, 0.3, true};
  s.wall_material = {"perspex", 3.2e9, 0.35, 1180.0};
  s.grains.small_diameter = 0.0041;
  s.grains.large_diameter = 0.0061;
  s.grains.height = 0.003;
  s.grains.material = {"rubber", 1e6, 0.49, 1100.0};
  s.grains.split = SizeSplit::by_count;
  s.grains.large_fraction = 0.39;
  s.grains.packing_fraction.reset();
  s.grains.count = 1234;
  s.intruders.diameter = 0.02;
  s.intruders.height = 0.004;
  s.intruders.material.name = "brass";
  s.intruders.material.youngs_modulus = 1e9;
  s.intruders.material.poisson_ratio = 0.34;
  s.intruders.material.density = 8500.0;
  s.intruders.arrangement = Arrangement::list;
  s.intruders.dx = 0.05;
  s.intruders.dy = 0.03;
  s.intruders.start = Vec2(0.11, 0.13);
  s.intruders.positions = {Vec2(0.1, 0.1), Vec2(0.2, 1.0 / 3.0)};
  s.driving = {DrivingMode::thrust, 7.5e-3, 0.35, false};
  s.pairs = {{0.1, 0.2}, {0.3, 0.4}, {0.5, 0.6}, {0.7, 0.8}, {0.9, 1.0}};
  s.basal = {{0.61, 0.31}, {0.62, 0.32}, 1e-3, 9.8};
  s.run.engine = "dem";
  s.run.duration = 2.5;
  s.run.stop_at_far_wall = true;
  s.run.far_wall_distance = 0.05;
  s.run.stop_when_stalled = true;
  s.run.stall_speed = 2e-4;
  s.run.stall_time = 0.5;
  s.run.sample_interval = 0.01;
  s.run.seed = 987654321012345ULL;
  s.run.threads = 2;
  s.run.drag_skip = 0.1;
  box2d_settings(s.run).dt = 1e-4;
  box2d_settings(s.run).velocity_iterations = 12;
  box2d_settings(s.run).position_iterations = 4;
  box2d_settings(s.run).restitution_threshold = 0.5;
  box2d_settings(s.run).warm_starting = false;
  box2d_settings(s.run).allow_sleeping = false;
  dem_settings(s.run) = {1e-7, "hertz_disk", 1e-4, 0.4, true, {}};
  s.prep = {1.5, ""};
  s.output.contacts = false;
  s.output.contacts_interval = 0.02;
  s.output.frames_interval = 0.04;
  s.output.frame_width = 640;
  s.output.frame_height = 480;
  s.output.frame_follow = true;
  s.output.frame_window = 0.1;
  s.output.frame_chains = false;
  s.output.frame_velocity = true;
  s.output.frame_packing_map = true;
  s.output.frame_roi = true;
  s.output.movie = true;
  s.output.dump_interval = 0.5;
  s.output.dump_lammps = false;
  s.output.dump_vtk = true;
  s.measure.roi_centre = {0.11, 0.13};
  s.measure.roi_side = 0.05;
  s.measure.pattern = {0.3, 0.2, 0.05, 0.2};
  s.output.checkpoint_interval = 2.5;
  return s;
}

TEST(SceneWriter, EveryFieldRoundTrips) {
  const Scene original = everything_changed();
  const Scene back = read_scene_string(write_scene_toml(original), "all.toml");
  testing::expect_same_scene(original, back);
}

TEST(SceneWriter, RelativePackingFileIsResolvedAndKept) {
  const fs::path dir = fs::temp_directory_path() / "granbox_scene_test";
  fs::create_directories(dir);
  std::ofstream(dir / "packing.txt") << "x\n";
  std::ofstream(dir / "s.toml") << "[prep]\npacking_file = \"packing.txt\"\n";
  const Scene s = read_scene_file((dir / "s.toml").string());
  EXPECT_EQ(s.prep.packing_file, (fs::absolute(dir) / "packing.txt").lexically_normal().string());
  const Scene back = read_scene_string(write_scene_toml(s), "elsewhere/other.toml");
  EXPECT_EQ(back.prep.packing_file, s.prep.packing_file);
  fs::remove_all(dir);
}

TEST(SceneWriter, WritesEveryKeyOfTheFormat) {
  Scene s = everything_changed();
  s.grains.packing_fraction = 0.7;  // the writer writes whichever of the two is set
  const toml::table doc = toml::parse(write_scene_toml(s));
  for (const auto& schema : scene_detail::scene_schema()) {
    std::string path(schema.path);
    if (path == "materials.*") path = "materials.rubber";
    // A law's parameters ([run.dem.<law>]) are written with that law only.
    const toml::table* written = &doc;
    toml::table law_doc;
    if (const std::string law = "run.dem."; path.rfind(law, 0) == 0) {
      Scene with_law = s;
      dem_settings(with_law.run).normal_law = path.substr(law.size());
      law_doc = toml::parse(write_scene_toml(with_law));
      written = &law_doc;
    }
    for (std::string_view key : schema.keys) {
      if (key == "dx_d" || key == "dy_d") continue;  // the writer resolves them into dx, dy
      const std::string dotted = path.empty() ? std::string(key) : path + "." + std::string(key);
      EXPECT_TRUE(written->at_path(dotted).node() != nullptr) << dotted;
    }
  }
}

TEST(SceneWriter, RefusesTwoMaterialsOfOneName) {
  Scene s;
  s.wall_material = {"steel", 2e11, 0.3, 7850.0};  // not the intruders' steel
  EXPECT_THROW(write_scene_toml(s), std::invalid_argument);
}

}  // namespace
}  // namespace granbox

namespace granbox {
namespace {

// A later version may word a key's comment otherwise: run and sweep identities compare the
// resolved scene without comments (sweep_command.cpp, run/checkpoint.cpp).
TEST(SceneText, CommentsAreNotPartOfTheScene) {
  EXPECT_EQ(without_trailing_comment("dt = 3.2e-06                 # s"), "dt = 3.2e-06");
  EXPECT_EQ(without_trailing_comment("path = \"/a # b/c.txt\"  # a file"),
            "path = \"/a # b/c.txt\"");
  EXPECT_EQ(without_trailing_comment("name = \"x\\\"#y\"  # z"), "name = \"x\\\"#y\"");
  EXPECT_EQ(without_trailing_comment("[run.dem]"), "[run.dem]");
  const std::string a = "# from a.toml\n[run]\nengine = \"dem\"  # one wording\n";
  const std::string b = "# from b.toml\n[run]\nengine = \"dem\"              # another\n";
  EXPECT_EQ(without_comments(a), without_comments(b));
  EXPECT_NE(without_comments(a), without_comments("[run]\nengine = \"box2d\"  # one wording\n"));
}

}  // namespace
}  // namespace granbox
