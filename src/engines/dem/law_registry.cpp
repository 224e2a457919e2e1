#include "engines/dem/law_registry.h"

namespace granbox::dem {
namespace {

// The neighbour loop over all pair slots, once for every law (OpenMP, static schedule: each
// slot is written by one thread only).
template <class Law>
void compute_contact_forces(const KernelContext& ctx, ContactList& list) {
  const int n = list.size();
#pragma omp parallel for schedule(static) num_threads(ctx.threads) if (ctx.threads > 1)
  for (int k = 0; k < n; ++k) {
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
