#pragma once
// The engine-neutral description of a run: SI units, every default resolved.
// Defaults are the values of docs/physical-setup.md (Carvalho & Franklin 2022); the scene file
// (src/scene) overrides them. See docs/scene-format.md for the file keys.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/basal_spec.h"
#include "core/engine_settings.h"
#include "core/material.h"
#include "core/vec2.h"

namespace granbox {

struct CellSpec {
  double length_x = 0.4;    // Lx, m
  double length_y = 0.4;    // Ly, m
  bool periodic_x = false;  // true: periodic along x (walls only at y = 0 and y = Ly)

  bool operator==(const CellSpec&) const = default;  // every field
};

enum class SizeSplit { by_area, by_count };

struct GrainSpec {
  double small_diameter = 0.004;  // m
  double large_diameter = 0.005;  // m
  double height = 0.0032;         // disk thickness, m (enters the mass)
  Material material{"polyurethane", 4.14e6, 0.50, 1280.0};
  SizeSplit split = SizeSplit::by_area;  // how large_fraction is counted
  double large_fraction = 0.5;  // share of large grains (of the grain area, or of the count)
  // Exactly one of the two sets the number of grains.
  std::optional<double> packing_fraction = 0.76;  // phi: disk area / cell area, intruders included
  std::optional<int> count;                       // total number of grains

  bool operator==(const GrainSpec&) const = default;  // every field
};

enum class Arrangement { single, type_I, type_II, type_III, type_IV, list };

struct IntruderSpec {
  double diameter = 0.016;  // d_int, m
  double height = 0.0036;   // m
  Material material{"steel", 1.96e9, 0.29, 7800.0};
  Arrangement arrangement = Arrangement::single;
  double dx = 0.0;  // Delta x: centre-centre separation along x, m
  double dy = 0.0;  // Delta y: centre-centre separation along y, m
  // Centroid of the group's bounding box at the start, m; defaults resolved by the reader
  // to (Lx/4, Ly/2).
  Vec2 start{0.1, 0.2};
  std::vector<Vec2> positions;  // arrangement == list: explicit centres, m

  bool operator==(const IntruderSpec&) const = default;  // every field
};

enum class DrivingMode { velocity, thrust };

struct DrivingSpec {
  DrivingMode mode = DrivingMode::velocity;
  double velocity = 2.7e-3;  // V, imposed x-velocity, m/s (mode velocity)
  double thrust = 0.8;       // F_T, force along +x on each intruder, N (mode thrust)
  bool fix_rotation = true;  // velocity mode: intruders do not rotate (true) or rotate freely

  bool operator==(const DrivingSpec&) const = default;  // every field
};

// Pair coefficients, one per kind of contact.
struct PairTable {
  PairCoefficients grain_grain{0.30, 1.20};
  PairCoefficients grain_intruder{0.70, 1.80};
  PairCoefficients grain_wall{0.70, 0.40};
  PairCoefficients intruder_intruder{0.56, 0.57};
  // Not given by the paper; the grain-wall values are the closest measured pair.
  PairCoefficients intruder_wall{0.70, 0.40};

  const PairCoefficients& get(BodyClass a, BodyClass b) const;

  bool operator==(const PairTable&) const = default;  // every field
};

struct RunSpec {
  std::string engine = "box2d";  // "box2d" or "dem"
  double duration = 10.0;        // simulated time, s (maximum, whatever end condition)
  // End conditions besides the duration (any one that holds ends the run):
  bool stop_at_far_wall = false;     // stop when the leading intruder centre is within
  double far_wall_distance = 0.032;  // this distance of the far (+x) wall, m (2 d_int)
  bool stop_when_stalled = false;    // stop when every intruder's speed stayed below
  double stall_speed = 1e-4;         // this speed, m/s,
  double stall_time = 1.0;           // for this long, s (counted after drag_skip)
  double sample_interval = 0.1;      // time between samples (time series, contact snapshots), s
  std::uint64_t seed = 1;            // seed of the packing generator
  int threads = 1;                   // worker threads (dem engine)
  double drag_skip = 0.0;            // start-up time excluded from time averages, s
  // run.<engine>.*: each engine's settings, its struct and key table in its own folder
  // (engines/box2d/box2d_settings.h, engines/dem/dem_settings.h).
  EngineSettings engines;

  bool operator==(const RunSpec&) const = default;  // every field
};

struct PrepSpec {
  double initial_spread = 1.3;  // grains first placed over a box this many times the cell side
  std::string packing_file;     // load a saved packing instead of generating (empty: generate)

