#pragma once
// Force chains (Radjai et al., PRL 80, 61 (1998)): the load-bearing split of the contacts
// (core/contact_forces.h: |f| above the mean |f| of that instant) and whether the
// load-bearing network connects the intruders to each other and to each wall.
// docs/measurements.md.
#include <array>
#include <vector>

#include "core/contact_forces.h"
#include "core/snapshot.h"

namespace granbox {

struct ChainStats {
  int contacts = 0;                          // all contacts
  int load_bearing = 0;                      // contacts with |f| > mean |f|
  int dissipative = 0;                       // the others
  double mean_force = 0.0;                   // mean |f|, N
  double load_bearing_force_fraction = 0.0;  // sum |f| over load-bearing / sum |f|, 1
  double dissipative_force_fraction = 0.0;   // 1 - the above (0 if no force), 1
  bool intruders_connected = false;          // every intruder in one load-bearing cluster
                                             // (true for a single intruder)
  std::array<bool, 4> intruder_to_wall{};    // some intruder shares a load-bearing cluster
                                             // with wall left, right, bottom, top
};

ChainStats chain_stats(const Snapshot& snapshot);

// Disjoint sets with path halving and union by size.
class UnionFind {
 public:
  explicit UnionFind(int n);
  int find(int a);
  void unite(int a, int b);

 private:
  std::vector<int> parent_;
  std::vector<int> size_;
};

// Index 0..3 of a WallId (left, right, bottom, top).
inline int wall_index(int wall_id) { return -wall_id - 1; }

}  // namespace granbox
