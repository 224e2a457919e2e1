// Masses, per-pair restitution of head-on collisions, refused scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "box2d_test_scenes.h"
#include "core/error.h"
#include "engines/box2d/box2d_settings.h"

namespace granbox::box2d_test {
namespace {

// Box2D's GetMass / GetInertia (reported by the snapshot) are the flat disk's.
TEST(Box2dContact, MassAndInertiaAreFlatDisks) {
  Scene scene = open_plate_scene();
  scene.driving.mode = DrivingMode::thrust;  // a free intruder: its Box2D mass is its own
  auto engine = make_box2d_with_diagnostics(
      scene, packing_of(scene, {intruder(0.05, 0.05), grain(0.1, 0.1), grain(0.15, 0.15, true)}));
  Snapshot s;
  engine->snapshot(s, false);
  ASSERT_EQ(s.bodies.size(), 3u);
  const double rho_h[3] = {7800.0 * 0.0036, 1280.0 * 0.0032, 1280.0 * 0.0032};
  for (int i = 0; i < 3; ++i) {
    const BodyState& b = s.bodies[i];
    const double mass = rho_h[i] * kPi * b.radius * b.radius;
    EXPECT_NEAR(b.mass, mass, 1e-6 * mass) << i;
    EXPECT_NEAR(b.inertia, 0.5 * mass * b.radius * b.radius, 1e-6 * b.inertia) << i;
  }
}

struct Collision {
  double before = 0;  // relative normal velocity before, m/s (< 0: approaching)
  double after = 0;   // after the bodies separated, m/s
};

// Runs until a contact has formed and ended; relative velocity of bodies 0 and 1 along x,
// or of body 0 alone against a wall when there is one body.
Collision collide(Engine& engine) {
  Collision c;
  bool touched = false;
  Snapshot s;
  for (int k = 0; k < 2000; ++k) {
    engine.snapshot(s, true);
    const double v = s.bodies.size() > 1 ? s.bodies[1].velocity.x() - s.bodies[0].velocity.x()
                                         : s.bodies[0].velocity.x();
    if (s.contacts.empty() && !touched) c.before = v;
    if (!s.contacts.empty()) touched = true;
    if (s.contacts.empty() && touched) {
      c.after = v;
      return c;
    }
    engine.step();
  }
  ADD_FAILURE() << "no complete collision";
  return c;
}

// Plate friction off (g = 0) so that the contact alone acts: the restitution is the pair's.
Scene frictionless_plate() {
  Scene scene = open_plate_scene();
  scene.basal.gravity = 0.0;
  return scene;
}

TEST(Box2dContact, GrainGrainRestitutionIsPairValue) {
  const Scene scene = frictionless_plate();
  auto engine =
      make_box2d_with_diagnostics(scene, packing_of(scene, {grain(0.09, 0.1), grain(0.11, 0.1)}));
  engine->set_velocity(0, Vec2(0.25, 0), 0);
  engine->set_velocity(1, Vec2(-0.25, 0), 0);
  const Collision c = collide(*engine);
  EXPECT_NEAR(-c.after / c.before, scene.pairs.grain_grain.restitution, 0.01);
}

TEST(Box2dContact, GrainWallRestitutionIsPairValue) {
  const Scene scene = frictionless_plate();
  auto engine = make_box2d_with_diagnostics(scene, packing_of(scene, {grain(0.01, 0.1)}));
  engine->set_velocity(0, Vec2(-0.3, 0), 0);
  const Collision c = collide(*engine);
  EXPECT_NEAR(-c.after / c.before, scene.pairs.grain_wall.restitution, 0.01);
}

TEST(Box2dContact, GrainIntruderRestitutionIsPairValue) {
  Scene scene = frictionless_plate();
  scene.driving.mode = DrivingMode::thrust;
  scene.driving.thrust = 0.0;  // a free intruder
  auto engine =
      make_box2d_with_diagnostics(scene, packing_of(scene, {intruder(0.1, 0.1), grain(0.12, 0.1)}));
  engine->set_velocity(1, Vec2(-0.3, 0), 0);
  const Collision c = collide(*engine);
  EXPECT_NEAR(-c.after / c.before, scene.pairs.grain_intruder.restitution, 0.01);
}

// Below the restitution threshold an impact is inelastic (Box2D's rule, scene's threshold):
// the grain comes to rest on the wall instead of bouncing.
TEST(Box2dContact, ImpactBelowRestitutionThresholdIsInelastic) {
  const Scene scene = frictionless_plate();
  auto engine =
      make_box2d_with_diagnostics(scene, packing_of(scene, {grain(0.00201, 0.1)}));  // 10 um gap
  const double v0 = 0.5 * box2d_settings(scene.run).restitution_threshold;
  engine->set_velocity(0, Vec2(-v0, 0), 0);
  run_steps(*engine, 200);  // 10 um at v0 = 0.5 mm/s: 20 ms = 100 steps
  Snapshot s;
  engine->snapshot(s, true);
  ASSERT_EQ(s.contacts.size(), 1u);
  EXPECT_EQ(s.contacts[0].j, wall_left);
  EXPECT_NEAR(s.bodies[0].velocity.x(), 0.0, 1e-3 * v0);
}

// A thrust intruder held by the wall through one grain is in static equilibrium: it must come
// to rest and stay there. Each step the thrust gives the resting intruder F_T dt / M of closing
// speed on the grain (3.5 mm/s here, above the 1 mm/s restitution threshold), and Box2D would
// answer it with the pair's restitution every step: the intruder bounces and never rests. With
// push_threshold_factor (default 2) the intruder's contacts are inelastic below 2 F_T dt / M.
TEST(Box2dContact, ThrustIntruderPushedAgainstAWallThroughAGrainRests) {
  for (const double factor : {2.0, 0.0}) {
    Scene scene = open_plate_scene();  // 0.2 m x 0.2 m, plate friction on
    scene.driving.mode = DrivingMode::thrust;
    scene.driving.thrust = 0.1;  // N: more than the intruder's own plate hold (0.039 N)
    box2d_settings(scene.run).push_threshold_factor = factor;
    // The grain touches the right wall, the intruder touches the grain (10 um gaps).
    auto engine = make_box2d_with_diagnostics(
        scene, packing_of(scene, {intruder(0.18799, 0.1), grain(0.19799, 0.1)}));
    run_steps(*engine, 500);  // 0.1 s: the gaps close, the impact is over
    double fastest = 0.0, x_min = 1.0, x_max = 0.0;
    for (int k = 0; k < 500; ++k) {
      engine->step();
      const BodyState b = body_state(*engine, 0);
      fastest = std::max(fastest, std::abs(b.velocity.x()));
      x_min = std::min(x_min, b.position.x());
      x_max = std::max(x_max, b.position.x());
    }
    const double push = scene.driving.thrust * engine->dt() / intruder_mass(scene);  // m/s
    if (factor > 0) {
      EXPECT_LT(fastest, 1e-6) << "at rest against the wall";
      EXPECT_LT(x_max - x_min, 1e-7);
      bool reported = false;
      for (const auto& [key, value] : engine->diagnostics())
        if (key == "intruder_restitution_threshold_m_s") {
          reported = true;
          EXPECT_NEAR(value, factor * push, 1e-6 * push);
        }
      EXPECT_TRUE(reported);
    } else {
      EXPECT_GT(fastest, 0.3 * push) << "without the rule the intruder bounces every step";
    }
  }
}

// Once at rest the pushed intruder, the grain and the plate make an island that Box2D puts to
// sleep (0.5 s below its tolerance): the thrust is not applied to a sleeping intruder, and the
// state stays as it is. Anything that moves it wakes it: the thrust acts again at once.
TEST(Box2dContact, ThrustIntruderAtRestSleepsAndWakesWhenMoved) {
  Scene scene = open_plate_scene();
  scene.driving.mode = DrivingMode::thrust;
  scene.driving.thrust = 0.1;
  auto engine = make_box2d_with_diagnostics(
      scene, packing_of(scene, {intruder(0.18799, 0.1), grain(0.19799, 0.1)}));
  run_steps(*engine, 5000);  // 1 s
  EXPECT_EQ(engine->world_stats().awake_bodies, 0);
  const BodyState rest = body_state(*engine, 0);
  EXPECT_EQ(rest.drive_force, Vec2(scene.driving.thrust, 0.0));
  // At rest: the grain's push and the plate balance the thrust (the readout of the last step).
  EXPECT_NEAR(rest.contact_force.x() + rest.basal_force.x() + rest.drive_force.x(), 0.0,
              1e-3 * scene.driving.thrust);
  run_steps(*engine, 500);
  EXPECT_EQ(body_state(*engine, 0).position, rest.position);  // asleep: nothing moves
  // Pulled back at 5 cm/s: awake, and the thrust brings it back against the grain.
  engine->set_velocity(0, Vec2(-0.05, 0.0), 0.0);
  engine->step();
  EXPECT_GT(engine->world_stats().awake_bodies, 0);
  double x_min = 1.0;
  for (int k = 0; k < 2500; ++k) {
    engine->step();
    x_min = std::min(x_min, body_state(*engine, 0).position.x());
  }
  EXPECT_LT(x_min, rest.position.x() - 1e-5);                                 // it moved back
  EXPECT_NEAR(body_state(*engine, 0).position.x(), rest.position.x(), 2e-5);  // and returned
}

TEST(Box2dContact, PeriodicCellIsRefused) {
  Scene scene = open_plate_scene();
  scene.cell.periodic_x = true;
  Packing packing = packing_of(scene, {grain(0.1, 0.1)});
  packing.periodic_x = true;
  try {
    make_box2d_with_diagnostics(scene, packing);
    FAIL() << "periodic scene accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "cell.periodic_x");
  }
}

}  // namespace
}  // namespace granbox::box2d_test
