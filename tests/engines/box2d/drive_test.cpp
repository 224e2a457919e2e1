// Driving: imposed velocity and constant thrust; the per-step motion cap counter.
#include <gtest/gtest.h>

#include <cmath>

#include "box2d_test_scenes.h"
#include "engines/box2d/box2d_settings.h"

namespace granbox::box2d_test {
namespace {

Scene block_scene(DrivingMode mode) {
  Scene scene = open_plate_scene(0.16, 0.06);
  scene.driving.mode = mode;
  scene.driving.velocity = 0.02;  // m/s, fast enough to push the block within the test
  scene.driving.thrust = 0.2;     // N
  return scene;
}

// The velocity-driven intruder keeps V exactly, its y, and its path x0 + V t, while it
// pushes the block; with fixed rotation it does not turn.
void expect_imposed_motion(bool fix_rotation) {
  Scene scene = block_scene(DrivingMode::velocity);
  scene.driving.fix_rotation = fix_rotation;
  const Packing packing = intruder_and_block(scene);
  auto engine = make_box2d_with_diagnostics(scene, packing);
  const Vec2 start = packing.disks[0].position;
  const double v = scene.driving.velocity;
  std::vector<BodyState> intruders;
  double max_drive = 0.0;
  for (int k = 0; k < 1500; ++k) {
    engine->step();
    engine->intruders(intruders);
    ASSERT_EQ(intruders.size(), 1u);
    const BodyState& s = intruders[0];
    ASSERT_NEAR(s.velocity.x(), v, 1e-6 * v) << "step " << k;
    ASSERT_EQ(s.velocity.y(), 0.0) << "step " << k;
    ASSERT_NEAR(s.position.y(), start.y(), 1e-9) << "step " << k;
    ASSERT_NEAR(s.position.x(), start.x() + v * engine->time(), 1e-8) << "step " << k;
    if (fix_rotation) {
      ASSERT_EQ(s.omega, 0.0);
    }
    max_drive = std::max(max_drive, s.drive_force.x());
  }
  // It reached the block (0.5 mm gap at 20 mm/s: 25 ms of the 0.3 s) and had to push.
  const double own_basal =
      scene.basal.intruder.dynamic_coefficient * intruder_mass(scene) * scene.basal.gravity;
  EXPECT_GT(max_drive, 1.5 * own_basal);
}

TEST(Box2dDrive, VelocityDrivenIntruderKeepsVelocityAndY) { expect_imposed_motion(true); }
TEST(Box2dDrive, VelocityDrivenFreeRotationKeepsVelocityAndY) { expect_imposed_motion(false); }

// Alone on the plate the velocity drive supplies exactly the dynamic basal friction.
TEST(Box2dDrive, VelocityDriveForceOfLoneIntruderIsBasalFriction) {
  Scene scene = block_scene(DrivingMode::velocity);
  auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, {intruder(0.05, 0.03)}));
  run_steps(*engine, 10);
  std::vector<BodyState> out;
  engine->intruders(out);
  const double basal =
      scene.basal.intruder.dynamic_coefficient * intruder_mass(scene) * scene.basal.gravity;
  EXPECT_NEAR(out[0].drive_force.x(), basal, 1e-9);
  EXPECT_NEAR(out[0].basal_force.x(), -basal, 1e-9);
  EXPECT_EQ(out[0].contact_force.norm(), 0.0);
}

// A lone thrust-driven intruder accelerates at (F_T - mu_d m g) / m along +x.
TEST(Box2dDrive, ThrustAcceleratesLoneIntruder) {
  Scene scene = block_scene(DrivingMode::thrust);
  scene.basal.intruder = {0.7, 0.5};  // distinct static and dynamic values
  auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, {intruder(0.03, 0.03)}));
  const double m = intruder_mass(scene);
  run_steps(*engine, 20);
  std::vector<BodyState> a, b;
  engine->intruders(a);
  run_steps(*engine, 100);
  engine->intruders(b);
  const double expected =
      (scene.driving.thrust - scene.basal.intruder.dynamic_coefficient * m * 9.81) / m;
  const double measured = (b[0].velocity.x() - a[0].velocity.x()) / (100 * engine->dt());
  EXPECT_NEAR(measured, expected, 1e-3 * expected);
  EXPECT_EQ(b[0].drive_force, Vec2(scene.driving.thrust, 0.0));
  EXPECT_NEAR(b[0].velocity.y(), 0.0, 1e-12);
  EXPECT_EQ(engine->cap_counters().near_cap_steps, 0);
}

