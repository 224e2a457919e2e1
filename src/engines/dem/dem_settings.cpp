// The dem engine's key table, one row per run.dem.* key (scene/key_table.h).
#include "engines/dem/dem_settings.h"

#include "engines/dem/dem_engine.h"
#include "scene/key_table.h"

namespace granbox {
namespace {

using namespace scene_detail;

// The values of run.dem.normal_law: the names of dem's law registry.
std::vector<std::string_view> law_names() {
  const std::span<const std::string_view> names = dem_normal_law_names();
  return {names.begin(), names.end()};
}

Table<DemSettings> table() {
  using S = DemSettings;
  Table<S> t;
  t.keys = {
      row::number<S>("dt", &S::dt, positive(), "s", "s",
                     "with `engine = \"dem\"`, at most 20% of the Rayleigh time"),
      row::named<S>("normal_law", &S::normal_law, law_names, "\"hertz\" or \"hertz_disk\""),
      row::number<S>("skin", &S::skin, non_negative(), "m", "Verlet-list skin, m",
                     "Verlet-list skin"),
      row::number<S>("inertia_factor", &S::inertia_factor, interval(0.0, false, 1.0, true), "-",
                     "I = factor m r^2", "I = factor m r^2 (0.5 flat disk, 0.4 LIGGGHTS spheres)"),
      row::boolean<S>("sleeping", &S::sleeping, "skip disks held at rest (exact)",
                      "skip the disks the plate holds at rest, and the contacts among them, "
                      "while nothing near them moves. Exact: a run gives the same bytes with it "
                      "on or off (docs/dem-engine.md)"),
  };
  return t;
}

}  // namespace

scene_detail::SceneTable dem_settings_table() {
  return scene_detail::bind(
      "run.dem", table(), [](auto& s) -> auto& { return dem_settings(s.run); });
}

}  // namespace granbox
