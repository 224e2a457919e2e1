// The scene format, one row per key (key_table.h): what the reader reads and checks, what the
// resolved scene writes, and what docs/scene-format.md lists.
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/bounded_read.h"
#include "core/packing_limits.h"
#include "scene/engine_catalogue.h"
#include "scene/key_table.h"
#include "scene/scene_materials.h"
#include "scene/scene_names.h"
#include "scene/sweep.h"

namespace granbox::scene_detail {
namespace {

constexpr int kMaxThreads = 4096;
constexpr int kMaxFrameSide = 16384;  // px

// A material picked by name ([materials.<name>] or a built-in one).
template <class S, class At>
Key<S> material(std::string_view key, At at, std::string_view note) {
  return row::custom<S>(
      key, "-", "a name of `[materials]`", "name in [materials]", note,
      [=](const Section& s, S& o, const ReadContext& c) {
        Material& m = std::invoke(at, o);
        m = c.materials.resolve(s, key, m);
      },
      [=](const S& o) -> ValueText { return quoted(std::invoke(at, o).name); });
}

// The name names the run's default directory (runs/<name>) and its tables: the rule of sweep
// case names (sweep.h), so that every name a scene gives is a directory name on any system.
Table<Scene> root_table() {
  Table<Scene> t;
  t.keys.push_back(row::custom<Scene>(
      "name", "-",
      "1-100 characters of `A-Z a-z 0-9 . _ = + -`, not starting with `.` or `-`, not `logs` or "
      "`report` (the rule of sweep case names)",
      "", "names the run's default directory `runs/<name>`",
      [](const Section& root, Scene& scene, const ReadContext&) {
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
        scene.name = given;
      },
      [](const Scene& scene) -> ValueText { return quoted(scene.name); }));
  return t;
}

Table<Scene> cell_table() {
  using S = Scene;
  Table<S> t;
  t.keys = {
      row::number<S>(
          "Lx", [](auto& s) -> auto& { return s.cell.length_x; }, positive(), "m",
          "cell length along x, m"),
      row::number<S>(
          "Ly", [](auto& s) -> auto& { return s.cell.length_y; }, positive(), "m",
          "cell width along y, m"),
      row::boolean<S>(
          "periodic_x", [](auto& s) -> auto& { return s.cell.periodic_x; },
          "periodic along x (walls only at y = 0, Ly)",
          "true: periodic along x, walls only at y = 0 and y = Ly (`engine = \"dem\"` "
          "only; box2d refuses it)"),
      material<S>(
          "wall_material", [](auto& s) -> auto& { return s.wall_material; }, "walls and plate"),
  };
  return t;
}

Table<GrainSpec> grains_table() {
  using S = GrainSpec;
  Table<S> t;
  t.keys = {
      row::number<S>("small_diameter", &S::small_diameter, positive(), "m", "m",
                     "at most `large_diameter`"),
      row::number<S>("large_diameter", &S::large_diameter, positive(), "m", "m"),
      row::number<S>("height", &S::height, positive(), "m", "disk thickness, m",
                     "disk thickness: enters the mass rho pi r^2 h"),
      material<S>("material", &S::material, ""),
      row::choice<S>("split", &S::split, split_names, "\"area\" or \"count\"",
                     "`\"area\"`: `large_fraction` is the large grains' share of the grain area; "
                     "`\"count\"`: of the number of grains"),
      row::number<S>("large_fraction", &S::large_fraction, interval(0.0, true, 1.0, true), "-",
                     "share of large grains (by split)",
                     "0.5 by area gives N_large/N_small ~ 0.64"),
      row::custom<S>(
          "packing_fraction", "-", interval(0.0, false, kMaxPackingFraction, true).describe(),
          "phi, intruders in",
          "disk area / cell area, intruders included; sets the number of grains (or `count`)",
          [](const Section& s, S& g, const ReadContext&) {
            double phi = 0.0;
            if (s.number("packing_fraction", phi, interval(0.0, false, kMaxPackingFraction, true)))
              g.packing_fraction = phi;
          },
          [](const S& g) -> ValueText {
            if (!g.packing_fraction) return std::nullopt;
            return format_number(*g.packing_fraction);
          }),
      row::custom<S>(
          "count", "-", "integer >= 1", "number of grains",
          "total number of grains; give `packing_fraction` or `count`, not both (`count` alone "
          "clears the default `packing_fraction`)",
          [](const Section& s, S& g, const ReadContext&) {
            std::int64_t count = 0;
            if (s.integer("count", count, 1, std::numeric_limits<int>::max()))
              g.count = static_cast<int>(count);
          },
          [](const S& g) -> ValueText {
            if (!g.count) return std::nullopt;
            return std::to_string(*g.count);
          },
          "(unset)"),
  };
  t.check = [](const Section& s, S& g, const ReadContext&) {
    const bool has_phi = s.has("packing_fraction");
    const bool has_count = s.has("count");
    if (has_phi && has_count) {
      s.fail("count", "give grains.packing_fraction or grains.count, not both");
    }
    if (has_count) g.packing_fraction.reset();
    if (has_phi) g.count.reset();
    if (g.small_diameter > g.large_diameter) {
      s.fail(s.has("small_diameter") ? "small_diameter" : "large_diameter",
             "small_diameter (" + format_plain(g.small_diameter) +
                 " m) is larger than large_diameter (" + format_plain(g.large_diameter) + " m)");
    }
  };
  return t;
}

// A separation in intruder diameters: read into the metres key (never written).
Key<IntruderSpec> separation_in_diameters(std::string_view key, double IntruderSpec::*metres,
                                          std::string_view note) {
  return row::custom<IntruderSpec>(
      key, "d_int", non_negative().describe(), "", note,
      [=](const Section& s, IntruderSpec& in, const ReadContext&) {
        double ratio = 0.0;
        if (!s.number(key, ratio, non_negative())) return;
        const std::string metres_key(key.substr(0, key.size() - 2));
        if (s.has(metres_key)) {
          s.fail(key, "give intruders." + metres_key + " (m) or intruders." + std::string(key) +
                          " (intruder diameters), not both");
        }
        in.*metres = ratio * in.diameter;
      },
      [](const IntruderSpec&) -> ValueText { return std::nullopt; });
}

Table<IntruderSpec> intruders_table() {
  using S = IntruderSpec;
  Table<S> t;
  t.keys = {
      row::number<S>("diameter", &S::diameter, positive(), "m", "m"),
      row::number<S>("height", &S::height, positive(), "m", "m"),
      material<S>("material", &S::material, ""),
      row::choice<S>("arrangement", &S::arrangement, arrangement_names, ""),
      row::number<S>("dx", &S::dx, non_negative(), "m", "centre-centre separation along x, m",
                     "centre-centre separation along x (Delta x)"),
      row::number<S>("dy", &S::dy, non_negative(), "m", "centre-centre separation along y, m",
                     "centre-centre separation along y (Delta y)"),
      separation_in_diameters("dx_d", &S::dx,
                              "Delta x in intruder diameters (read as `dx = dx_d * diameter`)"),
      separation_in_diameters("dy_d", &S::dy, "Delta y in intruder diameters"),
      row::custom<S>(
          "start", "m", "`[x, y]`", "centroid of the group at the start, m",
          "centroid of the group's bounding box at the start",
          [](const Section& s, S& in, const ReadContext& c) {
            if (!s.point("start", in.start))
              in.start = Vec2(c.scene.cell.length_x / 4.0, c.scene.cell.length_y / 2.0);
          },
          [](const S& in) -> ValueText { return point_text(in.start); }, "[Lx/4, Ly/2]"),
      row::custom<S>(
          "positions", "m", "`[[x, y], ...]`", "intruder centres, m",
          "only (and required) with `arrangement = \"list\"`",
          [](const Section& s, S& in, const ReadContext&) {
            const bool listed = in.arrangement == Arrangement::list;
            const bool given = s.point_list("positions", in.positions);
            if (listed && (!given || in.positions.empty())) {
              s.fail(given ? "positions" : "arrangement",
                     "arrangement \"list\" needs intruders.positions = [[x, y], ...] (m)");
            }
            if (!listed && given) {
              s.fail("positions",
                     "intruders.positions is only read with arrangement = \"list\" (here \"" +
                         std::string(arrangement_names()[static_cast<int>(in.arrangement)]) +
                         "\")");
            }
          },
          [](const S& in) -> ValueText {
            if (in.arrangement != Arrangement::list) return std::nullopt;
            std::string list = "[";
            for (std::size_t k = 0; k < in.positions.size(); ++k)
              list += (k ? ", " : "") + point_text(in.positions[k]);
            return list + "]";
          },
          "-"),
  };
  return t;
}

Table<DrivingSpec> driving_table() {
  using S = DrivingSpec;
  Table<S> t;
  t.keys = {
      row::choice<S>("mode", &S::mode, driving_mode_names, "",
                     "`\"velocity\"`: imposed x-velocity, y fixed; `\"thrust\"`: constant force "
                     "along +x, otherwise free"),
      row::number<S>("velocity", &S::velocity, positive(), "m/s",
                     "imposed x-velocity (mode velocity), m/s", "V, used in mode velocity"),
      row::number<S>("thrust", &S::thrust, positive(), "N",
                     "force along +x per intruder (mode thrust), N",
                     "F_T per intruder, used in mode thrust"),
      row::boolean<S>("fix_rotation", &S::fix_rotation, "velocity mode: intruders do not rotate",
                      "velocity mode: true, the intruders do not rotate; false, they rotate "
                      "freely"),
  };
  return t;
}

Table<PairCoefficients> pair_table() {
  using S = PairCoefficients;
  Table<S> t;
  t.keys = {
      row::number<S>("restitution", &S::restitution, interval(0.0, false, 1.0, true), "-",
                     "normal restitution coefficient", "normal coefficient of restitution"),
      row::number<S>("friction", &S::friction, non_negative(), "-", "Coulomb friction coefficient",
                     "Coulomb (dynamic) friction coefficient"),
  };
  return t;
}

Table<BasalSpec> basal_table() {
  using S = BasalSpec;
  Table<S> t;
  t.keys = {
      row::number<S>("threshold_speed", &S::threshold_speed, positive(), "m/s",
                     "static below, dynamic above, m/s", "v': static regime below, dynamic above"),
      row::number<S>("gravity", &S::gravity, positive(), "m/s^2", "loads the basal friction, m/s^2",
                     "loads the basal friction (N = m g)"),
  };
  return t;
}

Table<BasalFriction> basal_friction_table() {
  using S = BasalFriction;
  Table<S> t;
  t.keys = {
      row::number<S>("static", &S::static_coefficient, non_negative(), "-", "mu_s",
                     "mu_s, below basal.threshold_speed"),
      row::number<S>("dynamic", &S::dynamic_coefficient, non_negative(), "-", "mu_d",
                     "mu_d, at or above basal.threshold_speed"),
  };
  return t;
}

Table<RunSpec> run_table() {
  using S = RunSpec;
  Table<S> t;
  t.keys = {
      row::named<S>("engine", &S::engine, engine_names, "\"box2d\" or \"dem\""),
      row::number<S>("duration", &S::duration, positive(), "s", "simulated time (maximum), s",
                     "simulated time, the maximum whatever end condition"),
      row::number<S>("sample_interval", &S::sample_interval, positive(), "s", "s",
                     "at most `duration`; time series and contact snapshots"),
      row::custom<S>(
          "seed", "-", "integer in [0, 2^63 - 1]", "packing generator seed",
          "seed of the packing generator",
          [](const Section& s, S& r, const ReadContext&) {
            std::int64_t seed = 0;
            if (s.integer("seed", seed, 0)) r.seed = static_cast<std::uint64_t>(seed);
          },
          [](const S& r) -> ValueText { return std::to_string(r.seed); }),
      row::integer<S>("threads", &S::threads, 1, kMaxThreads, "-", "worker threads",
                      "worker threads of the dem engine (results are bit-identical for any "
                      "count; box2d runs on one)"),
      row::number<S>("drag_skip", &S::drag_skip, non_negative(), "s",
                     "start-up time left out of averages, s",
                     "below `duration`; start-up left out of time averages"),
      row::boolean<S>("stop_at_far_wall", &S::stop_at_far_wall, "",
                      "end when the leading intruder centre is within `far_wall_distance` of "
                      "the +x wall"),
      row::number<S>("far_wall_distance", &S::far_wall_distance, positive(), "m", "m", "2 d_int"),
      row::boolean<S>("stop_when_stalled", &S::stop_when_stalled, "",
                      "end when every intruder stayed slower than `stall_speed` for "
                      "`stall_time`"),
      row::number<S>("stall_speed", &S::stall_speed, positive(), "m/s", "m/s"),
      row::number<S>("stall_time", &S::stall_time, positive(), "s", "s",
                     "counted after `drag_skip`"),
  };
  t.check = [](const Section& s, S& r, const ReadContext&) {
    if (r.sample_interval > r.duration) {
      s.fail(s.has("sample_interval") ? "sample_interval" : "duration",
             "sample_interval (" + format_plain(r.sample_interval) +
                 " s) is longer than duration (" + format_plain(r.duration) + " s)");
    }
    if (r.drag_skip >= r.duration) {
      s.fail(s.has("drag_skip") ? "drag_skip" : "duration",
             "drag_skip (" + format_plain(r.drag_skip) + " s) leaves nothing of duration (" +
                 format_plain(r.duration) + " s) to average");
    }
  };
  return t;
}

Table<MeasureSpec> measure_table() {
  using S = MeasureSpec;
  Table<S> t;
  t.keys = {
      row::custom<S>(
          "roi_centre", "m", "`[x, y]`", "centre of the fixed region of interest, m",
          "centre of the fixed square region of interest",
          [](const Section& s, S& m, const ReadContext& c) {
            if (!s.point("roi_centre", m.roi_centre))
              m.roi_centre = Vec2(c.scene.cell.length_x / 2.0, c.scene.cell.length_y / 2.0);
          },
          [](const S& m) -> ValueText { return point_text(m.roi_centre); }, "[Lx/2, Ly/2]"),
      row::number<S>("roi_side", &S::roi_side, positive(), "m",
                     "side of the fixed region of interest, m",
                     "side of the fixed region of interest (the paper's 160 mm)"),
  };
  return t;
}

Table<PatternThresholds> pattern_table() {
  using S = PatternThresholds;
  Table<S> t;
  t.keys = {
      row::number<S>("contact_gap", &S::contact_gap, non_negative(), "d_int",
                     "clump: final distance <= d_int (1 + gap), d_int",
                     "clump when the final distance <= d_int (1 + contact_gap)"),
      row::number<S>("kept_tolerance", &S::kept_tolerance, non_negative(), "d_int",
                     "kept: |final - initial distance| <= this, d_int",
                     "separation kept when \\|final - initial distance\\| <= this"),
      row::number<S>("settle_tolerance", &S::settle_tolerance, non_negative(), "d_int",
                     "settled: final window within this, d_int",
                     "settled when the final window stays within this of its mean"),
      row::number<S>("final_fraction", &S::final_fraction, interval(0.0, false, 1.0, true), "1",
                     "final window: this share of the samples",
                     "the final window is this fraction of the samples (>= 1)"),
  };
  return t;
}

Table<PrepSpec> prep_table() {
  using S = PrepSpec;
  Table<S> t;
  t.keys = {
      row::number<S>("initial_spread", &S::initial_spread, interval(1.0, true, INFINITY, true), "-",
                     "placement box / cell side",
                     "grains first placed over a box this many times the cell side"),
      row::custom<S>(
          "packing_file", "-", "a path", "\"\": generate",
          "`\"\"`: generate; else a saved packing, relative to the scene file's directory; must "
          "exist and describe this scene: same cell and periodicity, the intruders where "
          "`[intruders]` puts them with its diameter, the grain counts and diameters `[grains]` "
          "asks for, `run.seed` its seed, every disk inside the cell, no overlap beyond 1% of "
          "the smaller radius (refused at the packing file's line otherwise). The resolved scene "
          "holds the absolute path",
          [](const Section& s, S& p, const ReadContext& c) {
            std::string file;
            if (!s.string("packing_file", file) || file.empty()) return;
            namespace fs = std::filesystem;
            fs::path path(file);
            if (path.is_relative()) path = fs::absolute(fs::path(c.base_directory) / path);
            path = path.lexically_normal();
            std::error_code error;
            if (const std::string kind = non_regular_kind(path.string()); !kind.empty())
              s.fail("packing_file", path.string() + " is " + kind +
                                         ", not a regular file (a packing file is read only "
                                         "from a regular file, or a symbolic link to one)");
            if (!fs::is_regular_file(path, error)) {
              s.fail("packing_file", "packing file not found: " + path.string());
            }
            p.packing_file = path.string();
          },
          [](const S& p) -> ValueText { return quoted(p.packing_file); }),
  };
  return t;
}

Table<OutputSpec> output_table() {
  using S = OutputSpec;
  Table<S> t;
  t.keys = {
      row::boolean<S>("contacts", &S::contacts, "write contact snapshots"),
      row::number<S>("contacts_interval", &S::contacts_interval, non_negative(), "s",
                     "s; 0: the sample interval", "0: the run's sample interval"),
      row::number<S>("frames_interval", &S::frames_interval, non_negative(), "s", "s; 0: no frames",
                     "0: no frames"),
      row::integer<S>("frame_width", &S::frame_width, 1, kMaxFrameSide, "px", "px"),
      row::integer<S>("frame_height", &S::frame_height, 1, kMaxFrameSide, "px", "px"),
      row::boolean<S>("frame_follow", &S::frame_follow,
                      "window following the intruders (else whole cell)",
                      "true: a square window that follows the intruders' centroid; false: the "
                      "whole cell"),
      row::number<S>("frame_window", &S::frame_window, positive(), "m",
                     "side of the followed window, m", "side of the followed window"),
      row::boolean<S>("frame_chains", &S::frame_chains, "force chains",
                      "force chains (load-bearing bright and thick, dissipative dark and thin)"),
      row::boolean<S>("frame_velocity", &S::frame_velocity, "grain velocity arrows"),
      row::boolean<S>("frame_packing_map", &S::frame_packing_map, "local packing-fraction heat map",
                      "local packing-fraction heat map (coarse-grained field of the "
                      "measurements)"),
      row::boolean<S>("frame_roi", &S::frame_roi, "outline of the fixed region of interest"),
      row::boolean<S>("movie", &S::movie, "also RUN_DIR/frames.mp4 (ffmpeg)",
                      "also encode `RUN_DIR/frames.mp4` with ffmpeg (a warning and PNG frames "
                      "only when ffmpeg is missing)"),
      row::number<S>("dump_interval", &S::dump_interval, non_negative(), "s",
                     "s between viewer dumps; 0: none",
                     "simulated time between viewer dumps; 0: none"),
      row::boolean<S>("dump_lammps", &S::dump_lammps, "LAMMPS dump custom + dump local (OVITO)",
                      "`RUN_DIR/dumps/particles.dump` (LAMMPS `dump custom`) and `contacts.dump` "
                      "(`dump local`), which OVITO reads"),
      row::boolean<S>("dump_vtk", &S::dump_vtk, "VTK .vtp + .pvd (ParaView)",
                      "`RUN_DIR/dumps/vtk/*.vtp` and a `.pvd` collection for ParaView"),
      row::number<S>("checkpoint_interval", &S::checkpoint_interval, non_negative(), "s",
                     "s; 0: only on SIGINT/SIGTERM",
                     "simulated time between checkpoints; 0: only on SIGINT/SIGTERM"),
  };
  return t;
}

Table<CompareSpec> compare_table() {
  using S = CompareSpec;
  constexpr std::string_view relative = "granbox compare tolerance, relative; < 0: not judged";
  constexpr std::string_view absolute = "granbox compare tolerance, absolute; < 0: not judged";
  const Range any{};
  Table<S> t;
  t.keys = {
      row::number<S>("drag", &S::drag, any, "-", relative,
                     "time-averaged drag per intruder and group mean, relative"),
      row::number<S>("Z", &S::coordination, any, "-", relative,
                     "coordination number (cell, moving ROI), relative"),
      row::number<S>("N", &S::non_rattlers, any, "-", relative,
                     "non-rattlers (cell, moving ROI), relative"),
      row::number<S>("rho", &S::anisotropy, any, "-", absolute,
                     "fabric anisotropy (cell, moving ROI), absolute"),
      row::number<S>("load_bearing", &S::load_bearing, any, "-", relative,
                     "load-bearing share of the contacts, relative"),
      row::number<S>("cavity_area", &S::cavity_area, any, "-", relative,
                     "cavity area per intruder, relative"),
      row::number<S>("separation", &S::separation, any, "-", relative,
                     "final distance of each intruder pair, relative"),
      row::number<S>("end_time", &S::end_time, any, "-", relative,
                     "simulated time to the end condition, relative"),
      row::boolean<S>("pattern", &S::pattern, "the group pattern must be the same",
                      "the group pattern must be the same"),
      row::number<S>("noise", &S::noise, non_negative(), "standard errors",
                     "standard errors of a time average allowed beyond the tolerance",
                     "a time average also agrees when the difference is within this many "
                     "combined standard errors beyond the tolerance; 0: tolerance only"),
  };
  return t;
}

// The three materials in use, each once, in full (two different materials of one name are a
// bug of the code that built the scene).
void write_materials(TomlWriter& w, const Scene& s) {
  std::vector<const Material*> written;
  for (const Material* m : {&s.grains.material, &s.intruders.material, &s.wall_material}) {
    bool seen = false;
    for (const Material* other : written) {
      if (other->name != m->name) continue;
      seen = true;
      if (other->youngs_modulus != m->youngs_modulus || other->poisson_ratio != m->poisson_ratio ||
          other->density != m->density) {
        throw std::invalid_argument("write_scene_toml: two different materials named \"" + m->name +
                                    "\"");
      }
    }
    if (seen) continue;
    written.push_back(m);
    w.table("materials." + toml_key(m->name));
    for (const Key<Material>& k : material_keys().keys)
      w.line(std::string(k.name), *k.write(*m), std::string(k.comment));
  }
}

// [materials] and [materials.<name>]: read first, by MaterialTable (scene_materials.h), since
// other tables name materials; written from the scene's three materials.
std::vector<SceneTable> material_tables() {
  SceneTable materials;
  materials.path = "materials";
  materials.tables = {"*"};
  materials.read = [](const Section&, Scene&, const ReadContext&) {};
  materials.write = write_materials;
  materials.docs = [] { return std::vector<KeyDoc>{}; };
  SceneTable one = bind(
      "materials.*", material_keys(), [](auto& s) -> auto& {
        return s.wall_material;  // docs only: a new material has no defaults
      });
  one.read = [](const Section&, Scene&, const ReadContext&) {};
  one.write = [](TomlWriter&, const Scene&) {};
  one.docs = [] {
    std::vector<KeyDoc> rows;
    for (const Key<Material>& k : material_keys().keys)
      rows.push_back(
          {std::string(k.name), std::string(k.unit), "-", k.allowed + "; " + std::string(k.note)});
    return rows;
  };
  return {materials, one};
}

std::vector<SceneTable> make_scene_tables() {
  std::vector<SceneTable> t;
  t.push_back(bind("", root_table(), [](auto& s) -> auto& { return s; },
                   {"cell", "grains", "intruders", "driving", "materials", "pairs", "basal", "run",
                    "prep", "measure", "output", "compare"}));
  t.push_back(bind(
      "cell", cell_table(), [](auto& s) -> auto& { return s; }));
  t.push_back(bind(
      "grains", grains_table(), [](auto& s) -> auto& { return s.grains; }));
  t.push_back(bind(
      "intruders", intruders_table(), [](auto& s) -> auto& { return s.intruders; }));
  t.push_back(bind(
      "driving", driving_table(), [](auto& s) -> auto& { return s.driving; }));
  for (SceneTable& m : material_tables()) t.push_back(std::move(m));
  t.push_back(
      bind("pairs", Table<Scene>{}, [](auto& s) -> auto& { return s; },
           {"grain_grain", "grain_intruder", "grain_wall", "intruder_intruder", "intruder_wall"}));
  // (Not a structured binding: clang 15 cannot capture one in the lambda.)
  const std::pair<const char*, PairCoefficients PairTable::*> pairs[] = {
      {"grain_grain", &PairTable::grain_grain},
      {"grain_intruder", &PairTable::grain_intruder},
      {"grain_wall", &PairTable::grain_wall},
      {"intruder_intruder", &PairTable::intruder_intruder},
      {"intruder_wall", &PairTable::intruder_wall}};
  for (const auto& entry : pairs) {
    PairCoefficients PairTable::*member = entry.second;
    t.push_back(bind(
        std::string("pairs.") + entry.first,
        pair_table(), [member](auto& s) -> auto& { return s.pairs.*member; }));
  }
  t.push_back(bind("basal", basal_table(), [](auto& s) -> auto& { return s.basal; },
                   {"grain", "intruder"}));
  t.push_back(bind(
      "basal.grain", basal_friction_table(), [](auto& s) -> auto& { return s.basal.grain; }));
  t.push_back(bind(
      "basal.intruder", basal_friction_table(), [](auto& s) -> auto& { return s.basal.intruder; }));
  // [run] and under it each registered engine's own table (engine_catalogue.h).
  std::vector<std::string_view> engine_tables;
  for (const EngineRow& e : engine_rows()) engine_tables.push_back(e.name);
  t.push_back(scene_detail::bind(
      "run", run_table(), [](auto& s) -> auto& { return s.run; }, engine_tables));
  for (const EngineRow& e : engine_rows())
    for (SceneTable& table : e.settings_tables()) t.push_back(std::move(table));
  t.push_back(
      bind("measure", measure_table(), [](auto& s) -> auto& { return s.measure; }, {"pattern"}));
  t.push_back(bind(
      "measure.pattern", pattern_table(), [](auto& s) -> auto& { return s.measure.pattern; }));
  t.push_back(bind(
      "prep", prep_table(), [](auto& s) -> auto& { return s.prep; }));
  t.push_back(bind(
      "output", output_table(), [](auto& s) -> auto& { return s.output; }));
  t.push_back(bind(
      "compare", compare_table(), [](auto& s) -> auto& { return s.compare; }));
  return t;
}

}  // namespace

const Table<Material>& material_keys() {
  static const Table<Material> t = [] {
    using S = Material;
    Table<S> m;
    m.keys = {
        row::number<S>("E", &S::youngs_modulus, positive(), "Pa", "Young's modulus, Pa",
                       "Young's modulus"),
        row::number<S>("nu", &S::poisson_ratio, interval(-1.0, false, 0.5, true), "-",
                       "Poisson ratio", "Poisson ratio"),
        row::number<S>("rho", &S::density, positive(), "kg/m^3", "density, kg/m^3", "density"),
    };
    return m;
  }();
  return t;
}

const std::vector<SceneTable>& scene_tables() {
  static const std::vector<SceneTable> tables = make_scene_tables();
  return tables;
}

const SceneTable* find_scene_table(std::string_view path) {
  for (const SceneTable& t : scene_tables())
    if (t.path == path) return &t;
  return nullptr;
}

}  // namespace granbox::scene_detail
