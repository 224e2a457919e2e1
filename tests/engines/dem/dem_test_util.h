#pragma once
// Helpers of the dem engine tests: small scenes and packings built in code, and an
// independent reference for the damped Hertz collision (RK4 on the contact ODE).
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "core/packing.h"
#include "core/scene.h"
#include "engines/dem/dem_engine.h"
#include "engines/dem/dem_settings.h"

namespace granbox::dem_test {

// A scene with no plate friction (gravity 0) in a cell of the given size.
inline Scene free_scene(double lx, double ly, double dt) {
  Scene s;
  s.cell = {lx, ly, false};
  s.basal.gravity = 0.0;
  s.run.engine = "dem";
  dem_settings(s.run).dt = dt;
  s.driving.mode = DrivingMode::thrust;
  s.driving.thrust = 0.0;
  return s;
}

inline Packing packing_of(const Scene& s, std::vector<Disk> disks, int intruders = 0) {
  Packing p;
  p.length_x = s.cell.length_x;
  p.length_y = s.cell.length_y;
  p.periodic_x = s.cell.periodic_x;
  p.intruder_count = intruders;
  p.disks = std::move(disks);
  return p;
}

inline Disk grain(double x, double y, double radius = 0.002) {
  return {Vec2(x, y), radius, radius > 0.00225 ? BodyKind::large_grain : BodyKind::small_grain};
}
inline Disk intruder(double x, double y, double radius = 0.008) {
  return {Vec2(x, y), radius, BodyKind::intruder};
}

// Effective Young's modulus Y*, Pa (independent restatement of the formula).
inline double reduced_youngs(const Material& a, const Material& b) {
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

struct Measured {
  double restitution = 0;  // separation / approach normal speed
  double duration = 0;     // s
};

// Steps until a contact has been made and lost: the separating normal speed `normal_speed`
// over `approach`, and the contact duration.
template <class NormalSpeed>
Measured measure_contact(Engine& engine, double approach, NormalSpeed normal_speed) {
  Snapshot s;
  bool started = false;
  double begin = 0;
  for (int n = 0; n < 1000000; ++n) {
    engine.step();
    engine.snapshot(s, true);
    const bool touching = !s.contacts.empty();
    if (touching && !started) started = true, begin = s.time - 0.5 * engine.dt();
    if (started && !touching)
      return {normal_speed(s) / approach, s.time - 0.5 * engine.dt() - begin};
  }
  ADD_FAILURE() << "no complete contact";
  return {};
}

// Outcome of a head-on Hertz collision with restitution-based damping.
struct CollisionOutcome {
  double restitution = 0;  // rebound / approach normal speed
  double duration = 0;     // contact time, s
  double peak_force = 0;   // N
};

// RK4 on m* d''(t) = -(4/3) Y* sqrt(R*) d^{3/2} - gamma(d) d', gamma = 2 sqrt(5/6) |beta|
// sqrt(2 Y* sqrt(R* d) m*), d(0) = 0, d'(0) = approach speed. Written apart from the engine.
inline CollisionOutcome reference_collision(double youngs, double radius, double mass, double speed,
                                            double restitution) {
  const double l = std::log(restitution);
  const double beta =
      restitution >= 1 ? 0 : -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  auto force = [&](double d, double rate) {
    if (d <= 0) return 0.0;
    const double damping =
        2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2 * youngs * std::sqrt(radius * d) * mass);
    return 4.0 / 3.0 * youngs * std::sqrt(radius) * std::pow(d, 1.5) + damping * rate;
  };
  const double tc = 2.8683 * std::pow(mass * mass / (radius * youngs * youngs * speed), 0.2);
  const double h = tc / 200000;
  double d = 0, rate = speed, t = 0, peak = 0;
  while (true) {
    auto acc = [&](double dd, double rr) { return -force(dd, rr) / mass; };
    const double k1d = rate, k1r = acc(d, rate);
    const double k2d = rate + h / 2 * k1r, k2r = acc(d + h / 2 * k1d, rate + h / 2 * k1r);
    const double k3d = rate + h / 2 * k2r, k3r = acc(d + h / 2 * k2d, rate + h / 2 * k2r);
    const double k4d = rate + h * k3r, k4r = acc(d + h * k3d, rate + h * k3r);
    const double d_next = d + h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    const double r_next = rate + h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    if (d_next <= 0) {  // interpolate the crossing
      t += h * d / (d - d_next);
      rate = r_next;
      break;
    }
    d = d_next, rate = r_next, t += h;
    peak = std::max(peak, force(d, rate));
  }
  return {-rate / speed, t, peak};
}

// Hertz theory without damping: duration 2.8683 (m*^2 / (R* Y*^2 v))^{1/5} and peak force
// (4/3) Y* sqrt(R*) d_max^{3/2}, d_max = (15 m* v^2 / (16 Y* sqrt(R*)))^{2/5}.
inline CollisionOutcome hertz_elastic(double youngs, double radius, double mass, double speed) {
  const double dmax = std::pow(15 * mass * speed * speed / (16 * youngs * std::sqrt(radius)), 0.4);
  return {1.0, 2.8683 * std::pow(mass * mass / (radius * youngs * youngs * speed), 0.2),
          4.0 / 3.0 * youngs * std::sqrt(radius) * std::pow(dmax, 1.5)};
}

// A jittered bidisperse triangular lattice of grains (about equal areas of 4 and 5 mm) in an
// lx x ly cell, with optional intruders first; overlaps where two large grains meet.
inline Packing lattice_packing(const Scene& s, double spacing, std::uint64_t seed,
                               const std::vector<Vec2>& intruders = {}) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Disk> disks;
  for (const Vec2& c : intruders)
    disks.push_back(intruder(c.x(), c.y(), 0.5 * s.intruders.diameter));
  const double row = spacing * std::sqrt(3.0) / 2;
  for (int j = 0; (j + 1) * row < s.cell.length_y; ++j)
    for (int i = 0; (i + 1) * spacing < s.cell.length_x; ++i) {
      const Vec2 c((i + 0.5 + 0.5 * (j % 2)) * spacing + 0.1e-3 * (u(rng) - 0.5),
                   (j + 0.5) * row + 0.5 * spacing + 0.1e-3 * (u(rng) - 0.5));
      if (c.x() > s.cell.length_x - spacing / 2 || c.y() > s.cell.length_y - spacing / 2) continue;
      bool clear = true;
      for (const Vec2& k : intruders)
        clear = clear && (c - k).norm() > 0.5 * s.intruders.diameter + spacing / 2;
      if (!clear) continue;
      const bool large = u(rng) < 0.39;  // N_large / N_small ~ 0.64
      disks.push_back(grain(c.x(), c.y(), large ? 0.0025 : 0.002));
    }
  return packing_of(s, std::move(disks), static_cast<int>(intruders.size()));
}

}  // namespace granbox::dem_test
