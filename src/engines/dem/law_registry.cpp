#include "engines/dem/law_registry.h"

#include <array>
#include <iterator>

namespace granbox::dem {
namespace {

// The neighbour loop over the pair slots [begin, end), once for every law (the engine's
// threads each run it on their own range: each slot is written by one thread only).
template <class Law>
void compute_contact_forces(const KernelContext& ctx, ContactList& list, int begin, int end) {
  if (!ctx.still) {  // a full pass: every slot, and whether its history moved
    for (int k = begin; k < end; ++k) {
      const double before = list.spring[k];
      if (list.second[k] >= 0)
        disk_disk<Law>(ctx, list, k);
      else
        disk_wall<Law>(ctx, list, k);
      list.steady[k] = same_bits(before, list.spring[k]);
    }
    return;
  }
  // Sleeping: a slot whose two disks (or disk and wall) are still and whose history the last
  // evaluation left unchanged has the same inputs as then, so it would give the same bits:
  // its entries and history stay as they are. Every other slot is evaluated, and records
  // whether its history moved.
  const std::uint8_t* still = ctx.still;
  for (int k = begin; k < end; ++k) {
    const int j = list.second[k];
    const int at_second = list.at_second[k];
    const bool same_inputs = list.steady[k] && still[list.first[k]] && (j < 0 || still[j]);
    const std::uint8_t fresh = same_inputs ? 0 : 1;
    list.fresh[list.at_first[k]] = fresh;
    if (at_second >= 0) list.fresh[at_second] = fresh;
    if (same_inputs && ctx.keep) continue;
    const double before = list.spring[k];
    if (j >= 0)
      disk_disk<Law>(ctx, list, k);
    else
      disk_wall<Law>(ctx, list, k);
    list.steady[k] = same_bits(before, list.spring[k]);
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
