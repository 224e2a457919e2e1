// Runaway detection in whole runs: a truly unstable setting is stopped, and before its state
// turns non-finite; the shipped scenes' physics is not (docs/dem-engine.md and
// docs/box2d-engine.md, "Runaway detection"). Shipped scenes at the paper's size: label long.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <string>

#include "engines/box2d/box2d_settings.h"
#include "engines/dem/dem_settings.h"
#include "engines/engine.h"
#include "prep/packing_prep.h"
#include "run/run_loop.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(GRANBOX_SOURCE_DIR) + "/scenes";

std::string temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("granbox_runaway_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// The N of the first "at step N" in the reason, or -1. (Not std::regex: GCC 12 warns
// -Wmaybe-uninitialized inside libstdc++'s regex under the sanitizer build.)
std::int64_t reported_step(const std::string& reason) {
  const std::string key = "at step ";
  for (std::size_t at = reason.find(key); at != std::string::npos; at = reason.find(key, at + 1)) {
    std::size_t end = at + key.size();
    while (end < reason.size() && std::isdigit(static_cast<unsigned char>(reason[end]))) ++end;
    if (end > at + key.size())
      return std::stoll(reason.substr(at + key.size(), end - at - key.size()));
  }
  return -1;
}

bool finite_state(const Snapshot& s) {
  for (const BodyState& b : s.bodies)
    if (!std::isfinite(b.position.x()) || !std::isfinite(b.position.y()) ||
        !std::isfinite(b.velocity.x()) || !std::isfinite(b.velocity.y()) || !std::isfinite(b.omega))
      return false;
  return true;
}

// The first step at which the engine's state is no longer finite, stepping it alone (the
// engines are deterministic, so this is the step the run would reach), or -1 within `limit`.
std::int64_t first_non_finite_step(const Scene& scene, const Packing& packing, std::int64_t limit) {
  auto engine = make_engine(scene, packing);
  Snapshot s;
  while (engine->steps() < limit) {
    engine->step();
    engine->snapshot(s, false);
    if (!finite_state(s)) return engine->steps();
  }
  return -1;
}

Scene small_scene() {
  Scene scene = read_scene_file(kScenes + "/small.toml");
  scene.output.frames_interval = 0;  // no renderer needed
  scene.output.contacts = false;
  return scene;
}

// The dem engine refuses a step above 20 % of the Rayleigh time before it starts (the scene
// reader and the engine, tests/scene), so its unstable setting here is an absurd thrust:
// 1e4 N on a 5.6 g intruder (12,500 times the paper's 0.8 N) drives it through the grains
// far above their wave speed within tens of steps. The run stops with a runaway at a step
// at which the state is still finite (failed_state.gbs shows where it went wrong).
TEST(RunawayRun, DemAbsurdThrustIsStoppedBeforeItsStateIsNaN) {
  Scene scene = small_scene();
  scene.run.engine = "dem";
  scene.driving.mode = DrivingMode::thrust;
  scene.driving.thrust = 1e4;
  scene.run.duration = 3000 * dem_settings(scene.run).dt;
  const Packing packing = prepare_packing(scene);
  const std::int64_t nan_step = first_non_finite_step(scene, packing, 3000);
  const std::string dir = temp_dir("dem_thrust");
  RunLoop loop(scene, packing, dir, true, nullptr);
  const RunOutcome outcome = loop.run();
  EXPECT_EQ(outcome.status, "failed");
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_NE(outcome.reason.find("runaway"), std::string::npos) << outcome.reason;
  const std::int64_t step = reported_step(outcome.reason);
  ASSERT_GT(step, 0) << outcome.reason;
  // 57 m/s after 1e4 N / 5.6 g x t: t = 32 us = 10 steps; checked every 31 steps.
  EXPECT_LE(step, 62) << outcome.reason;
  if (nan_step > 0) {
    EXPECT_LT(step, nan_step) << outcome.reason;
  }
  EXPECT_TRUE(fs::exists(dir + "/failed_state.gbs"));
  EXPECT_FALSE(fs::exists(dir + "/DONE"));
}

// box2d with an absurd thrust (1e4 N on a 5.6 g intruder, 12,500 times the paper's 0.8 N):
// the intruder is thrown through the grains far above any physical speed; stopped.
TEST(RunawayRun, Box2dAbsurdThrustIsStopped) {
  Scene scene = small_scene();
  scene.driving.mode = DrivingMode::thrust;
  scene.driving.thrust = 1e4;
  box2d_settings(scene.run).dt = 2e-4;
  scene.run.duration = 0.2;
  const Packing packing = prepare_packing(scene);
  const std::string dir = temp_dir("box2d_thrust");
  RunLoop loop(scene, packing, dir, true, nullptr);
  const RunOutcome outcome = loop.run();
  EXPECT_EQ(outcome.status, "failed");
  EXPECT_NE(outcome.reason.find("runaway"), std::string::npos) << outcome.reason;
  const std::int64_t step = reported_step(outcome.reason);
  ASSERT_GT(step, 0) << outcome.reason;
  // 1e4 N / 5.6 g passes the grains' wave speed (57 m/s) within 0.04 ms: the first steps.
  EXPECT_LE(step, 5) << outcome.reason;
}

// The same small cell at the paper's thrust and at constant velocity runs to its own end on
// both engines (the front compacted against the far wall included), well inside the limits.
void expect_sound_run(Scene scene, const std::string& name, const std::string& end) {
  const Packing packing = prepare_packing(scene);
  const std::string dir = temp_dir(name);
  RunLoop loop(scene, packing, dir, true, nullptr);
  const RunOutcome outcome = loop.run();
  EXPECT_EQ(outcome.status, "completed") << name << ": " << outcome.reason;
  EXPECT_EQ(outcome.reason, end) << name;
}

TEST(RunawayRun, SmallThrustRunsReachTheFarWallOnBothEngines) {
  for (const char* engine : {"box2d", "dem"}) {
    Scene scene = small_scene();
    scene.run.engine = engine;
    scene.driving.mode = DrivingMode::thrust;
    scene.driving.thrust = 0.8;
    box2d_settings(scene.run).dt = 2e-4;
    scene.run.duration = 1.0;
    scene.run.sample_interval = 0.005;
    scene.run.stop_at_far_wall = true;
    expect_sound_run(scene, std::string("thrust_") + engine, "far_wall");
  }
}

TEST(RunawayRun, SmallVelocityRunReachesTheFarWallOnBox2d) {
  Scene scene = small_scene();
  scene.run.duration = 10.0;            // 7.5 mm/s: the far wall at ~5.7 s
  box2d_settings(scene.run).dt = 1e-3;  // the constant-velocity scenes' step
  scene.run.sample_interval = 0.1;
  scene.run.stop_at_far_wall = true;
  expect_sound_run(scene, "velocity_box2d", "far_wall");
}

}  // namespace
}  // namespace granbox
