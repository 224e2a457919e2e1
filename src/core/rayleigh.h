#pragma once
// Rayleigh time: the time a Rayleigh surface wave takes to cross a particle. Explicit DEM
// steps are chosen as a small fraction of it (the paper: dt under 10% of T_R).
//   T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu))
#include <algorithm>
#include <cmath>

#include "core/material.h"
#include "core/scene.h"

namespace granbox {

// The explicit-step rule, written once: a step above kStepLimitFraction of the Rayleigh time
// is refused, one above kStepAdviceFraction is warned about (the paper used under 10%).
inline constexpr double kStepLimitFraction = 0.2;   // non-dimensional
inline constexpr double kStepAdviceFraction = 0.1;  // non-dimensional

// Rayleigh time of a particle of radius r (m) made of material m, s.
inline double rayleigh_time(const Material& m, double radius) {
  const double pi = 3.14159265358979323846;
  const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return pi * radius * std::sqrt(m.density / shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
}

// The smallest Rayleigh time of the scene's bodies (small grains and intruders), s.
inline double scene_rayleigh_time(const Scene& scene) {
  const double grain = rayleigh_time(scene.grains.material, 0.5 * scene.grains.small_diameter);
  const double intruder = rayleigh_time(scene.intruders.material, 0.5 * scene.intruders.diameter);
  return std::min(grain, intruder);
}

}  // namespace granbox
