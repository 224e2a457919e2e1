// Replays the fuzz corpus and every input that once crashed the reader (tests/fuzz/crashes/):
// each must give a Scene or an InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "prep/packing_prep.h"
#include "scene/scene_io.h"

namespace fs = std::filesystem;

namespace {
void replay_dir(const fs::path& dir, int& count) {
  if (!fs::is_directory(dir)) return;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    try {
      const granbox::Scene scene = granbox::read_scene_string(text.str(), entry.path().string());
      granbox::validate_packing_request(scene);
      (void)granbox::write_scene_toml(scene);
    } catch (const granbox::InputError&) {
    }
    ++count;
  }
}
}  // namespace

TEST(FuzzRegression, CorpusAndCrashesAreAnsweredWithoutCrashing) {
  int count = 0;
  const fs::path root = fs::path(GRANBOX_SOURCE_DIR) / "tests" / "fuzz";
  replay_dir(root / "crashes", count);
  replay_dir(root / "corpus", count);
  EXPECT_GT(count, 0) << "no corpus found under " << root;
}
