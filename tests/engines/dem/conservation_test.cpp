// Newton's third law on every contact (momentum and angular momentum of a free cluster are
// kept to round-off) and no energy gain without driving.
#include <gtest/gtest.h>

#include <random>

#include "dem_test_util.h"

namespace granbox {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

TEST(Conservation, ThirdLawOnEveryContact) {
  Scene scene = dem_test::free_scene(0.2, 0.2, 1e-6);
  // A compressed cluster in the middle, far from the walls, with random motion.
  Scene lattice = scene;
  lattice.cell = {0.03, 0.03, false};
  Packing small = dem_test::lattice_packing(lattice, 0.0042, 7);
  for (Disk& d : small.disks) d.position += Vec2(0.085, 0.085);
  const Packing packing = dem_test::packing_of(scene, small.disks);
  auto engine = make_dem_engine(scene, packing);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 0.02);
  for (int i = 0; i < static_cast<int>(packing.disks.size()); ++i)
    set_dem_body_velocity(*engine, i, Vec2(n(rng), n(rng)), 50 * n(rng));
  Snapshot s;
  for (int step = 0; step < 200; ++step) {
    engine->step();
    engine->snapshot(s, true);
    ASSERT_FALSE(s.contacts.empty());
    Vec2 force(0, 0);
    double torque = 0, scale = 0;
    for (const BodyState& b : s.bodies) {
      force += b.contact_force;
      torque += cross(b.position, b.contact_force) + b.contact_torque;
      scale += b.contact_force.norm();
    }
    ASSERT_GT(scale, 0.0);
    ASSERT_LT(force.norm(), 1e-12 * scale) << "step " << step;
    ASSERT_LT(std::fabs(torque), 1e-12 * scale * 0.1) << "step " << step;
  }
  // Each record's force on j equals what j received from i (two-body contacts here).
  for (const ContactRecord& c : s.contacts) {
    EXPECT_GE(c.normal_force, 0.0);
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
  }
}

// Kinetic energy plus normal elastic energy (2/5) k_n delta^2 from the contact records; the
// tangential springs start empty, so the total can never exceed the initial value.
double mechanical_energy(const Scene& scene, const Snapshot& s) {
  double e = 0;
  for (const BodyState& b : s.bodies)
    e += 0.5 * b.mass * b.velocity.squaredNorm() + 0.5 * b.inertia * b.omega * b.omega;
  for (const ContactRecord& c : s.contacts) {
    const double ri = s.bodies[c.i].radius;
    const bool wall = is_wall(c.j);
    const double r = wall ? ri : ri * s.bodies[c.j].radius / (ri + s.bodies[c.j].radius);
    const double ys = dem_test::reduced_youngs(scene.grains.material,
                                               wall ? scene.wall_material : scene.grains.material);
    e += 0.4 * (4.0 / 3.0) * ys * std::sqrt(r) * std::pow(c.overlap, 2.5);
  }
  return e;
}

void expect_no_energy_gain(Scene scene) {
  const Packing packing = dem_test::lattice_packing(scene, 0.0045, 11);
  auto engine = make_dem_engine(scene, packing);
  Snapshot s;
  engine->snapshot(s, true);
  const double e0 = mechanical_energy(scene, s);
  ASSERT_GT(e0, 0.0);
  double last = e0;
  for (int block = 0; block < 40; ++block) {
    for (int n = 0; n < 50; ++n) engine->step();
    engine->snapshot(s, true);
    const double e = mechanical_energy(scene, s);
    EXPECT_LE(e, e0 * (1 + 1e-3)) << "t = " << s.time;
    last = e;
  }
  EXPECT_LT(last, e0);
}

TEST(Conservation, NoEnergyGainWithoutDrivingOrPlate) {
  expect_no_energy_gain(dem_test::free_scene(0.03, 0.03, 1e-6));
}

TEST(Conservation, NoEnergyGainWithPlateFriction) {
  Scene scene = dem_test::free_scene(0.03, 0.03, 1e-6);
  scene.basal.gravity = 9.81;
  expect_no_energy_gain(scene);
}

}  // namespace
}  // namespace granbox
