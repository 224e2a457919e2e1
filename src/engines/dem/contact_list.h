#pragma once
// Verlet list of potential contacts (disk-disk and disk-wall) with skin, built with a cell
// list, carrying the tangential history (and the normal law's own, if it has one) of
// surviving pairs over each rebuild.
//
// Each pair is stored once (first < second, walls as negative WallId in second). The force
// pass writes what a slot gives each of its bodies to that body's own entries of a body-major
// array (contrib), each entry written by exactly one slot; every body then sums its entries in
// a fixed order: results do not depend on the number of threads or on scheduling.
#include <cstdint>
#include <vector>

#include "engines/dem/particles.h"

namespace granbox::dem {

// What one pair slot gives one of its bodies.
struct BodyForce {
  double fx = 0.0, fy = 0.0;  // force on the body, N
  double torque = 0.0;        // torque on the body, N m
};

// The force of one pair slot as a whole (snapshots, checkpoints).
struct SlotForce {
  double fx = 0.0, fy = 0.0;  // force on second (from first), N
  double torque[2] = {0, 0};  // torque on first [0] and on second [1], N m
};

// Constants of one pair slot, fixed between rebuilds, beside its contact distance (reach).
struct SlotConstants {
  double reduced_radius = 0.0;  // R* (walls: r_i), m
  double reduced_mass = 0.0;    // m* (walls: m_i), kg
  double height_sum = 0.0;      // H = h_i + h_j (walls: 2 h_i), m
  int pair_class = 0;           // 3 * PartnerClass(i) + PartnerClass(j or wall)
};

struct ContactList {
  std::vector<int> first;      // internal index i (particles.h), ascending
  std::vector<int> second;     // internal index j > i, or a WallId (< 0)
  std::vector<double> spring;  // tangential history s along t, m
  // The normal law's own history (contact_laws.h, `history_size` values per slot, e.g. the
  // largest overlap of a hysteretic law): slot k's at [k * law_history, (k + 1) * law_history).
  int law_history = 0;
  std::vector<double> law_state;
  // Per slot: the contact distance r_i + r_j (walls: r_i), m, on its own (the one constant a
  // slot whose disks do not touch reads), and the rest.
  std::vector<double> reach;
  std::vector<SlotConstants> constants;
  // Body p's entries: contrib[offsets[p] .. offsets[p+1]), first those of the slots where p is
  // first, then those where p is second, each in slot order. Slot k writes its first body's
  // entry at_first[k] and its second body's at_second[k] (-1 for a wall).
  std::vector<BodyForce> contrib;
  std::vector<int> offsets;
  std::vector<int> at_first, at_second;
  std::vector<int> slot_of_entry;  // the slot that writes entry e
  // Sleeping (dem_integrator.cpp): steady[k] = slot k's last evaluation left its history
  // unchanged bit for bit (set by the neighbour loop; valid after the first full pass).
  std::vector<std::uint8_t> steady;
  // cleared[k]: slot k's last evaluation found its disks apart and zeroed its entries, spring
  // and law history, which are still zero (nothing else writes them between passes): the next
  // evaluation that finds them apart has nothing to write. 0 after a rebuild or a restore.
  std::vector<std::uint8_t> cleared;

  int size() const { return static_cast<int>(first.size()); }
  // The force of slot k (from the entries of its bodies).
  SlotForce slot_force(int k) const {
    const BodyForce& a = contrib[at_first[k]];
    if (at_second[k] < 0) return {-a.fx, -a.fy, {a.torque, 0.0}};
    const BodyForce& b = contrib[at_second[k]];
    return {b.fx, b.fy, {a.torque, b.torque}};
  }
  // Sets slot k's entries from its force as a whole (restoring a checkpoint).
  void set_slot_force(int k, const SlotForce& f) {
    contrib[at_first[k]] = {-f.fx, -f.fy, f.torque[0]};
    if (at_second[k] >= 0) contrib[at_second[k]] = {f.fx, f.fy, f.torque[1]};
  }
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

// Fills the slot constants and the gather indices of a list whose first, second and spring are
// set (a rebuild, a restored checkpoint); the entries are zeroed.
void finish_contact_list(const Particles& particles, ContactList& list);

}  // namespace granbox::dem
