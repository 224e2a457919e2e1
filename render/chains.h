#pragma once
// Force-chain split after Radjai et al., PRL 80, 61 (1998): a contact is load-bearing when its
// force magnitude exceeds the mean over the snapshot's contacts, dissipative otherwise. A small
// local helper so the renderer does not depend on src/measure; callers may pass their own flags.
#include <vector>

#include "core/snapshot.h"

namespace granbox::render {

// |f| = sqrt(f_n^2 + f_t^2), N.
double contact_force_magnitude(const ContactRecord& contact);

// Mean |f| over the contacts, N (0 when there are none).
double mean_contact_force(const std::vector<ContactRecord>& contacts);

// One flag per contact: true where |f| > mean |f|.
std::vector<bool> load_bearing_flags(const std::vector<ContactRecord>& contacts);

}  // namespace granbox::render