  bool operator==(const PrepSpec&) const = default;  // every field
};

// Thresholds of the trajectory pattern classifier (measure/trajectories.h), in units of the
// intruder diameter d_int; scene keys measure.pattern.*. Rules: docs/measurements.md.
struct PatternThresholds {
  double contact_gap = 0.25;       // clump: final distance <= d_int (1 + contact_gap), 1
  double kept_tolerance = 0.25;    // kept: |final - initial distance| <= this d_int, 1
  double settle_tolerance = 0.10;  // settled: final window stays within this d_int of its mean, 1
  double final_fraction = 0.10;    // final window: this fraction of the samples (>= 1 sample), 1

  bool operator==(const PatternThresholds&) const = default;  // every field
};

struct MeasureSpec {
  Vec2 roi_centre{0.2, 0.2};  // centre of the fixed square region of interest, m; the reader
                              // resolves the default to the cell centre
  double roi_side = 0.16;     // side of the fixed region of interest, m (the paper's 160 mm)
  PatternThresholds pattern;  // trajectory pattern classifier (measure.pattern.*)

  bool operator==(const MeasureSpec&) const = default;  // every field
};

struct OutputSpec {
  bool contacts = true;            // write contact snapshots at the sample interval
  double contacts_interval = 0.0;  // s; 0 means the run's sample interval
  double frames_interval = 0.0;    // s; 0: no frames
  int frame_width = 1280;          // px
  int frame_height = 1280;         // px
  bool frame_follow = false;       // frames show a window following the intruders (else the cell)
  double frame_window = 0.15;      // side of the followed window, m
  bool frame_chains = true;        // draw force chains
  bool frame_velocity = false;     // draw grain velocity arrows
  bool frame_packing_map = false;  // draw the local packing-fraction heat map
  bool frame_roi = false;          // outline the fixed region of interest
  bool movie = false;              // also encode RUN_DIR/frames.mp4 (needs ffmpeg)
  double dump_interval = 0.0;      // s between viewer dumps (LAMMPS dump custom/local for
                                   // OVITO, VTK .vtp for ParaView); 0: none
  bool dump_lammps = true;         // write RUN_DIR/dumps/particles.dump, contacts.dump
  bool dump_vtk = false;           // write RUN_DIR/dumps/vtk/*.vtp + a .pvd collection
  double checkpoint_interval = 10.0;  // simulated time between checkpoints, s; 0: only on
                                      // SIGINT/SIGTERM

  bool operator==(const OutputSpec&) const = default;  // every field
};

// Tolerances of `granbox compare` (box2d against dem on one packing). A quantity agrees when
// |box2d - dem| <= tolerance * |dem| (relative) or <= tolerance (absolute, marked). A negative
// tolerance reports the quantity without judging it. Defaults: docs/compare.md.
struct CompareSpec {
  double drag = 0.2;          // time-averaged drag per intruder and group mean, relative
  double coordination = 0.1;  // Z, cell and moving ROI, relative
  double non_rattlers = 0.2;  // N, cell and moving ROI, relative
  double anisotropy = 0.1;    // fabric anisotropy rho, cell and moving ROI, absolute
  double load_bearing = 0.2;  // load-bearing share of the contacts, relative
  double cavity_area = 0.5;   // cavity area behind each intruder, relative
  double separation = 0.25;   // final centre-centre distance of each intruder pair, relative
  double end_time = 0.25;     // simulated time to the run's end condition, relative
  bool pattern = true;        // the group pattern (clump, attraction, ...) must be the same
  // A time average also agrees when the difference is within `noise` combined standard errors
  // sqrt(se_box2d^2 + se_dem^2) beyond the tolerance: not a significant difference.
  double noise = 2.0;  // standard errors, non-dimensional; 0: tolerance only

  bool operator==(const CompareSpec&) const = default;  // every field
};

struct Scene {
  std::string source_path;  // the scene file it was read from ("" if built in code)
  std::string name = "scene";
  CellSpec cell;
  GrainSpec grains;
  IntruderSpec intruders;
  DrivingSpec driving;
  PairTable pairs;
  BasalSpec basal;
  Material wall_material{"glass", 0.64e11, 0.23, 2500.0};
  RunSpec run;
  PrepSpec prep;
  MeasureSpec measure;
  OutputSpec output;
  CompareSpec compare;

  bool operator==(const Scene&) const = default;  // every field
};

// Mass and moment of inertia of a flat disk (short cylinder) of radius r, height h.
inline double disk_mass(double density, double radius, double height) {
  return density * 3.14159265358979323846 * radius * radius * height;
}
inline double disk_inertia(double mass, double radius) { return 0.5 * mass * radius * radius; }

}  // namespace granbox
