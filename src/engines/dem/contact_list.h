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

struct ContactList {
  std::vector<int> first;             // body id i
  std::vector<int> second;            // body id j > i, or a WallId (< 0)
  std::vector<double> spring;         // tangential history s along t, m
  std::vector<double> fx, fy;         // force on second (from first), N
  std::vector<double> torque_first;   // torque on first, N m
  std::vector<double> torque_second;  // torque on second, N m
  std::vector<int> offsets;           // body p's slots: refs[offsets[p] .. offsets[p+1])
  std::vector<int> refs;              // 2 * slot + (1 if p is the slot's second, 0 if first)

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

}  // namespace granbox::dem
