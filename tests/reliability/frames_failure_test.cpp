// Frames are optional: when frame files cannot be written the run still completes its other
// outputs (summary.json, the CSV tables, snapshots, DONE) and says why in the summary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "prep/packing_prep.h"
#include "run/run_loop.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

TEST(FramesFailure, RunCompletesItsOtherOutputsWhenFramesCannotBeWritten) {
  Scene scene = read_scene_file(std::string(GRANBOX_SOURCE_DIR) + "/scenes/small.toml");
  scene.run.duration = 0.3;
  scene.run.drag_skip = 0.1;
  scene.output.frames_interval = 0.1;
  scene.output.frame_width = 120;
  scene.output.frame_height = 120;
  const Packing packing = prepare_packing(scene);
  const fs::path dir = fs::temp_directory_path() / "granbox_frames_failure";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunLoop loop(scene, packing, dir.string(), true, nullptr);
  // The recorder has checked its directory; now nothing can be written there (a file stands
  // where the directory was: refused even to root, unlike a permission).
  fs::remove_all(dir / "frames");
  std::ofstream(dir / "frames") << "not a directory\n";
  const RunOutcome outcome = loop.run();
  EXPECT_EQ(outcome.status, "completed") << outcome.reason;
  EXPECT_EQ(outcome.reason, "duration");
  for (const char* f : {"summary.json", "intruders.csv", "drag.csv", "network.csv", "chains.csv",
                        "trajectories.csv", "DONE"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  const auto s = nlohmann::json::parse(text.str());
  EXPECT_EQ(s["status"], "completed");
  ASSERT_TRUE(s.contains("frames_note")) << s.dump(2);
  EXPECT_NE(s["frames_note"].get<std::string>().find("frame"), std::string::npos);
  EXPECT_GT(s["snapshots_written"].get<int>(), 0);
  EXPECT_TRUE(s["measures"].contains("network"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace granbox
