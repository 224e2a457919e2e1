// --set overrides: applied as if written in the file; refused the same way, at line 0.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engines/box2d/box2d_settings.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

using ::testing::HasSubstr;

const char* kBase = "[run]\nengine = \"box2d\"\n[grains]\npacking_fraction = 0.76\n";

InputError refused(const std::vector<std::string>& overrides, const std::string& text = kBase) {
  try {
    read_scene_string(text, "base.toml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "overrides accepted";
  return InputError("", -1, "", "");
}

TEST(SceneOverride, ReplacesFileValues) {
  const Scene s = read_scene_string(
      kBase, "base.toml",
      {"run.engine=\"dem\"", "grains.packing_fraction=0.72", "intruders.start=[0.1,0.2]"});
  EXPECT_EQ(s.run.engine, "dem");
  EXPECT_EQ(s.grains.packing_fraction, 0.72);
  EXPECT_EQ(s.intruders.start, Vec2(0.1, 0.2));
}

TEST(SceneOverride, LaterOverrideWins) {
  const Scene s = read_scene_string(kBase, "base.toml", {"run.seed=3", "run.seed = 7"});
  EXPECT_EQ(s.run.seed, 7u);
}

TEST(SceneOverride, CreatesTablesAndNewMaterials) {
  const Scene s = read_scene_string(kBase, "base.toml",
                                    {"materials.wood={E=1e10, nu=0.3, rho=700}",
                                     "grains.material=\"wood\"", "run.box2d.dt=5e-4"});
  EXPECT_EQ(s.grains.material.name, "wood");
  EXPECT_EQ(s.grains.material.density, 700.0);
  EXPECT_EQ(box2d_settings(s.run).dt, 5e-4);
}

TEST(SceneOverride, CountOverrideMeetsFilePackingFraction) {
  const InputError e = refused({"grains.count=100"});
  EXPECT_EQ(e.key(), "grains.count");
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.what(), HasSubstr("not both"));
  EXPECT_THAT(e.what(), HasSubstr("--set"));
}

TEST(SceneOverride, UnknownKeyIsRefusedWithSuggestion) {
  const InputError e = refused({"grains.packing_fracton=0.7"});
  EXPECT_EQ(e.key(), "grains.packing_fracton");
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.file(), "base.toml");
  EXPECT_THAT(e.what(), HasSubstr("did you mean 'packing_fraction'?"));
  EXPECT_THAT(e.what(), HasSubstr("--set"));
}

TEST(SceneOverride, UnknownTableIsRefused) {
  const InputError e = refused({"rum.engine=\"dem\""});
  EXPECT_EQ(e.key(), "rum");
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.what(), HasSubstr("did you mean 'run'?"));
}

TEST(SceneOverride, OutOfRangeValueIsRefused) {
  const InputError e = refused({"grains.packing_fraction=1.5"});
  EXPECT_EQ(e.key(), "grains.packing_fraction");
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.what(), HasSubstr("in (0, 0.84]"));
  EXPECT_THAT(e.what(), HasSubstr("--set"));
}

TEST(SceneOverride, BareStringIsNotATomlValue) {
  const InputError e = refused({"run.engine=dem"});
  EXPECT_EQ(e.key(), "run.engine");
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.what(), HasSubstr("--set 'run.engine=dem'"));
  EXPECT_THAT(e.what(), HasSubstr("strings need quotes"));
}

TEST(SceneOverride, MissingEqualsIsRefused) {
  const InputError e = refused({"run.engine"});
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.what(), HasSubstr("expected dotted.key=value"));
}

TEST(SceneOverride, FileErrorsKeepTheirLine) {
  const InputError e = refused({"run.seed=2"}, "[run]\nthreads = 0\n");
  EXPECT_EQ(e.key(), "run.threads");
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.what(), Not(HasSubstr("--set")));
}

}  // namespace
}  // namespace granbox
