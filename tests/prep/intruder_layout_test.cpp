// Arrangement geometry, against the centres written out from the definitions of
// docs/physical-setup.md (s = group centroid, dx, dy = centre-centre separations).
#include <gtest/gtest.h>

#include "prep/packing_prep.h"

namespace granbox {
namespace {

Scene arranged(Arrangement a, double dx, double dy) {
  Scene s;
  s.intruders.arrangement = a;
  s.intruders.start = Vec2(0.1, 0.2);
  s.intruders.dx = dx;
  s.intruders.dy = dy;
  return s;
}

void expect_centres(const std::vector<Vec2>& got, const std::vector<Vec2>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(got[i].x(), want[i].x(), 1e-15) << "intruder " << i;
    EXPECT_NEAR(got[i].y(), want[i].y(), 1e-15) << "intruder " << i;
  }
}

TEST(IntruderLayout, SingleSitsAtStart) {
  expect_centres(intruder_positions(arranged(Arrangement::single, 0.05, 0.03)), {{0.1, 0.2}});
}

TEST(IntruderLayout, TypeILeaderAheadOfSideBySidePair) {
  expect_centres(intruder_positions(arranged(Arrangement::type_I, 0.08, 0.03)),
                 {{0.14, 0.2}, {0.06, 0.185}, {0.06, 0.215}});
}

TEST(IntruderLayout, TypeIITrailerBehindSideBySidePair) {
  expect_centres(intruder_positions(arranged(Arrangement::type_II, 0.06, 0.02)),
                 {{0.13, 0.19}, {0.13, 0.21}, {0.07, 0.2}});
}

TEST(IntruderLayout, TypeIIIOffsetInXAndY) {
  expect_centres(intruder_positions(arranged(Arrangement::type_III, 0.04, 0.02)),
                 {{0.08, 0.19}, {0.12, 0.21}});
}

TEST(IntruderLayout, TypeIVSideBySideIgnoresDx) {
  expect_centres(intruder_positions(arranged(Arrangement::type_IV, 0.5, 0.04)),
                 {{0.1, 0.18}, {0.1, 0.22}});
}

TEST(IntruderLayout, GroupBoundingBoxCentredOnStart) {
  for (Arrangement a : {Arrangement::type_I, Arrangement::type_II, Arrangement::type_III}) {
    const std::vector<Vec2> c = intruder_positions(arranged(a, 0.08, 0.03));
    double x0 = 1, x1 = -1, y0 = 1, y1 = -1;
    for (const Vec2& p : c) {
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
    EXPECT_NEAR(0.5 * (x0 + x1), 0.1, 1e-15);
    EXPECT_NEAR(0.5 * (y0 + y1), 0.2, 1e-15);
    EXPECT_NEAR(x1 - x0, 0.08, 1e-15);
    EXPECT_NEAR(y1 - y0, 0.03, 1e-15);
  }
}

TEST(IntruderLayout, ListIsReturnedAsGiven) {
  Scene s = arranged(Arrangement::list, 0, 0);
  s.intruders.positions = {{0.05, 0.3}, {0.2, 0.1}, {0.3, 0.3}};
  expect_centres(intruder_positions(s), s.intruders.positions);
}

}  // namespace
}  // namespace granbox
