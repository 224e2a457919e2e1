// The hooke law (LIGGGHTS "model hooke" with "tangential history"), a law with a parameter of
// its own (run.dem.hooke.characteristic_velocity, V): a linear spring k_n set so that a head-on
// elastic impact at V reaches the Hertz peak overlap delta_H = (15 m* V^2 / (16 Y*
// sqrt(R*)))^(2/5), damped with gamma_n = -2 beta sqrt(k_n m*). A linear spring-dashpot of damping
// ratio |beta| restitutes exactly e and stays in contact pi / (omega0 sqrt(1 - beta^2)), omega0 =
// sqrt(k_n / m*) (closed forms, written here apart from the engine; tolerances 0.1%: the step
// resolves a contact in ~50,000 steps, and the engine agreed to 2e-5 when this was written). The
// scene keys: required with the law, refused without it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "dem_test_util.h"
#include "engines/dem/contact_laws.h"
#include "engines/dem/dem_settings.h"
#include "engines/dem/law_registry.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

using ::testing::HasSubstr;

double beta_of(double e) {
  return std::log(e) / std::sqrt(std::log(e) * std::log(e) + std::numbers::pi * std::numbers::pi);
}

Scene hooke_scene(double characteristic_velocity) {
  Scene scene = dem_test::free_scene(0.2, 0.2, 2e-8);
  dem_settings(scene.run).normal_law = "hooke";
  dem_settings(scene.run).laws.get<dem::HookeLaw::Parameters>().characteristic_velocity =
      characteristic_velocity;
  return scene;
}

// Two grains head on at relative speed 2 v, for restitution e, with V = 2 v.
dem_test::Measured head_on(double e, double v, double& stiffness, double& reduced_mass) {
  const double r = 0.002;
  Scene scene = hooke_scene(2 * v);
  scene.pairs.grain_grain.restitution = e;
  const Packing packing = dem_test::packing_of(
      scene, {dem_test::grain(0.1 - r - 1e-7, 0.1), dem_test::grain(0.1 + r + 1e-7, 0.1)});
  auto engine = make_dem_engine(scene, packing);
  set_dem_body_velocity(*engine, 0, Vec2(v, 0), 0);
  set_dem_body_velocity(*engine, 1, Vec2(-v, 0), 0);
  const Material& m = scene.grains.material;
  reduced_mass = 0.5 * disk_mass(m.density, r, scene.grains.height);
  const double ys = dem_test::reduced_youngs(m, m), rs = r / 2;
  // The spring whose elastic peak at approach speed V is the Hertz peak overlap.
  const double delta_h =
      std::pow(15 * reduced_mass * 4 * v * v / (16 * ys * std::sqrt(rs)), 2.0 / 5.0);
  stiffness = reduced_mass * 4 * v * v / (delta_h * delta_h);
  return dem_test::measure_contact(*engine, 2 * v, [](const Snapshot& s) {
    return s.bodies[1].velocity.x() - s.bodies[0].velocity.x();
  });
}

class HookeHeadOn : public ::testing::TestWithParam<double> {};

TEST_P(HookeHeadOn, RestitutesEAndLastsTheDampedHalfPeriod) {
  const double e = GetParam();
  double k = 0, mass = 0;
  const dem_test::Measured got = head_on(e, 0.01, k, mass);
  const double zeta = std::fabs(beta_of(e));
  const double duration = std::numbers::pi / (std::sqrt(k / mass) * std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(got.restitution, e, 0.001 * e);
  EXPECT_NEAR(got.duration, duration, 0.001 * duration);
}

INSTANTIATE_TEST_SUITE_P(Restitutions, HookeHeadOn, ::testing::Values(0.30, 0.70, 1.0));

TEST(HookeLaw, TangentialSpringAndDampingAreTheNormalOnes) {
  const dem::NormalLawEntry* law = dem::find_normal_law("hooke");
  ASSERT_NE(law, nullptr);
  EngineSettings laws;
  laws.get<dem::HookeLaw::Parameters>().characteristic_velocity = 0.5;
  const void* p = law->parameters(laws);
  ASSERT_NE(p, nullptr);
  const dem::NormalSpring a = law->evaluate({2.76e6, 1.1e6, 1e-3, 1e-6, 0, 0, 1e-4}, p, nullptr);
  const dem::NormalSpring b = law->evaluate({2.76e6, 1.1e6, 1e-3, 2e-6, 0, 0, 1e-4}, p, nullptr);
  const double kn = a.force / 1e-6;
  EXPECT_NEAR(b.force, 2 * a.force, 1e-12 * b.force);  // linear in the overlap
  EXPECT_EQ(a.tangential_stiffness, kn);               // k_t = k_n
  // gamma_t = gamma_n: the same damping stiffness, 6/5 k_n in the engine's -2 sqrt(5/6) beta
  // sqrt(S m*), i.e. gamma = -2 beta sqrt(k_n m*).
  EXPECT_EQ(a.tangential_damping_stiffness, a.damping_stiffness);
  EXPECT_NEAR(std::sqrt(5.0 / 6.0) * std::sqrt(a.damping_stiffness), std::sqrt(kn), 1e-12 * kn);
}

const std::string kHookeScene =
    "[run]\nengine = \"dem\"\nduration = 1.0\n[run.dem]\nnormal_law = \"hooke\"\n";

TEST(HookeScene, TheLawNeedsItsCharacteristicVelocity) {
  try {
    read_scene_string(kHookeScene, "hooke.toml");
    FAIL() << "hooke without a characteristic velocity was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.dem.normal_law");
    EXPECT_EQ(e.line(), 5);
    EXPECT_THAT(e.what(), HasSubstr("run.dem.hooke.characteristic_velocity"));
  }
}

TEST(HookeScene, ItsParametersWithAnotherLawAreRefused) {
  try {
    read_scene_string(
        "[run.dem]\nnormal_law = \"hertz\"\n[run.dem.hooke]\n"
        "characteristic_velocity = 0.1\n",
        "hertz.toml");
    FAIL() << "hooke's parameter with the hertz law was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.dem.hooke.characteristic_velocity");
    EXPECT_EQ(e.line(), 4);
    EXPECT_THAT(e.what(), HasSubstr("only with run.dem.normal_law = \"hooke\""));
  }
}

TEST(HookeScene, TheResolvedSceneHoldsTheParameterAndReadsBack) {
  const Scene scene = read_scene_string(
      kHookeScene + "[run.dem.hooke]\ncharacteristic_velocity = 0.25\n", "hooke.toml");
  EXPECT_EQ(dem_settings(scene.run).laws.get<dem::HookeLaw::Parameters>().characteristic_velocity,
            0.25);
  const std::string text = write_scene_toml(scene);
  EXPECT_THAT(text, HasSubstr("[run.dem.hooke]\ncharacteristic_velocity = 0.25"));
  Scene back = read_scene_string(text, "back.toml");
  back.source_path = scene.source_path;
  EXPECT_EQ(back, scene);
  // Another law's scene does not write the table, even with the parameter set (its resolved
  // text is as before the law).
  Scene hertz = scene;
  dem_settings(hertz.run).normal_law = "hertz";
  EXPECT_THAT(write_scene_toml(hertz), ::testing::Not(HasSubstr("run.dem.hooke")));
}

}  // namespace
}  // namespace granbox
