// How the dem engine shares a step between threads (engines/dem/work_split.h): an even start,
// convergence to ranges proportional to the threads' speeds, and no invalid split whatever the
// timings. That the results do not depend on the split is checked by Determinism.*.
#include "engines/dem/work_split.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace granbox::dem {
namespace {

void expect_valid(const std::vector<int>& split, int count) {
  ASSERT_EQ(split.front(), 0);
  ASSERT_EQ(split.back(), count);
  for (std::size_t t = 0; t + 1 < split.size(); ++t) EXPECT_LT(split[t], split[t + 1]) << t;
}

TEST(WorkSplit, EvenSplitCoversAllDisks) {
  for (int ranges : {1, 2, 3, 7}) {
    const std::vector<int> split = even_split(7937, ranges);
    ASSERT_EQ(split.size(), static_cast<std::size_t>(ranges + 1));
    expect_valid(split, 7937);
    for (int t = 0; t < ranges; ++t) EXPECT_NEAR(split[t + 1] - split[t], 7937.0 / ranges, 1.0);
  }
}

// Threads of speeds 1 : 0.7 (disks per unit time): the ranges converge to 1 : 0.7.
TEST(WorkSplit, ConvergesToTheThreadsSpeeds) {
  for (const std::vector<double>& speed :
       {std::vector<double>{1.0, 0.7}, std::vector<double>{0.5, 1.0, 1.0}}) {
    const int count = 8000;
    std::vector<int> split = even_split(count, static_cast<int>(speed.size()));
    for (int round = 0; round < 80; ++round) {
      std::vector<double> busy(speed.size());
      for (std::size_t t = 0; t < speed.size(); ++t) busy[t] = (split[t + 1] - split[t]) / speed[t];
      rebalance_split(split, busy);
      expect_valid(split, count);
    }
    double total = 0;
    for (double s : speed) total += s;
    for (std::size_t t = 0; t < speed.size(); ++t)
      EXPECT_NEAR(split[t + 1] - split[t], count * speed[t] / total, 0.01 * count) << t;
  }
}

TEST(WorkSplit, BadTimingsLeaveTheSplitValid) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::vector<double>& busy :
       {std::vector<double>{0.0, 1.0}, std::vector<double>{1.0, 0.0}, std::vector<double>{nan, 1.0},
        std::vector<double>{inf, 1.0}, std::vector<double>{1e-300, 1.0},
        std::vector<double>{1.0, 1e300}}) {
    std::vector<int> split = even_split(100, 2);
    for (int round = 0; round < 50; ++round) {
      rebalance_split(split, busy);
      expect_valid(split, 100);
    }
  }
  std::vector<int> tiny = even_split(3, 2);  // fewer than 2 disks per range: left alone
  rebalance_split(tiny, {1.0, 100.0});
  EXPECT_EQ(tiny, even_split(3, 2));
}

}  // namespace
}  // namespace granbox::dem
