// Golden forces: a small fixed configuration (an imposed-velocity intruder pushing into a
// compressed cluster beside a wall) run for a fixed number of steps; per-body contact and
// basal forces compared with tests/engines/dem/golden_forces.yaml within its tolerance.
// Regenerate with GRANBOX_REGENERATE_GOLDEN=1 (writes the file, then the test passes).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "dem_test_util.h"

namespace granbox {
namespace {

constexpr int kSteps = 400;

Snapshot golden_run() {
  Scene scene = dem_test::free_scene(0.03, 0.03, 2e-6);
  scene.basal.gravity = 9.81;
  scene.driving = {DrivingMode::velocity, 0.05, 0.8, false};
  const Packing packing = dem_test::lattice_packing(scene, 0.0044, 5, {Vec2(0.009, 0.015)});
  auto engine = make_dem_engine(scene, packing);
  for (int n = 0; n < kSteps; ++n) engine->step();
  Snapshot s;
  engine->snapshot(s, true);
  return s;
}

struct Row {
  double fx, fy, torque, bx, by, bt;
};

std::vector<Row> rows_of(const Snapshot& s) {
  std::vector<Row> rows;
  for (const BodyState& b : s.bodies)
    rows.push_back({b.contact_force.x(), b.contact_force.y(), b.contact_torque, b.basal_force.x(),
                    b.basal_force.y(), b.basal_torque});
  return rows;
}

void write_golden(const std::vector<Row>& rows, double tolerance) {
  std::ofstream out(GRANBOX_DEM_GOLDEN);
  out << "# dem engine golden forces (tests/engines/dem/golden_test.cpp); regenerate with\n"
      << "# GRANBOX_REGENERATE_GOLDEN=1 ./dem_engine_test --gtest_filter=Golden.*\n"
      << "steps: " << kSteps << "\n"
      << "tolerance: " << tolerance << "  # absolute, N and N m, per component\n"
      << "bodies:  # contact fx fy torque, basal fx fy torque\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "  - [%.17g, %.17g, %.17g, %.17g, %.17g, %.17g]\n", r.fx, r.fy,
                  r.torque, r.bx, r.by, r.bt);
    out << line;
  }
}

bool read_golden(std::vector<Row>& rows, double& tolerance, int& steps) {
  std::ifstream in(GRANBOX_DEM_GOLDEN);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    Row r;
    if (std::sscanf(line.c_str(), "steps: %d", &steps) == 1) continue;
    if (std::sscanf(line.c_str(), "tolerance: %lf", &tolerance) == 1) continue;
    if (std::sscanf(line.c_str(), "  - [%lf, %lf, %lf, %lf, %lf, %lf]", &r.fx, &r.fy, &r.torque,
                    &r.bx, &r.by, &r.bt) == 6)
      rows.push_back(r);
  }
  return true;
}

TEST(Golden, ForcesMatchFile) {
  const Snapshot s = golden_run();
  ASSERT_GT(s.contacts.size(), 10u);
  const std::vector<Row> now = rows_of(s);
  if (const char* regen = std::getenv("GRANBOX_REGENERATE_GOLDEN"); regen && *regen == '1') {
    write_golden(now, 1e-9);
    GTEST_SKIP() << "regenerated " << GRANBOX_DEM_GOLDEN;
  }
  std::vector<Row> want;
  double tolerance = 0;
  int steps = 0;
  ASSERT_TRUE(read_golden(want, tolerance, steps)) << "missing " << GRANBOX_DEM_GOLDEN;
  ASSERT_EQ(steps, kSteps);
  ASSERT_GT(tolerance, 0.0);
  ASSERT_EQ(want.size(), now.size());
  for (std::size_t i = 0; i < now.size(); ++i) {
    EXPECT_NEAR(now[i].fx, want[i].fx, tolerance) << "body " << i;
    EXPECT_NEAR(now[i].fy, want[i].fy, tolerance) << "body " << i;
    EXPECT_NEAR(now[i].torque, want[i].torque, tolerance) << "body " << i;
    EXPECT_NEAR(now[i].bx, want[i].bx, tolerance) << "body " << i;
    EXPECT_NEAR(now[i].by, want[i].by, tolerance) << "body " << i;
    EXPECT_NEAR(now[i].bt, want[i].bt, tolerance) << "body " << i;
  }
}

}  // namespace
}  // namespace granbox
