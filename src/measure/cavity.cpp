#include "measure/cavity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granbox {
namespace {

// A grid of square cells covering a box; values per cell, x fastest.
struct Raster {
  double x0 = 0, y0 = 0, h = 1;  // corner of cell (0,0), spacing, m
  int nx = 0, ny = 0;
  double cx(int i) const { return x0 + (i + 0.5) * h; }
  double cy(int j) const { return y0 + (j + 0.5) * h; }
};

Raster raster_over(const Box& box, double h) {
  Raster r;
  r.h = h;
  r.x0 = box.x0;
  r.y0 = box.y0;
  r.nx = std::max(1, static_cast<int>(std::ceil((box.x1 - box.x0) / h - 1e-9)));
  r.ny = std::max(1, static_cast<int>(std::ceil((box.y1 - box.y0) / h - 1e-9)));
  return r;
}

// Signed clearance of each cell centre: distance to the nearest disk surface or cell wall,
// capped at `cap` (negative inside a disk). skip: body id left out (-1: none).
std::vector<double> clearance(const Snapshot& s, const CellSpec& cell, const Raster& r, double cap,
                              int skip) {
  std::vector<double> d(static_cast<std::size_t>(r.nx) * r.ny, cap);
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i) {
      const double x = r.cx(i), y = r.cy(j);
      double w = std::min(y, cell.length_y - y);
      if (!cell.periodic_x) w = std::min({w, x, cell.length_x - x});
      d[j * r.nx + i] = std::min(cap, w);
    }
  for (const BodyState& b : s.bodies) {
    if (b.id == skip) continue;
    const double reach = b.radius + cap;
    const int i0 = std::max(0, static_cast<int>(std::floor((b.position.x() - reach - r.x0) / r.h)));
    const int i1 =
        std::min(r.nx - 1, static_cast<int>(std::floor((b.position.x() + reach - r.x0) / r.h)));
    const int j0 = std::max(0, static_cast<int>(std::floor((b.position.y() - reach - r.y0) / r.h)));
    const int j1 =
        std::min(r.ny - 1, static_cast<int>(std::floor((b.position.y() + reach - r.y0) / r.h)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double dist =
            std::hypot(r.cx(i) - b.position.x(), r.cy(j) - b.position.y()) - b.radius;
        double& v = d[j * r.nx + i];
        v = std::min(v, dist);
      }
  }
  return d;
}

// Fraction of cell (i, j) of r that lies inside the window.
double window_overlap(const Raster& r, int i, int j, const Box& w) {
  const double x0 = r.x0 + i * r.h, y0 = r.y0 + j * r.h;
  const double ox = std::max(0.0, std::min(x0 + r.h, w.x1) - std::max(x0, w.x0));
  const double oy = std::max(0.0, std::min(y0 + r.h, w.y1) - std::max(y0, w.y0));
  return ox * oy / (r.h * r.h);
}

// Covered fraction of a cell whose centre lies at signed distance s inside a boundary
// (s > 0 inside): a linear ramp over one cell, which removes the grid's staircase bias.
double coverage(double s, double h) { return std::clamp(0.5 + s / h, 0.0, 1.0); }

}  // namespace

double accessible_free_area(const Snapshot& s, const CellSpec& cell, const Box& window,
                            const CavityOptions& o) {
  const double h = o.resolution;
  const double reach = o.probe_radius + 2.0 * h;  // largest disk a probe centre paints
  const double margin = reach + 2.0 * h;
  const Box big{window.x0 - margin, window.y0 - margin, window.x1 + margin, window.y1 + margin};
  Raster r = raster_over(big, h);
  const std::vector<double> d = clearance(s, cell, r, reach, -1);
  // Opening: union of the disks B(p, min(clearance(p), reach)) over the cells p whose
  // clearance is at least the probe radius; each such disk is free space. inside[q] is the
  // signed distance of cell q into that union: a probe cell is inside its own disk; a cell
  // nearer an obstacle looks for the probe cells around it.
  const int k = static_cast<int>(reach / h) + 1;
  std::vector<double> inside(d.size(), -h);
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i) {
      const double c = d[j * r.nx + i];
      double& v = inside[j * r.nx + i];
      if (c >= o.probe_radius) {
        v = std::min(c, reach);
        continue;
      }
      if (c < -h) continue;  // deep inside an obstacle
      for (int jj = std::max(0, j - k); jj <= std::min(r.ny - 1, j + k); ++jj)
        for (int ii = std::max(0, i - k); ii <= std::min(r.nx - 1, i + k); ++ii) {
          const double cp = d[jj * r.nx + ii];
          if (cp < o.probe_radius) continue;
          const double dist = h * std::sqrt(double((ii - i) * (ii - i) + (jj - j) * (jj - j)));
          v = std::max(v, std::min(cp, reach) - dist);
        }
    }
  double cells = 0.0;
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i) {
      const double w = window_overlap(r, i, j, window);
      if (w > 0.0) cells += w * coverage(inside[j * r.nx + i], h);
    }
  return cells * h * h;
}

namespace {

// Area fraction of the window covered by disks other than `intruder`, among the area the
// intruder does not cover.
double grain_fraction(const Snapshot& s, const CellSpec& cell, const Box& window, double h,
                      int intruder) {
  const Box big{window.x0 - h, window.y0 - h, window.x1 + h, window.y1 + h};
  Raster r = raster_over(big, h);
  const std::vector<double> d = clearance(s, cell, r, h, intruder);
  const BodyState& b = s.bodies[intruder];
  double grains = 0.0, open = 0.0;
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i) {
      const double w = window_overlap(r, i, j, window);
      if (w <= 0.0) continue;
      const double into_intruder =
          b.radius - std::hypot(r.cx(i) - b.position.x(), r.cy(j) - b.position.y());
      open += w * (1.0 - coverage(into_intruder, h));
      grains += w * coverage(-d[j * r.nx + i], h);
    }
  return open > 0.0 ? grains / open : 0.0;
}

}  // namespace

std::vector<IntruderCavity> intruder_cavities(const Snapshot& s, const CellSpec& cell,
                                              const CavityOptions& o) {
  std::vector<IntruderCavity> out(s.intruder_count);
  for (int k = 0; k < s.intruder_count; ++k) {
    const BodyState& b = s.bodies[k];
    const double x = b.position.x(), y = b.position.y(), r = b.radius;
    out[k].cavity_area =
        accessible_free_area(s, cell, {x - r - o.behind_length, y - r, x, y + r}, o);
    out[k].front_packing_fraction =
        grain_fraction(s, cell, {x, y - r, x + r + o.front_length, y + r}, o.resolution, k);
  }
  return out;
}

}  // namespace granbox
