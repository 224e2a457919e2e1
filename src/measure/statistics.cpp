#include "measure/statistics.h"

#include <cmath>
#include <numeric>

namespace granbox {
namespace {

struct Level {
  int count = 0;          // number of blocks
  double variance = 0.0;  // biased variance (divided by count)
  double lag1 = 0.0;      // biased lag-1 autocovariance
};

Level describe(const std::vector<double>& x) {
  Level level;
  level.count = static_cast<int>(x.size());
  const double m = mean_of(x);
  double var = 0.0, cov = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    var += (x[k] - m) * (x[k] - m);
    if (k + 1 < x.size()) cov += (x[k] - m) * (x[k + 1] - m);
  }
  level.variance = var / level.count;
  level.lag1 = cov / level.count;
  return level;
}

// Pairs neighbouring points; an odd last point is dropped.
std::vector<double> halve(const std::vector<double>& x) {
  std::vector<double> out(x.size() / 2);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = 0.5 * (x[2 * k] + x[2 * k + 1]);
  return out;
}

}  // namespace

double mean_of(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double chi_square_quantile_99(int dof) {
  const double k = dof;
  const double z = 2.3263478740408408;  // standard normal 99 % quantile
  const double a = 2.0 / (9.0 * k);
  const double c = 1.0 - a + z * std::sqrt(a);
  return k * c * c * c;
}

BlockingResult blocking_standard_error(const std::vector<double>& values) {
  BlockingResult result;
  result.samples = static_cast<int>(values.size());
  result.mean = mean_of(values);
  if (values.size() < 2) return result;

  std::vector<Level> levels;
  for (std::vector<double> x = values; x.size() >= 2; x = halve(x)) levels.push_back(describe(x));
  const int depth = static_cast<int>(levels.size());
  result.naive_error = std::sqrt(levels[0].variance / (levels[0].count - 1));

  // M_j = sum_{k >= j} n_k (gamma_k / sigma_k^2)^2, chi-square with (depth - j) dof when
  // the blocks at level j are uncorrelated. The first level that passes is the plateau.
  std::vector<double> m(depth, 0.0);
  double tail = 0.0;
  for (int k = depth - 1; k >= 0; --k) {
    const Level& l = levels[k];
    const double g = l.variance > 0.0 ? l.lag1 / l.variance : 0.0;
    tail += l.count * g * g;
    m[k] = tail;
  }
  int chosen = depth - 1;
  for (int j = 0; j < depth; ++j) {
    if (m[j] < chi_square_quantile_99(depth - j)) {
      chosen = j;
      result.plateau_found = true;
      break;
    }
  }
  const Level& l = levels[chosen];
  result.level = chosen;
  result.standard_error = l.count > 1 ? std::sqrt(l.variance / (l.count - 1)) : 0.0;
  return result;
}

BlockingResult window_average(const TimeSeries& series, double t_skip, double t_end) {
  std::vector<double> picked;
  for (std::size_t k = 0; k < series.values.size(); ++k) {
    const double t = series.times[k];
    if (t >= t_skip && (t_end < 0.0 || t <= t_end)) picked.push_back(series.values[k]);
  }
  return blocking_standard_error(picked);
}

}  // namespace granbox
