// The compare suite at the paper's size (label long, not in the default suite): the shipped
// thrust scenes (0.4 m duo, 0.8 m trio) on both engines to the far wall, and the
// single-intruder scene for its first 20 s (dem: ~20 min CPU), through granbox compare.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string kGranbox = std::string(GRANBOX_BINARY_DIR) + "/src/app/granbox";
const std::string kScenes = std::string(GRANBOX_SOURCE_DIR) + "/scenes";

// Both runs complete; returns compare.json.
nlohmann::json compare(const std::string& scene, const std::string& extra) {
  const fs::path dir = fs::temp_directory_path() / ("granbox_compare_paper_" + scene);
  const std::string cmd = kGranbox + " compare " + kScenes + "/" + scene + ".toml " + extra +
                          " --frames 2 --quiet --force -o " + dir.string() + " > " + dir.string() +
                          ".md 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status)) << cmd;
  nlohmann::json j;
  std::ifstream in(dir / "compare.json");
  if (in) j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.contains("runs")) << dir;
  return j;
}

void expect_completed(const nlohmann::json& j, const std::string& end) {
  for (const char* engine : {"box2d", "dem"}) {
    ASSERT_TRUE(j["runs"].contains(engine));
    EXPECT_EQ(j["runs"][engine]["status"], "completed") << engine;
    EXPECT_EQ(j["runs"][engine]["end_reason"], end) << engine;
  }
}

TEST(ComparePaper, DuoThrustReachesTheFarWallOnBothEngines) {
  const nlohmann::json j = compare("duo_thrust", "--set compare.pattern=false");
  expect_completed(j, "far_wall");
}

TEST(ComparePaper, TrioThrustReachesTheFarWallOnBothEngines) {
  const nlohmann::json j = compare("trio_thrust", "--set compare.pattern=false");
  expect_completed(j, "far_wall");
}

// The drag and the moving region's network agree; the whole cell's Z and the load-bearing
// share are the documented engine differences (docs/results/README.md, the single intruder on
// both engines: box2d counts touching pairs, dem overlaps, over a cell mostly at rest), which
// compare reports as disagreements: the test holds that they are the only ones.
TEST(ComparePaper, SingleIntruderDragAgreesOverTheFirst20s) {
  const nlohmann::json j = compare("single_velocity", "--set run.duration=20.0");
  expect_completed(j, "duration");
  std::map<std::string, bool> agrees;
  for (const nlohmann::json& q : j["quantities"])
    if (q.value("judged", false)) agrees[q.value("name", "")] = q.value("agrees", false);
  for (const char* name : {"drag, intruder 0", "Z, moving ROI", "N, moving ROI", "rho, moving ROI",
                           "rho, cell", "cavity area, intruder"}) {
    ASSERT_TRUE(agrees.count(name)) << name;
    EXPECT_TRUE(agrees[name]) << name;
  }
  for (const auto& [name, ok] : agrees) {
    if (!ok) {
      EXPECT_TRUE(name == "Z, cell" || name == "load-bearing share of contacts") << name;
    }
  }
}

}  // namespace
