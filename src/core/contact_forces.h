#pragma once
// Snapshot-level helpers shared by measure, output and render: a contact's force magnitude
// and the load-bearing split of Radjai et al., PRL 80, 61 (1998): at each instant a contact is
// load-bearing ("strong") when |f| exceeds the mean |f| over all contacts of that instant,
// dissipative ("weak") otherwise. docs/measurements.md.
#include <cmath>
#include <vector>

#include "core/snapshot.h"

namespace granbox {

// |f| = sqrt(fn^2 + ft^2) of a contact, N.
inline double contact_force_magnitude(const ContactRecord& c) {
  return std::hypot(c.normal_force, c.tangential_force);
}

// Mean |f| over the contacts (0 if none), N.
inline double mean_contact_force(const std::vector<ContactRecord>& contacts) {
  if (contacts.empty()) return 0.0;
  double sum = 0.0;
  for (const ContactRecord& c : contacts) sum += contact_force_magnitude(c);
  return sum / static_cast<double>(contacts.size());
}

// Per contact: 1 if load-bearing (|f| > mean |f|), else 0.
inline std::vector<char> load_bearing_flags(const std::vector<ContactRecord>& contacts) {
  const double mean = mean_contact_force(contacts);
  std::vector<char> flags(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k)
    flags[k] = contact_force_magnitude(contacts[k]) > mean ? 1 : 0;
  return flags;
}

}  // namespace granbox
