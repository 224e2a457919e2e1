#pragma once
// Time-series statistics: mean and a standard error that accounts for correlation
// (Flyvbjerg & Petersen blocking, J. Chem. Phys. 91, 461 (1989), with the plateau chosen by
// Jonsson's M-test, Phys. Rev. E 98, 043304 (2018)). See docs/measurements.md, "Statistics".
#include <vector>

namespace granbox {

// One sampled quantity: values[k] measured at times[k].
struct TimeSeries {
  std::vector<double> times;   // s
  std::vector<double> values;  // unit of the quantity
  void add(double time, double value) {
    times.push_back(time);
    values.push_back(value);
  }
};

struct BlockingResult {
  double mean = 0.0;            // sample mean, unit of the data
  double standard_error = 0.0;  // standard error of the mean at the chosen level, unit of the data
  double naive_error = 0.0;     // sqrt(var / n), as if uncorrelated, unit of the data
  int level = 0;                // blocking level chosen (block length 2^level samples)
  int samples = 0;              // number of data points used
  bool plateau_found = false;   // false: no level passed the M-test (error is a lower bound)
};

double mean_of(const std::vector<double>& values);

// Blocking analysis of a (possibly correlated) series. Fewer than 2 points give
// standard_error 0 and plateau_found false.
BlockingResult blocking_standard_error(const std::vector<double>& values);

// Mean and blocked standard error of the values whose time lies in [t_skip, t_end]
// (t_end < 0: up to the last sample).
BlockingResult window_average(const TimeSeries& series, double t_skip, double t_end = -1.0);

// 99 % quantile of the chi-square distribution with dof degrees of freedom
// (Wilson-Hilferty approximation; exact enough for the M-test).
double chi_square_quantile_99(int dof);

}  // namespace granbox
