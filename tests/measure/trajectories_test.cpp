// Intruder roles, pair separations and the pattern classifier on synthetic trajectories.
#include "measure/trajectories.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "lattices.h"

namespace granbox {
namespace {

constexpr double kD = 0.016;  // d_int, m

Snapshot intruders(const std::vector<Vec2>& centres) {
  Snapshot s;
  s.intruder_count = static_cast<int>(centres.size());
  for (std::size_t k = 0; k < centres.size(); ++k)
    s.bodies.push_back(
        test::disk(int(k), centres[k].x(), centres[k].y(), kD / 2, BodyKind::intruder));
  return s;
}

TEST(Trajectories, RolesFollowTheArrangement) {
  const Snapshot type1 = intruders({{0.2, 0.2}, {0.14, 0.23}, {0.14, 0.17}});
  const std::vector<std::string> r1 = intruder_roles(Arrangement::type_I, type1);
  EXPECT_EQ(r1, (std::vector<std::string>{"leader", "trailer_upper", "trailer_lower"}));
  const std::vector<IntruderPair> p1 = intruder_pairs(r1);
  ASSERT_EQ(p1.size(), 3u);
  EXPECT_EQ(p1[0].name, "leader-trailer_lower");
  EXPECT_EQ(p1[2].name, "trailer_lower-trailer_upper");
  const PairSeparation s = pair_separation(type1, p1[0]);
  EXPECT_NEAR(s.dx, 0.06, 1e-15);
  EXPECT_NEAR(s.dy, 0.03, 1e-15);
  EXPECT_NEAR(s.distance, std::hypot(0.06, 0.03), 1e-15);

  const Snapshot type3 = intruders({{0.1, 0.2}, {0.14, 0.22}});
  EXPECT_EQ(intruder_roles(Arrangement::type_III, type3),
            (std::vector<std::string>{"trailer", "leader"}));
  EXPECT_EQ(intruder_pairs(intruder_roles(Arrangement::type_III, type3))[0].first, 1);
  const Snapshot type4 = intruders({{0.1, 0.23}, {0.1, 0.17}});
  EXPECT_EQ(intruder_pairs(intruder_roles(Arrangement::type_IV, type4))[0].name, "lower-upper");
  EXPECT_EQ(intruder_roles(Arrangement::type_I, type4)[0], "intruder_0");  // count mismatch
}

// Side-by-side pair whose transverse separation follows dy(t) (in d_int), sampled every
// 0.01 s for 20 s.
PairSeries series_of(const std::function<double(double)>& dy) {
  PairSeries s;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.01 * k;
    s.times.push_back(t);
    const double d = dy(t) * kD;
    s.values.push_back({0.0, d, d});
  }
  return s;
}

TEST(Trajectories, ClumpWhenThePairEndsTouching) {
  const PairOutcome o =
      classify_pair("p", series_of([](double t) { return 1.0 + 1.5 * std::exp(-t); }), kD);
  EXPECT_EQ(o.pattern, Pattern::clump);
  EXPECT_TRUE(o.settled);
  EXPECT_NEAR(o.final_state.dy / kD, 1.0, 1e-3);
  // 1.5 exp(-t) falls below the 0.1 d_int band at t = ln 15.
  EXPECT_NEAR(o.time_to_final, std::log(15.0), 0.02);
}

TEST(Trajectories, AttractionToAFixedSeparation) {
  const PairOutcome o =
      classify_pair("p", series_of([](double t) { return 2.0 + 1.75 * std::exp(-t / 2); }), kD);
  EXPECT_EQ(o.pattern, Pattern::attraction);
  EXPECT_NEAR(o.final_state.dy / kD, 2.0, 1e-3);
  EXPECT_NEAR(o.time_to_final, 2.0 * std::log(17.5), 0.03);
}

TEST(Trajectories, SeparationKept) {
  const PairOutcome o =
      classify_pair("p", series_of([](double t) { return 3.0 + 0.05 * std::sin(7 * t); }), kD);
  EXPECT_EQ(o.pattern, Pattern::separation_kept);
}

TEST(Trajectories, DivergenceAndUnsettledRuns) {
  EXPECT_EQ(
      classify_pair("p", series_of([](double t) { return 4.0 - 2.0 * std::exp(-t); }), kD).pattern,
      Pattern::divergence);
  const PairOutcome moving =
      classify_pair("p", series_of([](double t) { return 5.0 - 0.15 * t; }), kD);
  EXPECT_FALSE(moving.settled);
  EXPECT_EQ(moving.pattern, Pattern::undetermined);
}

TEST(Trajectories, ThresholdsAreConfigurable) {
  PatternThresholds loose;
  loose.kept_tolerance = 1.0;
  EXPECT_EQ(
      classify_pair("p", series_of([](double t) { return 2.5 + 0.5 * std::exp(-t); }), kD, loose)
          .pattern,
      Pattern::separation_kept);
  EXPECT_EQ(
      classify_pair("p", series_of([](double t) { return 2.5 + 0.5 * std::exp(-t); }), kD).pattern,
      Pattern::attraction);
}

TEST(Trajectories, GroupClumpsOnlyWhenEveryIntruderTouches) {
  const std::vector<IntruderPair> pairs = {{0, 1, "a-b"}, {0, 2, "a-c"}, {1, 2, "b-c"}};
  auto touching = series_of([](double t) { return 1.05 + 2.0 * std::exp(-t); });
  auto far = series_of([](double) { return 3.0; });
  const GroupOutcome all = classify_group(pairs, {touching, touching, far}, 3, kD);
  EXPECT_EQ(all.pattern, Pattern::clump);  // b touches a, c touches a
  const GroupOutcome two = classify_group(pairs, {touching, far, far}, 3, kD);
  EXPECT_EQ(two.pattern, Pattern::attraction);
  EXPECT_EQ(classify_group(pairs, {far, far, far}, 3, kD).pattern, Pattern::separation_kept);
  EXPECT_EQ(classify_group({}, {}, 1, kD).pattern, Pattern::none);
}

}  // namespace
}  // namespace granbox
