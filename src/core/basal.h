#pragma once
// The basal (plate) friction rule shared by both engines. See ARCHITECTURE.md,
// "Basal friction": one rule, one set of parameters.
//
// A disk of mass m lies flat on the plate with normal load N = m g, spread uniformly
// over its face. Below the threshold speed v' the contact is static: the plate holds the
// disk against in-plane forces up to mu_s N (and torques up to mu_s N 2r/3). At or above
// v' it slides: a force mu_d N opposing the velocity of the centre, and a torque
// mu_d N 2r/3 opposing the spin (the torque of a uniform pressure disk spinning in place).
#include "core/material.h"

namespace granbox {

struct BasalLimits {
  double max_force = 0.0;   // N
  double max_torque = 0.0;  // N m
  bool sliding = false;     // true: dynamic regime
};

// The friction a disk can receive from the plate in the given regime.
inline BasalLimits basal_limits_in(const BasalFriction& coefficients, double mass, double radius,
                                   double gravity, bool sliding) {
  const double mu = sliding ? coefficients.dynamic_coefficient : coefficients.static_coefficient;
  const double normal_load = mass * gravity;
  return {mu * normal_load, mu * normal_load * (2.0 / 3.0) * radius, sliding};
}

// The friction a disk can receive from the plate in its current state.
inline BasalLimits basal_limits(const BasalFriction& coefficients, double mass, double radius,
                                double gravity, double speed, double threshold_speed) {
  return basal_limits_in(coefficients, mass, radius, gravity, speed >= threshold_speed);
}

}  // namespace granbox
