// The project's scene files (scenes/*.toml, read by the scene reader) are valid packing
// requests, and the small scene prepares to the targets.
#include <gtest/gtest.h>

#include <filesystem>

#include "prep/packing_prep.h"
#include "prep_checks.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

std::string scene_path(const std::string& name) {
  return std::string(GRANBOX_SOURCE_DIR) + "/scenes/" + name;
}

TEST(SceneFiles, EverySceneIsAValidPackingRequest) {
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(GRANBOX_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    const Scene s = read_scene_file(entry.path().string());
    EXPECT_NO_THROW(validate_packing_request(s)) << entry.path();
    ++seen;
  }
  EXPECT_GE(seen, 5);
}

TEST(SceneFiles, TrioSceneHasLeaderAheadOfPair) {
  const Scene s = read_scene_file(scene_path("trio_thrust.toml"));
  const std::vector<Vec2> c = intruder_positions(s);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_NEAR(c[0].x() - c[1].x(), 3.75 * s.intruders.diameter, 1e-12);
  EXPECT_EQ(c[1].x(), c[2].x());
  EXPECT_NEAR(c[2].y() - c[1].y(), 1.88 * s.intruders.diameter, 1e-12);
}

TEST(SceneFiles, SmallScenePreparesToTargets) {
  const Scene s = read_scene_file(scene_path("small.toml"));
  const Packing p = prepare_packing(s);
  EXPECT_NEAR(p.packing_fraction(), *s.grains.packing_fraction, 0.002);
  const test::Geometry g = test::measure_geometry(p);
  EXPECT_LT(g.worst_pair, 0.01);
  EXPECT_LT(g.worst_intruder, 0.01);
  EXPECT_LE(g.worst_wall, 0.0);
}

}  // namespace
}  // namespace granbox
