#include "engines/registry.h"

#include <stdexcept>

#include "engines/box2d/box2d_engine.h"
#include "engines/box2d/box2d_settings.h"
#include "engines/dem/dem_engine.h"
#include "engines/dem/dem_settings.h"
#include "engines/engine.h"
#include "scene/key_table.h"

namespace granbox {
namespace {

// The registry: adding an engine is its folder and one row here; the scene reader (through
// scene/engine_catalogue.h), the checks that run before a run directory is touched and
// make_engine all read these rows.
constexpr EngineRow kEngines[] = {
    {.name = "box2d",
     .make = &make_box2d_engine,
     .normal_laws = nullptr,
     .no_periodic_reason = "has no periodic boundaries (Box2D cannot connect contacts across the "
                           "seam)",
     .time_step = [](const Scene& s) { return box2d_settings(s.run).dt; },
     .check = nullptr,
     .settings_tables = &box2d_settings_tables},
    {.name = "dem",
     .make = &make_dem_engine,
     .normal_laws = &dem_normal_law_names,
     .no_periodic_reason = "",
     .time_step = [](const Scene& s) { return dem_settings(s.run).dt; },
     .check = &check_dem_scene,
     .settings_tables = &dem_settings_tables},
};

// The rows reach the scene format before main runs (granbox_engines is linked whole, so this
// initialiser is in every program that links it).
const bool registered = (register_engine_rows(kEngines), true);

}  // namespace

std::unique_ptr<Engine> make_engine(const Scene& scene, const Packing& packing) {
  if (const EngineRow* row = find_engine(scene.run.engine)) return row->make(scene, packing);
  throw std::invalid_argument("unknown engine '" + scene.run.engine + "'");
}

}  // namespace granbox
