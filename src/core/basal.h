#pragma once
// The basal (plate) friction rule shared by both engines. See ARCHITECTURE.md,
// "Basal friction": one rule, one set of parameters (the scene's BasalSpec), read here only.
//
// A disk of mass m lies flat on the plate with normal load N = m g, spread uniformly
// over its face. Below the threshold speed v' the contact is static: the plate holds the
// disk against in-plane forces up to mu_s N (and torques up to mu_s N 2r/3). At or above
// v' it slides: a force mu_d N opposing the velocity of the centre, and a torque
// mu_d N 2r/3 opposing the spin (the torque of a uniform pressure disk spinning in place).
// The regime is chosen by the slip speed |v| + |omega| r (slip_speed below).
#include <cmath>

#include "core/basal_spec.h"

namespace granbox {

struct BasalLimits {
  double max_force = 0.0;   // N
  double max_torque = 0.0;  // N m
  bool sliding = false;     // true: dynamic regime
};

// The speed that selects the regime, m/s: that of the fastest point of the disk's face
// relative to the plate, |v| + |omega| r, from the speed of its centre (each engine computes
// |v| in its own precision). A disk spinning in place slides although its centre is at rest.
inline double slip_speed(double centre_speed, double omega, double radius) {
  return centre_speed + std::fabs(omega) * radius;
}

// Whether a disk of this slip speed slides (the dynamic regime).
inline bool basal_sliding(const BasalSpec& basal, double slip) {
  return slip >= basal.threshold_speed;
}

// The plate's coefficients for a disk of this class.
inline const BasalFriction& basal_coefficients(const BasalSpec& basal, bool intruder) {
  return intruder ? basal.intruder : basal.grain;
}

// The friction a disk (an intruder or a grain, of this mass and radius) can receive from the
// plate in the given regime.
inline BasalLimits basal_limits_in(const BasalSpec& basal, bool intruder, double mass,
                                   double radius, bool sliding) {
  const BasalFriction& c = basal_coefficients(basal, intruder);
  const double mu = sliding ? c.dynamic_coefficient : c.static_coefficient;
  const double normal_load = mass * basal.gravity;
  return {mu * normal_load, mu * normal_load * (2.0 / 3.0) * radius, sliding};
}

// The friction a disk can receive from the plate at this slip speed.
inline BasalLimits basal_limits(const BasalSpec& basal, bool intruder, double mass, double radius,
                                double slip) {
  return basal_limits_in(basal, intruder, mass, radius, basal_sliding(basal, slip));
}

}  // namespace granbox
