// Freezing (docs/box2d-engine.md, Freezing): grains the plate holds at rest become static
// bodies and come back when a load or an approaching body could move them. Each test holds a
// frozen run against the analytic basal rule or against the same run with freezing off.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "box2d_test_scenes.h"
#include "engines/box2d/box2d_settings.h"

namespace granbox::box2d_test {
namespace {

constexpr double kFreezeTime = 0.05;  // s

Scene freezing(Scene scene, double freeze_time = kFreezeTime) {
  box2d_settings(scene.run).freeze_time = freeze_time;
  return scene;
}

int frozen(const Box2dEngine& e) { return e.world_stats().frozen_bodies; }

int steps_for(double seconds, const Engine& e) {
  return static_cast<int>(std::ceil(seconds / e.dt()));
}

// A lone grain at rest freezes once held for freeze_time, not before; frozen, it reports its
// true mass, zero velocity and no plate force.
TEST(Box2dFreeze, GrainAtRestFreezesAfterFreezeTime) {
  const Scene scene = freezing(open_plate_scene());
  auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, {grain(0.1, 0.1)}));
  run_steps(*engine, steps_for(0.9 * kFreezeTime, *engine));
  EXPECT_EQ(frozen(*engine), 0);
  run_steps(*engine, steps_for(0.2 * kFreezeTime, *engine));
  EXPECT_EQ(frozen(*engine), 1);
  const BodyState s = body_state(*engine, 0);
  EXPECT_NEAR(s.mass, grain_mass(scene, 0.002), 1e-9 * s.mass);
  EXPECT_EQ(s.velocity.norm(), 0.0);
  EXPECT_EQ(s.basal_force.norm(), 0.0);
}

// Off by default: nothing freezes.
TEST(Box2dFreeze, OffByDefault) {
  const Scene scene = open_plate_scene();
  auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, {grain(0.1, 0.1)}));
  run_steps(*engine, steps_for(0.3, *engine));
  EXPECT_EQ(frozen(*engine), 0);
}

// A frozen grain pushed below thaw_load x mu_s m g stays frozen and the plate balances the
// push; above mu_s m g it thaws at once and slides with a = (F - mu_d m g) / m, as a grain
// that was never frozen (tests/engines/box2d/basal_test.cpp).
TEST(Box2dFreeze, PushThawsOnlyAboveTheHold) {
  const Scene scene = freezing(open_plate_scene());
  auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, {grain(0.1, 0.1)}));
  run_steps(*engine, steps_for(2 * kFreezeTime, *engine));
  ASSERT_EQ(frozen(*engine), 1);
  const double m = grain_mass(scene, 0.002), g = scene.basal.gravity;
  const double limit = scene.basal.grain.static_coefficient * m * g;
  const Vec2 start = body_state(*engine, 0).position;

  const Vec2 gentle = 0.9 * limit * Vec2(0.6, -0.8);
  engine->set_external_force(0, gentle);
  run_steps(*engine, 200);
  EXPECT_EQ(frozen(*engine), 1);
  BodyState s = body_state(*engine, 0);
  EXPECT_EQ((s.position - start).norm(), 0.0);
  EXPECT_NEAR((s.basal_force + gentle).norm(), 0.0, 1e-9 * limit);

  const double force = 1.2 * limit;
  engine->set_external_force(0, Vec2(force, 0.0));
  engine->step();
  EXPECT_EQ(frozen(*engine), 0);
  run_steps(*engine, 100);
  const BodyState a = body_state(*engine, 0);
  ASSERT_GT(a.velocity.x(), scene.basal.threshold_speed);
  run_steps(*engine, 200);
  const BodyState b = body_state(*engine, 0);
  const double acceleration = (b.velocity.x() - a.velocity.x()) / (200 * engine->dt());
  const double expected = (force - scene.basal.grain.dynamic_coefficient * m * g) / m;
  EXPECT_NEAR(acceleration, expected, 1e-3 * expected);
}

