#pragma once
// The one registry of normal contact laws: name -> value type, instantiated in the generic
// neighbour loop (compile-time dispatch: one loop per law). Adding a law = one value type in
// contact_laws.h + one row in law_registry.cpp; a law with Parameters also gets their key table
// in dem_settings.cpp (scene keys run.dem.<law>.*).
#include <span>
#include <string_view>
#include <vector>

#include "core/engine_settings.h"
#include "engines/dem/contact_laws.h"
#include "engines/dem/force_kernel.h"
#include "engines/dem/marks.h"

namespace granbox::dem {

struct NormalLawEntry {
  const char* name;  // scene key run.dem.normal_law
  // The neighbour loop over the slots [begin, end); slots whose history moved are appended to
  // unsteady.
  void (*compute_forces)(const KernelContext&, ContactList&, int begin, int end,
                         std::vector<int>& unsteady);
  // The same over the marked slots of [begin, end) only.
  void (*compute_marked)(const KernelContext&, ContactList&, const Marks& marked, int begin,
                         int end, std::vector<int>& unsteady);
  // The law alone (tests); parameters: its Parameters (nullptr for a law without); history:
  // its history_size values of one contact (nullptr for a law without), updated.
  NormalSpring (*evaluate)(const NormalInput&, const void* parameters, double* history);
  // Its Parameters inside DemSettings::laws (their defaults when not set); nullptr: none.
  const void* (*parameters)(const EngineSettings& laws);
  int history_size;  // values per contact of the law's own history (ContactList::law_state)
};

std::span<const NormalLawEntry> normal_laws();

// The rows' names, in the same order (the values run.dem.normal_law accepts).
std::span<const std::string_view> normal_law_names();

// nullptr if no law has that name.
const NormalLawEntry* find_normal_law(std::string_view name);

}  // namespace granbox::dem
