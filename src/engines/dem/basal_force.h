#pragma once
// Basal (plate) friction as an explicit force with a true static regime, on top of the shared
// rule of core/basal.h (which says how much the plate can give). Pure functions, SI units.
//
// The force is evaluated with the half-step velocity of velocity Verlet; the same force then
// acts for one full dt (the closing half kick of this step and the opening one of the next).
// "Free" velocity = velocity after that dt without the plate.
//  - static (speed below v'): the plate supplies the force that brings the free velocity to
//    zero within dt (cancelling the in-plane force and the residual velocity), capped at
//    mu_s m g; capped or not, it opposes the free velocity, so it never reverses it.
//  - sliding: mu_d m g opposing the velocity, but never more than what stops the velocity's
//    component along itself within dt (no reversal, no energy injected).
// The torque follows the same rule with I, omega and the torque limit mu m g 2r/3. The caller
// picks one regime for both from the slip speed |v| + |omega| r.
// When the static hold stays below its limit (`held`), the velocity after the step is zero by
// construction; the caller sets it to exactly zero rather than adding the rounded sum of the
// forces, so that a disk the plate holds is at rest bit for bit (what the dem engine's sleeping
// relies on, dem_integrator.cpp).
#include <algorithm>
#include <cmath>

#include "core/basal.h"
#include "core/vec2.h"

namespace granbox::dem {

// Basal friction force on a disk, N. velocity: m/s; other_force: every in-plane force but the
// plate's (contacts, thrust), N; mass_per_dt: m / dt, kg/s.
// held (optional): set true when the static regime holds below its limit, false otherwise.
inline Vec2 basal_friction_force(const Vec2& velocity, const Vec2& other_force, double mass_per_dt,
                                 const BasalLimits& limits, bool* held = nullptr) {
  if (held) *held = false;
  if (!limits.sliding) {
    Vec2 hold = -other_force - mass_per_dt * velocity;  // = -(m / dt) * free velocity
    const double magnitude2 = hold.squaredNorm();
    if (magnitude2 > limits.max_force * limits.max_force)
      hold *= limits.max_force / std::sqrt(magnitude2);
    else if (held)
      *held = true;
    return hold;
  }
  const double speed = velocity.norm();
  if (speed == 0.0) return Vec2(0.0, 0.0);
  const Vec2 direction = velocity / speed;
  const double stopping = mass_per_dt * velocity.dot(direction) + other_force.dot(direction);
  return -std::clamp(stopping, 0.0, limits.max_force) * direction;
}

// Basal friction torque on a disk, N m, same rule about the vertical axis. omega: rad/s;
// other_torque: N m; inertia_per_dt: I / dt, kg m^2/s; held as for the force.
inline double basal_friction_torque(double omega, double other_torque, double inertia_per_dt,
                                    const BasalLimits& limits, bool* held = nullptr) {
  const double stopping = other_torque + inertia_per_dt * omega;  // = (I / dt) * free omega
  if (held) *held = !limits.sliding && std::fabs(stopping) <= limits.max_torque;
  if (!limits.sliding) return -std::clamp(stopping, -limits.max_torque, limits.max_torque);
  if (omega == 0.0) return 0.0;
  const double sign = omega > 0.0 ? 1.0 : -1.0;
  return -sign * std::clamp(sign * stopping, 0.0, limits.max_torque);
}

}  // namespace granbox::dem
