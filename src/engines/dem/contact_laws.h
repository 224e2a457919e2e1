#pragma once
// Contact laws of the dem engine as small pure functions and value types (SI units).
// Normal laws are value types with evaluate(); they are listed once in law_registry.cpp. A law
// with parameters of its own declares them as `Parameters` (scene keys run.dem.<law>.*, whose
// rows are in dem_settings.cpp) and takes them as evaluate's second argument.
// Damping (restitution based) and tangential history are the LIGGGHTS hertz/history forms
// (Di Renzo & Di Maio 2005). See docs/dem-engine.md for the formulas and choices.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/material.h"

namespace granbox::dem {

// Effective moduli of a contact between two materials.
struct EffectiveModuli {
  double youngs = 0.0;  // Y*, Pa
  double shear = 0.0;   // G*, Pa
};

inline EffectiveModuli effective_moduli(const Material& a, const Material& b) {
  const double y = 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                          (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  const double g =
      1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
             2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
  return {y, g};
}

// beta = ln e / sqrt(ln^2 e + pi^2), non-dimensional, in [-1, 0]; e <= 0 gives -1.
inline double damping_beta(double restitution) {
  if (restitution <= 0.0) return -1.0;
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

// gamma = -2 sqrt(5/6) beta sqrt(S m*), kg/s, for a contact of tangent stiffness S (N/m) and
// reduced mass m* (kg).
inline double damping_coefficient(double beta, double stiffness, double reduced_mass) {
  return -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(stiffness * reduced_mass);
}

// What a normal law gives for one overlap. As in LIGGGHTS' normal models (and the DESIgn
// toolbox's), the law also fixes the stiffness of the Mindlin spring that goes with it; both
// laws here follow S_n = 1.5 k_n and k_t = 6 (G*/Y*) k_n with k_n = F / delta.
struct NormalSpring {
  double force = 0.0;                 // elastic repulsion k_n delta, N
  double damping_stiffness = 0.0;     // S_n in gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), N/m
  double tangential_stiffness = 0.0;  // k_t of the tangential spring, N/m
  // S_t in gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*), N/m (the Hertz laws: S_t = k_t).
  double tangential_damping_stiffness = 0.0;
};

// Inputs of a normal law for one contact.
struct NormalInput {
  double youngs = 0.0;          // Y*, Pa
  double shear = 0.0;           // G*, Pa
  double reduced_radius = 0.0;  // R*, m
  double overlap = 0.0;         // delta > 0, m
  double root = 0.0;            // sqrt(R* delta), m (computed once by the caller)
  double height_sum = 0.0;      // H = h_i + h_j, m (thickness-aware laws)
  double reduced_mass = 0.0;    // m*, kg (laws whose stiffness depends on the mass)
  double restitution = 0.0;     // e of the pair (laws that use it directly)
};

// Mindlin tangential stiffness of LIGGGHTS "tangential history": k_t = S_t = 8 G* sqrt(R* delta).
inline double tangential_stiffness(double shear_modulus, double root) {
  return 8.0 * shear_modulus * root;
}

// LIGGGHTS "model hertz": k_n = 4/3 Y* sqrt(R* delta), S_n = 2 Y* sqrt(R* delta) (= dF/d(delta)),
// k_t = 8 G* sqrt(R* delta).
struct HertzLaw {
  static NormalSpring evaluate(const NormalInput& in) {
    const double kt = tangential_stiffness(in.shear, in.root);
    return {(4.0 / 3.0) * in.youngs * in.root * in.overlap, 2.0 * in.youngs * in.root, kt, kt};
  }
};

// DESIgn toolbox disk law (LIGGGHTS "model hertz/disk" of A. Herman's sea-ice toolbox,
// USER-SEAICE/normal_model_hertz_disk.h): k_n = pi Y* H f(x), x = delta R* / (2 H^2),
// f(x) = (0.9117 x^2 + 0.2722 x + 0.003324) / (x^2 + 1.524 x + 0.03159), F = k_n delta. As
// there, the damping takes the secant k_n the way the Hertz law does, gamma_n = -beta
// sqrt(5 k_n m*) (S_n = 1.5 k_n, not dF/d(delta)), and k_t = 6 (G*/Y*) k_n.
struct HertzDiskLaw {
  static NormalSpring evaluate(const NormalInput& in) {
    const double h = in.height_sum;
    const double x = in.overlap * in.reduced_radius / (2.0 * h * h);
    const double f = ((0.9117 * x + 0.2722) * x + 0.003324) / ((x + 1.524) * x + 0.03159);
    const double kn = std::numbers::pi * in.youngs * h * f;
    const double kt = 6.0 * (in.shear / in.youngs) * kn;
    return {kn * in.overlap, 1.5 * kn, kt, kt};
  }
};

// LIGGGHTS "model hooke" (normal_model_hooke.h) with its "tangential history": a linear spring
// whose constant is the Hertz secant at the overlap of a head-on impact at the characteristic
// velocity V: k_n = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5), F = k_n delta,
// gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2)) = -2 beta sqrt(k_n m*), k_t = k_n and
// gamma_t = gamma_n. Here as S_n = S_t = 6/5 k_n in gamma = -2 sqrt(5/6) beta sqrt(S m*). A
// linear dashpot of damping ratio |beta| restitutes exactly e (no force limit, as LIGGGHTS).
struct HookeLaw {
  struct Parameters {
    // V, m/s (LIGGGHTS' characteristicVelocity); required with this law, 0: not given.
    double characteristic_velocity = 0.0;
    bool operator==(const Parameters&) const = default;
  };
  static NormalSpring evaluate(const NormalInput& in, const Parameters& p) {
    const double root_r = std::sqrt(in.reduced_radius);
    const double v = p.characteristic_velocity;
    const double kn = (16.0 / 15.0) * root_r * in.youngs *
                      std::pow(15.0 * in.reduced_mass * v * v / (16.0 * root_r * in.youngs), 0.2);
    return {kn * in.overlap, 1.2 * kn, kn, 1.2 * kn};
  }
};

// Walton & Braun's linear hysteretic law (J. Rheol. 30, 949, 1986; the hysteretic core of
// LIGGGHTS' hooke/hysteresis without its adhesion): loading along k1 up to the largest overlap
// delta_max the contact reached, unloading (and reloading below delta_max) along the stiffer
// k2 = k1 / e^2 from the pair's restitution e, F = k2 (delta - delta_0) >= 0 with delta_0 =
// delta_max (1 - k1/k2). No viscous normal damping: the hysteresis alone dissipates, and a
// head-on impact restitutes e = sqrt(k1/k2) exactly. Tangential as hooke: k_t = k1,
// gamma_t = -2 beta sqrt(k1 m*). History: delta_max, one value per contact.
struct WaltonBraunLaw {
  struct Parameters {
    double loading_stiffness = 0.0;  // k1, N/m; required with this law, 0: not given
    bool operator==(const Parameters&) const = default;
  };
  static constexpr int history_size = 1;  // history[0] = delta_max, m
  static NormalSpring evaluate(const NormalInput& in, const Parameters& p, double* history) {
    const double k1 = p.loading_stiffness;
    double& largest = history[0];
    double force;
    if (in.overlap >= largest) {
      largest = in.overlap;
      force = k1 * in.overlap;
    } else {
      const double k2 = k1 / (in.restitution * in.restitution);
      force = std::max(0.0, k2 * (in.overlap - largest * (1.0 - k1 / k2)));
    }
    return {force, 0.0, k1, 1.2 * k1};
  }
};

// Result of one tangential-history update.
struct TangentialUpdate {
  double force = 0.0;   // tangential force on body j along t, N
  double spring = 0.0;  // updated tangential spring (history) s, m
};

// Spring s accumulates the slip velocity u_t (of j relative to i at the contact, along t);
// force = -(k_t s + gamma_t u_t). If |k_t s| exceeds the Coulomb limit mu |F_n|, s is rescaled
// so that |k_t s| = mu |F_n| and the force is the spring alone (no damping), as LIGGGHTS.
inline TangentialUpdate tangential_history(double spring, double slip_velocity, double dt,
                                           double stiffness, double damping, double coulomb_limit) {
  const double s = spring + slip_velocity * dt;
  const double elastic = stiffness * std::fabs(s);
  if (elastic > coulomb_limit) {
    const double scaled = s * (coulomb_limit / elastic);
    return {-stiffness * scaled, scaled};
  }
  return {-(stiffness * s + damping * slip_velocity), s};
}

}  // namespace granbox::dem
