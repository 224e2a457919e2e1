#include "app/runaway.h"

#include <cmath>
#include <sstream>

namespace granbox {
namespace {

const char* kind_name(BodyKind k) {
  switch (k) {
    case BodyKind::small_grain:
      return "small grain";
    case BodyKind::large_grain:
      return "large grain";
    case BodyKind::intruder:
      return "intruder";
  }
  return "body";
}

std::string where(const Snapshot& s, const BodyState& b) {
  std::ostringstream o;
  o << kind_name(b.kind) << " " << b.id << " at step " << s.step << " (t = " << s.time << " s)";
  return o.str();
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

constexpr const char* kLikelyCause =
    "; likely cause: the time step is too large for the contact stiffness (compare dt with "
    "the Rayleigh time that 'granbox check' reports) or an unstable driving setting";

}  // namespace

RunawayLimits runaway_limits(const Scene& scene) {
  RunawayLimits limits;
  const Material& m = scene.grains.material;
  limits.max_speed = std::sqrt(m.youngs_modulus / m.density);
  limits.outside_margin = scene.grains.large_diameter;
  return limits;
}

std::optional<std::string> find_runaway(const Snapshot& s, const Scene& scene,
                                        const RunawayLimits& limits) {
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
  for (const ContactRecord& c : s.contacts) {
    if (c.i < 0 || c.i >= static_cast<int>(s.bodies.size())) continue;
    double r = s.bodies[c.i].radius;
    if (!is_wall(c.j) && c.j < static_cast<int>(s.bodies.size()))
      r = std::min(r, s.bodies[c.j].radius);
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
