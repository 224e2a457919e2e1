// The bad-input catalogue: one case per class of bad input, each through the real command
// line. Every one must give exit code 2, exactly one "error: FILE[:LINE]: [key 'K': ]what"
// line on stderr, and leave the output directory uncreated.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
// GCC 12 warns -Wmaybe-uninitialized inside libstdc++'s std::regex (its std::function states)
// under the sanitizer build: a false positive in the library's code, silenced for it alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string kGranbox = std::string(GRANBOX_BINARY_DIR) + "/src/app/granbox";

struct Case {
  const char* name;        // test name
  const char* scene;       // scene text ("" = a name alone: `args` say the rest)
  const char* extra_args;  // after the scene path
  const char* message;     // regex the one error line must match (after "error: ")
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithCode2AndOneClearLineBeforeAnyWork) {
  const Case& c = GetParam();
  const fs::path dir = fs::temp_directory_path() /
                       ("granbox_bad_" + std::string(c.name) + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.toml";
  std::ofstream(scene) << (*c.scene ? c.scene : "name = \"bad_input\"\n");
  std::ofstream(dir / "garbage.packing") << "granbox-packing 1 0.1 0.1 0 1 1 2\nnot a disk line\n";
  fs::create_directories(dir / "occupied");
  std::ofstream(dir / "occupied" / "notes.txt") << "someone's data";
  // A hostile file system (issue 38): a FIFO where a packing is named, a link as -o.
  ASSERT_EQ(mkfifo((dir / "fifo.packing").c_str(), 0644), 0);
  fs::create_directory_symlink(dir / "occupied", dir / "link");
  std::string args = c.extra_args;
  for (std::string::size_type p; (p = args.find("DIR")) != std::string::npos;)
    args.replace(p, 3, dir.string());
  const fs::path out = dir / "run";
  if (args.find("-o ") == std::string::npos) args += " -o " + out.string();
  const std::string cmd = "cd " + dir.string() + " && " + kGranbox + " run " + scene.string() +
                          " " + args + " 2>" + (dir / "err").string() + " >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << slurp(dir / "err");
  const std::string err = slurp(dir / "err");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  const std::regex shape("error: [^:\n]+(:[0-9]+)?: (key '[a-z_.A-Z0-9]+': )?.+\n");
  EXPECT_TRUE(std::regex_match(err, shape)) << err;
  EXPECT_TRUE(std::regex_search(err, std::regex(c.message))) << err;
  EXPECT_FALSE(fs::exists(out)) << "bad input must not create the output directory";
  fs::remove_all(dir);
}

const Case kCases[] = {
    {"syntax", "[grains\npacking_fraction = 0.7\n", "", "scene.toml:1: malformed TOML"},
    {"unknown_key", "[grains]\npacking_fracton = 0.7\n", "",
     "scene.toml:2: key 'grains.packing_fracton'.*did you mean 'packing_fraction'"},
    {"wrong_type", "[cell]\nLx = \"wide\"\n", "", "scene.toml:2: key 'cell.Lx': expected a number"},
    {"range", "[pairs.grain_grain]\nrestitution = 1.5\n", "",
     "scene.toml:2: key 'pairs.grain_grain.restitution': must be in \\(0, 1\\]"},
    {"negative_size", "[grains]\nsmall_diameter = -0.004\n", "",
     "scene.toml:2: key 'grains.small_diameter'"},
    {"zero_dt", "[run.box2d]\ndt = 0.0\n", "", "scene.toml:2: key 'run.box2d.dt'"},
    {"geometry", "[intruders]\nstart = [0.005, 0.2]\n", "", "key 'intruders.start'"},
    {"overlapping_intruders", "[intruders]\narrangement = \"type_IV\"\ndy = 0.01\n", "",
     "key 'intruders.dy'"},
    {"impossible_packing", "[grains]\npacking_fraction = 0.87\n", "",
     "key 'grains.packing_fraction'"},
    {"unstable_dt", "[run]\nengine = \"dem\"\n[run.dem]\ndt = 1e-4\n", "",
     "scene.toml:4: key 'run.dem.dt'.*Rayleigh time"},
    {"periodic_box2d", "", "--set cell.periodic_x=true",
     "scene.toml: key 'cell.periodic_x': the box2d engine has no periodic boundaries.*given by "
     "--set"},
    {"periodic_box2d_in_file", "[cell]\nperiodic_x = true\n", "",
     "scene.toml:2: key 'cell.periodic_x'.*use walls"},
    {"packing_fraction_jams", "[cell]\nLx = 0.1\nLy = 0.1\n[grains]\npacking_fraction = 0.84\n",
     "--quiet", "scene.toml:5: key 'grains.packing_fraction': the grains jam"},
    {"unknown_engine", "[run]\nengine = \"bullet\"\n", "",
     "scene.toml:2: key 'run.engine'.*box2d.*dem"},
    {"bad_override", "", "--set grains.packing_fraction=high", "--set"},
    {"missing_packing_file", "[prep]\npacking_file = \"nowhere.packing\"\n", "",
     "key 'prep.packing_file'"},
    {"unreadable_packing_file",
     "[cell]\nLx = 0.1\nLy = 0.1\n[prep]\npacking_file = \"garbage.packing\"\n", "",
     "garbage.packing:1: not a packing file"},
    {"output_dir_conflict", "", "-o DIR/occupied", "not empty"},
    // Runs that would take no step, or steps no clock can count, or a drive no step follows.
    {"dt_longer_than_run", "[run]\nduration = 1.0\n[run.box2d]\ndt = 10\n", "",
     "scene.toml:4: key 'run.box2d.dt': .*longer than run.duration.*no step"},
    {"dt_longer_than_run_default_dt", "[run]\nduration = 1e-4\nsample_interval = 1e-4\n", "",
     "scene.toml:2: key 'run.duration': run.box2d.dt = .* longer than run.duration"},
    {"starts_at_the_far_wall",
     "[intruders]\nstart = [0.385, 0.2]\n[run]\nstop_at_far_wall = true\n", "",
     "scene.toml:2: key 'intruders.start': .*far wall.*no step"},
    {"endless_duration", "[run]\nduration = 1e300\n", "",
     "scene.toml:2: key 'run.duration': .*2\\^52"},
    {"vanishing_dt", "[run.box2d]\ndt = 1e-300\n", "",
     "scene.toml:2: key 'run.box2d.dt': .*2\\^52"},
    {"velocity_beyond_wave_speed", "[driving]\nvelocity = 1e12\n", "",
     "scene.toml:2: key 'driving.velocity': .*elastic wave speed"},
    {"velocity_beyond_a_radius_per_step", "[driving]\nvelocity = 20.0\n", "",
     "scene.toml:2: key 'driving.velocity': .*per step"},
    {"velocity_by_set", "", "--engine dem --set driving.velocity=1e12",
     "key 'driving.velocity': .*given by --set"},
    {"output_dir_not_creatable", "", "-o DIR/garbage.packing/run",
     "cannot create the output directory: .*garbage.packing is not a directory"},
    // Names that no directory takes.
    {"escaping_name", "name = \"../escaped\"\n", "", "scene.toml:1: key 'name': .*run directory"},
    {"long_name",
     "name = "
     "\"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
     "aaaaaaaaaaa\"\n",
     "", "scene.toml:1: key 'name': .*1-100 characters"},
    // What a cell needs, said before anything is counted or allocated.
    {"cell_beyond_any_count", "[cell]\nLx = 1e9\n", "",
     "scene.toml:2: key 'cell.Lx': .*grains; granbox runs at most"},
    {"cell_beyond_memory", "[cell]\nLx = 40\nLy = 40\n", "",
     "scene.toml:2: key 'cell.Lx': .*GB of memory; this machine has"},
    {"cell_by_set", "", "--set cell.Lx=300 --set cell.Ly=300",
     "scene.toml: key 'cell.Lx': .*given by --set"},
    {"packing_check_by_set", "", "--set grains.packing_fraction=0.9",
     "scene.toml: key 'grains.packing_fraction': .*given by --set"},
    {"packing_check_at_its_line", "name = \"x\"\n[grains]\npacking_fraction = 0.9\n", "",
     "scene.toml:3: key 'grains.packing_fraction'"},
    // What the file system holds (issue 38; the other verbs' cases: hostile_fs_test.cpp).
    {"packing_file_fifo", "[prep]\npacking_file = \"fifo.packing\"\n", "",
     "scene.toml:2: key 'prep.packing_file': .*is a FIFO, not a regular file"},
    {"output_dir_symlink", "", "-o DIR/link", "link: is a symbolic link"},
    {"output_dir_symlink_force", "", "-o DIR/link --force", "link: is a symbolic link"},
    {"output_dir_without_record_force", "", "-o DIR/occupied --force",
     "holds no record of what granbox wrote there"},
    {"nul_in_a_value", "[run]\nengine = \"bo\\u0000x\"\n", "",
     "key 'run.engine': unknown value \"bo\\\\u0000x\"; allowed: \"box2d\", \"dem\""},
};

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

// An empty scene file (or one of comments only), and a directory given as the scene, are
// refused: granbox does not run its built-in defaults from a file that says nothing.
TEST(BadInputCatalogue, EmptyOrDirectorySceneIsRefused) {
  const fs::path dir =
      fs::temp_directory_path() / ("granbox_bad_empty_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "a_directory.toml");
  std::ofstream(dir / "empty.toml") << "";
  std::ofstream(dir / "comments.toml") << "# nothing but a comment\n\n   \n";
  for (const char* scene : {"empty.toml", "comments.toml", "a_directory.toml"}) {
    for (const char* command : {"run", "check", "sweep"}) {
      const std::string out = std::string(command) == "check" ? "" : " -o out";
      const std::string cmd = "cd " + dir.string() + " && " + kGranbox + " " + command + " " +
                              scene + out + " 2>err >/dev/null";
      const int status = std::system(cmd.c_str());
      ASSERT_TRUE(WIFEXITED(status));
      EXPECT_EQ(WEXITSTATUS(status), 2) << command << " " << scene;
      const std::string err = slurp(dir / "err");
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
      EXPECT_TRUE(err.find("holds no keys") != std::string::npos ||
                  err.find("is a directory") != std::string::npos)
          << err;
      EXPECT_FALSE(fs::exists(dir / "out")) << command << " " << scene;
    }
  }
  fs::remove_all(dir);
}

TEST(BadInputCatalogue, MissingSceneFile) {
  const std::string cmd =
      kGranbox + " run /no/such/scene.toml -o /tmp/granbox_never 2>&1 >/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists("/tmp/granbox_never"));
}

}  // namespace
