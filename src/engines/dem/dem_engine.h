#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "engines/engine.h"
#include "scene/engine_catalogue.h"

namespace granbox {

// The reference engine: soft-disk Hertz-Mindlin DEM with tangential history, basal friction
// with a static regime, velocity-Verlet integration (docs/dem-engine.md). Throws InputError
// for a scene that check_dem_scene refuses or an unknown run.dem.normal_law.
std::unique_ptr<Engine> make_dem_engine(const Scene& scene, const Packing& packing);

// The dem row's scene check: the explicit-step rule of core/rayleigh.h (run.dem.dt refused
// above kStepLimitFraction of the Rayleigh time, warned about above kStepAdviceFraction).
void check_dem_scene(const Scene& scene, SceneFindings& findings);

// The names of the normal-law registry (law_registry.cpp), for run.dem.normal_law.
std::span<const std::string_view> dem_normal_law_names();

// Facts about a running dem engine, for reports and benchmarks.
struct DemEngineInfo {
  double rayleigh_time = 0.0;      // smallest Rayleigh time of the scene's disks, s
  double dt_fraction = 0.0;        // dt / Rayleigh time, non-dimensional
  std::size_t memory_bytes = 0;    // heap held by the engine's arrays, bytes
  std::int64_t list_rebuilds = 0;  // Verlet-list rebuilds so far
  int list_pairs = 0;              // pair slots (disk-disk and disk-wall) in the Verlet list
};

// Throws std::invalid_argument if engine is not a dem engine.
DemEngineInfo dem_engine_info(const Engine& engine);

// Sets a body's velocity (m/s) and spin (rad/s): packings start at rest, so collision tests
// and tools give initial motion this way. Throws std::invalid_argument if not a dem engine.
void set_dem_body_velocity(Engine& engine, int body, const Vec2& velocity, double omega);

// Turns the basal torque off (true by default), for peer comparisons only: LIGGGHTS and LAMMPS
// scripts cannot apply a per-particle torque, so bench/peers runs both sides without it.
void set_dem_basal_torque(Engine& engine, bool enabled);

}  // namespace granbox
