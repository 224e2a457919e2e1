#include "prep/soft_disks.h"

#include <algorithm>
#include <cmath>

#include "core/cell_grid.h"

namespace granbox::prep {
namespace {

// FIRE constants (Bitzek et al. 2006), in units of unit mass and unit stiffness.
constexpr double fire_dt_start = 0.1;
constexpr double fire_dt_max = 0.5;
constexpr double fire_alpha_start = 0.1;
constexpr double fire_dt_grow = 1.1;
constexpr double fire_dt_shrink = 0.5;
constexpr double fire_alpha_shrink = 0.99;
constexpr int fire_delay = 5;
// Largest move of a disk in one iteration, as a share of the smallest radius.
constexpr double max_step_share = 0.1;

// Forces (harmonic repulsion of unit stiffness) and the largest inflated overlap.
class ForceField {
 public:
  explicit ForceField(const SoftDisks& d) : d_(d) {
    largest_grain_ = 0.0;
    for (std::size_t i = d.fixed_count; i < d.radius.size(); ++i)
      largest_grain_ = std::max(largest_grain_, d.radius[i]);
  }

  // Fills fx, fy (movable disks only; fixed ones get zero) and returns the largest overlap.
  double evaluate(std::vector<double>& fx, std::vector<double>& fy) {
    const std::size_t n = d_.x.size();
    fx.assign(n, 0.0);
    fy.assign(n, 0.0);
    max_overlap_ = 0.0;
    grid_.build(d_.x, d_.y, d_.fixed_count, d_.width, d_.height, 2.0 * (largest_grain_ + d_.skin));
    grain_pairs(fx, fy);
    for (int i = 0; i < d_.fixed_count; ++i) fixed_disk(i, fx, fy);
    for (std::size_t i = d_.fixed_count; i < n; ++i) walls(static_cast<int>(i), fx, fy);
    return max_overlap_;
  }

 private:
  // Separation vector from i to j (minimum image along a periodic x).
  void separation(int i, int j, double& dx, double& dy) const {
    dx = d_.x[j] - d_.x[i];
    dy = d_.y[j] - d_.y[i];
    if (d_.periodic_x) {
      if (dx > 0.5 * d_.width) dx -= d_.width;
      if (dx < -0.5 * d_.width) dx += d_.width;
    }
  }

  void pair(int i, int j, std::vector<double>& fx, std::vector<double>& fy) {
    double dx, dy;
    separation(i, j, dx, dy);
    const double reach = d_.radius[i] + d_.radius[j] + 2.0 * d_.skin;
    const double dist2 = dx * dx + dy * dy;
    if (dist2 >= reach * reach) return;
    const double dist = std::sqrt(dist2);
    const double overlap = reach - dist;
    max_overlap_ = std::max(max_overlap_, overlap);
    const double nx = dist > 0.0 ? dx / dist : 1.0;
    const double ny = dist > 0.0 ? dy / dist : 0.0;
    fx[i] -= overlap * nx;
    fy[i] -= overlap * ny;
    fx[j] += overlap * nx;
    fy[j] += overlap * ny;
  }

  int wrap_column(int c) const {
    const int n = grid_.columns();
    return d_.periodic_x ? ((c % n) + n) % n : c;
  }

  void cell_pairs(int cell, int other, std::vector<double>& fx, std::vector<double>& fy) {
    const std::vector<int>& items = grid_.items();
    for (int a = grid_.begin(cell); a < grid_.end(cell); ++a) {
      const int b0 = cell == other ? a + 1 : grid_.begin(other);
      for (int b = b0; b < grid_.end(other); ++b) pair(items[a], items[b], fx, fy);
    }
  }

