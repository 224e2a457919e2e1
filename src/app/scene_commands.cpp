// check and prepare: read a scene, validate it, print or save what it resolves to.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>

#include "app/commands.h"
#include "app/options.h"
#include "core/atomic_file.h"
#include "core/doc_blocks.h"
#include "core/error.h"
#include "core/rayleigh.h"
#include "measure/quantities.h"
#include "prep/packing_prep.h"
#include "scene/engine_catalogue.h"
#include "scene/scene_format_doc.h"
#include "scene/scene_io.h"
#include "scene/sweep.h"

namespace granbox {

namespace {

std::vector<std::string> all_overrides(const SceneArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  if (!args.engine.empty()) overrides.push_back("run.engine=\"" + args.engine + "\"");
  return overrides;
}

}  // namespace

InputError locate_in_scene(const InputError& e, const SceneArgs& args) {
  if (e.file() != args.scene_path) return e;
  return locate_refusal(e, args.scene_path, all_overrides(args));
}

Scene load_scene(const SceneArgs& args) {
  Scene scene = read_scene_file(args.scene_path, all_overrides(args));
  try {
    validate_packing_request(scene);
  } catch (const InputError& e) {
    throw locate_in_scene(e, args);
  }
  return scene;
}

int check_command(const SceneArgs& args, const std::string& check_case) {
  try {
    const Series series = load_series(args);
    const SweepCase* chosen = series.form == "scene" ? &series.cases.front() : nullptr;
    for (const SweepCase& c : series.cases)
      if (!check_case.empty() && c.name == check_case) chosen = &c;
    if (!check_case.empty() && (!chosen || series.form == "scene"))
      throw InputError(args.scene_path, 0, "", "no case named '" + check_case + "'");
    if (!chosen) {
      print_series(series);
      std::fprintf(stderr, "%s: ok; %zu cases, every one valid\n", args.scene_path.c_str(),
                   series.cases.size());
      return 0;
    }
    const Scene& scene = chosen->scene;
    for (const std::string& w : scene_warnings(scene)) std::cerr << "warning: " << w << "\n";
    std::cout << write_scene_toml(scene);
    const double rayleigh = scene_rayleigh_time(scene);
    std::string steps;  // each engine's step on this scene, against the Rayleigh time
    for (const EngineRow& e : engine_rows()) {
      char text[128];
      const double dt = e.time_step(scene);
      std::snprintf(text, sizeof text, ", %.*s dt = %.3g s (%.1f%% of it)",
                    static_cast<int>(e.name.size()), e.name.data(), dt, 100.0 * dt / rayleigh);
      steps += text;
    }
    std::fprintf(stderr, "%s: ok; Rayleigh time %.4g s%s\n", args.scene_path.c_str(), rayleigh,
                 steps.c_str());
    return 0;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

namespace {

// Regenerates the generated tables of a Markdown file in place (`regenerate` throws
// std::invalid_argument for a bad block); exit 2 with the file and line when it cannot.
int update_doc_file(const std::string& file, const std::string& what,
                    const std::function<std::string(const std::string&)>& regenerate) {
  try {
    const std::string text = read_scene_text(file, "Markdown");
    const std::string updated = regenerate(text);
    if (updated != text) write_file_atomic(file, updated);
    std::cerr << file << ": " << (updated == text ? "current" : what + " regenerated") << "\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << file << ": " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int keys_command(const std::string& update_file) {
  if (update_file.empty()) {
    std::cout << scene_keys_reference();
    return 0;
  }
  return update_doc_file(update_file, "key tables", [&](const std::string& text) {
    const std::string updated = regenerate_key_blocks(text);
    for (const std::string& path : tables_without_block(updated))
      std::cerr << "warning: " << update_file << " has no key block for [" << path << "]\n";
    return updated;
  });
}

int options_command(const std::string& update_file) {
  if (update_file.empty()) {
    std::cout << options_markdown({});
    return 0;
  }
  return update_doc_file(update_file, "option tables", [](const std::string& text) {
    return regenerate_doc_blocks(text, "options", options_markdown);
  });
}

int quantities_command(bool json, const std::string& update_file) {
  if (update_file.empty()) {
    if (json) {
      std::cout << quantities_json().dump(2) << "\n";
    } else {
      std::vector<std::string> groups;
      for (const QuantityGroup& g : quantity_groups()) groups.emplace_back(g.name);
      std::cout << quantities_markdown(groups);
    }
    return 0;
  }
  return update_doc_file(update_file, "quantity tables", [](const std::string& text) {
    return regenerate_doc_blocks(text, "quantities", quantities_markdown);
  });
}

int prepare_command(const SceneArgs& args, const std::string& packing_path, bool force) {
  Scene scene;
  try {
    scene = load_scene(args);
    if (std::filesystem::exists(packing_path) && !force)
      throw InputError(packing_path, 0, "",
                       "packing file exists; choose another path or pass --force");
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    const Packing packing = prepare_packing(scene);
    save_packing(packing, packing_path);
    std::fprintf(stderr, "%s: %zu disks (%d intruders), packing fraction %.4f\n",
                 packing_path.c_str(), packing.disks.size(), packing.intruder_count,
                 packing.packing_fraction());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace granbox
