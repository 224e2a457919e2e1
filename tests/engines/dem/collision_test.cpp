// Two-body collisions against Hertz theory: head-on disk-disk and disk-wall (restitution
// within 1%, duration and peak force within 2%), oblique impact on a wall (sliding: Coulomb
// impulse; sticking: angular momentum about the contact point, impulse inside the cone).
#include <gtest/gtest.h>

#include "dem_test_util.h"
#include "engines/dem/dem_settings.h"

namespace granbox {
namespace {

using dem_test::CollisionOutcome;

struct Impact {
  CollisionOutcome outcome;
  Snapshot after;  // state once the bodies have separated
};

// Steps until a contact has been made and lost; returns duration, peak normal force and the
// separating normal speed of `normal_speed`, divided by the approach speed.
template <class NormalSpeed>
Impact collide(Engine& engine, double approach, NormalSpeed normal_speed) {
  Snapshot s;
  bool started = false;
  double peak = 0, begin = 0, end = 0;
  for (int n = 0; n < 2000000; ++n) {
    engine.step();
    engine.snapshot(s, true);
    const bool touching = !s.contacts.empty();
    if (touching && !started) started = true, begin = s.time - 0.5 * engine.dt();
    if (touching) peak = std::max(peak, s.contacts[0].normal_force);
    if (started && !touching) {
      end = s.time - 0.5 * engine.dt();
      break;
    }
  }
  EXPECT_TRUE(started);
  return {{normal_speed(s) / approach, end - begin, peak}, s};
}

void expect_matches(const CollisionOutcome& got, const CollisionOutcome& want, double e) {
  EXPECT_NEAR(got.restitution, e, 0.01 * e);
  EXPECT_NEAR(got.duration, want.duration, 0.02 * want.duration);
  EXPECT_NEAR(got.peak_force, want.peak_force, 0.02 * want.peak_force);
}

struct HeadOn {
  double restitution;
  bool intruders;  // two steel intruders instead of two grains
};

class HeadOnCollision : public ::testing::TestWithParam<HeadOn> {};

TEST_P(HeadOnCollision, MatchesDampedHertz) {
  const HeadOn c = GetParam();
  Scene scene = dem_test::free_scene(0.2, 0.2, 2e-8);
  scene.pairs.grain_grain.restitution = c.restitution;
  scene.pairs.intruder_intruder.restitution = c.restitution;
  const double r = c.intruders ? 0.008 : 0.002;
  const double v = 0.1;  // each body, m/s
  const Disk a =
      c.intruders ? dem_test::intruder(0.1 - r - 1e-5, 0.1) : dem_test::grain(0.1 - r - 1e-5, 0.1);
  const Disk b =
      c.intruders ? dem_test::intruder(0.1 + r + 1e-5, 0.1) : dem_test::grain(0.1 + r + 1e-5, 0.1);
  const Packing packing = dem_test::packing_of(scene, {a, b}, c.intruders ? 2 : 0);
  auto engine = make_dem_engine(scene, packing);
  set_dem_body_velocity(*engine, 0, Vec2(v, 0), 0);
  set_dem_body_velocity(*engine, 1, Vec2(-v, 0), 0);
  const Impact run = collide(*engine, 2 * v, [](const Snapshot& s) {
    return s.bodies[1].velocity.x() - s.bodies[0].velocity.x();
  });
  const Material& m = c.intruders ? scene.intruders.material : scene.grains.material;
  const double h = c.intruders ? scene.intruders.height : scene.grains.height;
  const double mass = disk_mass(m.density, r, h);
  const double ys = dem_test::reduced_youngs(m, m);
  const auto want = c.restitution >= 1
                        ? dem_test::hertz_elastic(ys, r / 2, mass / 2, 2 * v)
                        : dem_test::reference_collision(ys, r / 2, mass / 2, 2 * v, c.restitution);
  expect_matches(run.outcome, want, c.restitution);
}

INSTANTIATE_TEST_SUITE_P(Restitutions, HeadOnCollision,
                         ::testing::Values(HeadOn{0.30, false}, HeadOn{0.56, false},
                                           HeadOn{0.70, false}, HeadOn{0.56, true},
                                           HeadOn{1.0, false}));

// Disk against the bottom glass wall: R* = r, m* = m, Y* of polyurethane-glass.
class WallCollision : public ::testing::TestWithParam<double> {};

TEST_P(WallCollision, MatchesDampedHertz) {
  const double e = GetParam();
  Scene scene = dem_test::free_scene(0.2, 0.2, 2e-8);
  scene.pairs.grain_wall.restitution = e;
  const double r = 0.002, v = 0.2;
  auto engine =
      make_dem_engine(scene, dem_test::packing_of(scene, {dem_test::grain(0.1, r + 1e-5)}));
  set_dem_body_velocity(*engine, 0, Vec2(0, -v), 0);
  const Impact run =
      collide(*engine, v, [](const Snapshot& s) { return s.bodies[0].velocity.y(); });
  const double mass = disk_mass(scene.grains.material.density, r, scene.grains.height);
  const double ys = dem_test::reduced_youngs(scene.grains.material, scene.wall_material);
  expect_matches(run.outcome, dem_test::reference_collision(ys, r, mass, v, e), e);
}

INSTANTIATE_TEST_SUITE_P(Restitutions, WallCollision, ::testing::Values(0.30, 0.70));

// Oblique impact of a grain on the bottom wall, incidence psi = v_t / v_n.
Impact oblique(double psi, Scene& scene, double restitution = 0.7) {
  scene = dem_test::free_scene(0.2, 0.2, 2e-8);
  scene.pairs.grain_wall.restitution = restitution;
  const double r = 0.002, vn = 0.1;
  auto engine =
      make_dem_engine(scene, dem_test::packing_of(scene, {dem_test::grain(0.1, r + 1e-6)}));
  set_dem_body_velocity(*engine, 0, Vec2(psi * vn, -vn), 0);
  return collide(*engine, vn, [](const Snapshot& s) { return s.bodies[0].velocity.y(); });
}

// Gross sliding (psi above mu (1 + e) (1 + 1/k) = 2.04 for e = 0.7): tangential impulse
// mu (1 + e) m v_n, spin mu (1 + e) v_n / (k r). Without damping (e = 1) the law meets it
// within 1%. With e = 0.7 the LIGGGHTS history law gives ~5% more impulse: at first touch the
// spring is below the cap, so the tangential damping (not bounded by the cone) acts, and the
// cap uses |F_n| over the short attractive tail of the damped normal force; allowed 6%.
struct Sliding {
  double restitution;
  double tolerance;  // relative, on the tangential impulse and the spin
};

class ObliqueSliding : public ::testing::TestWithParam<Sliding> {};

TEST_P(ObliqueSliding, FollowsCoulombImpulse) {
  Scene scene;
  const double psi = 4.0;
  const Impact run = oblique(psi, scene, GetParam().restitution);
  const double mu = scene.pairs.grain_wall.friction, e = GetParam().restitution;
  const double vn = 0.1, r = 0.002, k = dem_settings(scene.run).inertia_factor,
               tol = GetParam().tolerance;
  const BodyState& b = run.after.bodies[0];
  EXPECT_NEAR(run.outcome.restitution, e, 0.01 * e);
  const double dv = mu * (1 + e) * vn;
  EXPECT_NEAR(psi * vn - b.velocity.x(), dv, tol * dv);
  const double omega = -mu * (1 + e) * vn / (k * r);
  EXPECT_NEAR(b.omega, omega, tol * std::fabs(omega));
  EXPECT_GT(psi * vn - b.velocity.x(), dv);  // never less than the Coulomb impulse
}

INSTANTIATE_TEST_SUITE_P(Restitutions, ObliqueSliding,
                         ::testing::Values(Sliding{1.0, 0.01}, Sliding{0.7, 0.06}));

TEST(ObliqueImpact, StickingConservesAngularMomentumAboutContact) {
  Scene scene;
  const double psi = 0.5;  // well inside the sticking regime
  const Impact run = oblique(psi, scene);
  const double mu = scene.pairs.grain_wall.friction, e = scene.pairs.grain_wall.restitution;
  const double vn = 0.1, vt = psi * vn, r = 0.002;
  const BodyState& b = run.after.bodies[0];
  // L about a point of the wall: I omega - m r v_x; the wall force passes through it.
  const double before = -b.mass * r * vt;
  const double after = b.inertia * b.omega - b.mass * r * b.velocity.x();
  EXPECT_NEAR(after, before, 0.01 * std::fabs(before));
  // Tangential impulse strictly inside the friction cone, and the spin it produced.
  const double jt = b.mass * std::fabs(b.velocity.x() - vt), jn = b.mass * (1 + e) * vn;
  EXPECT_LT(jt, 0.95 * mu * jn);
  EXPECT_GT(jt, 0.0);
  EXPECT_LT(b.omega, 0.0);
}

}  // namespace
}  // namespace granbox