  // Half stencil: each pair of neighbouring cells visited once.
  void grain_pairs(std::vector<double>& fx, std::vector<double>& fy) {
    static constexpr int offsets[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (int row = 0; row < grid_.rows(); ++row) {
      for (int col = 0; col < grid_.columns(); ++col) {
        for (const auto& o : offsets) {
          const int c = wrap_column(col + o[0]);
          const int r = row + o[1];
          if (c < 0 || c >= grid_.columns() || r >= grid_.rows()) continue;
          cell_pairs(grid_.index(col, row), grid_.index(c, r), fx, fy);
        }
      }
    }
  }

  // A held disk against every grain near it.
  void fixed_disk(int i, std::vector<double>& fx, std::vector<double>& fy) {
    const double reach = d_.radius[i] + largest_grain_ + 2.0 * d_.skin;
    int c0 = grid_.raw_column(d_.x[i] - reach);
    int c1 = grid_.raw_column(d_.x[i] + reach);
    if (d_.periodic_x) {
      c1 = std::min(c1, c0 + grid_.columns() - 1);  // never visit a column twice
    } else {
      c0 = std::max(c0, 0);
      c1 = std::min(c1, grid_.columns() - 1);
    }
    const int r0 = grid_.row(d_.y[i] - reach);
    const int r1 = grid_.row(d_.y[i] + reach);
    const std::vector<int>& items = grid_.items();
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const int cell = grid_.index(wrap_column(c), r);
        for (int a = grid_.begin(cell); a < grid_.end(cell); ++a) pair(i, items[a], fx, fy);
      }
    }
  }

  void walls(int i, std::vector<double>& fx, std::vector<double>& fy) {
    const double r = d_.radius[i] + d_.skin;
    auto push = [&](double overlap, double& f, double sign) {
      if (overlap <= 0.0) return;
      max_overlap_ = std::max(max_overlap_, overlap);
      f += sign * overlap;
    };
    push(r - d_.y[i], fy[i], +1.0);
    push(d_.y[i] + r - d_.height, fy[i], -1.0);
    if (d_.periodic_x) return;
    push(r - d_.x[i], fx[i], +1.0);
    push(d_.x[i] + r - d_.width, fx[i], -1.0);
  }

  const SoftDisks& d_;
  CellGrid grid_;
  double largest_grain_ = 0.0;
  double max_overlap_ = 0.0;
};

double smallest_radius(const SoftDisks& d) {
  double r = 0.0;
  for (double ri : d.radius) r = (r == 0.0 || ri < r) ? ri : r;
  return r;
}

}  // namespace

void scale_box(SoftDisks& d, double ratio) {
  d.width *= ratio;
  d.height *= ratio;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    d.x[i] *= ratio;
    d.y[i] *= ratio;
  }
}

RelaxResult relax(SoftDisks& d, double tolerance, int max_iterations) {
  const std::size_t n = d.x.size();
  const std::size_t first = static_cast<std::size_t>(d.fixed_count);
  const double max_step = max_step_share * smallest_radius(d);
  std::vector<double> fx, fy, vx(n, 0.0), vy(n, 0.0);
  ForceField field(d);
  RelaxResult result;
  double dt = fire_dt_start;
  double alpha = fire_alpha_start;
  int since_reset = 0;
  result.max_overlap = field.evaluate(fx, fy);
  while (result.iterations < max_iterations && result.max_overlap >= tolerance) {
    double power = 0.0, v2 = 0.0, f2 = 0.0;
    for (std::size_t i = first; i < n; ++i) {
      power += fx[i] * vx[i] + fy[i] * vy[i];
      v2 += vx[i] * vx[i] + vy[i] * vy[i];
      f2 += fx[i] * fx[i] + fy[i] * fy[i];
    }
    if (power > 0.0) {
      const double mix = f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0;
      for (std::size_t i = first; i < n; ++i) {
        vx[i] = (1.0 - alpha) * vx[i] + mix * fx[i];
        vy[i] = (1.0 - alpha) * vy[i] + mix * fy[i];
      }
      if (++since_reset > fire_delay) {
        dt = std::min(dt * fire_dt_grow, fire_dt_max);
        alpha *= fire_alpha_shrink;
      }
    } else {
      since_reset = 0;
      dt *= fire_dt_shrink;
      alpha = fire_alpha_start;
      std::fill(vx.begin(), vx.end(), 0.0);
      std::fill(vy.begin(), vy.end(), 0.0);
    }
    for (std::size_t i = first; i < n; ++i) {
      vx[i] += fx[i] * dt;
      vy[i] += fy[i] * dt;
      double sx = vx[i] * dt, sy = vy[i] * dt;
      const double s = std::sqrt(sx * sx + sy * sy);
      if (s > max_step) {
        sx *= max_step / s;
        sy *= max_step / s;
      }
      d.x[i] += sx;
      d.y[i] += sy;
      if (d.periodic_x) d.x[i] -= d.width * std::floor(d.x[i] / d.width);
    }
    ++result.iterations;
    result.max_overlap = field.evaluate(fx, fy);
  }
  result.converged = result.max_overlap < tolerance;
  return result;
}

}  // namespace granbox::prep
