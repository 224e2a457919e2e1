#include "scene/scene_keys.h"

#include <algorithm>

#include "scene/nearest_name.h"

namespace granbox::scene_detail {

const std::vector<TableSchema>& scene_schema() {
  static const std::vector<TableSchema> schema = {
      {"",
       {"name"},
       {"cell", "grains", "intruders", "driving", "materials", "pairs", "basal", "run", "prep",
        "measure", "output", "compare"}},
      {"cell", {"Lx", "Ly", "periodic_x", "wall_material"}, {}},
      {"grains",
       {"small_diameter", "large_diameter", "height", "material", "split", "large_fraction",
        "packing_fraction", "count"},
       {}},
      {"intruders",
       {"diameter", "height", "material", "arrangement", "dx", "dy", "dx_d", "dy_d", "start",
        "positions"},
       {}},
      {"driving", {"mode", "velocity", "thrust", "fix_rotation"}, {}},
      {"materials", {}, {"*"}},
      {"materials.*", {"E", "nu", "rho"}, {}},
      {"pairs",
       {},
       {"grain_grain", "grain_intruder", "grain_wall", "intruder_intruder", "intruder_wall"}},
      {"pairs.grain_grain", {"restitution", "friction"}, {}},
      {"pairs.grain_intruder", {"restitution", "friction"}, {}},
      {"pairs.grain_wall", {"restitution", "friction"}, {}},
      {"pairs.intruder_intruder", {"restitution", "friction"}, {}},
      {"pairs.intruder_wall", {"restitution", "friction"}, {}},
      {"basal", {"threshold_speed", "gravity"}, {"grain", "intruder"}},
      {"basal.grain", {"static", "dynamic"}, {}},
      {"basal.intruder", {"static", "dynamic"}, {}},
      {"run",
       {"engine", "duration", "sample_interval", "seed", "threads", "drag_skip", "stop_at_far_wall",
        "far_wall_distance", "stop_when_stalled", "stall_speed", "stall_time"},
       {"box2d", "dem"}},
      {"run.box2d",
       {"dt", "velocity_iterations", "position_iterations", "restitution_threshold",
        "warm_starting", "allow_sleeping", "substep_motion", "max_substeps", "freeze_time",
        "freeze_speed", "freeze_load", "thaw_load"},
       {}},
      {"run.dem", {"dt", "normal_law", "skin", "inertia_factor", "sleeping"}, {}},
      {"prep", {"initial_spread", "packing_file"}, {}},
      {"output",
       {"contacts", "contacts_interval", "frames_interval", "frame_width", "frame_height",
        "frame_follow", "frame_window", "frame_chains", "frame_velocity", "frame_packing_map",
        "frame_roi", "movie", "dump_interval", "dump_lammps", "dump_vtk", "checkpoint_interval"},
       {}},
      {"measure", {"roi_centre", "roi_side"}, {"pattern"}},
      {"measure.pattern",
       {"contact_gap", "kept_tolerance", "settle_tolerance", "final_fraction"},
       {}},
      {"compare",
       {"drag", "Z", "N", "rho", "load_bearing", "cavity_area", "separation", "end_time", "pattern",
        "noise"},
       {}},
  };
  return schema;
}

namespace {

const TableSchema* find_schema(std::string_view path) {
  for (const TableSchema& t : scene_schema()) {
    if (t.path == path) return &t;
  }
  return nullptr;
}

std::string join(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

bool contains(const std::vector<std::string_view>& list, std::string_view name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

[[noreturn]] void refuse_unknown(const TableSchema& schema, const std::string& dotted,
                                 const toml::key& key, const toml::node& node,
                                 const Locator& locator) {
  std::vector<std::string_view> candidates = schema.keys;
  for (std::string_view t : schema.tables) {
    if (t != "*") candidates.push_back(t);
  }
  std::string message =
      std::string(node.is_table() ? "unknown table '" : "unknown key '") + dotted + "'";
  const std::string suggestion = nearest_name(key.str(), candidates);
  if (!suggestion.empty()) {
    message += "; did you mean '" + suggestion + "'?";
  } else {
    std::string list;
    for (std::string_view c : candidates) list += (list.empty() ? "" : ", ") + std::string(c);
    message += "; valid here: " + list;
  }
  const toml::source_region& where = key.source().begin.line ? key.source() : node.source();
  locator.fail(dotted, where, message);
}

void check_table(const toml::table& table, const TableSchema& schema, const std::string& prefix,
                 const Locator& locator) {
  for (auto&& [key, node] : table) {
    const std::string dotted = join(prefix, key.str());
    if (contains(schema.keys, key.str())) continue;  // value types are checked when read
    const bool named_table = contains(schema.tables, key.str());
    if (!named_table && !contains(schema.tables, "*")) {
      refuse_unknown(schema, dotted, key, node, locator);
    }
    if (!node.is_table()) {
      locator.fail(dotted, node.source(), "expected a table, got " + describe_type(node));
    }
    const std::string child_path = join(std::string(schema.path), named_table ? key.str() : "*");
    check_table(*node.as_table(), *find_schema(child_path), dotted, locator);
  }
}

}  // namespace

void check_known_keys(const toml::table& root, const Locator& locator) {
  check_table(root, *find_schema(""), "", locator);
}

}  // namespace granbox::scene_detail
