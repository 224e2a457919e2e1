// Blocked standard error against the analytic variance of the mean of an AR(1) series.
#include "measure/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace granbox {
namespace {

// x_t = phi x_{t-1} + e_t, e ~ N(0, 1), started from the stationary distribution.
std::vector<double> ar1(int n, double phi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(n);
  x[0] = noise(rng) / std::sqrt(1.0 - phi * phi);
  for (int k = 1; k < n; ++k) x[k] = phi * x[k - 1] + noise(rng);
  return x;
}

TEST(Statistics, MeanOfValues) {
  EXPECT_DOUBLE_EQ(mean_of({1.0, 2.0, 6.0}), 3.0);
  EXPECT_DOUBLE_EQ(mean_of({}), 0.0);
}

TEST(Statistics, BlockingMatchesAr1StandardError) {
  const int n = 1 << 16;
  const double phi = 0.8;
  const double variance = 1.0 / (1.0 - phi * phi);
  const double analytic = std::sqrt(variance / n * (1.0 + phi) / (1.0 - phi));
  const int seeds = 8;
  double sum_sq = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const BlockingResult b = blocking_standard_error(ar1(n, phi, seed));
    EXPECT_TRUE(b.plateau_found);
    EXPECT_GE(b.level, 3);
    // One estimate from ~10^3 blocks: within 25 % of the analytic value.
    EXPECT_NEAR(b.standard_error / analytic, 1.0, 0.25) << "seed " << seed;
    // The uncorrelated estimate is low by sqrt((1 + phi) / (1 - phi)) = 3.
    EXPECT_NEAR(b.naive_error * 3.0 / analytic, 1.0, 0.05);
    sum_sq += b.standard_error * b.standard_error;
  }
  // The mean of the squared errors over seeds: within 10 %.
  EXPECT_NEAR(std::sqrt(sum_sq / seeds) / analytic, 1.0, 0.10);
}

TEST(Statistics, UncorrelatedDataStayAtLevelZero) {
  const int n = 1 << 14;
  const BlockingResult b = blocking_standard_error(ar1(n, 0.0, 7));
  EXPECT_TRUE(b.plateau_found);
  EXPECT_NEAR(b.standard_error * std::sqrt(double(n)), 1.0, 0.1);
}

TEST(Statistics, WindowSkipsTheTransient) {
  TimeSeries s;
  for (int k = 0; k < 100; ++k) s.add(0.1 * k, k < 20 ? 100.0 : (k % 2 ? 1.0 : 3.0));
  const BlockingResult b = window_average(s, 1.95);
  EXPECT_EQ(b.samples, 80);
  EXPECT_DOUBLE_EQ(b.mean, 2.0);
  EXPECT_EQ(window_average(s, 1.95, 2.95).samples, 10);
}

TEST(Statistics, ChiSquareQuantileIsCloseToTables) {
  EXPECT_NEAR(chi_square_quantile_99(1), 6.635, 0.1);
  EXPECT_NEAR(chi_square_quantile_99(10), 23.209, 0.1);
  EXPECT_NEAR(chi_square_quantile_99(30), 50.892, 0.1);
}

}  // namespace
}  // namespace granbox
