#include "engines/dem/law_registry.h"

#include <array>
#include <iterator>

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

// The rows' names, for the scene reader (through the engine registry).
constexpr auto kNormalLawNames = [] {
  std::array<std::string_view, std::size(kNormalLaws)> names{};
  for (std::size_t k = 0; k < names.size(); ++k) names[k] = kNormalLaws[k].name;
  return names;
}();

}  // namespace

std::span<const NormalLawEntry> normal_laws() { return kNormalLaws; }

std::span<const std::string_view> normal_law_names() { return kNormalLawNames; }

const NormalLawEntry* find_normal_law(std::string_view name) {
  for (const NormalLawEntry& e : kNormalLaws)
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace granbox::dem
