#include "scene/engine_catalogue.h"

#include <cmath>
#include <stdexcept>

#include "core/number_text.h"

namespace granbox {
namespace {

std::span<const EngineRow>& registered() {
  static std::span<const EngineRow> rows;
  return rows;
}

std::string periodic_engines() {
  std::string names;
  for (const EngineRow& e : engine_rows())
    if (e.no_periodic_reason.empty())
      names += (names.empty() ? "\"" : ", \"") + std::string(e.name) + "\"";
  return names;
}

// A run takes whole steps of the engine's time step and counts them in a double-precision
// clock; beyond 2^52 steps t + dt no longer advances by dt.
constexpr double kMaxSteps = 4503599627370496.0;  // 2^52

// What every engine needs of a scene's times and speeds: at least one step, a step count a
// clock can follow, and an imposed speed below the grains' elastic wave speed (no contact can
// follow a faster body; the runaway check stops any body above it) that moves the intruders by
// less than a small grain's radius per step.
void check_steps_and_speed(const EngineRow& row, const Scene& s, SceneFindings& findings) {
  const double dt = row.time_step(s);
  const std::string dt_key = "run." + std::string(row.name) + ".dt";
  if (dt > s.run.duration) {
    findings.refusals.push_back(
        {dt_key,
         dt_key + " = " + format_plain(dt) + " s is longer than run.duration = " +
             format_plain(s.run.duration) + " s: the run would take no step",
         "run.duration"});
    return;
  }
  if (s.run.duration / dt > kMaxSteps) {
    findings.refusals.push_back(
        {"run.duration",
         "run.duration / " + dt_key + " = " + format_short(s.run.duration / dt) +
             " steps: more than 2^52 (" + format_short(kMaxSteps) +
             "), which a double-precision clock cannot count; shorten run.duration or "
             "lengthen the step",
         dt_key});
    return;
  }
  const Material& m = s.grains.material;
  const double wave = std::sqrt(m.youngs_modulus / m.density);
  if (s.driving.mode == DrivingMode::thrust) {
    // One step of the thrust alone must not take an intruder past the wave speed.
    const double r = 0.5 * s.intruders.diameter;
    const double mass = s.intruders.material.density * M_PI * r * r * s.intruders.height;
    const double gain = std::abs(s.driving.thrust) * dt / mass;
    if (gain >= wave)
      findings.refusals.push_back({"driving.thrust",
                                   "driving.thrust = " + format_plain(s.driving.thrust) +
                                       " N accelerates an intruder (" + format_short(mass) +
                                       " kg) by " + format_short(gain) + " m/s in one step of " +
                                       dt_key + ", beyond the elastic wave speed of the grains (" +
                                       format_short(wave) + " m/s): no step can follow it",
                                   dt_key});
    return;
  }
  const double v = std::abs(s.driving.velocity);
  if (v >= wave) {
    findings.refusals.push_back(
        {"driving.velocity", "driving.velocity = " + format_plain(s.driving.velocity) +
                                 " m/s is not below the elastic wave speed of the grains (" +
                                 format_short(wave) + " m/s): no contact can follow it"});
    return;
  }
  const double radius = 0.5 * std::min(s.grains.small_diameter, s.grains.large_diameter);
  if (v * dt > radius)
    findings.refusals.push_back({"driving.velocity",
                                 "driving.velocity = " + format_plain(s.driving.velocity) +
                                     " m/s moves the intruders " + format_short(v * dt) +
                                     " m per step of " + dt_key + " = " + format_plain(dt) +
                                     " s, more than a small grain's radius (" +
                                     format_short(radius) + " m): they would pass through grains",
                                 dt_key});
}

}  // namespace

void register_engine_rows(std::span<const EngineRow> rows) { registered() = rows; }

std::span<const EngineRow> engine_rows() {
  if (registered().empty())
    throw std::logic_error(
        "no engine is registered: a program that reads scenes links granbox_engines");
  return registered();
}

const EngineRow* find_engine(std::string_view name) {
  for (const EngineRow& e : engine_rows())
    if (name == e.name) return &e;
  return nullptr;
}

std::vector<std::string_view> engine_names() {
  std::vector<std::string_view> names;
  for (const EngineRow& e : engine_rows()) names.push_back(e.name);
  return names;
}

SceneFindings check_scene_for_engine(const Scene& scene) {
  SceneFindings findings;
  const EngineRow* row = find_engine(scene.run.engine);
  if (!row) {
    findings.refusals.push_back({"run.engine", "unknown engine \"" + scene.run.engine + "\""});
    return findings;
  }
  if (scene.cell.periodic_x && !row->no_periodic_reason.empty())
    findings.refusals.push_back(
        {"cell.periodic_x",
         "the " + std::string(row->name) + " engine " + std::string(row->no_periodic_reason) +
             "; use walls (cell.periodic_x = false) or run.engine = " + periodic_engines()});
  check_steps_and_speed(*row, scene, findings);
  if (row->check && findings.refusals.empty()) row->check(scene, findings);
  return findings;
}

}  // namespace granbox
