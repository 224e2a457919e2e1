// The walton_braun law, a law with history of its own (the largest overlap of each contact,
// ContactList::law_state): loading along k1, unloading along k2 = k1 / e^2. Without viscous
// damping a head-on impact restitutes e = sqrt(k1/k2) exactly, and the contact lasts a quarter
// period on each branch plus the free flight from delta_0 = delta_max (1 - e^2) back to zero
// overlap (closed forms, written here apart from the engine). The history must survive the
// Verlet-list rebuilds during a contact (a small skin rebuilds many times per impact: a lost
// delta_max would put the unloading back on k1 and give e = 1) and a checkpoint.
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

constexpr double kLoading = 2000.0;  // k1, N/m
constexpr double kRadius = 0.002;    // m

Scene walton_braun_scene(double e, double skin) {
  Scene scene = dem_test::free_scene(0.2, 0.2, 1e-6);
  dem_settings(scene.run).normal_law = "walton_braun";
  dem_settings(scene.run).skin = skin;
  dem_settings(scene.run).laws.get<dem::WaltonBraunLaw::Parameters>().loading_stiffness = kLoading;
  scene.pairs.grain_grain.restitution = e;
  return scene;
}

std::unique_ptr<Engine> head_on_engine(const Scene& scene, double v) {
  const Packing packing = dem_test::packing_of(scene, {dem_test::grain(0.1 - kRadius - 1e-7, 0.1),
                                                       dem_test::grain(0.1 + kRadius + 1e-7, 0.1)});
  auto engine = make_dem_engine(scene, packing);
  set_dem_body_velocity(*engine, 0, Vec2(v, 0), 0);
  set_dem_body_velocity(*engine, 1, Vec2(-v, 0), 0);
  return engine;
}

double relative_speed(const Snapshot& s) {
  return s.bodies[1].velocity.x() - s.bodies[0].velocity.x();
}

struct Case {
  double restitution;
  double skin;  // m
};

class WaltonBraunHeadOn : public ::testing::TestWithParam<Case> {};

TEST_P(WaltonBraunHeadOn, RestitutesSqrtK1OverK2AndLastsBothQuarterPeriods) {
  const Case c = GetParam();
  const double v = 0.01, approach = 2 * v;
  const Scene scene = walton_braun_scene(c.restitution, c.skin);
  auto engine = head_on_engine(scene, v);
  const dem_test::Measured got = dem_test::measure_contact(*engine, approach, relative_speed);
  const double m = 0.5 * disk_mass(scene.grains.material.density, kRadius, scene.grains.height);
  const double k2 = kLoading / (c.restitution * c.restitution);
  const double largest = approach * std::sqrt(m / kLoading);  // delta_max
  const double flight = largest * (1 - kLoading / k2) / (c.restitution * approach);
  const double duration =
      0.5 * std::numbers::pi * (std::sqrt(m / kLoading) + std::sqrt(m / k2)) + flight;
  EXPECT_NEAR(got.restitution, c.restitution, 0.002 * c.restitution);
  EXPECT_NEAR(got.duration, duration, 0.002 * duration);
  if (c.skin < 1e-5) {
    EXPECT_GT(dem_engine_info(*engine).list_rebuilds, 10);  // during the impact
  }
}

INSTANTIATE_TEST_SUITE_P(Restitutions, WaltonBraunHeadOn,
                         ::testing::Values(Case{0.3, 5e-4}, Case{0.7, 5e-4}, Case{1.0, 5e-4},
                                           Case{0.5, 2e-7}));

// A state saved during an impact (history mid-way) continues bit for bit.
TEST(WaltonBraunLaw, ACheckpointInTheMiddleOfAnImpactCarriesTheHistory) {
  const Scene scene = walton_braun_scene(0.5, 5e-4);
  auto engine = head_on_engine(scene, 0.01);
  Snapshot s;
  do {
    engine->step();
    engine->snapshot(s, true);
  } while (s.contacts.empty() || relative_speed(s) < 0);  // into the unloading
  const std::string state = engine->save_state();
  auto restored = head_on_engine(scene, 0.01);
  restored->restore_state(state);
  for (int n = 0; n < 3000; ++n) engine->step(), restored->step();
  Snapshot a, b;
  engine->snapshot(a, false), restored->snapshot(b, false);
  EXPECT_EQ(a.bodies[0].velocity.x(), b.bodies[0].velocity.x());
  EXPECT_EQ(a.bodies[1].position.x(), b.bodies[1].position.x());
  EXPECT_NEAR(relative_speed(a), 0.5 * 0.02, 0.002 * 0.01);  // it did rebound at e
}

TEST(WaltonBraunScene, TheLawNeedsItsStiffnessAndAStepThatResolvesIt) {
  const std::string law =
      "[run]\nengine = \"dem\"\nduration = 1.0\n[run.dem]\n"
      "normal_law = \"walton_braun\"\n";
  try {
    read_scene_string(law, "wb.toml");
    FAIL() << "walton_braun without k1 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.dem.normal_law");
    EXPECT_THAT(e.what(), HasSubstr("loading_stiffness"));
  }
  // The paper's small grains (m* = 1.6e-5 kg) and e = 0.3: k1 = 1e6 N/m gives k2 = 1.1e7 N/m,
  // a half period of 3.8e-6 s, so the paper's 3.2e-6 s step is refused.
  try {
    read_scene_string(law + "[run.dem.walton_braun]\nloading_stiffness = 1e6\n", "wb.toml");
    FAIL() << "a step that does not resolve k2 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "run.dem.walton_braun.loading_stiffness");
    EXPECT_THAT(e.what(), HasSubstr("half period"));
  }
  const Scene ok =
      read_scene_string(law + "[run.dem.walton_braun]\nloading_stiffness = 1e4\n", "wb.toml");
  EXPECT_EQ(dem_settings(ok.run).laws.get<dem::WaltonBraunLaw::Parameters>().loading_stiffness,
            1e4);
}

}  // namespace
}  // namespace granbox
