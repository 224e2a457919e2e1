// An intruder pushing a hexagonal block of grains: drag, Newton's third law on the contact
// records, momentum balance of the reported forces, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "box2d_test_scenes.h"
#include "engines/box2d/box2d_settings.h"

namespace granbox::box2d_test {
namespace {

Scene pushing_scene(DrivingMode mode) {
  Scene scene = open_plate_scene(0.16, 0.06);
  scene.driving.mode = mode;
  scene.driving.velocity = 0.02;  // m/s
  scene.driving.thrust = 0.3;     // N
  return scene;
}

// Velocity drive into the block: a positive, finite mean drag, at least the basal friction
// of the intruder and of the grains that had to move, and far below a jam.
TEST(Box2dBlock, PushingTheBlockGivesPositiveFiniteDrag) {
  const Scene scene = pushing_scene(DrivingMode::velocity);
  const Packing packing = intruder_and_block(scene);
  auto engine = make_box2d_with_diagnostics(scene, packing);
  run_steps(*engine, 500);  // contact after 25 ms; let the front build up
  double sum = 0.0;
  const int n = 1000;
  std::vector<BodyState> out;
  for (int k = 0; k < n; ++k) {
    engine->step();
    engine->intruders(out);
    sum += out[0].drive_force.x();
  }
  const double drag = sum / n;
  const double m_grain = grain_mass(scene, 0.002);
  const double own_basal =
      scene.basal.intruder.dynamic_coefficient * intruder_mass(scene) * scene.basal.gravity;
  const double block_basal = scene.basal.grain.static_coefficient * m_grain * scene.basal.gravity *
                             (packing.disks.size() - 1);
  EXPECT_TRUE(std::isfinite(drag));
  EXPECT_GT(drag, own_basal + 10 * scene.basal.grain.dynamic_coefficient * m_grain * 9.81);
  EXPECT_LT(drag, own_basal + 2.0 * block_basal);
  EXPECT_EQ(engine->cap_counters().near_cap_steps, 0);
}

Vec2 wall_reactions(const Snapshot& s) {
  Vec2 sum = Vec2::Zero();
  for (const ContactRecord& c : s.contacts)
    if (is_wall(c.j)) sum += force_on_j(c);
  return sum;
}

// Each record's force acts on j and, opposite, on i; summed per body the records give the
// bodies' contact forces; the sum over all bodies is minus the force on the walls.
TEST(Box2dBlock, ContactRecordsObeyNewtonsThirdLaw) {
  const Scene scene = pushing_scene(DrivingMode::velocity);
  auto engine = make_box2d_with_diagnostics(scene, intruder_and_block(scene));
  run_steps(*engine, 1200);
  Snapshot s;
  engine->snapshot(s, true);
  ASSERT_GT(s.contacts.size(), 100u);
  std::vector<Vec2> from_records(s.bodies.size(), Vec2::Zero());
  double scale = 0.0;
  for (const ContactRecord& c : s.contacts) {
    ASSERT_GE(c.normal_force, 0.0);
    ASSERT_NEAR(c.normal.norm(), 1.0, 1e-6);
    ASSERT_GE(c.i, 0);
    ASSERT_TRUE(is_wall(c.j) || c.j > c.i);
    const Vec2 f = force_on_j(c);
    from_records[c.i] -= f;
    if (!is_wall(c.j)) from_records[c.j] += f;
    scale = std::max(scale, f.norm());
  }
  Vec2 total = Vec2::Zero();
  for (const BodyState& b : s.bodies) {
    EXPECT_NEAR((b.contact_force - from_records[b.id]).norm(), 0.0, 1e-9 * scale) << b.id;
    total += b.contact_force;
  }
  EXPECT_NEAR((total + wall_reactions(s)).norm(), 0.0, 1e-9 * scale);
  EXPECT_GT(s.bodies[0].contact_force.norm(), 0.0);
}

// Thrust drive: the reported forces (contact + basal + drive) account for every body's
// momentum change over a step, so they are the forces Box2D actually applied. Tolerance:
// Box2D's float velocities (~1 m/s here) round to ~6e-8 m/s, i.e. m ulp(v) / dt ~ 2e-6 N.
// The readout is that of the step's last Box2D step (docs/box2d-engine.md), so the identity
// holds for a step of one Box2D step: sub-steps off here.
TEST(Box2dBlock, ReportedForcesBalanceMomentumChange) {
  Scene scene = pushing_scene(DrivingMode::thrust);
  box2d_settings(scene.run).max_substeps = 1;
  auto engine = make_box2d_with_diagnostics(scene, intruder_and_block(scene));
  run_steps(*engine, 300);
  Snapshot before, after;
  engine->snapshot(before, false);
  engine->step();
  engine->snapshot(after, false);
  Vec2 momentum_rate = Vec2::Zero(), force = Vec2::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < after.bodies.size(); ++i) {
    const BodyState& b = after.bodies[i];
    momentum_rate += b.mass * (b.velocity - before.bodies[i].velocity) / engine->dt();
    const Vec2 f = b.contact_force + b.basal_force + b.drive_force;
    EXPECT_NEAR((b.mass * (b.velocity - before.bodies[i].velocity) / engine->dt() - f).norm(), 0.0,
                3e-5 * scene.driving.thrust)
        << "body " << i;
    force += f;
    scale = std::max(scale, b.contact_force.norm());
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_NEAR((momentum_rate - force).norm(), 0.0, 3e-5 * scene.driving.thrust);
}

// Same scene and packing: bit-identical snapshots, contacts included.
TEST(Box2dBlock, SameInputGivesIdenticalSnapshots) {
  const Scene scene = pushing_scene(DrivingMode::thrust);
  Snapshot runs[2];
  for (Snapshot& s : runs) {
    auto engine = make_box2d_with_diagnostics(scene, intruder_and_block(scene));
    run_steps(*engine, 400);
    engine->snapshot(s, true);
  }
  ASSERT_EQ(runs[0].bodies.size(), runs[1].bodies.size());
  ASSERT_EQ(runs[0].contacts.size(), runs[1].contacts.size());
  for (std::size_t i = 0; i < runs[0].bodies.size(); ++i) {
    const BodyState &a = runs[0].bodies[i], &b = runs[1].bodies[i];
    ASSERT_EQ(a.position, b.position) << i;
    ASSERT_EQ(a.velocity, b.velocity) << i;
    ASSERT_EQ(a.angle, b.angle) << i;
    ASSERT_EQ(a.omega, b.omega) << i;
    ASSERT_EQ(a.contact_force, b.contact_force) << i;
    ASSERT_EQ(a.basal_force, b.basal_force) << i;
  }
  for (std::size_t k = 0; k < runs[0].contacts.size(); ++k) {
    const ContactRecord &a = runs[0].contacts[k], &b = runs[1].contacts[k];
    ASSERT_EQ(a.i, b.i);
    ASSERT_EQ(a.j, b.j);
    ASSERT_EQ(a.point, b.point);
    ASSERT_EQ(a.normal_force, b.normal_force);
    ASSERT_EQ(a.tangential_force, b.tangential_force);
  }
  EXPECT_GT(runs[0].bodies[0].position.x(), 0.021);  // it moved
}

}  // namespace
}  // namespace granbox::box2d_test
