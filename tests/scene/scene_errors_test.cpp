// Every validation rule of the scene reader refuses with the right key, line and message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/nearest_name.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

using ::testing::HasSubstr;

struct BadCase {
  std::string label;    // test name suffix
  std::string text;     // scene file
  std::string key;      // expected InputError::key()
  int line;             // expected InputError::line()
  std::string message;  // expected substring of what()
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.label; }

const std::vector<BadCase>& bad_cases() {
  static const std::vector<BadCase> cases = {
      {"Malformed", "[cell]\nLx = 0.4\nLy = = 3\n", "", 3, "malformed TOML"},
      {"UnknownKey", "[grains]\nheight = 0.003\npacking_fracton = 0.7\n", "grains.packing_fracton",
       3, "unknown key 'grains.packing_fracton'; did you mean 'packing_fraction'?"},
      {"UnknownTable", "\n[grain]\nheight = 0.003\n", "grain", 2,
       "unknown table 'grain'; did you mean 'grains'?"},
      {"UnknownRootKey", "nmae = \"x\"\n", "nmae", 1, "did you mean 'name'?"},
      {"UnknownKeyFarFromAll", "[run]\nzzzzzzzzzz = 1\n", "run.zzzzzzzzzz", 2,
       "valid here: engine, duration"},
      {"UnknownPair", "[pairs.grain_grian]\nfriction = 1.0\n", "pairs.grain_grian", 1,
       "did you mean 'grain_grain'?"},
      {"UnknownMaterialKey", "[materials.steel]\nEE = 1e9\n", "materials.steel.EE", 2,
       "did you mean 'E'?"},
      {"TableExpected", "cell = 3\n", "cell", 1, "expected a table, got an integer"},
      {"StringForNumber", "[cell]\nLx = \"big\"\n", "cell.Lx", 2,
       "expected a number (float or integer), got a string"},
      {"FloatForInteger", "[run]\nthreads = 2.0\n", "run.threads", 2,
       "expected an integer, got a float"},
      {"IntegerForBoolean", "[cell]\nperiodic_x = 1\n", "cell.periodic_x", 2, "expected a boolean"},
      {"NumberForString", "[run]\nengine = 2\n", "run.engine", 2, "expected a string"},
      {"InfiniteNumber", "[run]\nduration = inf\n", "run.duration", 2, "finite"},
      {"ZeroLx", "[cell]\nLx = 0\n", "cell.Lx", 2, "must be > 0 (got 0)"},
      {"NegativeLy", "[cell]\nLy = -0.4\n", "cell.Ly", 2, "must be > 0 (got -0.4)"},
      {"ZeroSmallDiameter", "[grains]\nsmall_diameter = 0.0\n", "grains.small_diameter", 2,
       "must be > 0"},
      {"NegativeLargeDiameter", "[grains]\nlarge_diameter = -0.005\n", "grains.large_diameter", 2,
       "must be > 0"},
      {"ZeroGrainHeight", "[grains]\nheight = 0\n", "grains.height", 2, "must be > 0"},
      {"ZeroIntruderDiameter", "[intruders]\ndiameter = 0\n", "intruders.diameter", 2,
       "must be > 0"},
      {"NegativeIntruderHeight", "[intruders]\nheight = -1\n", "intruders.height", 2,
       "must be > 0"},
      {"ZeroYoungsModulus", "[materials.steel]\nE = 0\n", "materials.steel.E", 2, "must be > 0"},
      {"NegativeDensity", "[materials.glass]\n\nrho = -2500\n", "materials.glass.rho", 3,
       "must be > 0"},
      {"PoissonAboveHalf", "[materials.polyurethane]\nnu = 0.6\n", "materials.polyurethane.nu", 2,
       "must be in (-1, 0.5] (got 0.6)"},
      {"PoissonMinusOne", "[materials.steel]\nnu = -1\n", "materials.steel.nu", 2, "in (-1, 0.5]"},
      {"ZeroRestitution", "[pairs.grain_wall]\nrestitution = 0\n", "pairs.grain_wall.restitution",
       2, "in (0, 1]"},
      {"RestitutionAboveOne", "[pairs.grain_grain]\nrestitution = 1.1\n",
       "pairs.grain_grain.restitution", 2, "in (0, 1]"},
      {"NegativeFriction", "[pairs.intruder_intruder]\nfriction = -0.1\n",
       "pairs.intruder_intruder.friction", 2, "must be >= 0"},
      {"NegativeBasalFriction", "[basal.grain]\nstatic = -0.7\n", "basal.grain.static", 2,
       "must be >= 0"},
      {"PackingFractionTooHigh", "[grains]\npacking_fraction = 0.95\n", "grains.packing_fraction",
       2, "in (0, 0.84]"},
      {"PackingFractionZero", "[grains]\npacking_fraction = 0\n", "grains.packing_fraction", 2,
       "in (0, 0.84]"},
      {"LargeFractionAboveOne", "[grains]\nlarge_fraction = 1.2\n", "grains.large_fraction", 2,
       "in [0, 1]"},
      {"LargeFractionNegative", "[grains]\nlarge_fraction = -0.1\n", "grains.large_fraction", 2,
       "in [0, 1]"},
      {"CountZero", "[grains]\ncount = 0\n", "grains.count", 2, "must be >= 1 (got 0)"},
      {"CountAndPackingFraction", "[grains]\npacking_fraction = 0.7\ncount = 100\n", "grains.count",
       3, "not both"},
      {"Box2dDtZero", "[run.box2d]\ndt = 0\n", "run.box2d.dt", 2, "must be > 0"},
      {"DemDtNegative", "[run.dem]\ndt = -1e-6\n", "run.dem.dt", 2, "must be > 0"},
      {"PatternGapNegative", "[measure.pattern]\ncontact_gap = -0.1\n",
       "measure.pattern.contact_gap", 2, "must be >= 0"},
      {"PatternFinalFractionZero", "[measure.pattern]\n\nfinal_fraction = 0\n",
       "measure.pattern.final_fraction", 3, "must be in (0, 1]"},
      {"PatternUnknownKey", "[measure.pattern]\ncontact_gapp = 0.1\n",
       "measure.pattern.contact_gapp", 2, "did you mean 'contact_gap'?"},
      {"DurationZero", "[run]\nduration = 0\n", "run.duration", 2, "must be > 0"},
      {"SampleIntervalZero", "[run]\nsample_interval = 0\n", "run.sample_interval", 2,
       "must be > 0"},
      {"SampleIntervalAboveDuration", "[run]\nduration = 1.0\nsample_interval = 2.0\n",
       "run.sample_interval", 3, "longer than duration"},
      {"DragSkipAboveDuration", "[run]\nduration = 1.0\ndrag_skip = 1.0\n", "run.drag_skip", 3,
       "leaves nothing"},
      {"SmallLargerThanLarge", "[grains]\nsmall_diameter = 0.006\n", "grains.small_diameter", 2,
       "larger than large_diameter"},
      {"UnknownEngine", "[run]\nengine = \"lammps\"\n", "run.engine", 2,
       "unknown value \"lammps\"; allowed: \"box2d\", \"dem\""},
      {"UnknownArrangement", "[intruders]\narrangement = \"type_V\"\n", "intruders.arrangement", 2,
       "allowed: \"single\", \"type_I\", \"type_II\", \"type_III\", \"type_IV\", \"list\""},
      {"UnknownMode", "[driving]\nmode = \"push\"\n", "driving.mode", 2,
       "allowed: \"velocity\", \"thrust\""},
      {"UnknownNormalLaw", "[run.dem]\nnormal_law = \"linear_spring\"\n", "run.dem.normal_law", 2,
       "allowed: \"hertz\", \"hertz_disk\""},
      {"UnknownSplit", "[grains]\nsplit = \"volume\"\n", "grains.split", 2,
       "allowed: \"area\", \"count\""},
      {"UnknownMaterialName", "[grains]\nmaterial = \"wood\"\n", "grains.material", 2,
       "unknown material \"wood\"; allowed: \"polyurethane\", \"steel\", \"glass\""},
      {"MisspeltMaterialName", "[intruders]\nmaterial = \"steal\"\n", "intruders.material", 2,
       "unknown material \"steal\" (did you mean \"steel\"?)"},
      {"MisspeltArrangement", "[intruders]\narrangement = \"type_iv\"\n", "intruders.arrangement",
       2, "unknown value \"type_iv\" (did you mean \"type_IV\"?); allowed:"},
      {"UnknownWallMaterial", "[cell]\nwall_material = \"perspex\"\n", "cell.wall_material", 2,
       "unknown material \"perspex\""},
      {"NewMaterialIncomplete", "[materials.wood]\nE = 1e9\nnu = 0.3\n", "materials.wood.rho", 1,
       "needs E, nu and rho; rho is missing"},
      {"ListWithoutPositions", "[intruders]\narrangement = \"list\"\n", "intruders.arrangement", 2,
       "needs intruders.positions"},
      {"PositionsWithoutList", "[intruders]\npositions = [[0.1, 0.2]]\n", "intruders.positions", 2,
       "only read with arrangement = \"list\" (here \"single\")"},
      {"BadStartPoint", "[intruders]\nstart = [0.1]\n", "intruders.start", 2,
       "expected a point [x, y]"},
      {"BadPosition", "[intruders]\narrangement = \"list\"\npositions = [[0.1, 0.2], [\"a\", 0]]\n",
       "intruders.positions", 3, "expected a number"},
      {"DxTwice", "[intruders]\ndx = 0.06\ndx_d = 3.75\n", "intruders.dx_d", 3, "not both"},
      {"NegativeDy", "[intruders]\ndy_d = -1\n", "intruders.dy_d", 2, "must be >= 0"},
      {"ThreadsZero", "[run]\nthreads = 0\n", "run.threads", 2, "must be in [1, 4096] (got 0)"},
      {"NegativeSeed", "[run]\nseed = -3\n", "run.seed", 2, "must be >= 0"},
      {"DemDtAboveRayleigh", "[run]\nengine = \"dem\"\n[run.dem]\ndt = 2e-5\n", "run.dem.dt", 4,
       "run.dem.dt = 2e-05 s is above 20% of the Rayleigh time 8.717e-05 s (limit 1.743e-05 s"},
      {"DemDefaultDtAboveRayleigh",
       "[run]\nengine = \"dem\"\n[materials.steel]\nE = 1e14\n[materials.polyurethane]\nE = "
       "1e14\n",
       "run.dem.dt", 2, "the default dt applies"},
      {"EmptyName", "name = \"\"\n", "name", 1, "cannot name a run directory"},
      {"EscapingName", "name = \"../escaped\"\n", "name", 1, "cannot name a run directory"},
      {"SlashInName", "name = \"a/b\"\n", "name", 1, "cannot name a run directory"},
      {"ZeroFrameWidth", "[output]\nframe_width = 0\n", "output.frame_width", 2, "must be in"},
      {"SpreadBelowOne", "[prep]\ninitial_spread = 0.9\n", "prep.initial_spread", 2,
       "must be >= 1"},
      {"MissingPackingFile", "[prep]\npacking_file = \"no/such/packing.txt\"\n",
       "prep.packing_file", 2, "packing file not found"},
  };
  return cases;
}

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, IsRefusedWithKeyLineAndMessage) {
  const BadCase& c = GetParam();
  try {
    read_scene_string(c.text, "bad.toml");
    FAIL() << "accepted: " << c.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.toml");
    EXPECT_EQ(e.key(), c.key);
    EXPECT_EQ(e.line(), c.line);
    EXPECT_THAT(e.what(), HasSubstr(c.message));
  }
}

