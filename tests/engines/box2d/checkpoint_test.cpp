// Checkpoints of the box2d engine: a restored engine reproduces the saved state bit for bit,
// continues the step count and the imposed path, is deterministic, and its continuation
// stays within solver tolerance of the uninterrupted run; bad bytes are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "box2d_test_scenes.h"
#include "engines/box2d/box2d_settings.h"

namespace granbox::box2d_test {
namespace {

constexpr int kSaveStep = 600;  // 0.6 s: the far grains sleep, the intruder meets the block
constexpr int kContinue = 200;  // steps after the restore

Scene checkpoint_scene() {
  Scene scene = open_plate_scene(0.16, 0.06);
  scene.driving.mode = DrivingMode::velocity;
  scene.driving.velocity = 0.02;        // m/s
  box2d_settings(scene.run).dt = 1e-3;  // s; sleeping (after 0.5 s) within a short test
  return scene;
}

// The block scene plus five isolated grains in the open right part, which fall asleep after
// 0.5 s at rest.
Packing checkpoint_packing(const Scene& scene) {
  Packing p = intruder_and_block(scene);
  for (int k = 0; k < 5; ++k) p.disks.push_back(grain(0.11 + 0.01 * k, 0.03));
  return p;
}

void expect_same_bodies(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const BodyState& x = a.bodies[i];
    const BodyState& y = b.bodies[i];
    EXPECT_EQ(x.position, y.position) << "body " << i;  // bitwise (== on doubles)
    EXPECT_EQ(x.angle, y.angle) << "body " << i;
    EXPECT_EQ(x.velocity, y.velocity) << "body " << i;
    EXPECT_EQ(x.omega, y.omega) << "body " << i;
    EXPECT_EQ(x.contact_force, y.contact_force) << "body " << i;
    EXPECT_EQ(x.contact_torque, y.contact_torque) << "body " << i;
    EXPECT_EQ(x.basal_force, y.basal_force) << "body " << i;
    EXPECT_EQ(x.basal_torque, y.basal_torque) << "body " << i;
    EXPECT_EQ(x.drive_force, y.drive_force) << "body " << i;
  }
}

Snapshot snap(const Engine& engine) {
  Snapshot s;
  engine.snapshot(s, true);
  return s;
}

struct Saved {
  std::string bytes;  // engine state at kSaveStep
  Snapshot at_save;   // snapshot at kSaveStep
  int awake = 0;      // awake disks at kSaveStep
};

const Saved& saved() {
  static const Saved s = [] {
    const Scene scene = checkpoint_scene();
    auto engine = make_box2d_with_diagnostics(scene, checkpoint_packing(scene));
    run_steps(*engine, kSaveStep);
    Saved out;
    out.bytes = engine->save_state();
    out.at_save = snap(*engine);
    out.awake = engine->world_stats().awake_bodies;
    return out;
  }();
  return s;
}

std::unique_ptr<Box2dEngine> restored() {
  const Scene scene = checkpoint_scene();
  auto engine = make_box2d_with_diagnostics(scene, checkpoint_packing(scene));
  engine->restore_state(saved().bytes);
  return engine;
}

TEST(Box2dCheckpoint, RestoredSnapshotEqualsSavedBitwise) {
  ASSERT_TRUE(make_box2d_engine(checkpoint_scene(), checkpoint_packing(checkpoint_scene()))
                  ->supports_checkpoints());
  auto engine = restored();
  const Snapshot s = snap(*engine);
  expect_same_bodies(saved().at_save, s);
  ASSERT_EQ(s.contacts.size(), saved().at_save.contacts.size());
  EXPECT_GT(s.contacts.size(), 100u);
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    EXPECT_EQ(s.contacts[k].normal_force, saved().at_save.contacts[k].normal_force);
    EXPECT_EQ(s.contacts[k].point, saved().at_save.contacts[k].point);
  }
  EXPECT_GT(saved().at_save.bodies[0].contact_force.norm(), 0.0);  // readout is not zero
  std::vector<BodyState> intruders;
  engine->intruders(intruders);
  EXPECT_EQ(intruders[0].drive_force, saved().at_save.bodies[0].drive_force);
  // Sleeping bodies stay asleep (the isolated grains, at rest for 0.6 s).
  EXPECT_LE(saved().awake, static_cast<int>(s.bodies.size()) - 5);
  EXPECT_EQ(engine->world_stats().awake_bodies, saved().awake);
  // Saving again gives the same bytes.
  EXPECT_EQ(engine->save_state(), saved().bytes);
}

