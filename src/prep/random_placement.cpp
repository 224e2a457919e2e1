#include "prep/random_placement.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace granbox::prep {
namespace {

// Grid of placed disks that grows as disks are added (cells at least one grain diameter).
class PlacementGrid {
 public:
  PlacementGrid(const SoftDisks& d, double cell) : d_(d) {
    nx_ = std::max(1, static_cast<int>(std::floor(d.width / cell)));
    ny_ = std::max(1, static_cast<int>(std::floor(d.height / cell)));
    cells_.resize(static_cast<std::size_t>(nx_ * ny_));
  }
  void add(int i) { cells_[index(column(d_.x[i]), row(d_.y[i]))].push_back(i); }
  // True if a disk of radius r at (x, y) overlaps a placed grain within reach of it.
  bool blocked(double x, double y, double r, double reach) const {
    const int r0 = row(y - reach), r1 = row(y + reach);
    int c0 = raw_column(x - reach), c1 = raw_column(x + reach);
    if (d_.periodic_x) {
      c1 = std::min(c1, c0 + nx_ - 1);
    } else {
      c0 = std::max(c0, 0);
      c1 = std::min(c1, nx_ - 1);
    }
    for (int rr = r0; rr <= r1; ++rr)
      for (int c = c0; c <= c1; ++c)
        for (int j : cells_[index(wrap(c), rr)])
          if (overlaps(x, y, r, j)) return true;
    return false;
  }
  bool overlaps(double x, double y, double r, int j) const {
    double dx = d_.x[j] - x;
    const double dy = d_.y[j] - y;
    if (d_.periodic_x) dx -= d_.width * std::round(dx / d_.width);
    const double reach = r + d_.radius[j];
    return dx * dx + dy * dy < reach * reach;
  }

 private:
  int raw_column(double x) const { return static_cast<int>(std::floor(x / d_.width * nx_)); }
  int column(double x) const { return std::clamp(raw_column(x), 0, nx_ - 1); }
  int row(double y) const {
    return std::clamp(static_cast<int>(std::floor(y / d_.height * ny_)), 0, ny_ - 1);
  }
  int wrap(int c) const { return ((c % nx_) + nx_) % nx_; }
  int index(int c, int r) const { return r * nx_ + c; }

  const SoftDisks& d_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

bool hits_fixed(const SoftDisks& d, const PlacementGrid& grid, double x, double y, double r) {
  for (int j = 0; j < d.fixed_count; ++j)
    if (grid.overlaps(x, y, r, j)) return true;
  return false;
}

}  // namespace

int place_at_random(SoftDisks& d, RandomStream& random, int max_attempts) {
  double largest = 0.0;
  for (std::size_t i = d.fixed_count; i < d.radius.size(); ++i)
    largest = std::max(largest, d.radius[i]);
  PlacementGrid grid(d, 2.0 * largest);
  int stuck = 0;
  for (std::size_t i = d.fixed_count; i < d.radius.size(); ++i) {
    const double r = d.radius[i];
    const double x_lo = d.periodic_x ? 0.0 : r, x_hi = d.periodic_x ? d.width : d.width - r;
    bool free_spot = false;
    for (int attempt = 0; attempt < max_attempts && !free_spot; ++attempt) {
      d.x[i] = random.uniform(x_lo, x_hi);
      d.y[i] = random.uniform(r, d.height - r);
      free_spot =
          !hits_fixed(d, grid, d.x[i], d.y[i], r) && !grid.blocked(d.x[i], d.y[i], r, r + largest);
    }
    if (!free_spot) ++stuck;
    grid.add(static_cast<int>(i));
  }
  return stuck;
}

}  // namespace granbox::prep
