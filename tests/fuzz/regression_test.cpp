// Replays the fuzz corpora and every input that once crashed a reader (tests/fuzz/crashes/):
// scene inputs must give a Scene or an InputError; checkpoint, packing and snapshot inputs
// their reader's value or refusal (fuzz/readers.h). The committed seeds must be what this
// build writes, so that the fuzzers start from real files of the current formats.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/error.h"
#include "fuzz/readers.h"
#include "prep/packing_prep.h"
#include "scene/scene_io.h"

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(GRANBOX_SOURCE_DIR) / "tests" / "fuzz";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void scene_input(std::string_view text) {
  try {
    const granbox::Scene scene = granbox::read_scene_string(std::string(text), "replay.toml");
    granbox::validate_packing_request(scene);
    (void)granbox::write_scene_toml(scene);
  } catch (const granbox::InputError&) {
  }
}

int replay_dir(const fs::path& dir, const std::function<void(std::string_view)>& reader) {
  int count = 0;
  if (!fs::is_directory(dir)) return count;
  for (const auto& entry : fs::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    reader(slurp(entry.path()));
    ++count;
  }
  return count;
}

}  // namespace

TEST(FuzzRegression, SceneCorpusAndCrashesAreAnsweredWithoutCrashing) {
  int count = replay_dir(kRoot / "crashes", scene_input);
  count += replay_dir(kRoot / "corpus", scene_input);
  EXPECT_GT(count, 0) << "no corpus found under " << kRoot;
}

TEST(FuzzRegression, BinaryAndPackingCorporaAreAnsweredWithoutCrashing) {
  EXPECT_GT(replay_dir(kRoot / "corpus-checkpoint", granbox::fuzz::checkpoint_input), 0);
  EXPECT_GT(replay_dir(kRoot / "corpus-packing", granbox::fuzz::packing_input), 0);
  EXPECT_GT(replay_dir(kRoot / "corpus-snapshot", granbox::fuzz::snapshot_input), 0);
  replay_dir(kRoot / "crashes-checkpoint", granbox::fuzz::checkpoint_input);
  replay_dir(kRoot / "crashes-packing", granbox::fuzz::packing_input);
  replay_dir(kRoot / "crashes-snapshot", granbox::fuzz::snapshot_input);
}

// The seeds are this build's files (GRANBOX_WRITE_FUZZ_SEEDS=1 rewrites them), and a real
// checkpoint, packing and snapshot pass their reader whole.
TEST(FuzzRegression, SeedsAreThisBuildsFiles) {
  const std::pair<fs::path, std::string> seeds[] = {
      {kRoot / "corpus-checkpoint" / "seed_dem", granbox::fuzz::seed_checkpoint_body("dem")},
      {kRoot / "corpus-packing" / "seed", granbox::fuzz::seed_packing()},
      {kRoot / "corpus-snapshot" / "seed", granbox::fuzz::seed_snapshot()}};
  for (const auto& [path, bytes] : seeds) {
    if (std::getenv("GRANBOX_WRITE_FUZZ_SEEDS")) {
      fs::create_directories(path.parent_path());
      std::ofstream(path, std::ios::binary) << bytes;
    }
    EXPECT_EQ(slurp(path), bytes) << path << " is stale: GRANBOX_WRITE_FUZZ_SEEDS=1 "
                                  << "fuzz_regression_test rewrites it";
  }
  // box2d's state holds Box2D's own bookkeeping, which differs between processes: its seed
  // is written with the others but not compared.
  if (std::getenv("GRANBOX_WRITE_FUZZ_SEEDS"))
    std::ofstream(kRoot / "corpus-checkpoint" / "seed_box2d", std::ios::binary)
        << granbox::fuzz::seed_checkpoint_body("box2d");
  granbox::fuzz::checkpoint_input(granbox::fuzz::seed_checkpoint_body("dem"));
  EXPECT_NO_THROW(granbox::read_packing_text(granbox::fuzz::seed_packing(), "seed"));
}
