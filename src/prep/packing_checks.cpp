// A loaded packing is checked against the scene it is used with, before anything runs: a
// packing says where every disk starts, and the resolved scene.toml of the run must describe
// that packing, not another one (packing_prep.h, check_packing_for_scene).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"  // GCC bug 105651, as in packing_file.cpp
#endif
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/cell_grid.h"
#include "prep/grain_counts.h"
#include "prep/packing_prep.h"

namespace granbox {
namespace {

// Overlaps of a disk with another or with a wall up to this fraction of the smaller radius
// are accepted (a packing made elsewhere); a prepared packing has none.
constexpr double kOverlapBound = 0.01;

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

std::string point(const Vec2& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ")"; }

bool same_length(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

class Checker {
 public:
  Checker(const Scene& scene, const Packing& packing, const std::string& path)
      : scene_(scene), packing_(packing), path_(path) {}

  void run() {
    header();
    disks();
    overlaps();
  }

 private:
  // Disk k is on line k + 2 of the file (the header is line 1).
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(path_, line, "",
                     message +
                         "; prepare a packing for this scene (granbox prepare SCENE -o "
                         "FILE) or use the scene it was made for");
  }
  [[noreturn]] void fail_disk(std::size_t k, const std::string& message) const {
    fail(static_cast<int>(k) + 2, disk_name(k) + " " + message);
  }
  std::string disk_name(std::size_t k) const {
    const Disk& d = packing_.disks[k];
    const std::string kind = d.kind == BodyKind::intruder      ? "intruder"
                             : d.kind == BodyKind::small_grain ? "small grain"
                                                               : "large grain";
    return kind + " " + std::to_string(k) + " at " + point(d.position) + " m";
  }

  void header() const {
    const CellSpec& cell = scene_.cell;
    if (!same_length(packing_.length_x, cell.length_x) ||
        !same_length(packing_.length_y, cell.length_y))
      fail(1, "the packing's cell is " + num(packing_.length_x) + " x " + num(packing_.length_y) +
                  " m, the scene's (cell.Lx, cell.Ly) " + num(cell.length_x) + " x " +
                  num(cell.length_y) + " m");
    if (packing_.periodic_x != cell.periodic_x)
      fail(1, std::string("the packing is ") + (packing_.periodic_x ? "" : "not ") +
                  "periodic along x, the scene's cell.periodic_x = " +
                  (cell.periodic_x ? "true" : "false"));
    const std::size_t intruders = intruder_positions(scene_).size();
    if (static_cast<std::size_t>(packing_.intruder_count) != intruders)
      fail(1, "the packing has " + std::to_string(packing_.intruder_count) +
                  " intruders, the scene's intruders.arrangement places " +
                  std::to_string(intruders));
    const prep::GrainCounts want = prep::grain_counts(scene_);
    long long small = 0, large = 0;
    for (const Disk& d : packing_.disks) {
      small += d.kind == BodyKind::small_grain;
      large += d.kind == BodyKind::large_grain;
    }
    if (small != want.small || large != want.large)
      fail(1, "the packing has " + std::to_string(small) + " small and " + std::to_string(large) +
                  " large grains, the scene's grains section (packing_fraction or count, split, "
                  "large_fraction) asks for " +
                  std::to_string(want.small) + " and " + std::to_string(want.large));
    if (packing_.seed != scene_.run.seed)
      fail(1, "the packing was made with seed " + std::to_string(packing_.seed) +
                  ", the scene's run.seed = " + std::to_string(scene_.run.seed) +
                  " (the run would be recorded as another seed's)");
  }

  void disks() const {
    const std::vector<Vec2> where = intruder_positions(scene_);
    const double tol = 1e-9 * std::max(scene_.cell.length_x, scene_.cell.length_y);
    const double r_int = 0.5 * scene_.intruders.diameter;
    const double r_small = 0.5 * scene_.grains.small_diameter;
    const double r_large = 0.5 * scene_.grains.large_diameter;
    for (std::size_t k = 0; k < packing_.disks.size(); ++k) {
      const Disk& d = packing_.disks[k];
      if (d.kind == BodyKind::intruder) {
        if (!same_length(d.radius, r_int))
          fail_disk(k, "has radius " + num(d.radius) +
                           " m, the scene's intruders.diameter / 2 = " + num(r_int) + " m");
        if ((d.position - where[k]).norm() > tol)
          fail_disk(k,
                    "is not where the scene puts it: intruders.start, .arrangement, .dx and "
                    ".dy place it at " +
                        point(where[k]) + " m");
      } else {
        const bool small = d.kind == BodyKind::small_grain;
        const double r = small ? r_small : r_large;
        if (!same_length(d.radius, r))
          fail_disk(k, "has radius " + num(d.radius) + " m, the scene's grains." +
                           (small ? "small_diameter" : "large_diameter") + " / 2 = " + num(r) +
                           " m");
      }
      inside(k);
    }
  }

  // Inside the cell: the centre within it, and no deeper into a wall than the bound.
  void inside(std::size_t k) const {
    const Disk& d = packing_.disks[k];
    const double x = d.position.x(), y = d.position.y(), r = d.radius;
    const double Lx = packing_.length_x, Ly = packing_.length_y;
    const double allowed = kOverlapBound * r;
    const bool x_out =
        packing_.periodic_x ? (x < 0 || x >= Lx) : (x - r < -allowed || x + r > Lx + allowed);
    if (x_out || y - r < -allowed || y + r > Ly + allowed)
      fail_disk(k, "(radius " + num(r) + " m) is not inside the " + num(Lx) + " x " + num(Ly) +
                       " m cell" + (packing_.periodic_x ? " (x in [0, Lx) when periodic)" : ""));
  }

  void overlaps() const {
    const int n = static_cast<int>(packing_.disks.size());
    if (n < 2) return;
    std::vector<double> x(n), y(n);
    double r_max = 0;
    for (int i = 0; i < n; ++i) {
      x[i] = packing_.disks[i].position.x();
      y[i] = packing_.disks[i].position.y();
      r_max = std::max(r_max, packing_.disks[i].radius);
    }
    const double Lx = packing_.length_x, Ly = packing_.length_y;
    CellGrid grid;
    grid.build(x, y, 0, Lx, Ly, 2 * r_max);
    const int nx = grid.columns(), ny = grid.rows();
    for (int i = 0; i < n; ++i) {
      const int ci = grid.column(x[i]), ri = grid.row(y[i]);
      std::vector<int> columns;
      for (int dc = -1; dc <= 1; ++dc) {
        int c = ci + dc;
        if (packing_.periodic_x) c = (c % nx + nx) % nx;
        if (c < 0 || c >= nx || std::find(columns.begin(), columns.end(), c) != columns.end())
          continue;
        columns.push_back(c);
      }
      for (int c : columns)
        for (int row = std::max(0, ri - 1); row <= std::min(ny - 1, ri + 1); ++row) {
          const int cell = grid.index(c, row);
          for (int at = grid.begin(cell); at < grid.end(cell); ++at) {
            const int j = grid.items()[at];
            if (j <= i) continue;
            double dx = x[j] - x[i];
            if (packing_.periodic_x) dx -= Lx * std::nearbyint(dx / Lx);
            const double dy = y[j] - y[i];
            const double ri_ = packing_.disks[i].radius, rj = packing_.disks[j].radius;
            const double overlap = ri_ + rj - std::sqrt(dx * dx + dy * dy);
            if (overlap > kOverlapBound * std::min(ri_, rj))
              fail_disk(static_cast<std::size_t>(j),
                        "overlaps " + disk_name(static_cast<std::size_t>(i)) + " (line " +
                            std::to_string(i + 2) + ") by " + num(overlap) +
                            " m, more than 1% of the smaller radius");
          }
        }
    }
  }

  const Scene& scene_;
  const Packing& packing_;
  const std::string& path_;
};

}  // namespace

void check_packing_for_scene(const Scene& scene, const Packing& packing, const std::string& path) {
  Checker(scene, packing, path).run();
}

}  // namespace granbox
