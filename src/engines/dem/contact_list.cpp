#include "engines/dem/contact_list.h"

#include <algorithm>
#include <cmath>

#include "core/cell_grid.h"
#include "core/snapshot.h"

namespace granbox::dem {
namespace {

// Neighbouring columns of column c (itself included), each once.
std::vector<int> neighbour_columns(int c, int n, bool periodic) {
  std::vector<int> out;
  for (int d = -1; d <= 1; ++d) {
    int k = c + d;
    if (periodic) k = (k % n + n) % n;
    if (k < 0 || k >= n) continue;
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  }
  return out;
}

bool within(const Particles& p, const Box& box, int i, int j, double skin) {
  const double dx = box.wrap_dx(p.x[j] - p.x[i]);
  const double dy = p.y[j] - p.y[i];
  const double reach = p.radius[i] + p.radius[j] + skin;
  return dx * dx + dy * dy < reach * reach;
}

void collect_candidates(const Particles& p, int i, int intruder_count, const Box& box, double skin,
                        const CellGrid& grid, const std::vector<int>& walls,
                        std::vector<int>& out) {
  out.clear();
  for (int w : walls) {
    double gap, nx, ny;
    wall_geometry(w, box, p.x[i], p.y[i], gap, nx, ny);
    if (gap < p.radius[i] + skin) out.push_back(w);
  }
  if (i < intruder_count) {
    for (int j = i + 1; j < p.count; ++j)
      if (within(p, box, i, j, skin)) out.push_back(j);
  } else {
    const int cy = grid.row(p.y[i]);
    for (int ky : neighbour_columns(cy, grid.rows(), false))
      for (int kx : neighbour_columns(grid.column(p.x[i]), grid.columns(), box.periodic_x)) {
        const int c = grid.index(kx, ky);
        for (int s = grid.begin(c); s < grid.end(c); ++s) {
          const int j = grid.items()[s];
          if (j > i && within(p, box, i, j, skin)) out.push_back(j);
        }
      }
  }
  std::sort(out.begin(), out.end());
}

// The contact distance r_i + r_j (walls: r_i), m.
double slot_reach(const Particles& p, int i, int j) {
  return j < 0 ? p.radius[i] : p.radius[i] + p.radius[j];
}

SlotConstants slot_constants(const Particles& p, int i, int j) {
  if (j < 0)
    return {p.radius[i], p.mass[i], 2.0 * p.height[i], 3 * p.partner_class[i] + wall_class};
  const double reach = slot_reach(p, i, j);
  return {p.radius[i] * p.radius[j] / reach, p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]),
          p.height[i] + p.height[j], 3 * p.partner_class[i] + p.partner_class[j]};
}

void build_refs(int body_count, ContactList& list) {
  std::vector<int> as_first(body_count, 0), as_second(body_count, 0);
  for (int k = 0; k < list.size(); ++k) {
    ++as_first[list.first[k]];
    if (list.second[k] >= 0) ++as_second[list.second[k]];
  }
  list.offsets.assign(body_count + 1, 0);
  std::vector<int> fill_first(body_count), fill_second(body_count);
  for (int b = 0; b < body_count; ++b) {
    fill_first[b] = list.offsets[b];
    fill_second[b] = list.offsets[b] + as_first[b];
    list.offsets[b + 1] = fill_second[b] + as_second[b];
  }
  list.at_first.resize(list.size());
  list.at_second.resize(list.size());
  for (int k = 0; k < list.size(); ++k) {
    list.at_first[k] = fill_first[list.first[k]]++;
    list.at_second[k] = list.second[k] >= 0 ? fill_second[list.second[k]]++ : -1;
  }
  list.contrib.assign(list.offsets.back(), BodyForce{});
  list.slot_of_entry.resize(list.offsets.back());
  for (int k = 0; k < list.size(); ++k) {
    list.slot_of_entry[list.at_first[k]] = k;
    if (list.at_second[k] >= 0) list.slot_of_entry[list.at_second[k]] = k;
  }
  list.steady.assign(list.size(), 0);
  list.cleared.assign(list.size(), 0);
}

}  // namespace

std::vector<int> box_walls(const Box& box) {
  if (box.periodic_x) return {wall_top, wall_bottom};
  return {wall_top, wall_bottom, wall_right, wall_left};
}

void wall_geometry(int wall, const Box& box, double x, double y, double& gap, double& nx,
                   double& ny) {
  switch (wall) {
    case wall_left:
      gap = x, nx = -1.0, ny = 0.0;
      return;
    case wall_right:
      gap = box.length_x - x, nx = 1.0, ny = 0.0;
      return;
    case wall_bottom:
      gap = y, nx = 0.0, ny = -1.0;
      return;
    default:
      gap = box.length_y - y, nx = 0.0, ny = 1.0;
      return;
  }
}

void rebuild_contact_list(const Particles& p, int intruder_count, const Box& box, double skin,
                          ContactList& list) {
  double grain_radius = 0.0;
  for (int i = intruder_count; i < p.count; ++i) grain_radius = std::max(grain_radius, p.radius[i]);
  CellGrid grid;  // the grains only: an intruder looks at every body above it
  grid.build(p.x, p.y, intruder_count, box.length_x, box.length_y,
             std::max(2.0 * grain_radius + skin,
                      std::max(box.length_x, box.length_y) / 4096.0));  // bounded cell count
  const std::vector<int> walls = box_walls(box);

  ContactList next;
  const int h = list.law_history;
  next.law_history = h;
  next.first.reserve(list.first.size() + 16);
  next.second.reserve(list.first.size() + 16);
  next.spring.reserve(list.first.size() + 16);
  std::vector<int> candidates;
  int old = 0;
  for (int i = 0; i < p.count; ++i) {
    collect_candidates(p, i, intruder_count, box, skin, grid, walls, candidates);
    for (int j : candidates) {
      // Both lists are sorted by (first, second): a merge finds the surviving history.
      while (old < list.size() &&
             (list.first[old] < i || (list.first[old] == i && list.second[old] < j)))
        ++old;
      const bool kept = old < list.size() && list.first[old] == i && list.second[old] == j;
      next.first.push_back(i);
      next.second.push_back(j);
      next.spring.push_back(kept ? list.spring[old] : 0.0);
      for (int v = 0; v < h; ++v)
        next.law_state.push_back(kept ? list.law_state[std::size_t(old) * h + v] : 0.0);
    }
  }
  finish_contact_list(p, next);
  list = std::move(next);
}

void finish_contact_list(const Particles& p, ContactList& list) {
  list.constants.resize(list.first.size());
  list.reach.resize(list.first.size());
  for (int k = 0; k < list.size(); ++k) {
    list.reach[k] = slot_reach(p, list.first[k], list.second[k]);
    list.constants[k] = slot_constants(p, list.first[k], list.second[k]);
  }
  build_refs(p.count, list);
}

}  // namespace granbox::dem
