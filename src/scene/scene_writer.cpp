// write_scene_toml: the resolved Scene as a commented TOML document (every key).
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "scene/scene_io.h"
#include "scene/scene_names.h"
#include "scene/toml_access.h"

namespace granbox {
namespace {

using scene_detail::format_number;

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04X", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string toml_key(const std::string& key) {
  const bool bare = !key.empty() && key.find_first_not_of(
                                        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_-") == std::string::npos;
  return bare ? key : quote(key);
}

std::string point(const Vec2& p) {
  std::string text = "[";
  text += format_number(p.x());
  text += ", ";
  text += format_number(p.y());
  return text + "]";
}

// Writes "key = value  # comment" lines under [table] headers.
class TomlWriter {
 public:
  void table(const std::string& header) { out_ << "\n[" << header << "]\n"; }
  void line(const std::string& key, const std::string& value, const std::string& comment) {
    std::string text = key + " = " + value;
    if (!comment.empty()) text.append(text.size() < 44 ? 44 - text.size() : 1, ' ');
    out_ << text << (comment.empty() ? "" : "# " + comment) << "\n";
  }
  void number(const std::string& key, double v, const std::string& comment) {
    line(key, format_number(v), comment);
  }
  void integer(const std::string& key, long long v, const std::string& comment) {
    line(key, std::to_string(v), comment);
  }
  void boolean(const std::string& key, bool v, const std::string& comment) {
    line(key, v ? "true" : "false", comment);
  }
  void string(const std::string& key, const std::string& v, const std::string& comment) {
    line(key, quote(v), comment);
  }
  void raw(const std::string& text) { out_ << text; }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

template <class Enum>
std::string name_of(const std::vector<std::string_view>& names, Enum value) {
  return std::string(names.at(static_cast<std::size_t>(value)));
}

void write_cell(TomlWriter& w, const Scene& s) {
  w.table("cell");
  w.number("Lx", s.cell.length_x, "cell length along x, m");
  w.number("Ly", s.cell.length_y, "cell width along y, m");
  w.boolean("periodic_x", s.cell.periodic_x, "periodic along x (walls only at y = 0, Ly)");
  w.string("wall_material", s.wall_material.name, "name in [materials]");
}

void write_grains(TomlWriter& w, const GrainSpec& g) {
  w.table("grains");
  w.number("small_diameter", g.small_diameter, "m");
  w.number("large_diameter", g.large_diameter, "m");
  w.number("height", g.height, "disk thickness, m");
  w.string("material", g.material.name, "name in [materials]");
  w.string("split", name_of(scene_detail::split_names(), g.split), "\"area\" or \"count\"");
  w.number("large_fraction", g.large_fraction, "share of large grains (by split)");
  if (g.packing_fraction) w.number("packing_fraction", *g.packing_fraction, "phi, intruders in");
  if (g.count) w.integer("count", *g.count, "number of grains");
}

void write_intruders(TomlWriter& w, const IntruderSpec& in) {
  w.table("intruders");
  w.number("diameter", in.diameter, "m");
  w.number("height", in.height, "m");
  w.string("material", in.material.name, "name in [materials]");
  w.string("arrangement", name_of(scene_detail::arrangement_names(), in.arrangement), "");
  w.number("dx", in.dx, "centre-centre separation along x, m");
  w.number("dy", in.dy, "centre-centre separation along y, m");
  w.line("start", point(in.start), "centroid of the group at the start, m");
  if (in.arrangement != Arrangement::list) return;
  std::string list = "[";
  for (std::size_t k = 0; k < in.positions.size(); ++k) {
    list += (k ? ", " : "") + point(in.positions[k]);
  }
  w.line("positions", list + "]", "intruder centres, m");
}

void write_driving(TomlWriter& w, const DrivingSpec& d) {
  w.table("driving");
  w.string("mode", name_of(scene_detail::driving_mode_names(), d.mode), "");
  w.number("velocity", d.velocity, "imposed x-velocity (mode velocity), m/s");
  w.number("thrust", d.thrust, "force along +x per intruder (mode thrust), N");
  w.boolean("fix_rotation", d.fix_rotation, "velocity mode: intruders do not rotate");
}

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
    w.number("E", m->youngs_modulus, "Young's modulus, Pa");
    w.number("nu", m->poisson_ratio, "Poisson ratio");
    w.number("rho", m->density, "density, kg/m^3");
  }
}

void write_pair(TomlWriter& w, const std::string& name, const PairCoefficients& p) {
  w.table("pairs." + name);
  w.number("restitution", p.restitution, "normal restitution coefficient");
  w.number("friction", p.friction, "Coulomb friction coefficient");
}

void write_pairs(TomlWriter& w, const PairTable& p) {
  write_pair(w, "grain_grain", p.grain_grain);
  write_pair(w, "grain_intruder", p.grain_intruder);
  write_pair(w, "grain_wall", p.grain_wall);
  write_pair(w, "intruder_intruder", p.intruder_intruder);
  write_pair(w, "intruder_wall", p.intruder_wall);
}

void write_basal(TomlWriter& w, const BasalSpec& b) {
  w.table("basal");
  w.number("threshold_speed", b.threshold_speed, "static below, dynamic above, m/s");
  w.number("gravity", b.gravity, "loads the basal friction, m/s^2");
  w.table("basal.grain");
  w.number("static", b.grain.static_coefficient, "mu_s");
  w.number("dynamic", b.grain.dynamic_coefficient, "mu_d");
  w.table("basal.intruder");
  w.number("static", b.intruder.static_coefficient, "mu_s");
  w.number("dynamic", b.intruder.dynamic_coefficient, "mu_d");
}

void write_run(TomlWriter& w, const RunSpec& r) {
  w.table("run");
  w.string("engine", r.engine, "\"box2d\" or \"dem\"");
  w.number("duration", r.duration, "simulated time (maximum), s");
  w.number("sample_interval", r.sample_interval, "s");
  w.integer("seed", static_cast<long long>(r.seed), "packing generator seed");
  w.integer("threads", r.threads, "worker threads");
  w.number("drag_skip", r.drag_skip, "start-up time left out of averages, s");
  w.boolean("stop_at_far_wall", r.stop_at_far_wall, "");
  w.number("far_wall_distance", r.far_wall_distance, "m");
  w.boolean("stop_when_stalled", r.stop_when_stalled, "");
  w.number("stall_speed", r.stall_speed, "m/s");
  w.number("stall_time", r.stall_time, "s");
  w.table("run.box2d");
  w.number("dt", r.box2d.dt, "s");
  w.integer("velocity_iterations", r.box2d.velocity_iterations, "per step");
  w.integer("position_iterations", r.box2d.position_iterations, "per step");
  w.number("restitution_threshold", r.box2d.restitution_threshold, "m/s");
  w.boolean("warm_starting", r.box2d.warm_starting, "");
  w.boolean("allow_sleeping", r.box2d.allow_sleeping, "resting clusters sleep until touched");
  w.number("substep_motion", r.box2d.substep_motion,
           "small-grain radii the fastest body may move per Box2D step");
  w.integer("max_substeps", r.box2d.max_substeps, "Box2D steps per step at most");
  w.number("freeze_time", r.box2d.freeze_time,
           "s a grain is held at rest before it freezes; 0 off");
  w.number("freeze_speed", r.box2d.freeze_speed, "fraction of basal.threshold_speed");
  w.number("freeze_load", r.box2d.freeze_load, "held below this fraction of the plate's hold");
  w.number("thaw_load", r.box2d.thaw_load, "thaws above this fraction of the plate's hold");
  w.table("run.dem");
  w.number("dt", r.dem.dt, "s");
  w.string("normal_law", r.dem.normal_law, "\"hertz\" or \"hertz_disk\"");
  w.number("skin", r.dem.skin, "Verlet-list skin, m");
  w.number("inertia_factor", r.dem.inertia_factor, "I = factor m r^2");
  w.boolean("sleeping", r.dem.sleeping, "skip disks held at rest (exact)");
}

void write_prep_output(TomlWriter& w, const PrepSpec& p, const OutputSpec& o) {
  w.table("prep");
  w.number("initial_spread", p.initial_spread, "placement box / cell side");
  w.string("packing_file", p.packing_file, "\"\": generate");
  w.table("output");
  w.boolean("contacts", o.contacts, "write contact snapshots");
  w.number("contacts_interval", o.contacts_interval, "s; 0: the sample interval");
  w.number("frames_interval", o.frames_interval, "s; 0: no frames");
  w.integer("frame_width", o.frame_width, "px");
  w.integer("frame_height", o.frame_height, "px");
  w.boolean("frame_follow", o.frame_follow, "window following the intruders (else whole cell)");
  w.number("frame_window", o.frame_window, "side of the followed window, m");
  w.boolean("frame_chains", o.frame_chains, "force chains");
  w.boolean("frame_velocity", o.frame_velocity, "grain velocity arrows");
  w.boolean("frame_packing_map", o.frame_packing_map, "local packing-fraction heat map");
  w.boolean("frame_roi", o.frame_roi, "outline of the fixed region of interest");
  w.boolean("movie", o.movie, "also RUN_DIR/frames.mp4 (ffmpeg)");
  w.number("dump_interval", o.dump_interval, "s between viewer dumps; 0: none");
  w.boolean("dump_lammps", o.dump_lammps, "LAMMPS dump custom + dump local (OVITO)");
  w.boolean("dump_vtk", o.dump_vtk, "VTK .vtp + .pvd (ParaView)");
  w.number("checkpoint_interval", o.checkpoint_interval, "s; 0: only on SIGINT/SIGTERM");
}

}  // namespace

