#pragma once
// How the dem engine shares a step between its threads: thread t takes the disks
// [split[t], split[t+1]) (and the pair slots whose first disk is among them). The split starts
// even and follows the threads' measured speed, so that a slower core (another tenant's load,
// a laptop's efficiency core) gets fewer disks. Results do not depend on the split.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace granbox::dem {

// Even split of count disks into ranges ranges.
inline std::vector<int> even_split(int count, int ranges) {
  std::vector<int> split(ranges + 1);
  for (int t = 0; t <= ranges; ++t)
    split[t] = static_cast<int>(static_cast<std::int64_t>(count) * t / ranges);
  return split;
}

// Moves the split points a fifth of the way toward ranges proportional to each range's speed
// (disks per second of its work time busy[t], s), so that timing noise does not make them
// jump. Every range keeps at least one disk; unusable timings leave the split as it is.
inline void rebalance_split(std::vector<int>& split, const std::vector<double>& busy) {
  const int ranges = static_cast<int>(busy.size());
  const int count = split.back();
  if (ranges < 2 || count < 2 * ranges) return;
  std::vector<double> rate(ranges);
  double total = 0.0;
  for (int t = 0; t < ranges; ++t) {
    if (!(busy[t] > 0.0)) return;
    rate[t] = (split[t + 1] - split[t]) / busy[t];
    total += rate[t];
  }
  if (!(total > 0.0) || !std::isfinite(total)) return;
  for (int t = 0; t + 1 < ranges; ++t) {
    const int have = split[t + 1] - split[t];
    const double target = split[t] + have + 0.2 * (count * rate[t] / total - have);
    const int lo = split[t] + 1, hi = count - (ranges - 1 - t);
    split[t + 1] = std::clamp(static_cast<int>(std::lround(target)), lo, hi);
  }
}

}  // namespace granbox::dem