INSTANTIATE_TEST_SUITE_P(Rules, BadScene, ::testing::ValuesIn(bad_cases()),
                         [](const auto& info) { return info.param.label; });

// The edges of each range are accepted.
TEST(SceneLimits, InclusiveBoundsAreAccepted) {
  const Scene s = read_scene_string(
      "[grains]\npacking_fraction = 0.84\nlarge_fraction = 1\n[materials.polyurethane]\nnu = "
      "0.5\n[pairs.grain_grain]\nrestitution = 1.0\nfriction = 0\n",
      "edge.toml");
  EXPECT_EQ(s.grains.packing_fraction, 0.84);
  EXPECT_EQ(s.grains.large_fraction, 1.0);
  EXPECT_EQ(s.pairs.grain_grain.restitution, 1.0);
  EXPECT_EQ(s.pairs.grain_grain.friction, 0.0);
}

TEST(NearestName, EditDistanceIsLevenshtein) {
  EXPECT_EQ(scene_detail::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(scene_detail::edit_distance("", "abc"), 3u);
  EXPECT_EQ(scene_detail::edit_distance("same", "same"), 0u);
}

TEST(NearestName, SuggestsOnlyLikelyTypos) {
  const std::vector<std::string_view> keys = {"packing_fraction", "count", "height"};
  EXPECT_EQ(scene_detail::nearest_name("packing_fracton", keys), "packing_fraction");
  EXPECT_EQ(scene_detail::nearest_name("Count", keys), "count");
  EXPECT_EQ(scene_detail::nearest_name("temperature", keys), "");
}

TEST(SceneLimits, MissingFileIsAnInputError) {
  try {
    read_scene_file("/no/such/scene.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/no/such/scene.toml");
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
}

}  // namespace
}  // namespace granbox
