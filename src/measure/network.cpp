#include "measure/network.h"

#include <cmath>

namespace granbox {

bool Region::contains(const Vec2& p) const {
  if (whole_cell) return true;
  const double h = 0.5 * side;
  return std::abs(p.x() - centre.x()) <= h && std::abs(p.y() - centre.y()) <= h;
}

Region moving_roi(const Snapshot& snapshot, double dy, double intruder_diameter) {
  Vec2 c(0, 0);
  const int n = snapshot.intruder_count;
  for (int k = 0; k < n; ++k) c += snapshot.bodies[k].position;
  if (n > 0) c /= n;
  return Region::square(c, dy + 3.0 * intruder_diameter);
}

double fabric_anisotropy(double r11, double r12, double r22) {
  const double d = 0.5 * (r11 - r22);
  return 2.0 * std::sqrt(d * d + r12 * r12);
}

namespace {

void fill_adjacency(const Snapshot& s, const NetworkOptions& options, ContactGraph& g) {
  const int n = static_cast<int>(s.bodies.size());
  std::vector<int> degree(n + 1, 0);
  for (const ContactRecord& c : s.contacts) {
    if (is_wall(c.j)) {
      if (options.count_wall_contacts) ++degree[c.i];
    } else {
      ++degree[c.i];
      ++degree[c.j];
    }
  }
  g.offsets.assign(n + 1, 0);
  for (int b = 0; b < n; ++b) g.offsets[b + 1] = g.offsets[b] + degree[b];
  g.partners.resize(g.offsets[n]);
  g.normals.resize(g.offsets[n]);
  std::vector<int> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (const ContactRecord& c : s.contacts) {
    if (is_wall(c.j) && !options.count_wall_contacts) continue;
    g.partners[fill[c.i]] = c.j;
    g.normals[fill[c.i]++] = c.normal;
    if (is_wall(c.j)) continue;
    g.partners[fill[c.j]] = c.i;
    g.normals[fill[c.j]++] = c.normal;
  }
  g.contact_counts.resize(n);
  for (int b = 0; b < n; ++b) g.contact_counts[b] = degree[b];
}

// Removes particles with fewer than min_contacts contacts, updating their partners, until
// no particle is left below the threshold (a fixed point).
void remove_rattlers(const NetworkOptions& options, ContactGraph& g) {
  const int n = static_cast<int>(g.contact_counts.size());
  std::vector<int> count = g.contact_counts;
  g.non_rattler.assign(n, 1);
  std::vector<int> queue;
  for (int b = 0; b < n; ++b)
    if (count[b] < options.min_contacts) {
      g.non_rattler[b] = 0;
      queue.push_back(b);
    }
  while (!queue.empty()) {
    const int b = queue.back();
    queue.pop_back();
    for (int k = g.offsets[b]; k < g.offsets[b + 1]; ++k) {
      const int p = g.partners[k];
      if (is_wall(p) || !g.non_rattler[p]) continue;
      if (--count[p] < options.min_contacts) {
        g.non_rattler[p] = 0;
        queue.push_back(p);
      }
    }
  }
}

}  // namespace

ContactGraph build_contact_graph(const Snapshot& snapshot, const NetworkOptions& options) {
  ContactGraph g;
  fill_adjacency(snapshot, options, g);
  remove_rattlers(options, g);
  return g;
}

NetworkStats network_stats(const Snapshot& snapshot, const ContactGraph& g, const Region& region) {
  NetworkStats out;
  long all_contacts = 0, backbone_contacts = 0;
  double r11 = 0, r12 = 0, r22 = 0;
  for (const BodyState& body : snapshot.bodies) {
    if (!region.contains(body.position)) continue;
    const int b = body.id;
    ++out.particles;
    all_contacts += g.contact_counts[b];
    if (!g.non_rattler[b]) continue;
    ++out.non_rattlers;
    for (int k = g.offsets[b]; k < g.offsets[b + 1]; ++k) {
      const int p = g.partners[k];
      if (!is_wall(p) && !g.non_rattler[p]) continue;
      const Vec2& n = g.normals[k];
      r11 += n.x() * n.x();
      r12 += n.x() * n.y();
      r22 += n.y() * n.y();
      ++backbone_contacts;
    }
  }
  out.rattlers = out.particles - out.non_rattlers;
  if (out.particles > 0) out.coordination = static_cast<double>(all_contacts) / out.particles;
  if (out.non_rattlers > 0)
    out.coordination_nr = static_cast<double>(backbone_contacts) / out.non_rattlers;
  if (backbone_contacts > 0) {
    out.r11 = r11 / backbone_contacts;
    out.r12 = r12 / backbone_contacts;
    out.r22 = r22 / backbone_contacts;
    out.anisotropy = fabric_anisotropy(out.r11, out.r12, out.r22);
  }
  return out;
}

}  // namespace granbox
