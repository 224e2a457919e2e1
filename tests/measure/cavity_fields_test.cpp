// Cavity area of known holes; coarse-grained packing fraction of a uniform lattice;
// field file round trip.
#include <gtest/gtest.h>

#include <cmath>

#include "lattices.h"
#include "measure/cavity.h"
#include "measure/fields.h"

namespace granbox {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Area a probe of radius p cannot reach in the cusp between two touching disks of radius r
// (on one side of their line of centres).
double cusp_area(double r, double p) {
  const double height = std::sqrt((r + p) * (r + p) - r * r);
  const double theta = std::acos(r / (r + p));
  return r * height - r * r * theta - 0.5 * p * p * (kPi - 2 * theta);
}

TEST(Cavity, LoneIntruderLeavesTheWholeWindowBehindItFree) {
  Snapshot s;
  s.intruder_count = 1;
  s.bodies = {test::disk(0, 0.2, 0.2, 0.008, BodyKind::intruder)};
  const CellSpec cell;  // 0.4 m x 0.4 m
  CavityOptions o;
  const std::vector<IntruderCavity> c = intruder_cavities(s, cell, o);
  ASSERT_EQ(c.size(), 1u);
  const double r = 0.008, expected = 2 * r * (r + o.behind_length) - 0.5 * kPi * r * r;
  EXPECT_NEAR(c[0].cavity_area / expected, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(c[0].front_packing_fraction, 0.0);
}

// Touching square lattice (spacing 4 mm) with the rows strictly between two rows removed: a
// band free of grains. The window's lower and upper edges run through the centres of the
// band's edge rows, its sides through disk centres; so it holds n half disks and two quarter
// disks per edge row, and the 2n cusps between neighbours that a probe cannot enter.
TEST(Cavity, BandInALatticeMatchesTheGeometry) {
  const double r = 0.002, a = 2 * r;
  const int n = 6, m = 5, lattice = 30, j0 = 10, i0 = 12;
  Snapshot s;
  for (int j = 0; j < lattice; ++j)
    for (int i = 0; i < lattice; ++i) {
      if (j > j0 && j < j0 + m) continue;
      s.bodies.push_back(test::disk(int(s.bodies.size()), r + a * i, r + a * j, r));
    }
  CellSpec cell;
  cell.length_x = cell.length_y = lattice * a;
  const Box window{r + a * i0, r + a * j0, r + a * (i0 + n), r + a * (j0 + m)};
  CavityOptions o;
  const double area = accessible_free_area(s, cell, window, o);
  const double expected = n * m * a * a - n * kPi * r * r - 2 * n * cusp_area(r, o.probe_radius);
  EXPECT_NEAR(area / expected, 1.0, 0.005);
  // A window without the band has only interstices, which the probe does not enter.
  EXPECT_NEAR(accessible_free_area(s, cell, {r, r, r + 5 * a, r + 5 * a}, o), 0.0, 1e-12);
}

TEST(Cavity, FrontPackingFractionOfALatticeAheadOfTheIntruder) {
  // Intruder at the left of a touching square lattice; the front window is all lattice.
  const double r = 0.002, a = 2 * r;
  Snapshot s;
  s.intruder_count = 1;
  s.bodies.push_back(test::disk(0, 0.05, 0.1, 0.008, BodyKind::intruder));
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 40; ++i) {
      const double x = 0.058 + r + a * i, y = r + a * j;
      s.bodies.push_back(test::disk(int(s.bodies.size()), x, y, r));
    }
  CavityOptions o;
  o.front_length = 0.024;  // 6 lattice cells beyond the intruder surface
  const IntruderCavity c = intruder_cavities(s, CellSpec{}, o)[0];
  // Window x in [0.05, 0.082]: the half behind 0.058 is the intruder or empty corners.
  // Grain area in [0.058, 0.082] x [0.092, 0.108] is pi/4 of it.
  const double window = 0.032 * 0.016, intruder_half = 0.5 * kPi * 0.008 * 0.008;
  const double grains = kPi / 4 * 0.024 * 0.016;
  EXPECT_NEAR(c.front_packing_fraction, grains / (window - intruder_half), 0.01);
}

TEST(Fields, UniformLatticeHasUniformPackingFraction) {
  const double r = 0.002, a = 0.0045;
  const int n = 44;
  Snapshot s;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      BodyState b = test::disk(j * n + i, a * (i + 0.5), a * (j + 0.5), r);
      b.velocity = Vec2(0.01, -0.02);
      s.bodies.push_back(b);
    }
  CellSpec cell;
  cell.length_x = cell.length_y = n * a;
  const CoarseField f = coarse_grain(s, cell);
  EXPECT_EQ(f.nx, n);
  const double expected = kPi * r * r / (a * a);
  int checked = 0;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const double x = f.x0 + i * f.hx, y = f.y0 + j * f.hy;
      const double margin = 5 * 0.0045;
      if (x < margin || y < margin || x > cell.length_x - margin || y > cell.length_y - margin)
        continue;
      ++checked;
      EXPECT_NEAR(f.packing[j * f.nx + i] / expected, 1.0, 0.005);
      EXPECT_NEAR(f.vx[j * f.nx + i], 0.01, 1e-6);
      EXPECT_NEAR(f.vy[j * f.nx + i], -0.02, 1e-6);
    }
  EXPECT_GT(checked, 500);
}

TEST(Fields, FileRoundTrip) {
  CoarseField f;
  f.time = 1.5;
  f.step = 42;
  f.nx = 3;
  f.ny = 2;
  f.x0 = f.y0 = 0.01;
  f.hx = f.hy = 0.02;
  f.packing = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  f.vx = {1, 2, 3, 4, 5, 6};
  f.vy = {-1, -2, -3, -4, -5, -6};
  const CoarseField g = decode_field(encode_field(f), "memory");
  EXPECT_EQ(g.step, 42);
  EXPECT_EQ(g.nx, 3);
  EXPECT_EQ(g.packing, f.packing);
  EXPECT_EQ(g.vy, f.vy);
  EXPECT_THROW(decode_field("GBFIELD1xx", "bad"), std::runtime_error);
  EXPECT_EQ(field_file_name(12345), "field_000012345.gbf");
}

}  // namespace
}  // namespace granbox
