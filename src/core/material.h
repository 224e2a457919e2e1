#pragma once
// Materials, per-pair contact coefficients and basal (plate) friction parameters.
#include <string>

namespace granbox {

// Elastic and inertial properties of one material.
struct Material {
  std::string name;             // label, e.g. "polyurethane"
  double youngs_modulus = 0.0;  // E, Pa
  double poisson_ratio = 0.0;   // nu, non-dimensional
  double density = 0.0;         // rho, kg/m^3

  bool operator==(const Material&) const = default;  // every field
};

// Coefficients of one kind of disk-disk or disk-wall contact.
struct PairCoefficients {
  double restitution = 0.5;  // normal coefficient of restitution e, non-dimensional
  double friction = 0.5;     // Coulomb (dynamic) friction coefficient mu, non-dimensional

  bool operator==(const PairCoefficients&) const = default;  // every field
};

// Friction of a disk lying flat on the glass plate. Normal load is m g.
struct BasalFriction {
  double static_coefficient = 0.7;   // mu_s, non-dimensional, used below the threshold speed
  double dynamic_coefficient = 0.4;  // mu_d, non-dimensional, used above the threshold speed

  bool operator==(const BasalFriction&) const = default;  // every field
};

// The kinds of contact partners; walls count as one class.
enum class BodyClass { grain, intruder, wall };

}  // namespace granbox
