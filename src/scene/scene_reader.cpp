#include "scene/scene_reader.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "engines/registry.h"
#include "scene/scene_materials.h"
#include "scene/scene_names.h"
#include "scene/sweep.h"

namespace granbox::scene_detail {
namespace {

constexpr int kMaxThreads = 4096;
constexpr int kMaxIterations = 100000;
constexpr int kMaxFrameSide = 16384;  // px

template <class Enum>
void read_choice(const Section& s, std::string_view key, const std::vector<std::string_view>& names,
                 Enum& out) {
  std::size_t index = 0;
  if (s.choice(key, names, index)) out = static_cast<Enum>(index);
}

void read_name_choice(const Section& s, std::string_view key,
                      const std::vector<std::string_view>& names, std::string& out) {
  std::size_t index = 0;
  if (s.choice(key, names, index)) out = std::string(names[index]);
}

// The values of run.<engine>.normal_law: the names of that engine's law registry.
std::vector<std::string_view> law_names(std::string_view engine) {
  const EngineRow* row = find_engine(engine);
  if (!row || !row->normal_laws) return {};
  const std::span<const std::string_view> names = row->normal_laws();
  return {names.begin(), names.end()};
}

void read_cell(const Section& s, const MaterialTable& materials, Scene& scene) {
  s.number("Lx", scene.cell.length_x, positive());
  s.number("Ly", scene.cell.length_y, positive());
  s.boolean("periodic_x", scene.cell.periodic_x);
  scene.wall_material = materials.resolve(s, "wall_material", scene.wall_material);
}

void read_grain_amount(const Section& s, GrainSpec& g) {
  double phi = 0.0;
  std::int64_t count = 0;
  const bool has_phi = s.number("packing_fraction", phi, interval(0.0, false, 0.9, true));
  const bool has_count = s.integer("count", count, 1, std::numeric_limits<int>::max());
  if (has_phi && has_count) {
    s.fail("count", "give grains.packing_fraction or grains.count, not both");
  }
  if (has_phi) {
    g.packing_fraction = phi;
    g.count.reset();
  }
  if (has_count) {
    g.count = static_cast<int>(count);
    g.packing_fraction.reset();
  }
}

void read_grains(const Section& s, const MaterialTable& materials, GrainSpec& g) {
  s.number("small_diameter", g.small_diameter, positive());
  s.number("large_diameter", g.large_diameter, positive());
  s.number("height", g.height, positive());
  g.material = materials.resolve(s, "material", g.material);
  read_choice(s, "split", split_names(), g.split);
  s.number("large_fraction", g.large_fraction, interval(0.0, true, 1.0, true));
  read_grain_amount(s, g);
  if (g.small_diameter > g.large_diameter) {
    s.fail(s.has("small_diameter") ? "small_diameter" : "large_diameter",
           "small_diameter (" + format_plain(g.small_diameter) +
               " m) is larger than large_diameter (" + format_plain(g.large_diameter) + " m)");
  }
}

// A separation given in metres (key) or in intruder diameters (key + "_d").
void read_separation(const Section& s, const std::string& key, double diameter, double& out) {
  const std::string in_diameters = key + "_d";
  double ratio = 0.0;
  const bool metres = s.number(key, out, non_negative());
  if (s.number(in_diameters, ratio, non_negative())) {
    if (metres) {
      s.fail(in_diameters, "give intruders." + key + " (m) or intruders." + in_diameters +
                               " (intruder diameters), not both");
    }
    out = ratio * diameter;
  }
}

void read_positions(const Section& s, IntruderSpec& in) {
  const bool listed = in.arrangement == Arrangement::list;
  const bool given = s.point_list("positions", in.positions);
  if (listed && (!given || in.positions.empty())) {
    s.fail(given ? "positions" : "arrangement",
           "arrangement \"list\" needs intruders.positions = [[x, y], ...] (m)");
  }
  if (!listed && given) {
    s.fail("positions", "intruders.positions is only read with arrangement = \"list\" (here \"" +
                            std::string(arrangement_names()[static_cast<int>(in.arrangement)]) +
                            "\")");
  }
}

void read_intruders(const Section& s, const MaterialTable& materials, const CellSpec& cell,
                    IntruderSpec& in) {
  s.number("diameter", in.diameter, positive());
  s.number("height", in.height, positive());
  in.material = materials.resolve(s, "material", in.material);
  read_choice(s, "arrangement", arrangement_names(), in.arrangement);
  read_separation(s, "dx", in.diameter, in.dx);
  read_separation(s, "dy", in.diameter, in.dy);
  if (!s.point("start", in.start)) in.start = Vec2(cell.length_x / 4.0, cell.length_y / 2.0);
  read_positions(s, in);
}

void read_driving(const Section& s, DrivingSpec& d) {
  read_choice(s, "mode", driving_mode_names(), d.mode);
  s.number("velocity", d.velocity, positive());
  s.number("thrust", d.thrust, positive());
  s.boolean("fix_rotation", d.fix_rotation);
}

void read_pair(const Section& s, PairCoefficients& p) {
  s.number("restitution", p.restitution, interval(0.0, false, 1.0, true));
  s.number("friction", p.friction, non_negative());
}

void read_pairs(const Section& s, PairTable& p) {
  read_pair(s.sub("grain_grain"), p.grain_grain);
  read_pair(s.sub("grain_intruder"), p.grain_intruder);
  read_pair(s.sub("grain_wall"), p.grain_wall);
  read_pair(s.sub("intruder_intruder"), p.intruder_intruder);
  read_pair(s.sub("intruder_wall"), p.intruder_wall);
}

void read_basal_friction(const Section& s, BasalFriction& f) {
  s.number("static", f.static_coefficient, non_negative());
  s.number("dynamic", f.dynamic_coefficient, non_negative());
}

void read_basal(const Section& s, BasalSpec& b) {
  s.number("threshold_speed", b.threshold_speed, positive());
  s.number("gravity", b.gravity, positive());
  read_basal_friction(s.sub("grain"), b.grain);
  read_basal_friction(s.sub("intruder"), b.intruder);
}

void read_box2d(const Section& s, Box2dSettings& b) {
  s.number("dt", b.dt, positive());
  s.integer("velocity_iterations", b.velocity_iterations, 1, kMaxIterations);
  s.integer("position_iterations", b.position_iterations, 0, kMaxIterations);
  s.number("restitution_threshold", b.restitution_threshold, non_negative());
  s.number("substep_motion", b.substep_motion, positive());
  s.integer("max_substeps", b.max_substeps, 1, 4096);
  s.number("freeze_time", b.freeze_time, non_negative());
  s.number("freeze_speed", b.freeze_speed, interval(0.0, false, 1.0, true));
  s.number("freeze_load", b.freeze_load, interval(0.0, false, 1.0, true));
  s.number("thaw_load", b.thaw_load, interval(0.0, false, 1.0, true));
  s.boolean("warm_starting", b.warm_starting);
  s.boolean("allow_sleeping", b.allow_sleeping);
}

void read_dem(const Section& s, DemSettings& d) {
  s.number("dt", d.dt, positive());
  read_name_choice(s, "normal_law", law_names("dem"), d.normal_law);
  s.number("skin", d.skin, non_negative());
  s.number("inertia_factor", d.inertia_factor, interval(0.0, false, 1.0, true));
  s.boolean("sleeping", d.sleeping);
}

void read_end_conditions(const Section& s, RunSpec& r) {
  s.boolean("stop_at_far_wall", r.stop_at_far_wall);
  s.number("far_wall_distance", r.far_wall_distance, positive());
  s.boolean("stop_when_stalled", r.stop_when_stalled);
  s.number("stall_speed", r.stall_speed, positive());
  s.number("stall_time", r.stall_time, positive());
}

void check_run_times(const Section& s, const RunSpec& r) {
  if (r.sample_interval > r.duration) {
    s.fail(s.has("sample_interval") ? "sample_interval" : "duration",
           "sample_interval (" + format_plain(r.sample_interval) + " s) is longer than duration (" +
               format_plain(r.duration) + " s)");
  }
  if (r.drag_skip >= r.duration) {
    s.fail(s.has("drag_skip") ? "drag_skip" : "duration",
           "drag_skip (" + format_plain(r.drag_skip) + " s) leaves nothing of duration (" +
               format_plain(r.duration) + " s) to average");
  }
}

// The chosen engine's checks (engines/registry.h: periodic support, its own rules such as the
// dem time step), refused at the line of the key at fault; a key the file does not give is
// refused at run.engine, since the engine choice makes its default wrong.
void check_engine(const Section& doc, const Scene& scene) {
  const SceneFindings findings = check_scene_for_engine(scene);
  if (findings.refusals.empty()) return;
  const SceneFinding& f = findings.refusals.front();
  for (const std::string& key : {f.key, f.also}) {
    if (key.empty()) continue;
    Section table = doc;
    std::string_view rest = key;
    for (std::size_t dot; (dot = rest.find('.')) != std::string_view::npos;
         rest.remove_prefix(dot + 1))
      table = table.sub(rest.substr(0, dot));
    if (table.has(rest)) table.fail(rest, f.message);
  }
  std::string_view rest = f.key;
  rest.remove_prefix(rest.rfind('.') == std::string_view::npos ? 0 : rest.rfind('.') + 1);
  doc.sub("run").fail_at(
      "engine", f.key, f.message + "; the default " + std::string(rest) + " applies: set " + f.key);
}

void read_run(const Section& s, RunSpec& r) {
  read_name_choice(s, "engine", engine_names(), r.engine);
  s.number("duration", r.duration, positive());
  s.number("sample_interval", r.sample_interval, positive());
  std::int64_t seed = 0;
  if (s.integer("seed", seed, 0)) r.seed = static_cast<std::uint64_t>(seed);
  s.integer("threads", r.threads, 1, kMaxThreads);
  s.number("drag_skip", r.drag_skip, non_negative());
  read_end_conditions(s, r);
  check_run_times(s, r);
  read_box2d(s.sub("box2d"), r.box2d);
  read_dem(s.sub("dem"), r.dem);
}

void read_packing_file(const Section& s, const std::string& base_directory, std::string& out) {
  std::string file;
  if (!s.string("packing_file", file) || file.empty()) return;
  namespace fs = std::filesystem;
  fs::path path(file);
  if (path.is_relative()) path = fs::absolute(fs::path(base_directory) / path);
  path = path.lexically_normal();
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    s.fail("packing_file", "packing file not found: " + path.string());
  }
  out = path.string();
}

void read_prep(const Section& s, const std::string& base_directory, PrepSpec& p) {
  s.number("initial_spread", p.initial_spread, interval(1.0, true, INFINITY, true));
  read_packing_file(s, base_directory, p.packing_file);
}

void read_output(const Section& s, OutputSpec& o) {
  s.boolean("contacts", o.contacts);
  s.number("contacts_interval", o.contacts_interval, non_negative());
  s.number("frames_interval", o.frames_interval, non_negative());
  s.integer("frame_width", o.frame_width, 1, kMaxFrameSide);
  s.integer("frame_height", o.frame_height, 1, kMaxFrameSide);
  s.boolean("frame_follow", o.frame_follow);
  s.number("frame_window", o.frame_window, positive());
  s.boolean("frame_chains", o.frame_chains);
  s.boolean("frame_velocity", o.frame_velocity);
  s.boolean("frame_packing_map", o.frame_packing_map);
  s.boolean("frame_roi", o.frame_roi);
  s.boolean("movie", o.movie);
  s.number("dump_interval", o.dump_interval, non_negative());
  s.boolean("dump_lammps", o.dump_lammps);
  s.boolean("dump_vtk", o.dump_vtk);
  s.number("checkpoint_interval", o.checkpoint_interval, non_negative());
}

void read_measure(const Section& s, const CellSpec& cell, MeasureSpec& m) {
  if (!s.point("roi_centre", m.roi_centre))
    m.roi_centre = Vec2(cell.length_x / 2.0, cell.length_y / 2.0);
  s.number("roi_side", m.roi_side, positive());
  const Section pattern = s.sub("pattern");
  pattern.number("contact_gap", m.pattern.contact_gap, non_negative());
  pattern.number("kept_tolerance", m.pattern.kept_tolerance, non_negative());
  pattern.number("settle_tolerance", m.pattern.settle_tolerance, non_negative());
  pattern.number("final_fraction", m.pattern.final_fraction, interval(0.0, false, 1.0, true));
}

void read_compare(const Section& s, CompareSpec& c) {
  s.number("drag", c.drag);
  s.number("Z", c.coordination);
  s.number("N", c.non_rattlers);
  s.number("rho", c.anisotropy);
  s.number("load_bearing", c.load_bearing);
  s.number("cavity_area", c.cavity_area);
  s.number("separation", c.separation);
  s.number("end_time", c.end_time);
  s.boolean("pattern", c.pattern);
  s.number("noise", c.noise, non_negative());
}

// The name names the run's default directory (runs/<name>) and its tables: the rule of sweep
// case names (sweep.h), so that every name a scene gives is a directory name on any system.
void read_name(const Section& root, std::string& name) {
  std::string given;
  if (!root.string("name", given)) return;
  if (!is_valid_case_name(given)) {
    // Built with append(): GCC 12 warns falsely (-Wrestrict) on chained operator+.
    std::string message = "'";
    message.append(given, 0, 60).append(given.size() > 60 ? "...'" : "'");
    message.append(
        " cannot name a run directory: use 1-100 characters of A-Z a-z 0-9 . _ = + -, not "
        "starting with '.' or '-', and not 'logs' or 'report'");
    root.fail("name", message);
  }
  name = given;
}

}  // namespace

Scene scene_from_table(const toml::table& root, const Locator& locator,
                       const std::string& base_directory) {
  Scene scene;
  const Section doc(locator, &root, "");
  MaterialTable materials(scene);
  materials.read(doc.sub("materials"));
  read_name(doc, scene.name);
  read_cell(doc.sub("cell"), materials, scene);
  read_grains(doc.sub("grains"), materials, scene.grains);
  read_intruders(doc.sub("intruders"), materials, scene.cell, scene.intruders);
  read_driving(doc.sub("driving"), scene.driving);
  read_pairs(doc.sub("pairs"), scene.pairs);
  read_basal(doc.sub("basal"), scene.basal);
  read_run(doc.sub("run"), scene.run);
  check_engine(doc, scene);
  read_prep(doc.sub("prep"), base_directory, scene.prep);
  read_measure(doc.sub("measure"), scene.cell, scene.measure);
  read_output(doc.sub("output"), scene.output);
  read_compare(doc.sub("compare"), scene.compare);
  return scene;
}

}  // namespace granbox::scene_detail