// A grain launched at a frozen one: the struck grain thaws before they touch, and the
// collision ends as it does with freezing off.
TEST(Box2dFreeze, ImpactOnAFrozenGrainMatchesTheUnfrozenRun) {
  struct Result {
    Vec2 a, b;
    int frozen_before = 0;
  };
  const auto run = [](bool freeze) {
    Scene scene = open_plate_scene();
    if (freeze) scene = freezing(scene);
    auto engine = make_box2d_with_diagnostics(
        scene, packing_of(scene, {grain(0.05, 0.1), grain(0.085, 0.1)}));
    engine->set_velocity(0, Vec2(0.6, 0.0), 0.0);
    run_steps(*engine, steps_for(0.06, *engine));  // still 0.35 m/s, 4 mm short of contact
    Result r;
    r.frozen_before = frozen(*engine);
    run_steps(*engine, steps_for(0.3, *engine));
    r.a = body_state(*engine, 0).position;
    r.b = body_state(*engine, 1).position;
    return r;
  };
  const Result off = run(false), on = run(true);
  EXPECT_EQ(on.frozen_before, 1);  // the struck grain was frozen when the other came
  ASSERT_GT((off.b - Vec2(0.085, 0.1)).norm(), 1e-3);  // the struck grain was moved
  EXPECT_NEAR((on.a - off.a).norm(), 0.0, 1e-6);
  EXPECT_NEAR((on.b - off.b).norm(), 0.0, 1e-6);
}

// Frozen grains do not collide in Box2D; snapshots still list their contacts with each other
// and with the walls (zero force), the same pairs as with freezing off.
TEST(Box2dFreeze, FrozenGrainsKeepTheirContactsInSnapshots) {
  const auto pairs = [](bool freeze) {
    Scene scene = open_plate_scene();
    if (freeze) scene = freezing(scene);
    // Touching pairs with 1 um overlap (below Box2D's 5 um slop, so nothing pushes them
    // apart): two grains, and a grain on the left wall.
    const std::vector<Disk> disks{grain(0.1, 0.1), grain(0.1 + 0.004 - 1e-6, 0.1),
                                  grain(0.002 - 1e-6, 0.05)};
    auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, disks));
    run_steps(*engine, steps_for(2 * kFreezeTime, *engine));
    Snapshot s;
    engine->snapshot(s, true);
    std::set<std::pair<int, int>> out;
    for (const ContactRecord& c : s.contacts) {
      out.insert({c.i, c.j});
      if (freeze) {
        EXPECT_EQ(c.normal_force, 0.0);
      }
      EXPECT_NEAR(c.overlap, 1e-6, 2e-7);
    }
    return std::make_pair(out, frozen(*engine));
  };
  const auto [off, none] = pairs(false);
  const auto [on, all] = pairs(true);
  EXPECT_EQ(none, 0);
  EXPECT_EQ(all, 3);
  EXPECT_EQ(off.size(), 2u);
  EXPECT_EQ(on, off);
}

