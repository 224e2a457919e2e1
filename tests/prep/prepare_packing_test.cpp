// The small cell (0.1 m x 0.1 m, phi = 0.76) prepared: the paper's targets, checked by brute
// force over every pair.
#include <gtest/gtest.h>

#include "prep/packing_prep.h"
#include "prep_checks.h"

namespace granbox {
namespace {

const Packing& small_packing() {
  static const Packing p = prepare_packing(test::small_cell_scene());
  return p;
}

TEST(PreparePacking, PackingFractionWithinTolerance) {
  EXPECT_NEAR(small_packing().packing_fraction(), 0.76, 0.002);
}

TEST(PreparePacking, EqualAreasGiveLargeToSmallRatioOfRadiiSquared) {
  const Packing& p = small_packing();
  const double ratio = static_cast<double>(test::count_kind(p, BodyKind::large_grain)) /
                       test::count_kind(p, BodyKind::small_grain);
  EXPECT_NEAR(ratio, (2.0 * 2.0) / (2.5 * 2.5), 0.01);  // (r_s / r_l)^2 = 0.64
}

TEST(PreparePacking, IntrudersFirstAtRequestedCentres) {
  const Packing& p = small_packing();
  ASSERT_EQ(p.intruder_count, 1);
  EXPECT_EQ(p.disks[0].kind, BodyKind::intruder);
  EXPECT_EQ(p.disks[0].position, Vec2(0.03, 0.05));
  EXPECT_EQ(p.disks[0].radius, 0.008);
  for (std::size_t i = 1; i < p.disks.size(); ++i) EXPECT_NE(p.disks[i].kind, BodyKind::intruder);
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.length_x, 0.1);
  EXPECT_FALSE(p.periodic_x);
}

TEST(PreparePacking, NoOverlapAboveOnePercentAndAllInside) {
  const test::Geometry g = test::measure_geometry(small_packing());
  EXPECT_LT(g.worst_pair, 0.01);
  EXPECT_LT(g.worst_intruder, 0.01);
  EXPECT_LE(g.worst_wall, 0.0);
}

TEST(PreparePacking, SameSeedSamePackingOtherSeedDiffers) {
  const Packing again = prepare_packing(test::small_cell_scene(7));
  const Packing& first = small_packing();
  ASSERT_EQ(again.disks.size(), first.disks.size());
  for (std::size_t i = 0; i < first.disks.size(); ++i) {
    ASSERT_EQ(again.disks[i].position, first.disks[i].position) << i;
    ASSERT_EQ(again.disks[i].kind, first.disks[i].kind) << i;
  }
  const Packing other = prepare_packing(test::small_cell_scene(8));
  int moved = 0;
  for (std::size_t i = 1; i < std::min(other.disks.size(), first.disks.size()); ++i)
    moved += other.disks[i].position != first.disks[i].position;
  EXPECT_GT(moved, static_cast<int>(first.disks.size()) / 2);
}

TEST(PreparePacking, CountSplitAndPeriodicCell) {
  Scene s = test::small_cell_scene();
  s.cell.periodic_x = true;
  s.intruders.arrangement = Arrangement::type_IV;
  s.intruders.dy = 0.03;
  s.grains.split = SizeSplit::by_count;
  s.grains.packing_fraction = 0.72;
  const Packing p = prepare_packing(s);
  EXPECT_NEAR(p.packing_fraction(), 0.72, 0.002);
  const int large = test::count_kind(p, BodyKind::large_grain);
  const int small = test::count_kind(p, BodyKind::small_grain);
  EXPECT_LE(std::abs(large - small), 2);  // half of the count each
  EXPECT_TRUE(p.periodic_x);
  const test::Geometry g = test::measure_geometry(p);
  EXPECT_LT(g.worst_pair, 0.01);
  EXPECT_LT(g.worst_intruder, 0.01);
  EXPECT_LE(g.worst_wall, 0.0);
  for (const Disk& d : p.disks) {
    EXPECT_GE(d.position.x(), 0.0);
    EXPECT_LT(d.position.x(), 0.1);
  }
}

TEST(PreparePacking, PeriodicSeamThroughIntruder) {
  Scene s = test::small_cell_scene();
  s.cell.periodic_x = true;
  s.intruders.start = Vec2(0.003, 0.05);  // the disk straddles x = 0 (allowed when periodic)
  ASSERT_NO_THROW(validate_packing_request(s));
  s.cell.periodic_x = false;
  EXPECT_THROW(validate_packing_request(s), InputError);
  s.cell.periodic_x = true;
  const Packing p = prepare_packing(s);
  const test::Geometry g = test::measure_geometry(p);
  EXPECT_LT(g.worst_pair, 0.01);
  EXPECT_LT(g.worst_intruder, 0.01);
  EXPECT_LE(g.worst_wall, 0.0);
}

TEST(PreparePacking, GrainCountIsHonoured) {
  Scene s = test::small_cell_scene();
  s.grains.packing_fraction.reset();
  s.grains.count = 400;
  const Packing p = prepare_packing(s);
  EXPECT_EQ(p.disks.size(), 401u);
  EXPECT_LT(test::measure_geometry(p).worst_pair, 0.01);
}

TEST(PreparePacking, ProgressRisesToOne) {
  std::vector<double> seen;
  Scene s = test::small_cell_scene();
  s.grains.packing_fraction = 0.70;
  prepare_packing(s, [&](double f) { seen.push_back(f); });
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(PreparePacking, ImpossibleRequestThrowsInputError) {
  Scene s = test::small_cell_scene();
  s.grains.packing_fraction = 0.95;
  EXPECT_THROW(prepare_packing(s), InputError);
}

}  // namespace
}  // namespace granbox
