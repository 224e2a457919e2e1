#pragma once
// The engines as the scene format sees them: one row per engine, which the engine registry
// (engines/registry.cpp) registers when the program starts. The scene library names no engine
// and does not link one: it reads run.engine, each engine's [run.<name>] table (the engine's own
// key table, from its folder) and the engine's scene checks from these rows, and refuses a scene
// the chosen engine cannot run, with the file's line, before anything is prepared or written.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/packing.h"
#include "core/scene.h"

namespace granbox {

class Engine;
namespace scene_detail {
struct SceneTable;
}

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
  // Its settings' key tables: [run.<name>] first, then any under it (the struct lives in
  // RunSpec::engines).
  std::vector<scene_detail::SceneTable> (*settings_tables)();
};

// Called once by the engine registry (engines/registry.cpp) as the program starts.
void register_engine_rows(std::span<const EngineRow> rows);

// Every registered engine, in registry order. Throws std::logic_error when none is registered
// (a program that reads scenes must link granbox_engines).
std::span<const EngineRow> engine_rows();

// The row named `name`; nullptr if none.
const EngineRow* find_engine(std::string_view name);

// The registry's engine names, in registry order.
std::vector<std::string_view> engine_names();

// Every check of scene.run.engine's row on the scene: periodic support, steps and speeds, then
// row.check. An unknown engine name is one refusal (key run.engine).
SceneFindings check_scene_for_engine(const Scene& scene);

}  // namespace granbox
