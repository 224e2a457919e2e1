#include "run/runaway.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace granbox {
namespace {

std::string where(const Snapshot& s, const BodyState& b) {
  std::ostringstream o;
  o << kind_name(b.kind) << " " << b.id << " at step " << s.step << " (t = " << s.time << " s)";
  return o.str();
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

constexpr const char* kLikelyCause =
    "; likely cause: the time step is too large for the contact stiffness (compare dt with "
    "the Rayleigh time that 'granbox check' reports) or an unstable driving setting";

// The smaller radius of the pair (the body's own against a wall); 0 for a bad index.
double pair_radius(const Snapshot& s, const ContactRecord& c) {
  if (c.i < 0 || c.i >= static_cast<int>(s.bodies.size())) return 0.0;
  double r = s.bodies[c.i].radius;
  if (!is_wall(c.j) && c.j < static_cast<int>(s.bodies.size()))
    r = std::min(r, s.bodies[c.j].radius);
  return r;
}

}  // namespace

double max_overlap_ratio(const Snapshot& s) {
  double worst = 0.0;
  for (const ContactRecord& c : s.contacts) {
    const double r = pair_radius(s, c);
    if (r > 0) worst = std::max(worst, c.overlap / r);
  }
  return worst;
}

RunawayLimits runaway_limits(const Scene& scene) {
  RunawayLimits limits;
  const Material& m = scene.grains.material;
  limits.max_speed = std::sqrt(m.youngs_modulus / m.density);
  limits.outside_margin = scene.grains.large_diameter;
  // One large grain at 1 m/s: a run given no energy at all may still move that much.
  const double large_mass =
      disk_mass(m.density, 0.5 * scene.grains.large_diameter, scene.grains.height);
  limits.energy_floor = 0.5 * large_mass * 1.0 * 1.0;
  return limits;
}

double kinetic_energy(const Snapshot& s) {
  double e = 0.0;
  for (const BodyState& b : s.bodies)
    e += 0.5 * b.mass * b.velocity.squaredNorm() + 0.5 * b.inertia * b.omega * b.omega;
  return e;
}

double elastic_energy_bound(const Snapshot& s) {
  double e = 0.0;
  for (const ContactRecord& c : s.contacts) e += c.normal_force * std::max(c.overlap, 0.0);
  return e;
}

void EnergyLedger::add_drive_power(const std::vector<BodyState>& intruders, double dt) {
  for (const BodyState& b : intruders)
    drive_work += std::max(0.0, b.drive_force.dot(b.velocity)) * dt;
}

bool within_runaway_limits(const KinematicCheck& k, const Scene& scene, const RunawayLimits& limits,
                           const EnergyLedger& energy) {
  const double m = limits.outside_margin;
  const bool outside_x =
      !scene.cell.periodic_x && (k.min_x < -m || k.max_x > scene.cell.length_x + m);
  const bool outside = outside_x || k.min_y < -m || k.max_y > scene.cell.length_y + m;
  const double allowed = limits.energy_factor * (energy.supplied() + limits.energy_floor);
  return k.finite && !(k.max_speed > limits.max_speed) && !outside && k.kinetic_energy <= allowed;
}

std::optional<std::string> find_runaway(const Snapshot& s, const Scene& scene,
                                        const RunawayLimits& limits, const EnergyLedger* energy) {
  const double lx = scene.cell.length_x, ly = scene.cell.length_y;
  for (const BodyState& b : s.bodies) {
    if (!finite(b.position) || !finite(b.velocity) || !std::isfinite(b.omega) ||
        !finite(b.contact_force) || !finite(b.basal_force))
      return "non-finite state (NaN or inf) of " + where(s, b) + kLikelyCause;
    const double speed = b.velocity.norm();
    if (speed > limits.max_speed) {
      std::ostringstream o;
      o << "speed " << speed << " m/s of " << where(s, b) << " exceeds the elastic wave speed "
        << limits.max_speed << " m/s of the grain material" << kLikelyCause;
      return o.str();
    }
    const double m = limits.outside_margin;
    const bool outside_x =
        !scene.cell.periodic_x && (b.position.x() < -m || b.position.x() > lx + m);
    if (outside_x || b.position.y() < -m || b.position.y() > ly + m) {
      std::ostringstream o;
      o << where(s, b) << " left the cell: centre (" << b.position.x() << ", " << b.position.y()
        << ") m" << kLikelyCause;
      return o.str();
    }
  }
  if (energy) {
    const double kinetic = kinetic_energy(s);
    const double allowed = limits.energy_factor * (energy->supplied() + limits.energy_floor);
    if (!(kinetic <= allowed)) {
      std::ostringstream o;
      o << "kinetic energy " << kinetic << " J at step " << s.step << " (t = " << s.time
        << " s) exceeds " << limits.energy_factor << " x the energy the run was given ("
        << energy->supplied() << " J: initial kinetic and elastic energy plus the driving's work"
        << ", floor " << limits.energy_floor << " J): energy created by the integration"
        << kLikelyCause;
      return o.str();
    }
  }
  for (const ContactRecord& c : s.contacts) {
    const double r = pair_radius(s, c);
    if (r <= 0) continue;
    if (c.overlap > limits.max_overlap_ratio * r) {
      std::ostringstream o;
      o << "overlap " << c.overlap << " m between body " << c.i << " and "
        << (is_wall(c.j) ? "wall " : "body ") << c.j << " exceeds "
        << limits.max_overlap_ratio * 100 << "% of the smaller radius at step " << s.step
        << kLikelyCause;
      return o.str();
    }
  }
  return std::nullopt;
}

}  // namespace granbox
