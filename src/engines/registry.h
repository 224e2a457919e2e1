#pragma once
// The engine registry as the rest of granbox sees it: one row per engine (kEngines in
// registry.cpp) with its name, factory, the names of its laws and its scene checks. This header
// names no engine type (only core's Scene and Packing), so the scene reader uses it to accept
// engine and law names and to refuse a scene the chosen engine cannot run, with the file's
// line, before anything is prepared or written.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/packing.h"
#include "core/scene.h"

namespace granbox {

class Engine;

// One thing an engine check found in a scene: the dotted key at fault and one sentence.
struct SceneFinding {
  SceneFinding(std::string k, std::string m, std::string a = "")
      : key(std::move(k)), message(std::move(m)), also(std::move(a)) {}
  std::string key;      // dotted scene key, e.g. "run.dem.dt"
  std::string message;  // what is wrong, with the allowed values
  std::string also;     // another key at fault, where the file gives it and not `key` ("": none)
};

struct SceneFindings {
  std::vector<SceneFinding> refusals;  // the engine cannot run this scene
  std::vector<SceneFinding> warnings;  // allowed but suspicious
};

struct EngineRow {
  std::string_view name;  // run.engine
  std::unique_ptr<Engine> (*make)(const Scene&, const Packing&);
  // Values of run.<name>.normal_law, in registry order; nullptr: the engine has no law key.
  std::span<const std::string_view> (*normal_laws)();
  // Why cell.periodic_x = true is refused (one clause); empty: periodic cells run.
  std::string_view no_periodic_reason;
  double (*time_step)(const Scene&);  // the step the engine takes on this scene, s
  // The engine's own checks of a scene (e.g. its time step rule); nullptr: none.
  void (*check)(const Scene&, SceneFindings&);
};

// Every registered engine, in registry order.
std::span<const EngineRow> engine_rows();

// The row named `name`; nullptr if none.
const EngineRow* find_engine(std::string_view name);

// The registry's engine names, in registry order.
std::vector<std::string_view> engine_names();

// Every check of scene.run.engine's row on the scene: periodic support, then row.check.
// An unknown engine name is one refusal (key run.engine).
SceneFindings check_scene_for_engine(const Scene& scene);

}  // namespace granbox
