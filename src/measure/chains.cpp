#include "measure/chains.h"

#include <cmath>
#include <utility>

namespace granbox {

UnionFind::UnionFind(int n) : parent_(n), size_(n, 1) {
  for (int k = 0; k < n; ++k) parent_[k] = k;
}

int UnionFind::find(int a) {
  while (parent_[a] != a) {
    parent_[a] = parent_[parent_[a]];
    a = parent_[a];
  }
  return a;
}

void UnionFind::unite(int a, int b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (size_[a] < size_[b]) std::swap(a, b);
  parent_[b] = a;
  size_[a] += size_[b];
}

ChainStats chain_stats(const Snapshot& s) {
  ChainStats out;
  out.contacts = static_cast<int>(s.contacts.size());
  out.mean_force = mean_contact_force(s.contacts);
  const int n = static_cast<int>(s.bodies.size());
  UnionFind sets(n + 4);  // bodies, then the four walls
  double strong_sum = 0.0, total_sum = 0.0;
  for (const ContactRecord& c : s.contacts) {
    const double f = contact_force_magnitude(c);
    total_sum += f;
    if (!(f > out.mean_force)) continue;
    ++out.load_bearing;
    strong_sum += f;
    sets.unite(c.i, is_wall(c.j) ? n + wall_index(c.j) : c.j);
  }
  out.dissipative = out.contacts - out.load_bearing;
  if (total_sum > 0.0) {
    out.load_bearing_force_fraction = strong_sum / total_sum;
    out.dissipative_force_fraction = 1.0 - out.load_bearing_force_fraction;
  }
  out.intruders_connected = true;
  for (int k = 1; k < s.intruder_count; ++k)
    if (sets.find(k) != sets.find(0)) out.intruders_connected = false;
  for (int w = 0; w < 4; ++w)
    for (int k = 0; k < s.intruder_count; ++k)
      if (sets.find(k) == sets.find(n + w)) out.intruder_to_wall[w] = true;
  return out;
}

}  // namespace granbox
