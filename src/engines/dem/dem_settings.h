#pragma once
// The dem engine's settings (scene keys run.dem.*): the struct, held in RunSpec::engines, and its
// key table (dem_settings.cpp), which the engine's row registers with the scene format.
#include <string>
#include <vector>

#include "core/scene.h"

namespace granbox {

namespace scene_detail {
struct SceneTable;
}

struct DemSettings {
  double dt = 3.2e-6;                // time step, s
  std::string normal_law = "hertz";  // registered normal law ("hertz", "hertz_disk")
  double skin = 0.0005;              // Verlet-list skin, m
  double inertia_factor = 0.5;       // I = factor m r^2: 0.5 flat disk; 0.4 matches LIGGGHTS
                                     // spheres, non-dimensional
  // Skip the disks the plate holds at rest and the contacts between them while nothing that
  // could change them moves (exact: on and off give the same bytes; docs/dem-engine.md).
  bool sleeping = true;
  // Each normal law's own parameters (run.dem.<law>.*, e.g. HookeLaw::Parameters), by type.
  EngineSettings laws;

  bool operator==(const DemSettings&) const = default;  // every field
};

inline DemSettings& dem_settings(RunSpec& run) { return run.engines.get<DemSettings>(); }
inline const DemSettings& dem_settings(const RunSpec& run) {
  return run.engines.get<DemSettings>();
}

// The key tables of run.dem.* and of each law's run.dem.<law>.*, bound to RunSpec::engines (the
// engine row's settings_tables).
std::vector<scene_detail::SceneTable> dem_settings_tables();

}  // namespace granbox
