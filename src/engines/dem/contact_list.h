#pragma once
// Verlet list of potential contacts (disk-disk and disk-wall) with skin, built with a cell
// list, carrying the tangential history of surviving pairs over each rebuild.
//
// Each pair is stored once (first < second, walls as negative WallId in second), its forces
// are written to its own slot, and every body gathers its slots in a fixed order (refs):
// results do not depend on the number of threads or on scheduling.
#include <vector>

#include "engines/dem/particles.h"

namespace granbox::dem {

// What one pair slot passes to its two bodies (one cache line holds two slots).
struct SlotForce {
  double fx = 0.0, fy = 0.0;  // force on second (from first), N
  double torque[2] = {0, 0};  // torque on first [0] and on second [1], N m
};

// Constants of one pair slot, fixed between rebuilds.
struct SlotConstants {
  double reach = 0.0;           // r_i + r_j (walls: r_i), m
  double reduced_radius = 0.0;  // R* (walls: r_i), m
  double reduced_mass = 0.0;    // m* (walls: m_i), kg
  double height_sum = 0.0;      // H = h_i + h_j (walls: 2 h_i), m
  int pair_class = 0;           // 3 * PartnerClass(i) + PartnerClass(j or wall)
};

struct ContactList {
  std::vector<int> first;                // body id i
  std::vector<int> second;               // body id j > i, or a WallId (< 0)
  std::vector<double> spring;            // tangential history s along t, m
  std::vector<SlotForce> force;          // per slot
  std::vector<SlotConstants> constants;  // per slot
  // Body p's slots: refs[offsets[p] .. middle[p]) where p is first (it receives -force),
  // refs[middle[p] .. offsets[p+1]) where p is second (+force); each in slot order.
  std::vector<int> offsets;
  std::vector<int> middle;
  std::vector<int> refs;  // slot indices

  int size() const { return static_cast<int>(first.size()); }
};

// Walls present in the box, in the order the list stores them (ascending id).
std::vector<int> box_walls(const Box& box);

// Distance from a disk centre to a wall plane, m, and the unit normal from the disk to the wall.
void wall_geometry(int wall, const Box& box, double x, double y, double& gap, double& nx,
                   double& ny);

// Rebuilds list for the disks' current positions: pairs closer than r_i + r_j + skin, walls
// closer than r + skin. Disks [0, intruder_count) are searched against all others; the rest by
// a cell list sized for the largest grain radius. History of pairs present before is kept.
void rebuild_contact_list(const Particles& particles, int intruder_count, const Box& box,
                          double skin, ContactList& list);

// Fills the slot constants and the gather indices of a list whose first, second, spring and
// force are set (a restored checkpoint).
void finish_contact_list(const Particles& particles, ContactList& list);

}  // namespace granbox::dem
