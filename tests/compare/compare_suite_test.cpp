// The compare suite: `granbox compare` on small cells (this folder's scenes, their [compare]
// tolerances from the dem engine's seed spread, README.md) must say "agree"; the paper-size
// cases (label long) likewise with the scenes under scenes/.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "compare_cli.h"

namespace fs = std::filesystem;
using namespace granbox_compare_test;

namespace {

nlohmann::json expect_agree(const std::string& scene, const std::string& extra = "") {
  int code = -1;
  nlohmann::json j = compare(scene, extra, code);
  const std::string table = j["__table"].get<std::string>();
  if (!j.contains("verdict")) {
    ADD_FAILURE() << "no compare.json: " << table;
    return j;
  }
  EXPECT_EQ(j["verdict"], "agree") << table;
  EXPECT_EQ(code, 0) << table;
  // Every output a user opens.
  const fs::path dir = j["__dir"].get<std::string>();
  EXPECT_TRUE(fs::exists(dir / "compare.md"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "side_by_side_1.png"));
  EXPECT_TRUE(fs::exists(dir / "box2d" / "DONE"));
  EXPECT_TRUE(fs::exists(dir / "dem" / "DONE"));
  // Both engines ran on the one packing.
  EXPECT_EQ(slurp(dir / "box2d" / "packing.txt"), slurp(dir / "dem" / "packing.txt"));
  if (code == 0 && j["verdict"] == "agree") {
    fs::remove_all(dir);
    fs::remove(dir.string() + ".out");
  }
  return j;
}

// Under thrust, compare says what the rigid engine does not reproduce.
void expect_thrust_note(const nlohmann::json& j) {
  bool noted = false;
  if (j.contains("notes"))
    for (const auto& n : j["notes"]) noted = noted || n.get<std::string>().rfind("thrust:", 0) == 0;
  EXPECT_TRUE(noted) << j.value("__table", std::string());
}

TEST(CompareSuite, SingleIntruderAtConstantVelocity) {
  expect_agree(kHere + "/single_velocity.toml");
}
TEST(CompareSuite, TypeIVDuoAtConstantVelocityDy15) {
  expect_agree(kHere + "/duo_velocity_dy15.toml");
}
TEST(CompareSuite, TypeIVDuoAtConstantVelocityDy25) {
  expect_agree(kHere + "/duo_velocity_dy25.toml");
}
TEST(CompareSuite, TypeIVDuoUnderThrust) {
  expect_thrust_note(expect_agree(kHere + "/duo_thrust_IV.toml"));
}
TEST(CompareSuite, TypeIIIDuoUnderThrust) {
  expect_thrust_note(expect_agree(kHere + "/duo_thrust_III.toml"));
}

}  // namespace
