// The dem engine's key table, one row per run.dem.* key (scene/key_table.h).
#include "engines/dem/dem_settings.h"

#include "engines/dem/contact_laws.h"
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
      row::named<S>("normal_law", &S::normal_law, law_names, "a registered normal law"),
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

// The parameters of the law `name` (its table run.dem.<name>): written into the resolved scene
// only when that law is chosen, and refused in a scene file that chooses another law (nothing
// given is silently ignored).
template <class P>
SceneTable law_table(std::string_view name, Table<P> table) {
  SceneTable t = bind(
      "run.dem." + std::string(name), std::move(table),
      [](auto& s) -> auto& { return dem_settings(s.run).laws.template get<P>(); });
  t.read = [read = t.read, name, keys = t.keys](const Section& section, Scene& scene,
                                                const ReadContext& context) {
    if (dem_settings(scene.run).normal_law != name)
      for (std::string_view key : keys)
        if (section.has(key))
          section.fail(key, "only with run.dem.normal_law = \"" + std::string(name) +
                                "\" (the scene's law is \"" + dem_settings(scene.run).normal_law +
                                "\")");
    read(section, scene, context);
  };
  t.write = [write = t.write, name](TomlWriter& w, const Scene& scene) {
    if (dem_settings(scene.run).normal_law == name) write(w, scene);
  };
  return t;
}

Table<dem::HookeLaw::Parameters> hooke_table() {
  using S = dem::HookeLaw::Parameters;
  Table<S> t;
  t.keys = {
      row::number<S>("characteristic_velocity", &S::characteristic_velocity, non_negative(), "m/s",
                     "m/s, sets k_n (LIGGGHTS characteristicVelocity)",
                     "required (> 0) with `normal_law = \"hooke\"`: the impact speed whose Hertz "
                     "overlap sets the linear spring k_n (LIGGGHTS' characteristicVelocity); "
                     "0: not given"),
  };
  return t;
}

Table<dem::WaltonBraunLaw::Parameters> walton_braun_table() {
  using S = dem::WaltonBraunLaw::Parameters;
  Table<S> t;
  t.keys = {
      row::number<S>("loading_stiffness", &S::loading_stiffness, non_negative(), "N/m",
                     "N/m, k1 (unloading k1 / e^2)",
                     "required (> 0) with `normal_law = \"walton_braun\"`: the loading spring k1; "
                     "the unloading spring is k1 / e^2 with the pair's restitution e; 0: not "
                     "given"),
  };
  return t;
}

// The laws with parameters, each with its table (the names are rows of law_registry.cpp).
struct LawTable {
  std::string_view name;  // a literal: the [run.dem] table lists it as a sub-table
  SceneTable table;
};
std::vector<LawTable> law_tables() {
  return {{"hooke", law_table("hooke", hooke_table())},
          {"walton_braun", law_table("walton_braun", walton_braun_table())}};
}

}  // namespace

std::vector<scene_detail::SceneTable> dem_settings_tables() {
  std::vector<LawTable> laws = law_tables();
  std::vector<std::string_view> names;
  for (const LawTable& l : laws) names.push_back(l.name);
  std::vector<scene_detail::SceneTable> tables = {scene_detail::bind(
      "run.dem", table(), [](auto& s) -> auto& { return dem_settings(s.run); }, names)};
  for (LawTable& l : laws) tables.push_back(std::move(l.table));
  return tables;
}

}  // namespace granbox
