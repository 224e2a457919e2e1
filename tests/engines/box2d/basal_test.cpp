// Basal (plate) friction of a lone disk against the analytic rule of src/core/basal.h.
#include <gtest/gtest.h>

#include <cmath>

#include "box2d_test_scenes.h"

namespace granbox::box2d_test {
namespace {

struct LoneGrain {
  Scene scene = open_plate_scene();
  std::unique_ptr<Box2dEngine> engine;
  double mass = 0;
  double radius = 0.002;
  LoneGrain() {
    engine = make_box2d_with_diagnostics(scene, packing_of(scene, {grain(0.1, 0.1)}));
    mass = grain_mass(scene, radius);
  }
  double g() const { return scene.basal.gravity; }
  const BasalFriction& mu() const { return scene.basal.grain; }
};

// A grain launched at v0 slides v0^2 / (2 mu_d g) before it stops.
TEST(Box2dBasal, LaunchedGrainStopsAfterAnalyticDistance) {
  LoneGrain t;
  const Vec2 v0(0.12, 0.16);  // |v0| = 0.2 m/s
  t.engine->set_velocity(0, v0, 0.0);
  const Vec2 start = body_state(*t.engine, 0).position;
  int steps = 0;
  while (body_state(*t.engine, 0).velocity.norm() > 0.0 && steps < 2000) {
    t.engine->step();
    ++steps;
  }
  const BodyState end = body_state(*t.engine, 0);
  ASSERT_EQ(end.velocity.norm(), 0.0) << "still moving after " << steps << " steps";
  const double expected = v0.squaredNorm() / (2.0 * t.mu().dynamic_coefficient * t.g());
  const Vec2 travel = end.position - start;
  EXPECT_NEAR(travel.norm(), expected, 0.02 * expected);
  EXPECT_NEAR(travel.normalized().dot(v0.normalized()), 1.0, 1e-6);  // along v0
  // Stopping time v0 / (mu_d g), to within two steps.
  const double stop_time = v0.norm() / (t.mu().dynamic_coefficient * t.g());
  EXPECT_NEAR(t.engine->time(), stop_time, 2.0 * t.engine->dt());
}

// Below mu_s m g the plate holds the grain at rest, step after step, with a basal force
// that balances the push exactly.
TEST(Box2dBasal, PushBelowStaticLimitHoldsGrain) {
  LoneGrain t;
  const double limit = t.mu().static_coefficient * t.mass * t.g();
  const Vec2 push = 0.95 * limit * Vec2(0.6, -0.8);
  t.engine->set_external_force(0, push);
  const Vec2 start = body_state(*t.engine, 0).position;
  for (int k = 0; k < 5000; ++k) {
    t.engine->step();
    if (k % 500 != 0) continue;
    const BodyState s = body_state(*t.engine, 0);
    ASSERT_LT((s.position - start).norm(), 1e-9) << "step " << k;
    ASSERT_EQ(s.velocity.norm(), 0.0) << "step " << k;
    EXPECT_NEAR((s.basal_force + push).norm(), 0.0, 1e-5 * limit);
  }
}

// Above mu_s m g the grain slides; once faster than v' the dynamic coefficient acts:
// a = (F - mu_d m g) / m.
TEST(Box2dBasal, PushAboveStaticLimitSlidesWithDynamicFriction) {
  LoneGrain t;
  const double limit = t.mu().static_coefficient * t.mass * t.g();
  const double force = 1.2 * limit;
  t.engine->set_external_force(0, Vec2(force, 0.0));
  run_steps(*t.engine, 100);
  const BodyState a = body_state(*t.engine, 0);
  ASSERT_GT(a.velocity.x(), t.scene.basal.threshold_speed);
  run_steps(*t.engine, 200);
  const BodyState b = body_state(*t.engine, 0);
  const double acceleration = (b.velocity.x() - a.velocity.x()) / (200 * t.engine->dt());
  const double expected = (force - t.mu().dynamic_coefficient * t.mass * t.g()) / t.mass;
  EXPECT_NEAR(acceleration, expected, 1e-3 * expected);
  EXPECT_NEAR(b.basal_force.x(), -t.mu().dynamic_coefficient * t.mass * t.g(), 1e-4 * limit);
  EXPECT_NEAR(b.velocity.y(), 0.0, 1e-12);
}

// A disk spinning in place slides on the plate (its rim is faster than v'): the basal torque
// mu_d m g 2r/3 decelerates it at d(omega)/dt = -(4/3) mu_d g / r, and it stops.
TEST(Box2dBasal, SpinningGrainDeceleratesAtAnalyticRate) {
  LoneGrain t;
  const double omega0 = 50.0;
  t.engine->set_velocity(0, Vec2::Zero(), omega0);
  const int n = 40;
  run_steps(*t.engine, n);
  const BodyState s = body_state(*t.engine, 0);
  const double rate = 4.0 / 3.0 * t.mu().dynamic_coefficient * t.g() / t.radius;
  EXPECT_NEAR(s.omega, omega0 - rate * n * t.engine->dt(), 1e-3 * omega0);
  const double torque = t.mu().dynamic_coefficient * t.mass * t.g() * 2.0 * t.radius / 3.0;
  EXPECT_NEAR(s.basal_torque, -torque, 1e-4 * torque);
  EXPECT_EQ(s.velocity.norm(), 0.0);  // spin alone does not move the centre
  run_steps(*t.engine, 100);          // omega0 / rate = 19 ms < 28 ms
  EXPECT_EQ(body_state(*t.engine, 0).omega, 0.0);
}

}  // namespace
}  // namespace granbox::box2d_test