// A row of five touching grains, frozen, pushed at one end along the row. The plate holds the
// row against a push of several single holds mu_s m g (one frozen grain holds only its own:
// the load must pass from grain to grain as they thaw), and above the five grains' hold the
// row slides as one body with a = (F - 5 mu_d m g) / (5 m). Both as with freezing off.
TEST(Box2dFreeze, PushedRowHoldsAndSlidesAsWithoutFreezing) {
  struct Row {
    double travel = 0;    // of the last grain, m
    double velocity = 0;  // of the last grain at the end, m/s
    int frozen_at_push = 0;
  };
  const auto push_row = [](bool freeze, double holds) {
    Scene scene = open_plate_scene();
    if (freeze) scene = freezing(scene);
    std::vector<Disk> disks;
    for (int k = 0; k < 5; ++k) disks.push_back(grain(0.05 + k * (0.004 - 1e-6), 0.1));
    auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, disks));
    run_steps(*engine, steps_for(2 * kFreezeTime, *engine));
    Row r;
    r.frozen_at_push = frozen(*engine);
    const double hold =
        scene.basal.grain.static_coefficient * grain_mass(scene, 0.002) * scene.basal.gravity;
    const double x0 = body_state(*engine, 4).position.x();
    engine->set_external_force(0, Vec2(holds * hold, 0.0));
    run_steps(*engine, steps_for(0.2, *engine));
    const BodyState last = body_state(*engine, 4);
    r.travel = last.position.x() - x0;
    r.velocity = last.velocity.x();
    return r;
  };
  const Scene scene = open_plate_scene();
  const double m = grain_mass(scene, 0.002), g = scene.basal.gravity;
  for (const double holds : {1.5, 3.0, 7.0}) {
    const Row off = push_row(false, holds), on = push_row(true, holds);
    EXPECT_EQ(on.frozen_at_push, 5) << holds;
    EXPECT_EQ(off.frozen_at_push, 0) << holds;
    // Below the hold the row only creeps (the solver's slack: ~1 um at 1.5 holds, 0.1 mm
    // at 3, where the dynamic hold 5 mu_d m g = 2.9 mu_s m g is passed); frozen or not alike.
    EXPECT_NEAR(on.travel, off.travel, 0.05 * std::abs(off.travel) + 1e-7) << holds;
    if (holds < 5) {
      EXPECT_LT(std::abs(off.travel), 2e-4) << holds;
    } else {
      const double hold = scene.basal.grain.static_coefficient * m * g;
      const double a = (holds * hold - 5 * scene.basal.grain.dynamic_coefficient * m * g) / (5 * m);
      EXPECT_NEAR(off.velocity, a * 0.2, 0.02 * a * 0.2) << holds;
      EXPECT_NEAR(on.velocity, off.velocity, 0.01 * off.velocity) << holds;
    }
  }
}

// A checkpoint carries the frozen set and the hold timers: restored, the engine saves the
// same bytes, and a second restore continues identically.
TEST(Box2dFreeze, CheckpointKeepsFrozenGrains) {
  Scene scene = open_plate_scene(0.16, 0.06);
  scene.driving.mode = DrivingMode::velocity;
  scene.driving.velocity = 0.02;
  box2d_settings(scene.run).dt = 1e-3;
  scene = freezing(scene);
  Packing packing = intruder_and_block(scene);
  for (const double x : {0.12, 0.13, 0.14, 0.15})  // at rest, out of the block's way: frozen
    packing.disks.push_back(grain(x, 0.03));
  auto engine = make_box2d_with_diagnostics(scene, packing);
  run_steps(*engine, 300);
  ASSERT_GE(frozen(*engine), 4);
  const std::string saved = engine->save_state();
  auto a = make_box2d_with_diagnostics(scene, packing);
  auto b = make_box2d_with_diagnostics(scene, packing);
  a->restore_state(saved);
  b->restore_state(saved);
  const std::string again = a->save_state();
  ASSERT_EQ(again.size(), saved.size());
  std::size_t first = 0;
  while (first < saved.size() && again[first] == saved[first]) ++first;
  EXPECT_EQ(first, saved.size()) << "the states differ from byte " << first;
  EXPECT_EQ(frozen(*a), frozen(*engine));
  run_steps(*a, 200);
  run_steps(*b, 200);
  EXPECT_TRUE(a->save_state() == b->save_state());
}

// kinematics() (the runaway check's cheap readout) gives the snapshot's bodies, positions
// and velocities to the bit.
TEST(Box2dFreeze, KinematicsMatchSnapshot) {
  Scene scene = freezing(open_plate_scene(0.16, 0.06));
  scene.driving.mode = DrivingMode::velocity;
  scene.driving.velocity = 0.02;
  auto engine = make_box2d_with_diagnostics(scene, intruder_and_block(scene));
  run_steps(*engine, 400);
  Snapshot full, quick;
  engine->snapshot(full, true);
  engine->kinematics(quick);
  ASSERT_EQ(full.bodies.size(), quick.bodies.size());
  EXPECT_TRUE(quick.contacts.empty());
  for (std::size_t i = 0; i < full.bodies.size(); ++i) {
    EXPECT_EQ(full.bodies[i].position, quick.bodies[i].position) << i;
    EXPECT_EQ(full.bodies[i].velocity, quick.bodies[i].velocity) << i;
    EXPECT_EQ(full.bodies[i].mass, quick.bodies[i].mass) << i;
  }
}

}  // namespace
}  // namespace granbox::box2d_test
