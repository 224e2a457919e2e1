#include "render/chains.h"

#include <cmath>

namespace granbox::render {

double contact_force_magnitude(const ContactRecord& contact) {
  return std::hypot(contact.normal_force, contact.tangential_force);
}

double mean_contact_force(const std::vector<ContactRecord>& contacts) {
  if (contacts.empty()) return 0.0;
  double sum = 0.0;
  for (const ContactRecord& c : contacts) sum += contact_force_magnitude(c);
  return sum / static_cast<double>(contacts.size());
}

std::vector<bool> load_bearing_flags(const std::vector<ContactRecord>& contacts) {
  const double mean = mean_contact_force(contacts);
  std::vector<bool> flags(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k)
    flags[k] = contact_force_magnitude(contacts[k]) > mean;
  return flags;
}

}  // namespace granbox::render
