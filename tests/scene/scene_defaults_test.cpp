// The defaults of an empty scene file are the paper's setup (docs/physical-setup.md).
#include <gtest/gtest.h>

#include "core/rayleigh.h"
#include "engines/dem/dem_settings.h"
#include "scene/scene_io.h"
#include "scene_compare.h"

namespace granbox {
namespace {

TEST(SceneDefaults, EmptyFileGivesTheStructDefaults) {
  const Scene read = read_scene_string("", "empty.toml");
  Scene expected;
  testing::expect_same_scene(read, expected);
  EXPECT_EQ(read.source_path, "empty.toml");
}

// The pattern classifier's thresholds (docs/measurements.md), as scene keys.
TEST(SceneDefaults, PatternThresholdsAreTheDocumentedOnesAndAreSceneKeys) {
  const Scene s = read_scene_string("", "empty.toml");
  EXPECT_EQ(s.measure.pattern.contact_gap, 0.25);
  EXPECT_EQ(s.measure.pattern.kept_tolerance, 0.25);
  EXPECT_EQ(s.measure.pattern.settle_tolerance, 0.10);
  EXPECT_EQ(s.measure.pattern.final_fraction, 0.10);
  const Scene set = read_scene_string(
      "[measure.pattern]\ncontact_gap = 0.5\nkept_tolerance = 0.1\nsettle_tolerance = 0.2\n"
      "final_fraction = 0.3\n",
      "pattern.toml");
  EXPECT_EQ(set.measure.pattern.contact_gap, 0.5);
  EXPECT_EQ(set.measure.pattern.kept_tolerance, 0.1);
  EXPECT_EQ(set.measure.pattern.settle_tolerance, 0.2);
  EXPECT_EQ(set.measure.pattern.final_fraction, 0.3);
}

TEST(SceneDefaults, GeometryIsThePapers) {
  const Scene s = read_scene_string("", "empty.toml");
  EXPECT_EQ(s.cell.length_x, 0.4);
  EXPECT_EQ(s.cell.length_y, 0.4);
  EXPECT_FALSE(s.cell.periodic_x);
  EXPECT_EQ(s.grains.small_diameter, 0.004);
  EXPECT_EQ(s.grains.large_diameter, 0.005);
  EXPECT_EQ(s.grains.height, 0.0032);
  EXPECT_EQ(s.grains.split, SizeSplit::by_area);  // equal areas of small and large grains
  EXPECT_EQ(s.grains.large_fraction, 0.5);
  EXPECT_EQ(s.grains.packing_fraction, 0.76);
  EXPECT_FALSE(s.grains.count.has_value());
  EXPECT_EQ(s.intruders.diameter, 0.016);
  EXPECT_EQ(s.intruders.height, 0.0036);
  EXPECT_EQ(s.intruders.arrangement, Arrangement::single);
  EXPECT_EQ(s.intruders.start, Vec2(0.1, 0.2));  // Lx/4, Ly/2
}

TEST(SceneDefaults, MaterialsAreThePapers) {
  const Scene s = read_scene_string("", "empty.toml");
  EXPECT_EQ(s.grains.material.name, "polyurethane");
  EXPECT_EQ(s.grains.material.youngs_modulus, 4.14e6);
  EXPECT_EQ(s.grains.material.poisson_ratio, 0.50);
  EXPECT_EQ(s.grains.material.density, 1280.0);
  EXPECT_EQ(s.intruders.material.name, "steel");
  EXPECT_EQ(s.intruders.material.youngs_modulus, 1.96e9);
  EXPECT_EQ(s.intruders.material.poisson_ratio, 0.29);
  EXPECT_EQ(s.intruders.material.density, 7800.0);
  EXPECT_EQ(s.wall_material.name, "glass");
  EXPECT_EQ(s.wall_material.youngs_modulus, 0.64e11);
  EXPECT_EQ(s.wall_material.poisson_ratio, 0.23);
  EXPECT_EQ(s.wall_material.density, 2500.0);
}

TEST(SceneDefaults, CoefficientsAreThePapers) {
  const Scene s = read_scene_string("", "empty.toml");
  EXPECT_EQ(s.pairs.grain_grain.restitution, 0.30);
  EXPECT_EQ(s.pairs.grain_grain.friction, 1.20);
  EXPECT_EQ(s.pairs.grain_intruder.restitution, 0.70);
  EXPECT_EQ(s.pairs.grain_intruder.friction, 1.80);
  EXPECT_EQ(s.pairs.grain_wall.restitution, 0.70);
  EXPECT_EQ(s.pairs.grain_wall.friction, 0.40);
  EXPECT_EQ(s.pairs.intruder_intruder.restitution, 0.56);
  EXPECT_EQ(s.pairs.intruder_intruder.friction, 0.57);
  EXPECT_EQ(s.basal.grain.static_coefficient, 0.70);
  EXPECT_EQ(s.basal.grain.dynamic_coefficient, 0.40);
  EXPECT_EQ(s.basal.intruder.static_coefficient, 0.70);
  EXPECT_EQ(s.basal.intruder.dynamic_coefficient, 0.70);
  EXPECT_EQ(s.basal.threshold_speed, 5e-4);
  EXPECT_EQ(s.basal.gravity, 9.81);
}

TEST(SceneDefaults, DrivingAndStepAreThePapers) {
  const Scene s = read_scene_string("", "empty.toml");
  EXPECT_EQ(s.driving.mode, DrivingMode::velocity);
  EXPECT_EQ(s.driving.velocity, 2.7e-3);
  EXPECT_EQ(s.driving.thrust, 0.8);
  EXPECT_EQ(dem_settings(s.run).dt, 3.2e-6);
}

TEST(SceneDefaults, StartFollowsTheCell) {
  const Scene s = read_scene_string("[cell]\nLx = 0.8\nLy = 0.3\n", "cell.toml");
  EXPECT_EQ(s.intruders.start, Vec2(0.2, 0.15));
}

TEST(SceneDefaults, IntegersAreAcceptedAsFloats) {
  const Scene s = read_scene_string("[cell]\nLx = 1\n", "int.toml");
  EXPECT_EQ(s.cell.length_x, 1.0);
}

// Reference values by hand: T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766), G = E/(2(1+nu)).
TEST(Rayleigh, MatchesHandComputedValues) {
  const Material polyurethane{"polyurethane", 4.14e6, 0.5, 1280.0};
  const Material steel{"steel", 1.96e9, 0.29, 7800.0};
  EXPECT_NEAR(rayleigh_time(polyurethane, 0.002), 1.99715516e-4, 1e-12);
  EXPECT_NEAR(rayleigh_time(steel, 0.008), 8.71654710e-5, 1e-12);
  const Scene defaults;
  EXPECT_NEAR(scene_rayleigh_time(defaults), 8.71654710e-5, 1e-12);  // the intruder's is shorter
}

TEST(Rayleigh, PaperStepIsUnderTenPercent) {
  const Scene s = read_scene_string("[run]\nengine = \"dem\"\n", "dem.toml");
  EXPECT_LT(dem_settings(s.run).dt, 0.1 * scene_rayleigh_time(s));
  EXPECT_TRUE(scene_warnings(s).empty());
}

TEST(Rayleigh, WarnsBetweenTenAndTwentyPercent) {
  // 0.1 T_R = 8.7e-6 s < 1.2e-5 s < 0.2 T_R = 1.74e-5 s
  const Scene s = read_scene_string("[run]\nengine = \"dem\"\n[run.dem]\ndt = 1.2e-5\n", "w.toml");
  const auto warnings = scene_warnings(s);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("10% of the Rayleigh time"), std::string::npos);
}

TEST(Rayleigh, NoWarningForBox2dEngine) {
  const Scene s = read_scene_string("[run.dem]\ndt = 1.2e-5\n", "w.toml");
  EXPECT_TRUE(scene_warnings(s).empty());
}

}  // namespace
}  // namespace granbox
