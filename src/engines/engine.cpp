#include "engines/engine.h"

#include <stdexcept>

#include "engines/box2d/box2d_engine.h"
#include "engines/dem/dem_engine.h"
#include "engines/registry.h"

namespace granbox {
namespace {

// The registry: adding an engine is its folder and one row here; the scene reader, the
// checks that run before a run directory is touched and make_engine all read these rows.
constexpr EngineRow kEngines[] = {
    {.name = "box2d",
     .make = &make_box2d_engine,
     .normal_laws = nullptr,
     .no_periodic_reason = "has no periodic boundaries (Box2D cannot connect contacts across the "
                           "seam)",
     .time_step = [](const Scene& s) { return s.run.box2d.dt; },
     .check = nullptr},
    {.name = "dem",
     .make = &make_dem_engine,
     .normal_laws = &dem_normal_law_names,
     .no_periodic_reason = "",
     .time_step = [](const Scene& s) { return s.run.dem.dt; },
     .check = &check_dem_scene},
};

std::string periodic_engines() {
  std::string names;
  for (const EngineRow& e : kEngines)
    if (e.no_periodic_reason.empty())
      names += (names.empty() ? "\"" : ", \"") + std::string(e.name) + "\"";
  return names;
}

}  // namespace

std::string Engine::save_state() const {
  throw std::runtime_error("the " + std::string(name()) + " engine cannot write checkpoints");
}

void Engine::restore_state(const std::string&) {
  throw std::runtime_error("the " + std::string(name()) + " engine cannot resume checkpoints");
}

std::span<const EngineRow> engine_rows() { return kEngines; }

const EngineRow* find_engine(std::string_view name) {
  for (const EngineRow& e : kEngines)
    if (name == e.name) return &e;
  return nullptr;
}

std::vector<std::string_view> engine_names() {
  std::vector<std::string_view> names;
  for (const EngineRow& e : kEngines) names.push_back(e.name);
  return names;
}

SceneFindings check_scene_for_engine(const Scene& scene) {
  SceneFindings findings;
  const EngineRow* row = find_engine(scene.run.engine);
  if (!row) {
    findings.refusals.push_back({"run.engine", "unknown engine \"" + scene.run.engine + "\""});
    return findings;
  }
  if (scene.cell.periodic_x && !row->no_periodic_reason.empty())
    findings.refusals.push_back(
        {"cell.periodic_x",
         "the " + std::string(row->name) + " engine " + std::string(row->no_periodic_reason) +
             "; use walls (cell.periodic_x = false) or run.engine = " + periodic_engines()});
  if (row->check) row->check(scene, findings);
  return findings;
}

std::unique_ptr<Engine> make_engine(const Scene& scene, const Packing& packing) {
  if (const EngineRow* row = find_engine(scene.run.engine)) return row->make(scene, packing);
  throw std::invalid_argument("unknown engine '" + scene.run.engine + "'");
}

}  // namespace granbox
