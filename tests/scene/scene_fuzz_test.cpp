// Damaged scene files are refused with InputError (never another exception, never a crash).
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "scene/scene_io.h"

namespace granbox {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Deletes, duplicates or replaces a few characters at random positions.
std::string mutate(std::string text, std::mt19937& rng) {
  const std::string alphabet = "=[]\"'.,#0123456789eE-+ \nabcxyz_{}";
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = rng() % text.size();
    switch (rng() % 3) {
      case 0:
        text.erase(at, 1);
        break;
      case 1:
        text.insert(at, 1, text[at]);
        break;
      default:
        text[at] = alphabet[rng() % alphabet.size()];
        break;
    }
  }
  return text;
}

TEST(SceneFuzz, DamagedFilesReadOrRaiseInputError) {
  const std::string original =
      read_text(std::string(GRANBOX_SOURCE_DIR) + "/scenes/trio_thrust.toml");
  ASSERT_FALSE(original.empty());
  std::mt19937 rng(12345);
  int refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::string text = mutate(original, rng);
    try {
      const Scene s = read_scene_string(text, "fuzz.toml");
      const Scene back = read_scene_string(write_scene_toml(s), "fuzz.toml");
      EXPECT_EQ(write_scene_toml(back), write_scene_toml(s)) << text;
    } catch (const InputError& e) {
      ++refused;
      EXPECT_GE(e.line(), 0);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << text;
    }
  }
  EXPECT_GT(refused, 300);  // most damage is caught
}

}  // namespace
}  // namespace granbox
