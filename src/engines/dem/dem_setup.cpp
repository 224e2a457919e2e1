#include "engines/dem/dem_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/number_text.h"
#include "core/rayleigh.h"
#include "engines/dem/contact_laws.h"
#include "engines/dem/dem_engine.h"
#include "engines/dem/dem_settings.h"
#include "engines/dem/law_registry.h"

namespace granbox::dem {
namespace {

InputError dem_error(const Scene& scene, const std::string& key, const std::string& message) {
  return InputError(scene.source_path, 0, key, message);
}

BodyClass body_class(int c) {
  return c == grain_class ? BodyClass::grain
                          : (c == intruder_class ? BodyClass::intruder : BodyClass::wall);
}

const Material& class_material(const Scene& scene, int c) {
  if (c == grain_class) return scene.grains.material;
  if (c == intruder_class) return scene.intruders.material;
  return scene.wall_material;
}

}  // namespace

void check_dem_settings(const Scene& scene) {
  const DemSettings& s = dem_settings(scene.run);
  if (!(s.dt > 0.0)) throw dem_error(scene, "run.dem.dt", "time step must be positive");
  SceneFindings findings;
  check_dem_scene(scene, findings);
  if (!findings.refusals.empty())
    throw dem_error(scene, findings.refusals.front().key, findings.refusals.front().message);
  if (!(s.skin >= 0.0)) throw dem_error(scene, "run.dem.skin", "skin must be >= 0");
  if (!(s.inertia_factor > 0.0))
    throw dem_error(scene, "run.dem.inertia_factor", "inertia factor must be positive");
  if (scene.run.threads < 1) throw dem_error(scene, "run.threads", "threads must be >= 1");
}

Particles make_particles(const Scene& scene, const Packing& packing) {
  Particles p;
  p.resize(static_cast<int>(packing.disks.size()));
  for (int i = 0; i < p.count; ++i) {
    const Disk& d = packing.disks[i];
    const bool intruder = d.kind == BodyKind::intruder;
    const Material& m = intruder ? scene.intruders.material : scene.grains.material;
    p.x[i] = d.position.x();
    p.y[i] = d.position.y();
    p.radius[i] = d.radius;
    p.height[i] = intruder ? scene.intruders.height : scene.grains.height;
    p.mass[i] = disk_mass(m.density, d.radius, p.height[i]);
    p.inertia[i] = dem_settings(scene.run).inertia_factor * p.mass[i] * d.radius * d.radius;
    p.inv_mass[i] = 1.0 / p.mass[i];
    p.inv_inertia[i] = 1.0 / p.inertia[i];
    p.partner_class[i] = intruder ? intruder_class : grain_class;
    p.kind[i] = static_cast<std::uint8_t>(d.kind);
  }
  return p;
}

std::vector<int> locality_order(const Packing& packing) {
  const int n = static_cast<int>(packing.disks.size());
  double radius = 0.0;
  for (int i = packing.intruder_count; i < n; ++i)
    radius = std::max(radius, packing.disks[i].radius);
  const double cell = std::max(2.0 * radius, 1e-9);
  const bool rows_along_x = packing.length_x <= packing.length_y;  // slow index: longer side
  auto cell_of = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
  std::vector<std::pair<std::int64_t, std::int64_t>> key(n);
  for (int i = 0; i < n; ++i) {
    const Vec2& c = packing.disks[i].position;
    key[i] = rows_along_x ? std::pair(cell_of(c.y()), cell_of(c.x()))
                          : std::pair(cell_of(c.x()), cell_of(c.y()));
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin() + packing.intruder_count, order.end(),
                   [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

void make_pair_table(const Scene& scene, PairConstants (&table)[9]) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const EffectiveModuli e =
          effective_moduli(class_material(scene, a), class_material(scene, b));
      const PairCoefficients& c = scene.pairs.get(body_class(a), body_class(b));
      table[3 * a + b] = {e.youngs, e.shear, damping_beta(c.restitution), c.friction,
                          c.restitution};
    }
}

}  // namespace granbox::dem

namespace granbox {

void check_dem_scene(const Scene& scene, SceneFindings& findings) {
  const DemSettings& settings = dem_settings(scene.run);
  if (settings.normal_law == "hooke" &&
      !(settings.laws.get<dem::HookeLaw::Parameters>().characteristic_velocity > 0.0)) {
    findings.refusals.push_back(
        {"run.dem.hooke.characteristic_velocity",
         "run.dem.normal_law = \"hooke\" needs run.dem.hooke.characteristic_velocity > 0 (m/s: the "
         "impact speed whose Hertz overlap sets the spring constant, LIGGGHTS' "
         "characteristicVelocity)",
         "run.dem.normal_law"});
    return;
  }
  if (settings.normal_law == "walton_braun") {
    const double k1 = settings.laws.get<dem::WaltonBraunLaw::Parameters>().loading_stiffness;
    if (!(k1 > 0.0)) {
      findings.refusals.push_back(
          {"run.dem.walton_braun.loading_stiffness",
           "run.dem.normal_law = \"walton_braun\" needs run.dem.walton_braun.loading_stiffness > "
           "0 (N/m: the loading spring k1)",
           "run.dem.normal_law"});
      return;
    }
    // The stiffest branch, k2 = k1 / e^2 with the smallest restitution of the pairs, on the
    // lightest contact (two small grains, m* = m/2): its half period pi sqrt(m*/k2) takes at
    // least 10 steps (the velocity Verlet scheme is stable below 0.64 of it).
    const PairTable& pairs = scene.pairs;
    double e = 1.0;
    for (const PairCoefficients* c : {&pairs.grain_grain, &pairs.grain_intruder, &pairs.grain_wall,
                                      &pairs.intruder_intruder, &pairs.intruder_wall})
      e = std::min(e, c->restitution);
    const double m = 0.5 * disk_mass(scene.grains.material.density,
                                     0.5 * scene.grains.small_diameter, scene.grains.height);
    const double half_period = std::numbers::pi * std::sqrt(m * e * e / k1);
    if (settings.dt > 0.1 * half_period)
      findings.refusals.push_back(
          {"run.dem.dt",
           "run.dem.dt = " + format_plain(settings.dt) +
               " s is above a tenth of the stiffest walton_braun contact's half period " +
               format_short(half_period) + " s (k1 / e^2 = " + format_short(k1 / (e * e)) +
               " N/m on two small grains); lower it or the loading stiffness",
           "run.dem.walton_braun.loading_stiffness"});
    return;
  }
  const double dt = settings.dt;
  const double rayleigh = scene_rayleigh_time(scene);
  const auto share = [&](double fraction) {
    return format_short(100.0 * fraction) + "% of the Rayleigh time " + format_short(rayleigh) +
           " s";
  };
  if (dt > kStepLimitFraction * rayleigh) {
    findings.refusals.push_back(
        {"run.dem.dt",
         "run.dem.dt = " + format_plain(dt) + " s is above " + share(kStepLimitFraction) +
             " (limit " + format_short(kStepLimitFraction * rayleigh) +
             " s; the paper used under " + format_short(100.0 * kStepAdviceFraction) + "%)"});
  } else if (dt > kStepAdviceFraction * rayleigh) {
    findings.warnings.push_back({"run.dem.dt", "run.dem.dt = " + format_plain(dt) + " s is above " +
                                                   share(kStepAdviceFraction) +
                                                   "; contacts may be poorly resolved"});
  }
}

std::span<const std::string_view> dem_normal_law_names() { return dem::normal_law_names(); }

}  // namespace granbox
