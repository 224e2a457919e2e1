// Up-front checks of a packing request: everything that would make prepare_packing fail or
// silently produce something other than what the scene asks for.
#include <unistd.h>

#include <cmath>
#include <sstream>

#include "core/packing_limits.h"
#include "prep/grain_counts.h"
#include "prep/packing_prep.h"

namespace granbox {
namespace {

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] void refuse(const Scene& scene, const std::string& key, const std::string& msg) {
  throw InputError(scene.source_path, 0, key, msg);
}

void require_positive(const Scene& scene, const std::string& key, double v) {
  if (!(std::isfinite(v) && v > 0.0)) refuse(scene, key, "must be > 0, got " + text(v));
}

void check_sizes(const Scene& scene) {
  require_positive(scene, "cell.Lx", scene.cell.length_x);
  require_positive(scene, "cell.Ly", scene.cell.length_y);
  require_positive(scene, "grains.small_diameter", scene.grains.small_diameter);
  require_positive(scene, "grains.large_diameter", scene.grains.large_diameter);
  require_positive(scene, "intruders.diameter", scene.intruders.diameter);
  const GrainSpec& g = scene.grains;
  const bool large_is_larger = g.large_diameter >= g.small_diameter;
  const double d_max = large_is_larger ? g.large_diameter : g.small_diameter;
  const double side = std::min(scene.cell.length_x, scene.cell.length_y);
  if (4.0 * d_max > side)
    refuse(scene, large_is_larger ? "grains.large_diameter" : "grains.small_diameter",
           "grains of diameter " + text(d_max) + " m must fit at least 4 across the cell's " +
               "shorter side (" + text(side) + " m)");
  if (!(g.large_fraction >= 0.0 && g.large_fraction <= 1.0))
    refuse(scene, "grains.large_fraction", "must be in [0, 1], got " + text(g.large_fraction));
  const double spread = scene.prep.initial_spread;
  if (!(std::isfinite(spread) && spread >= 1.0))
    refuse(scene, "prep.initial_spread",
           "must be >= 1 (placement box / cell), got " + text(spread));
}

// Failure of one disk of radius r at p against the cell: "" when inside and clear of the
// walls; otherwise the axis ("x" or "y") and a description.
struct Placement {
  std::string axis;
  std::string problem;
};

Placement place_in_cell(const CellSpec& cell, Vec2 p, double r) {
  if (!(p.x() >= 0.0 && p.x() <= cell.length_x) || (cell.periodic_x && p.x() >= cell.length_x))
    return {"x", "leaves the cell (x must be in [0, " + text(cell.length_x) + "] m)"};
  if (!(p.y() >= 0.0 && p.y() <= cell.length_y))
    return {"y", "leaves the cell (y must be in [0, " + text(cell.length_y) + "] m)"};
  if (!cell.periodic_x && (p.x() - r <= 0.0 || p.x() + r >= cell.length_x))
    return {"x", "touches a wall (x must be in (" + text(r) + ", " + text(cell.length_x - r) +
                     ") m for an intruder of radius " + text(r) + " m)"};
  if (p.y() - r <= 0.0 || p.y() + r >= cell.length_y)
    return {"y", "touches a wall (y must be in (" + text(r) + ", " + text(cell.length_y - r) +
                     ") m for an intruder of radius " + text(r) + " m)"};
  return {};
}

std::string position_text(int i, Vec2 p) {
  return "intruder " + std::to_string(i) + " at (" + text(p.x()) + ", " + text(p.y()) + ") m";
}

void check_intruders_in_cell(const Scene& scene, const std::vector<Vec2>& centres) {
  const IntruderSpec& in = scene.intruders;
  const double r = 0.5 * in.diameter;
  const bool listed = in.arrangement == Arrangement::list;
  if (!listed) {
    if (!(in.dx >= 0.0 && std::isfinite(in.dx)))
      refuse(scene, "intruders.dx", "must be >= 0, got " + text(in.dx));
    if (!(in.dy >= 0.0 && std::isfinite(in.dy)))
      refuse(scene, "intruders.dy", "must be >= 0, got " + text(in.dy));
    const Placement at_start = place_in_cell(scene.cell, in.start, r);
    if (!at_start.problem.empty())
      refuse(scene, "intruders.start", "the group's centre " + at_start.problem);
  }
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Placement p = place_in_cell(scene.cell, centres[i], r);
    if (p.problem.empty()) continue;
    const std::string key =
        listed ? "intruders.positions" : (p.axis == "x" ? "intruders.dx" : "intruders.dy");
    refuse(scene, key, position_text(static_cast<int>(i), centres[i]) + " " + p.problem);
  }
  // A run that stops at the far wall must not start there: it would end before its first step.
  const RunSpec& run = scene.run;
  if (run.stop_at_far_wall)
    for (std::size_t i = 0; i < centres.size(); ++i)
      if (centres[i].x() >= scene.cell.length_x - run.far_wall_distance)
        refuse(scene, listed ? "intruders.positions" : "intruders.start",
               position_text(static_cast<int>(i), centres[i]) +
                   " starts within run.far_wall_distance = " + text(run.far_wall_distance) +
                   " m of the far wall (x = " + text(scene.cell.length_x) +
                   " m), where run.stop_at_far_wall ends the run: it would take no step");
}

