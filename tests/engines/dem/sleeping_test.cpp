// Sleeping (run.dem.sleeping): the dem engine skips the grains the plate holds at rest and the
// contacts among them, and must give the same bits as evaluating everything. Each case runs
// the same scene with sleeping on and off and compares the whole state (positions, velocities,
// angles, spins, contact and basal forces, every contact with its force) bit for bit, and
// checks that the census saw grains at rest (so that the comparison tested something).
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "dem_test_util.h"
#include "engines/dem/dem_settings.h"
#include "prep/packing_prep.h"

namespace granbox {
namespace {

// Every double of the snapshot, as bits.
std::vector<std::uint64_t> bits_of(const Snapshot& s) {
  std::vector<std::uint64_t> out;
  auto add = [&](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    out.push_back(b);
  };
  for (const BodyState& b : s.bodies) {
    add(b.position.x()), add(b.position.y()), add(b.velocity.x()), add(b.velocity.y());
    add(b.angle), add(b.omega), add(b.contact_force.x()), add(b.contact_force.y());
    add(b.contact_torque), add(b.basal_force.x()), add(b.basal_force.y()), add(b.basal_torque);
  }
  for (const ContactRecord& c : s.contacts) {
    out.push_back(static_cast<std::uint64_t>(c.i) * 1000003u +
                  static_cast<std::uint64_t>(c.j + 16));
    add(c.normal_force), add(c.tangential_force), add(c.point.x()), add(c.point.y());
    add(c.overlap);
  }
  return out;
}

double diagnostic(const Engine& e, const std::string& name) {
  for (const auto& [key, value] : e.diagnostics())
    if (key == name) return value;
  ADD_FAILURE() << "no diagnostic " << name;
  return -1.0;
}

struct Case {
  DrivingMode mode = DrivingMode::velocity;
  int threads = 1;
  bool periodic = false;
  int steps = 4000;
};

// The paper's grains, plate and intruder in a small cell at phi = 0.76 (prepared as a user's
// run gets it): most grains come to rest, held by the plate.
Scene case_scene(const Case& c, bool sleeping) {
  Scene scene;
  scene.run.engine = "dem";
  scene.cell = {0.08, 0.05, c.periodic};
  scene.intruders.start = Vec2(0.02, 0.025);
  scene.driving = {c.mode, 0.0075, 0.05, true};  // V: the paper's faster run
  scene.run.threads = c.threads;
  dem_settings(scene.run).skin = 0.00005;  // several rebuilds in the run
  dem_settings(scene.run).sleeping = sleeping;
  return scene;
}

struct Outcome {
  std::vector<std::uint64_t> bits;
  std::vector<std::pair<std::string, double>> diagnostics;
  std::int64_t rebuilds = 0;
};

Outcome run_case(const Case& c, bool sleeping) {
  const Scene scene = case_scene(c, sleeping);
  const Packing packing = prepare_packing(scene);
  auto engine = make_dem_engine(scene, packing);
  for (int n = 0; n < c.steps; ++n) engine->step();
  Snapshot s;
  engine->snapshot(s, true);
  return {bits_of(s), engine->diagnostics(), dem_engine_info(*engine).list_rebuilds};
}

void expect_same_bits(const Case& c) {
  const Outcome on = run_case(c, true), off = run_case(c, false);
  ASSERT_EQ(on.bits.size(), off.bits.size());
  EXPECT_TRUE(on.bits == off.bits) << "sleeping on and off differ";
  EXPECT_EQ(on.diagnostics, off.diagnostics) << "the census differs";
  EXPECT_GT(on.rebuilds, 1);
  double mean = -1.0;
  for (const auto& [key, value] : on.diagnostics)
    if (key == "disks_at_rest_mean") mean = value;
  EXPECT_GT(mean, 30.0) << "hardly anything slept: the comparison tests little";
}

TEST(Sleeping, OnAndOffGiveTheSameBitsUnderConstantVelocity) { expect_same_bits({}); }

TEST(Sleeping, OnAndOffGiveTheSameBitsUnderThrust) {
  expect_same_bits({DrivingMode::thrust, 1, false, 4000});
}

TEST(Sleeping, OnAndOffGiveTheSameBitsOnTwoThreadsAndPeriodic) {
  expect_same_bits({DrivingMode::velocity, 2, true, 3000});
  // and the same bits as one thread
  EXPECT_TRUE(run_case({DrivingMode::velocity, 2, true, 3000}, true).bits ==
              run_case({DrivingMode::velocity, 1, true, 3000}, false).bits);
}

// The plate stops a held grain exactly (basal_force.h): velocity and spin are +0, not the
// rounded sum of its forces.
TEST(Sleeping, AHeldGrainIsExactlyAtRest) {
  Scene scene = dem_test::free_scene(0.05, 0.05, 3.2e-6);
  scene.basal.gravity = 9.81;
  const Packing packing = dem_test::packing_of(scene, {dem_test::grain(0.025, 0.025)});
  auto engine = make_dem_engine(scene, packing);
  set_dem_body_velocity(*engine, 0, Vec2(1e-5, -2e-6), 3e-3);  // below v' = 1e-4 m/s
  for (int n = 0; n < 3; ++n) engine->step();
  Snapshot s;
  engine->snapshot(s, false);
  const double zero = 0.0;
  EXPECT_EQ(std::memcmp(&s.bodies[0].velocity.x(), &zero, sizeof zero), 0);
  EXPECT_EQ(std::memcmp(&s.bodies[0].velocity.y(), &zero, sizeof zero), 0);
  EXPECT_EQ(std::memcmp(&s.bodies[0].omega, &zero, sizeof zero), 0);
  for (int n = 0; n < 3; ++n) engine->step();
  EXPECT_EQ(diagnostic(*engine, "disks_at_rest_at_end"), 1.0);
}

// A checkpoint carries the sleeping flags: the restored engine continues with the same bits
// and the same census as the uninterrupted one, and a state saved with sleeping on continues
// identically in an engine with it off.
TEST(Sleeping, CheckpointContinuesWithTheSameBitsAndCensus) {
  const Case c{DrivingMode::velocity, 1, false, 2000};
  const Packing packing = prepare_packing(case_scene(c, true));
  auto engine = make_dem_engine(case_scene(c, true), packing);
  for (int n = 0; n < 1500; ++n) engine->step();
  const std::string state = engine->save_state();
  for (int n = 0; n < 1500; ++n) engine->step();
  Snapshot a;
  engine->snapshot(a, true);
  for (bool sleeping : {true, false}) {
    auto restored = make_dem_engine(case_scene(c, sleeping), packing);
    restored->restore_state(state);
    for (int n = 0; n < 1500; ++n) restored->step();
    Snapshot b;
    restored->snapshot(b, true);
    EXPECT_TRUE(bits_of(a) == bits_of(b)) << "sleeping " << sleeping;
    EXPECT_EQ(engine->diagnostics(), restored->diagnostics()) << "sleeping " << sleeping;
  }
  EXPECT_GT(diagnostic(*engine, "disks_at_rest_mean"), 30.0);
}

}  // namespace
}  // namespace granbox
