// granbox compare's verdict on a short run (also under the sanitizers): it can say
// "disagree", names the quantity, and exits 3.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "compare_cli.h"

namespace fs = std::filesystem;
using namespace granbox_compare_test;

namespace {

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