TEST(Box2dCheckpoint, StepsTimeAndImposedPathContinue) {
  const Scene scene = checkpoint_scene();
  auto engine = restored();
  EXPECT_EQ(engine->steps(), kSaveStep);
  EXPECT_EQ(engine->time(), kSaveStep * box2d_settings(scene.run).dt);
  engine->step();
  EXPECT_EQ(engine->steps(), kSaveStep + 1);
  const double t = (kSaveStep + 1) * box2d_settings(scene.run).dt;
  EXPECT_EQ(engine->time(), t);
  // The intruder sits on x0 + V t, rounded once to float in Box2D's millimetres.
  const double cx = 0.5 * scene.cell.length_x;
  const float x_mm = static_cast<float>((0.020 + 0.02 * t - cx) * 1e3);
  EXPECT_EQ(body_state(*engine, 0).position.x(), static_cast<double>(x_mm) / 1e3 + cx);
}

TEST(Box2dCheckpoint, TwoRestoresContinueIdentically) {
  auto a = restored();
  auto b = restored();
  run_steps(*a, kContinue);
  run_steps(*b, kContinue);
  expect_same_bodies(snap(*a), snap(*b));
  EXPECT_EQ(a->save_state(), b->save_state());
}

// The continuation differs from the uninterrupted run (rebuilt contact order, cold basal
// joints): by solver-tolerance amounts after one step (docs: ~1 um for grains moving 25 um
// per step; bound 5 um), then, the packing being chaotic (a 1e-9 N nudge grows to ~1 mm in
// 0.2 s), only statistically: the intruder's mean drag over 0.2 s within 10 %.
TEST(Box2dCheckpoint, ContinuationStaysCloseToUninterruptedRun) {
  const Scene scene = checkpoint_scene();
  auto straight = make_box2d_with_diagnostics(scene, checkpoint_packing(scene));
  run_steps(*straight, kSaveStep);
  auto engine = restored();
  std::vector<BodyState> out;
  double drag = 0.0;
  double drag_reference = 0.0;
  for (int k = 0; k < kContinue; ++k) {
    straight->step();
    engine->step();
    if (k == 0) {
      const Snapshot a = snap(*straight);
      const Snapshot b = snap(*engine);
      double worst = 0.0;
      for (std::size_t i = 0; i < a.bodies.size(); ++i)
        worst = std::max(worst, (a.bodies[i].position - b.bodies[i].position).norm());
      std::printf("first step after restore: max |dx| = %.3g m\n", worst);
      EXPECT_LT(worst, 5e-6);
    }
    straight->intruders(out);
    drag_reference += out[0].drive_force.x();
    engine->intruders(out);
    drag += out[0].drive_force.x();
  }
  std::printf("mean drag over %d steps: restored / uninterrupted = %.4f\n", kContinue,
              drag / drag_reference);
  EXPECT_GT(drag_reference, 0.0);
  EXPECT_NEAR(drag / drag_reference, 1.0, 0.10);
}

TEST(Box2dCheckpoint, BadStatesThrowAndLeaveTheEngineUntouched) {
  const std::string& good = saved().bytes;
  std::string wrong_magic = good;
  wrong_magic[0] ^= 0x5a;
  std::string bad_dt = good;
  bad_dt[8 + 8 + 4] ^= 0x01;  // after magic, disk count, intruder count
  const std::vector<std::string> bad{"",
                                     "garbage",
                                     good.substr(0, good.size() / 2),
                                     good.substr(0, good.size() - 1),
                                     good + "x",
                                     wrong_magic,
                                     bad_dt};
  const Scene scene = checkpoint_scene();
  auto engine = make_box2d_with_diagnostics(scene, checkpoint_packing(scene));
  run_steps(*engine, 3);
  const Snapshot before = snap(*engine);
  for (const std::string& bytes : bad) {
    EXPECT_THROW(engine->restore_state(bytes), std::runtime_error) << bytes.size() << " bytes";
    expect_same_bodies(before, snap(*engine));
    EXPECT_EQ(engine->steps(), 3);
  }
  // A state saved for another packing.
  Packing fewer = checkpoint_packing(scene);
  fewer.disks.pop_back();
  auto other = make_box2d_with_diagnostics(scene, fewer);
  EXPECT_THROW(other->restore_state(good), std::runtime_error);
}

}  // namespace
}  // namespace granbox::box2d_test
