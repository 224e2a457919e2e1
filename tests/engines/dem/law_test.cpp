// Contact laws alone and through the engine: static Hertz force, the hertz_disk law, every
// registered law's damping and tangential stiffnesses, the Coulomb reset, the time-step guard,
// periodic x.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "dem_test_util.h"
#include "engines/dem/contact_laws.h"
#include "engines/dem/dem_settings.h"
#include "engines/dem/law_registry.h"

namespace granbox {
namespace {

// Two grains at rest overlapping by delta: the record holds the law's elastic force.
double static_force(const std::string& law, double delta) {
  Scene scene = dem_test::free_scene(0.1, 0.1, 1e-6);
  dem_settings(scene.run).normal_law = law;
  const double r = 0.002;
  const Packing p = dem_test::packing_of(
      scene, {dem_test::grain(0.05, 0.05, r), dem_test::grain(0.05 + 2 * r - delta, 0.05, r)});
  auto engine = make_dem_engine(scene, p);
  Snapshot s;
  engine->snapshot(s, true);
  EXPECT_EQ(s.contacts.size(), 1u);
  EXPECT_NEAR(s.contacts[0].overlap, delta, 1e-15);
  EXPECT_NEAR(s.bodies[1].contact_force.x(), s.contacts[0].normal_force, 1e-15);
  return s.contacts[0].normal_force;
}

TEST(ContactLaw, StaticHertzForce) {
  const Scene scene;
  const double ys = dem_test::reduced_youngs(scene.grains.material, scene.grains.material);
  const double delta = 2e-5, r = 0.001;
  EXPECT_NEAR(static_force("hertz", delta), 4.0 / 3.0 * ys * std::sqrt(r) * std::pow(delta, 1.5),
              1e-12);
}

TEST(ContactLaw, StaticHertzDiskForce) {
  const Scene scene;
  const double ys = dem_test::reduced_youngs(scene.grains.material, scene.grains.material);
  const double delta = 2e-5, r = 0.001, h = 2 * scene.grains.height;
  const double x = delta * r / (2 * h * h);
  const double f = (0.9117 * x * x + 0.2722 * x + 0.003324) / (x * x + 1.524 * x + 0.03159);
  EXPECT_NEAR(static_force("hertz_disk", delta), std::numbers::pi * ys * h * f * delta, 1e-12);
}

// The Hertz-family laws (hertz, hertz_disk): positive force and stiffnesses, and the LIGGGHTS
// convention that ties the damping and tangential stiffnesses to the secant k_n = F / delta:
// S_n = 1.5 k_n (the Hertz ratio 2 / (4/3)), k_t = 6 (G*/Y*) k_n (8 G* / ((4/3) Y*)) and
// S_t = k_t. For the Hertz law S_n is also the tangent dF/d(delta) (finite difference) and
// k_t = 8 G* sqrt(R* delta). (hooke, a linear spring, has its own rules: HookeLaw tests.)
TEST(ContactLaw, TheHertzLawsTieTheirStiffnessesToTheSecant) {
  ASSERT_GE(dem::normal_laws().size(), 2u);
  EXPECT_STREQ(dem::normal_laws()[0].name, "hertz");
  const double ys = 2.76e6, gs = 1.1e6, r = 1e-3, h = 0.0064;
  for (const char* name : {"hertz", "hertz_disk"}) {
    const dem::NormalLawEntry& law = *dem::find_normal_law(name);
    EXPECT_EQ(law.parameters(EngineSettings{}), nullptr) << name;
    for (double delta : {1e-7, 1e-6, 1e-5, 1e-4}) {
      auto eval = [&](double d) {
        return law.evaluate({ys, gs, r, d, std::sqrt(r * d), h}, nullptr, nullptr);
      };
      const dem::NormalSpring s = eval(delta);
      ASSERT_GT(s.force, 0.0);
      const double secant = s.force / delta;
      EXPECT_NEAR(s.damping_stiffness, 1.5 * secant, 1e-12 * secant) << law.name << " " << delta;
      EXPECT_NEAR(s.tangential_stiffness, 6.0 * gs / ys * secant, 1e-12 * secant)
          << law.name << " " << delta;
      EXPECT_EQ(s.tangential_damping_stiffness, s.tangential_stiffness) << law.name;
      if (std::string(law.name) == "hertz") {
        const double step = 1e-4 * delta;
        const double fd = (eval(delta + step).force - eval(delta - step).force) / (2 * step);
        EXPECT_NEAR(s.damping_stiffness, fd, 1e-6 * fd) << delta;
        EXPECT_NEAR(s.tangential_stiffness, 8 * gs * std::sqrt(r * delta), 1e-9 * fd) << delta;
      }
    }
  }
  EXPECT_EQ(dem::find_normal_law("no_such_law"), nullptr);
}

TEST(ContactLaw, CoulombResetKeepsSpringOnTheCone) {
  const double kt = 1000, gamma = 0.5, limit = 0.01;
  const dem::TangentialUpdate stick = dem::tangential_history(0.0, 1e-3, 1e-3, kt, gamma, limit);
  EXPECT_DOUBLE_EQ(stick.spring, 1e-6);
  EXPECT_DOUBLE_EQ(stick.force, -(kt * 1e-6 + gamma * 1e-3));
  const dem::TangentialUpdate slide = dem::tangential_history(2e-5, 1e-3, 1e-3, kt, gamma, limit);
  EXPECT_DOUBLE_EQ(std::fabs(kt * slide.spring), limit);
  EXPECT_DOUBLE_EQ(slide.force, -limit);  // spring alone, no damping
  const dem::TangentialUpdate back = dem::tangential_history(-2e-5, -1e-3, 1e-3, kt, gamma, limit);
  EXPECT_DOUBLE_EQ(back.force, limit);
}

TEST(ContactLaw, DampingBetaMatchesRestitution) {
  EXPECT_NEAR(dem::damping_beta(0.3),
              std::log(0.3) / std::sqrt(std::pow(std::log(0.3), 2) + M_PI * M_PI), 1e-15);
  EXPECT_EQ(dem::damping_beta(1.0), 0.0);
}

TEST(DemEngine, UnknownLawIsInputError) {
  Scene scene = dem_test::free_scene(0.1, 0.1, 1e-6);
  dem_settings(scene.run).normal_law = "linear_spring";
  try {
    make_dem_engine(scene, dem_test::packing_of(scene, {dem_test::grain(0.05, 0.05)}));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.dem.normal_law");
  }
}

TEST(DemEngine, RefusesTimeStepAboveFifthOfRayleighTime) {
  Scene scene = dem_test::free_scene(0.1, 0.1, 1e-6);
  auto rayleigh = [](const Material& m, double r) {
    const double g = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
    return M_PI * r * std::sqrt(m.density / g) / (0.1631 * m.poisson_ratio + 0.8766);
  };
  // The smallest over the grains (small radius) and the intruders (here the steel intruder).
  const double tr =
      std::min(rayleigh(scene.grains.material, 0.002), rayleigh(scene.intruders.material, 0.008));
  EXPECT_NEAR(tr, 8.72e-5, 0.01e-5);
  const Packing p = dem_test::packing_of(scene, {dem_test::grain(0.05, 0.05)});
  dem_settings(scene.run).dt = 0.19 * tr;
  auto ok = make_dem_engine(scene, p);
  EXPECT_NEAR(dem_engine_info(*ok).rayleigh_time, tr, 1e-12 * tr);
  dem_settings(scene.run).dt = 0.21 * tr;
  try {
    make_dem_engine(scene, p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.dem.dt");
  }
  dem_settings(scene.run).dt = dem_settings(Scene().run).dt;  // the paper's 3.2e-6 s is accepted
  EXPECT_NO_THROW(make_dem_engine(scene, p));
}

TEST(DemEngine, PeriodicXContactAcrossTheBoundary) {
  Scene scene = dem_test::free_scene(0.1, 0.1, 1e-6);
  scene.cell.periodic_x = true;
  const Packing p = dem_test::packing_of(
      scene, {dem_test::grain(0.0015, 0.05), dem_test::grain(0.1 - 0.0015, 0.05)});
  auto engine = make_dem_engine(scene, p);
  Snapshot s;
  engine->snapshot(s, true);
  ASSERT_EQ(s.contacts.size(), 1u);
  EXPECT_NEAR(s.contacts[0].overlap, 0.001, 1e-12);
  EXPECT_GT(s.bodies[0].contact_force.x(), 0.0);  // pushed towards +x, away from its image
}

}  // namespace
}  // namespace granbox
