#pragma once
// Uniform grid of square-ish cells over the box, rebuilt by counting sort (each cell lists its
// points in ascending index). Cells are at least `range` wide, so every pair closer than range
// lies in the same or adjacent cells. The one grid of the packing preparation (prep/) and of
// dem's Verlet-list rebuild (engines/dem/contact_list.cpp).
#include <algorithm>
#include <cmath>
#include <vector>

namespace granbox {

class CellGrid {
 public:
  // Bins points [first, x.size()) of (x, y) over [0, width] x [0, height].
  void build(const std::vector<double>& x, const std::vector<double>& y, int first, double width,
             double height, double range) {
    nx_ = std::max(1, static_cast<int>(std::floor(width / range)));
    ny_ = std::max(1, static_cast<int>(std::floor(height / range)));
    inv_w_ = nx_ / width;
    inv_h_ = ny_ / height;
    const int n = static_cast<int>(x.size());
    start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
    cell_of_.resize(static_cast<std::size_t>(n));
    for (int i = first; i < n; ++i) {
      cell_of_[i] = index(column(x[i]), row(y[i]));
      ++start_[cell_of_[i] + 1];
    }
    for (int c = 0; c < nx_ * ny_; ++c) start_[c + 1] += start_[c];
    items_.resize(static_cast<std::size_t>(n - first));
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int i = first; i < n; ++i) items_[fill[cell_of_[i]]++] = i;
  }
  int columns() const { return nx_; }
  int rows() const { return ny_; }
  // Column of x without clamping (may be outside [0, columns())).
  int raw_column(double x) const { return to_int(std::floor(x * inv_w_)); }
  int column(double x) const { return std::clamp(to_int(x * inv_w_), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(to_int(y * inv_h_), 0, ny_ - 1); }
  int index(int col, int row) const { return row * nx_ + col; }
  // Points of one cell: items()[begin(c) .. end(c)).
  int begin(int c) const { return start_[c]; }
  int end(int c) const { return start_[c + 1]; }
  const std::vector<int>& items() const { return items_; }

 private:
  // c as an int (truncated), for any c: a coordinate beyond int range (a damaged packing file)
  // is held to +-2^30 and NaN taken as 0 first, so that the conversion is defined; within
  // that range it is the plain conversion.
  static int to_int(double c) {
    if (!(c == c)) return 0;
    return static_cast<int>(std::clamp(c, -1073741824.0, 1073741824.0));
  }

  int nx_ = 1;
  int ny_ = 1;
  double inv_w_ = 1.0;
  double inv_h_ = 1.0;
  std::vector<int> start_;
  std::vector<int> cell_of_;
  std::vector<int> items_;
};

}  // namespace granbox
