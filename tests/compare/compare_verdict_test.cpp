// granbox compare's verdict on a short run (also under the sanitizers): it can say
// "disagree", names the quantity, and exits 3.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string kGranbox = std::string(GRANBOX_BINARY_DIR) + "/src/app/granbox";
const std::string kHere = std::string(GRANBOX_SOURCE_DIR) + "/tests/compare";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs granbox compare on a scene and returns compare.json (the table is in the message).
nlohmann::json compare(const std::string& scene, const std::string& extra, int& exit_code) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("granbox_compare_" + fs::path(scene).stem().string() + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string cmd = kGranbox + " compare " + scene + " " + extra + " --frames 1 --quiet -o " +
                          dir.string() + " > " + dir.string() + ".out 2>&1";
  const int status = std::system(cmd.c_str());
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  nlohmann::json j;
  std::ifstream in(dir / "compare.json");
  if (in) j = nlohmann::json::parse(in);
  j["__table"] = slurp(dir.string() + ".out");
  j["__dir"] = dir.string();
  return j;
}

// The verdict can say "disagree" and names the quantity: the same small run with a drag
// tolerance no two engines meet (0.01 %) and no allowance for the statistical noise.
TEST(CompareSuite, VerdictNamesTheQuantityThatDisagrees) {
  int code = -1;
  const nlohmann::json j = compare(kHere + "/single_velocity.toml",
                                   "--set compare.drag=1e-4 --set compare.noise=0 --set "
                                   "run.duration=0.6 --set run.drag_skip=0.2",
                                   code);
  const std::string table = j["__table"].get<std::string>();
  ASSERT_TRUE(j.contains("verdict")) << table;
  EXPECT_EQ(j["verdict"], "disagree") << table;
  EXPECT_EQ(code, 3) << table;
  bool named = false;
  for (const auto& d : j["disagreements"])
    named = named || d.get<std::string>().rfind("drag", 0) == 0;
  EXPECT_TRUE(named) << table;
  EXPECT_NE(table.find("DISAGREE"), std::string::npos) << table;
}

}  // namespace