void check_intruders_apart(const Scene& scene, const std::vector<Vec2>& centres) {
  const IntruderSpec& in = scene.intruders;
  const double lx = scene.cell.length_x;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    for (std::size_t j = i + 1; j < centres.size(); ++j) {
      Vec2 d = centres[j] - centres[i];
      if (scene.cell.periodic_x) d.x() -= lx * std::round(d.x() / lx);
      if (d.norm() >= in.diameter * (1.0 - 1e-12)) continue;
      std::string key = "intruders.positions";
      if (in.arrangement != Arrangement::list)
        key = centres[i].x() == centres[j].x() ? "intruders.dy" : "intruders.dx";
      refuse(scene, key,
             "intruders " + std::to_string(i) + " and " + std::to_string(j) +
                 " overlap: centre distance " + text(d.norm()) +
                 " m must be at least the intruder diameter " + text(in.diameter) + " m");
    }
  }
}

// Random close packing of bidisperse disks (core/packing_limits.h).
constexpr double max_packing_fraction = kMaxPackingFraction;
constexpr double phi_tolerance = 0.002;

void check_grain_number(const Scene& scene) {
  const GrainSpec& g = scene.grains;
  if (g.count && g.packing_fraction)
    refuse(scene, "grains.count", "set grains.count or grains.packing_fraction, not both");
  if (!g.count && !g.packing_fraction)
    refuse(scene, "grains.packing_fraction", "set grains.packing_fraction or grains.count");
  const double cell_area = scene.cell.length_x * scene.cell.length_y;
  const double phi_intruders = prep::intruder_area(scene) / cell_area;
  const prep::GrainCounts c = prep::grain_counts(scene);
  const std::string limit = text(max_packing_fraction);
  if (g.count) {
    if (*g.count < 0) refuse(scene, "grains.count", "must be >= 0, got " + text(*g.count));
    if (c.packing_fraction > max_packing_fraction)
      refuse(scene, "grains.count",
             std::to_string(*g.count) + " grains give a packing fraction of " +
                 text(c.packing_fraction) + "; at most " + limit +
                 " (random close packing of bidisperse disks) can be reached");
    return;
  }
  const double phi = *g.packing_fraction;
  if (!(phi > 0.0 && phi <= max_packing_fraction))
    refuse(scene, "grains.packing_fraction",
           "must be in (0, " + limit + "] (random close packing of bidisperse disks), got " +
               text(phi));
  if (phi_intruders >= phi)
    refuse(scene, "grains.packing_fraction",
           "the intruders alone cover " + text(phi_intruders) +
               " of the cell; the packing fraction must be larger than that, got " + text(phi));
  if (std::abs(c.packing_fraction - phi) > phi_tolerance)
    refuse(scene, "grains.packing_fraction",
           "the cell is too small to reach " + text(phi) + " within " + text(phi_tolerance) +
               " with whole grains (best: " + text(c.packing_fraction) + ")");
}

// Memory a run takes per disk, bytes: measured 2.1 KB (box2d) and 1.2 KB (dem) per disk
// between the 0.4 m and 0.8 m cells (bench/RESULTS.md, "Memory per disk"), taken 4x.
constexpr double kBytesPerDisk = 8192.0;
// Disks a run can count (int indices everywhere, with room for contacts).
constexpr double kMaxDisks = 1e8;

double physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// What the cell needs, said before anything is counted or allocated: the number of grains the
// scene asks for, and the memory a run of them takes, against what this machine has.
void check_grain_budget(const Scene& scene) {
  const GrainSpec& g = scene.grains;
  const double cell_area = scene.cell.length_x * scene.cell.length_y;
  const double mean_area =
      0.25 * M_PI * 0.5 *
      (g.small_diameter * g.small_diameter + g.large_diameter * g.large_diameter);
  const double grains = g.count ? static_cast<double>(*g.count)
                                : g.packing_fraction.value_or(0.0) * cell_area / mean_area;
  const std::string key = g.count ? "grains.count" : "cell.Lx";
  const std::string cell =
      text(scene.cell.length_x) + " x " + text(scene.cell.length_y) + " m cell";
  if (!std::isfinite(grains) || grains > kMaxDisks)
    refuse(scene, key,
           "the " + cell + " needs about " + text(grains) + " grains; granbox runs at most " +
               text(kMaxDisks) + " disks");
  const double need = (grains + 1.0) * kBytesPerDisk, have = physical_memory();
  if (have > 0 && need > 0.8 * have)
    refuse(scene, key,
           "the " + cell + " needs about " + text(std::round(grains)) + " grains and ~" +
               text(std::round(need / 1e9 * 10) / 10) + " GB of memory; this machine has " +
               text(std::round(have / 1e9 * 10) / 10) + " GB (a run may use 80% of it)");
}

}  // namespace

void validate_packing_request(const Scene& scene) {
  check_sizes(scene);
  check_grain_budget(scene);
  const std::vector<Vec2> centres = intruder_positions(scene);
  check_intruders_in_cell(scene, centres);
  check_intruders_apart(scene, centres);
  check_grain_number(scene);
}

}  // namespace granbox
