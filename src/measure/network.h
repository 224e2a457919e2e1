#pragma once
// Contact network of one snapshot: coordination number, rattlers, fabric tensor and its
// anisotropy (Bi et al., Nature 480, 355 (2011)), over the whole cell or a square region.
// Definitions and rules: docs/measurements.md, "Contact network".
#include <vector>

#include "core/snapshot.h"
#include "core/vec2.h"

namespace granbox {

// Where particles are counted: the whole cell, or a square (a particle belongs to it when
// its centre lies inside, boundary included).
struct Region {
  bool whole_cell = true;  // true: every body; false: the square below
  Vec2 centre{0, 0};       // square centre, m
  double side = 0.0;       // square side, m

  static Region cell() { return {}; }
  static Region square(const Vec2& centre, double side) { return {false, centre, side}; }
  bool contains(const Vec2& p) const;
};

// The moving region of interest: a square of side dy + 3 d_int centred on the centroid of
// the intruders (dy: the scene's initial transverse separation, 0 for one intruder).
Region moving_roi(const Snapshot& snapshot, double dy, double intruder_diameter);

struct NetworkOptions {
  bool count_wall_contacts = true;  // a disk-wall contact counts as a contact of the disk
  int min_contacts = 2;             // a particle with fewer contacts is a rattler
};

// Adjacency of a snapshot and its rattler analysis (whole cell), shared by every region.
struct ContactGraph {
  std::vector<int> offsets;         // CSR: contacts of body b are [offsets[b], offsets[b+1])
  std::vector<int> partners;        // body id or WallId
  std::vector<Vec2> normals;        // unit contact normals (sign irrelevant for the fabric)
  std::vector<char> non_rattler;    // per body: 1 if it survives the iterated removal
  std::vector<int> contact_counts;  // per body: contacts before any removal
};

ContactGraph build_contact_graph(const Snapshot& snapshot, const NetworkOptions& options = {});

struct NetworkStats {
  int particles = 0;             // bodies with centre in the region (intruders included)
  double coordination = 0.0;     // Z: mean contacts per particle (all particles), 1
  int non_rattlers = 0;          // N: particles in the region that are not rattlers
  int rattlers = 0;              // particles - non_rattlers
  double coordination_nr = 0.0;  // Z over non-rattlers, contacts among non-rattlers only, 1
  double r11 = 0.0, r12 = 0.0, r22 = 0.0;  // fabric tensor <n n> of the non-rattler
                                           // contacts, trace 1 (0 if none), 1
  double anisotropy = 0.0;  // rho = 2 sqrt((R11-R22)^2/4 + R12^2) = lambda1 - lambda2, 1
};

NetworkStats network_stats(const Snapshot& snapshot, const ContactGraph& graph,
                           const Region& region);

// Fabric anisotropy of a trace-1 2D tensor: difference of its eigenvalues.
double fabric_anisotropy(double r11, double r12, double r22);

}  // namespace granbox
