#include "engines/engine.h"

#include <stdexcept>

#include "engines/box2d/box2d_engine.h"
#include "engines/dem/dem_engine.h"

namespace granbox {
namespace {

struct EngineEntry {
  const char* name;
  std::unique_ptr<Engine> (*make)(const Scene&, const Packing&);
};

// The registry: adding an engine is one row here.
constexpr EngineEntry kEngines[] = {
    {"box2d", &make_box2d_engine},
    {"dem", &make_dem_engine},
};

}  // namespace

std::string Engine::save_state() const {
  throw std::runtime_error("the " + std::string(name()) + " engine cannot write checkpoints");
}

void Engine::restore_state(const std::string&) {
  throw std::runtime_error("the " + std::string(name()) + " engine cannot resume checkpoints");
}

std::vector<std::string> engine_names() {
  std::vector<std::string> names;
  for (const EngineEntry& e : kEngines) names.emplace_back(e.name);
  return names;
}

std::unique_ptr<Engine> make_engine(const Scene& scene, const Packing& packing) {
  for (const EngineEntry& e : kEngines)
    if (scene.run.engine == e.name) return e.make(scene, packing);
  throw std::invalid_argument("unknown engine '" + scene.run.engine + "'");
}

}  // namespace granbox
