#include "engines/dem/law_registry.h"

namespace granbox::dem {
namespace {

// The neighbour loop over the pair slots [begin, end), once for every law (the engine's
// threads each run it on their own range: each slot is written by one thread only).
template <class Law>
void compute_contact_forces(const KernelContext& ctx, ContactList& list, int begin, int end) {
  for (int k = begin; k < end; ++k) {
    if (list.second[k] >= 0)
      disk_disk<Law>(ctx, list, k);
    else
      disk_wall<Law>(ctx, list, k);
  }
}

template <class Law>
constexpr NormalLawEntry entry(const char* name) {
  return {name, &compute_contact_forces<Law>, &Law::evaluate};
}

constexpr NormalLawEntry kNormalLaws[] = {
    entry<HertzLaw>("hertz"),
    entry<HertzDiskLaw>("hertz_disk"),
};

}  // namespace

std::span<const NormalLawEntry> normal_laws() { return kNormalLaws; }

const NormalLawEntry* find_normal_law(std::string_view name) {
  for (const NormalLawEntry& e : kNormalLaws)
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace granbox::dem