std::string write_scene_toml(const Scene& s) {
  TomlWriter w;
  w.raw("# granbox scene, fully resolved (SI units; keys: docs/scene-format.md)\n");
  if (!s.source_path.empty()) w.raw("# read from " + quote(s.source_path) + "\n");
  w.string("name", s.name, "");
  write_cell(w, s);
  write_grains(w, s.grains);
  write_intruders(w, s.intruders);
  write_driving(w, s.driving);
  write_materials(w, s);
  write_pairs(w, s.pairs);
  write_basal(w, s.basal);
  write_run(w, s.run);
  w.table("measure");
  w.line("roi_centre", point(s.measure.roi_centre), "centre of the fixed region of interest, m");
  w.number("roi_side", s.measure.roi_side, "side of the fixed region of interest, m");
  const PatternThresholds& p = s.measure.pattern;
  w.table("measure.pattern");
  w.number("contact_gap", p.contact_gap, "clump: final distance <= d_int (1 + gap), d_int");
  w.number("kept_tolerance", p.kept_tolerance, "kept: |final - initial distance| <= this, d_int");
  w.number("settle_tolerance", p.settle_tolerance, "settled: final window within this, d_int");
  w.number("final_fraction", p.final_fraction, "final window: this share of the samples");
  write_prep_output(w, s.prep, s.output);
  const CompareSpec& c = s.compare;
  const char* tol = "granbox compare tolerance, relative; < 0: not judged";
  w.table("compare");
  w.number("drag", c.drag, tol);
  w.number("Z", c.coordination, tol);
  w.number("N", c.non_rattlers, tol);
  w.number("rho", c.anisotropy, "granbox compare tolerance, absolute; < 0: not judged");
  w.number("load_bearing", c.load_bearing, tol);
  w.number("cavity_area", c.cavity_area, tol);
  w.number("separation", c.separation, tol);
  w.number("end_time", c.end_time, tol);
  w.boolean("pattern", c.pattern, "the group pattern must be the same");
  w.number("noise", c.noise, "standard errors of a time average allowed beyond the tolerance");
  return w.str();
}

}  // namespace granbox
