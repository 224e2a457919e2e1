#include "engines/dem/law_registry.h"

#include <array>
#include <iterator>
#include <vector>

namespace granbox::dem {
namespace {

// One slot: its force, and whether its history moved (listed in unsteady if so).
template <class Law>
[[gnu::always_inline]] inline void evaluate_slot(const KernelContext& ctx, const SlotArrays& a,
                                                 int k, std::vector<int>& unsteady) {
  constexpr int h = law_history_size<Law>();
  const double before = a.spring[k];
  [[maybe_unused]] double history_before[h > 0 ? h : 1];
  if constexpr (h > 0)
    for (int v = 0; v < h; ++v) history_before[v] = a.law_state[std::size_t(k) * h + v];
  if (a.second[k] >= 0)
    disk_disk<Law>(ctx, a, k);
  else
    disk_wall<Law>(ctx, a, k);
  bool steady = same_bits(before, a.spring[k]);
  if constexpr (h > 0)
    for (int v = 0; v < h; ++v)
      steady = steady && same_bits(history_before[v], a.law_state[std::size_t(k) * h + v]);
  a.steady[k] = steady;
  if (!steady) unsteady.push_back(k);
}

// The neighbour loop over the pair slots [begin, end), once for every law (the engine's
// threads each run it on their own range: each slot is written by one thread only). The
// context and the arrays are local copies (SlotArrays).
template <class Law>
void compute_contact_forces(const KernelContext& context, ContactList& list, int begin, int end,
                            std::vector<int>& unsteady) {
  const KernelContext ctx = context;
  const SlotArrays a = slot_arrays(*ctx.particles, list);
  for (int k = begin; k < end; ++k) evaluate_slot<Law>(ctx, a, k, unsteady);
}

// The same over the marked slots of [begin, end) only (sleeping: the others keep their force).
template <class Law>
void compute_marked_forces(const KernelContext& context, ContactList& list, const Marks& marked,
                           int begin, int end, std::vector<int>& unsteady) {
  const KernelContext ctx = context;
  const SlotArrays a = slot_arrays(*ctx.particles, list);
  marked.for_each(begin, end, [&](int k) { evaluate_slot<Law>(ctx, a, k, unsteady); });
}

template <class Law>
NormalSpring evaluate(const NormalInput& in, const void* parameters, double* history) {
  return evaluate_law<Law>(in, parameters, history);
}

template <class Law>
const void* parameters_of(const EngineSettings& laws) {
  if constexpr (HasParameters<Law>)
    return &laws.get<typename Law::Parameters>();
  else
    return nullptr;
}

template <class Law>
constexpr NormalLawEntry entry(const char* name) {
  return {name,           &compute_contact_forces<Law>, &compute_marked_forces<Law>,
          &evaluate<Law>, &parameters_of<Law>,          law_history_size<Law>()};
}

constexpr NormalLawEntry kNormalLaws[] = {
    entry<HertzLaw>("hertz"),
    entry<HertzDiskLaw>("hertz_disk"),
    entry<HookeLaw>("hooke"),
    entry<WaltonBraunLaw>("walton_braun"),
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
