// Head-on impacts with the hertz_disk law (the DESIgn toolbox disk law). In the paper's regime
// x = delta R* / (2 H^2) stays below ~1e-3, where f(x) = f(0) (1 + O(30 x)): the law is a
// linear spring k0 = pi Y* H f(0). The toolbox (LIGGGHTS USER-SEAICE normal_model_hertz_disk.h)
// damps it as LIGGGHTS damps Hertz, with the secant: gamma = |beta(e)| sqrt(5 k_n m*), i.e. a
// linear dashpot of damping ratio zeta = sqrt(5/4) |beta(e)|, whose restitution is
// exp(-pi zeta / sqrt(1 - zeta^2)), not e: the 5/6 and 3/2 belong to the Hertz exponent (a linear
// spring would need zeta = |beta|). The tests check the closed-form linear spring-dashpot result
// (restitution within 1%, contact duration pi / (omega0 sqrt(1 - zeta^2)) within 1%) and that it
// is below e.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_test_util.h"
#include "engines/dem/dem_settings.h"

namespace granbox {
namespace {

constexpr double f0 = 0.003324 / 0.03159;  // f(0) of the DESIgn rational fit

double beta_of(double e) {
  return std::log(e) / std::sqrt(std::log(e) * std::log(e) + std::numbers::pi * std::numbers::pi);
}

struct LinearDashpot {
  double restitution;  // separation / approach normal speed
  double duration;     // s, from touch to delta = 0 again
};

LinearDashpot linear_dashpot(double stiffness, double reduced_mass, double e) {
  const double zeta = std::sqrt(5.0 / 4.0) * std::fabs(beta_of(e));
  const double damped = std::sqrt(stiffness / reduced_mass) * std::sqrt(1 - zeta * zeta);
  return {std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)),
          std::numbers::pi / damped};
}

Scene disk_law_scene() {
  Scene scene = dem_test::free_scene(0.2, 0.2, 2e-8);
  dem_settings(scene.run).normal_law = "hertz_disk";
  return scene;
}

void expect_linear_dashpot(const dem_test::Measured& got, const LinearDashpot& want, double e) {
  EXPECT_NEAR(got.restitution, want.restitution, 0.01 * want.restitution);
  EXPECT_NEAR(got.duration, want.duration, 0.01 * want.duration);
  EXPECT_LT(got.restitution, e * (1 - 0.5 * (1 - want.restitution / e)));  // visibly below e
}

class HertzDiskHeadOn : public ::testing::TestWithParam<double> {};

TEST_P(HertzDiskHeadOn, GrainsFollowLinearDashpotOfSqrtFiveFourthsBeta) {
  const double e = GetParam(), r = 0.002, v = 0.01;  // each grain, m/s
  Scene scene = disk_law_scene();
  scene.pairs.grain_grain.restitution = e;
  const Packing packing = dem_test::packing_of(
      scene, {dem_test::grain(0.1 - r - 1e-7, 0.1), dem_test::grain(0.1 + r + 1e-7, 0.1)});
  auto engine = make_dem_engine(scene, packing);
  set_dem_body_velocity(*engine, 0, Vec2(v, 0), 0);
  set_dem_body_velocity(*engine, 1, Vec2(-v, 0), 0);
  const dem_test::Measured got = dem_test::measure_contact(*engine, 2 * v, [](const Snapshot& s) {
    return s.bodies[1].velocity.x() - s.bodies[0].velocity.x();
  });
  const Material& m = scene.grains.material;
  const double mass = disk_mass(m.density, r, scene.grains.height);
  const double k0 =
      std::numbers::pi * dem_test::reduced_youngs(m, m) * 2 * scene.grains.height * f0;
  expect_linear_dashpot(got, linear_dashpot(k0, mass / 2, e), e);
}

INSTANTIATE_TEST_SUITE_P(Restitutions, HertzDiskHeadOn, ::testing::Values(0.30, 0.56, 0.70));

// Against a wall: H = 2 h (the mirror-image disk: granbox's choice, the toolbox leaves H unset
// for walls), R* = r, m* = m.
TEST(HertzDiskWall, FollowsLinearDashpotWithMirrorThickness) {
  const double e = 0.7, r = 0.002, v = 0.02;
  Scene scene = disk_law_scene();
  scene.pairs.grain_wall.restitution = e;
  auto engine =
      make_dem_engine(scene, dem_test::packing_of(scene, {dem_test::grain(0.1, r + 1e-7)}));
  set_dem_body_velocity(*engine, 0, Vec2(0, -v), 0);
  const dem_test::Measured got = dem_test::measure_contact(
      *engine, v, [](const Snapshot& s) { return s.bodies[0].velocity.y(); });
  const double mass = disk_mass(scene.grains.material.density, r, scene.grains.height);
  const double ys = dem_test::reduced_youngs(scene.grains.material, scene.wall_material);
  const double k0 = std::numbers::pi * ys * 2 * scene.grains.height * f0;
  expect_linear_dashpot(got, linear_dashpot(k0, mass, e), e);
}

}  // namespace
}  // namespace granbox