// 0.8 N on a lone intruder at dt = 1 ms: it passes 1 m/s (half of Box2D's 2 mm/step cap)
// after ~8 ms; the engine must count those steps. At dt = 0.2 ms over the same 20 ms the
// cap is 10 m/s and is never approached. Sub-steps off: they would keep it from the cap.
TEST(Box2dDrive, CountsStepsNearTheTranslationCap) {
  for (const double dt : {1e-3, 2e-4}) {
    Scene scene = block_scene(DrivingMode::thrust);
    scene.driving.thrust = 0.8;
    box2d_settings(scene.run).dt = dt;
    box2d_settings(scene.run).max_substeps = 1;
    auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, {intruder(0.02, 0.03)}));
    run_steps(*engine, static_cast<int>(std::lround(0.02 / dt)));
    const Box2dCapCounters caps = engine->cap_counters();
    if (dt == 1e-3) {
      EXPECT_GT(caps.near_cap_steps, 5);
      EXPECT_GE(caps.max_translation_fraction, 0.5);
    } else {
      EXPECT_EQ(caps.near_cap_steps, 0);
      EXPECT_LT(caps.max_translation_fraction, 0.5);
    }
  }
}

// Sub-steps: the same 0.8 N intruder at dt = 1 ms. Each step is split so that no Box2D step
// moves it more than substep_motion small-grain radii (0.1 x 2 mm = 0.2 mm at the split's
// start; it accelerates by F/m h within the step, 0.14 m/s per ms here), the split follows
// its speed (v dt / 0.2 mm), and the motion is the same as without the split: constant
// acceleration (F - mu_d m g) / m, whatever the Box2D step.
TEST(Box2dDrive, SubstepsFollowTheFastestBody) {
  Scene scene = block_scene(DrivingMode::thrust);
  scene.driving.thrust = 0.8;
  box2d_settings(scene.run).dt = 1e-3;
  auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, {intruder(0.02, 0.03)}));
  const double r_small = 0.5 * scene.grains.small_diameter;
  const double allowed = box2d_settings(scene.run).substep_motion * r_small;  // m per Box2D step
  std::int64_t box2d_steps_before = 0;
  Snapshot s;
  for (int k = 0; k < 20; ++k) {
    engine->snapshot(s, false);
    const double v = s.bodies[0].velocity.norm();
    engine->step();
    const Box2dCapCounters caps = engine->cap_counters();
    const std::int64_t split = caps.substeps - box2d_steps_before;
    box2d_steps_before = caps.substeps;
    EXPECT_EQ(split, std::max<std::int64_t>(
                         1, static_cast<std::int64_t>(std::ceil(v * 1e-3 / allowed - 1e-9))))
        << "step " << k << ", v = " << v;
    EXPECT_LE(v * 1e-3 / static_cast<double>(split), allowed * (1 + 1e-6));
  }
  EXPECT_GT(engine->cap_counters().substepped_steps, 10);
  EXPECT_EQ(engine->cap_counters().near_cap_steps, 0);
  engine->snapshot(s, false);
  const BodyState& b = s.bodies[0];
  const double a =
      (0.8 - scene.basal.intruder.dynamic_coefficient * b.mass * scene.basal.gravity) / b.mass;
  EXPECT_NEAR(b.velocity.x(), a * 0.02, 0.01 * a * 0.02);
}

}  // namespace
}  // namespace granbox::box2d_test
