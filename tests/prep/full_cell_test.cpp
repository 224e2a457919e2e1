// The paper's full-size cell (0.4 m x 0.4 m, phi = 0.76, ~7,900 grains) meets its packing
// targets; about 0.7 s of CPU, so it runs in the default suite.
#include <gtest/gtest.h>

#include "prep/packing_prep.h"
#include "prep_checks.h"

namespace granbox {
namespace {

TEST(PreparePackingFullCell, PaperCellMeetsTargets) {
  Scene s;  // defaults: 0.4 m x 0.4 m, phi = 0.76, one intruder at (0.1, 0.2)
  const Packing p = prepare_packing(s);
  EXPECT_NEAR(p.packing_fraction(), 0.76, 0.002);
  const int large = test::count_kind(p, BodyKind::large_grain);
  const int small = test::count_kind(p, BodyKind::small_grain);
  EXPECT_NEAR(static_cast<double>(large) / small, 0.64, 0.005);
  EXPECT_NEAR(large + small, 7900, 100);
  const test::Geometry g = test::measure_geometry(p);
  EXPECT_LT(g.worst_pair, 0.01);
  EXPECT_LT(g.worst_intruder, 0.01);
  EXPECT_LE(g.worst_wall, 0.0);
}

}  // namespace
}  // namespace granbox
