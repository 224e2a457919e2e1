#pragma once
// Per-slot force of the neighbour loop (law_registry.cpp), generic over the normal law: for a pair
// slot of the contact list, the normal force (law + restitution damping) and the tangential history
// force (Mindlin spring, Coulomb cap), written to the slot. Pairs that do not touch get zero force
// and lose their history.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "engines/dem/contact_laws.h"
#include "engines/dem/contact_list.h"
#include "engines/dem/particles.h"

namespace granbox::dem {

// Constants of one class pair (grain, intruder, wall).
struct PairConstants {
  double youngs = 0.0;       // Y*, Pa
  double shear = 0.0;        // G*, Pa
  double beta = 0.0;         // damping beta from the restitution, non-dimensional
  double friction = 0.0;     // Coulomb mu, non-dimensional
  double restitution = 0.0;  // e, non-dimensional (laws that use it directly)
};

struct KernelContext {
  const Particles* particles = nullptr;
  Box box;
  const PairConstants* table = nullptr;  // table[3 * class_i + class_j]
  double history_dt = 0.0;  // time the tangential spring integrates over (dt; 0 at start), s
  const void* law_parameters = nullptr;  // the law's Parameters, for a law that has them
};

// Whether a normal law declares Parameters, and how many history values per contact it keeps
// (contact_laws.h), and its evaluation in each case.
template <class Law>
concept HasParameters = requires {
  typename Law::Parameters;
};

template <class Law>
constexpr int law_history_size() {
  if constexpr (requires { Law::history_size; })
    return Law::history_size;
  else
    return 0;
}

template <class Law>
[[gnu::always_inline]] inline NormalSpring evaluate_law(const NormalInput& in,
                                                        const void* parameters,
                                                        [[maybe_unused]] double* history) {
  if constexpr (law_history_size<Law>() > 0)
    return Law::evaluate(in, *static_cast<const typename Law::Parameters*>(parameters), history);
  else if constexpr (HasParameters<Law>)
    return Law::evaluate(in, *static_cast<const typename Law::Parameters*>(parameters));
  else
    return Law::evaluate(in);
}

// Relative motion of a contact, j relative to i, in the contact frame.
struct ContactKinematics {
  double nx = 1.0, ny = 0.0;     // unit normal from i to j
  double overlap = 0.0;          // delta, m
  double arm_i = 0.0;            // lever arm r_i - delta/2, m
  double arm_j = 0.0;            // lever arm r_j - delta/2 (walls: unused), m
  double normal_velocity = 0.0;  // u . n, > 0 separating, m/s
  double slip_velocity = 0.0;    // u . t at the contact, rotation included, m/s
};

// Force on j of one touching contact, in the contact frame.
struct ContactForce {
  double normal = 0.0;      // along n, > 0 repulsive, N
  double tangential = 0.0;  // along t = (-n_y, n_x), N
  double spring = 0.0;      // updated tangential history, m
};

// Equal as bits (+0 and -0 differ, as they may downstream).
inline bool same_bits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

template <class Law>
[[gnu::always_inline]] inline ContactForce contact_force(
    const ContactKinematics& k, const PairConstants& c, double reduced_radius, double reduced_mass,
    double height_sum, double spring, double history_dt, const void* law_parameters,
    double* law_history) {
  const double root = std::sqrt(reduced_radius * k.overlap);
  const NormalSpring s = evaluate_law<Law>(
      {c.youngs, c.shear, reduced_radius, k.overlap, root, height_sum, reduced_mass, c.restitution},
      law_parameters, law_history);
  const double fn =
      s.force - damping_coefficient(c.beta, s.damping_stiffness, reduced_mass) * k.normal_velocity;
  const double kt = s.tangential_stiffness;
  const TangentialUpdate t =
      tangential_history(spring, k.slip_velocity, history_dt, kt,
                         damping_coefficient(c.beta, s.tangential_damping_stiffness, reduced_mass),
                         c.friction * std::fabs(fn));
  return {fn, t.force, t.spring};
}

// Raw views of what the neighbour loop reads and writes, taken once per loop (slot_arrays) and
// held in a local: the compiler keeps them in registers. Reached through the vectors instead,
// every store of a steady flag (a byte, which may alias anything) would reload them all.
struct SlotArrays {
  const double *x, *y, *vx, *vy, *omega, *radius;  // the disks (particles.h)
  const int *first, *second, *at_first, *at_second;
  const double* reach;
  const SlotConstants* constants;
  double* spring;
  double* law_state;
  BodyForce* contrib;
  std::uint8_t* steady;
  std::uint8_t* cleared;
};

inline SlotArrays slot_arrays(const Particles& p, ContactList& l) {
  return {p.x.data(),        p.y.data(),         p.vx.data(),      p.vy.data(),
          p.omega.data(),    p.radius.data(),    l.first.data(),   l.second.data(),
          l.at_first.data(), l.at_second.data(), l.reach.data(),   l.constants.data(),
          l.spring.data(),   l.law_state.data(), l.contrib.data(), l.steady.data(),
          l.cleared.data()};
}

template <class Law>
[[gnu::always_inline]] inline void clear_slot(const SlotArrays& a, int k) {
  if (a.cleared[k]) return;  // zero already, bit for bit
  a.cleared[k] = 1;
  a.contrib[a.at_first[k]] = BodyForce{};
  if (a.at_second[k] >= 0) a.contrib[a.at_second[k]] = BodyForce{};
  a.spring[k] = 0.0;
  constexpr int h = law_history_size<Law>();
  for (int v = 0; v < h; ++v) a.law_state[std::size_t(k) * h + v] = 0.0;
}

// Slot k's normal-law history (nullptr for a law without one).
template <class Law>
[[gnu::always_inline]] inline double* law_history_of(const SlotArrays& a, int k) {
  constexpr int h = law_history_size<Law>();
  if constexpr (h > 0)
    return a.law_state + std::size_t(k) * h;
  else
    return nullptr;
}

// Writes the slot's force to its bodies' entries: -F and its torque to first, +F and its
// torque to second (a wall has no entry).
template <bool kWall>
[[gnu::always_inline]] inline void store_slot(const SlotArrays& a, int k,
                                              const ContactKinematics& m, const ContactForce& f) {
  const double fx = f.normal * m.nx - f.tangential * m.ny;
  const double fy = f.normal * m.ny + f.tangential * m.nx;
  a.contrib[a.at_first[k]] = {-fx, -fy, -m.arm_i * f.tangential};
  if constexpr (!kWall) a.contrib[a.at_second[k]] = {fx, fy, -m.arm_j * f.tangential};
  a.spring[k] = f.spring;
  a.cleared[k] = 0;
}

template <class Law>
[[gnu::always_inline]] inline void disk_disk(const KernelContext& ctx, const SlotArrays& a, int k) {
  const SlotConstants& sc = a.constants[k];
  const int i = a.first[k], j = a.second[k];
  const double dx = ctx.box.wrap_dx(a.x[j] - a.x[i]), dy = a.y[j] - a.y[i];
  const double d2 = dx * dx + dy * dy, reach = a.reach[k];
  if (d2 >= reach * reach) return clear_slot<Law>(a, k);
  ContactKinematics m;
  const double d = std::sqrt(d2), inv_d = 1.0 / d;
  m.nx = dx * inv_d, m.ny = dy * inv_d;
  m.overlap = reach - d;
  m.arm_i = a.radius[i] - 0.5 * m.overlap;
  m.arm_j = a.radius[j] - 0.5 * m.overlap;
  const double ux = a.vx[j] - a.vx[i], uy = a.vy[j] - a.vy[i];
  m.normal_velocity = ux * m.nx + uy * m.ny;
  m.slip_velocity = -ux * m.ny + uy * m.nx - a.omega[i] * m.arm_i - a.omega[j] * m.arm_j;
  const ContactForce f = contact_force<Law>(
      m, ctx.table[sc.pair_class], sc.reduced_radius, sc.reduced_mass, sc.height_sum, a.spring[k],
      ctx.history_dt, ctx.law_parameters, law_history_of<Law>(a, k));
  store_slot<false>(a, k, m, f);
}

// A wall is a fixed plane: R* = r_i, m* = m_i, H = 2 h_i (mirror-image disk).
template <class Law>
[[gnu::always_inline]] inline void disk_wall(const KernelContext& ctx, const SlotArrays& a, int k) {
  const SlotConstants& sc = a.constants[k];
  const int i = a.first[k];
  const double reach = a.reach[k];
  double gap;
  ContactKinematics m;
  wall_geometry(a.second[k], ctx.box, a.x[i], a.y[i], gap, m.nx, m.ny);
  if (gap >= reach) return clear_slot<Law>(a, k);
  m.overlap = reach - gap;
  m.arm_i = a.radius[i] - 0.5 * m.overlap;
  const double ux = -a.vx[i], uy = -a.vy[i];
  m.normal_velocity = ux * m.nx + uy * m.ny;
  m.slip_velocity = -ux * m.ny + uy * m.nx - a.omega[i] * m.arm_i;
  const ContactForce f = contact_force<Law>(
      m, ctx.table[sc.pair_class], sc.reduced_radius, sc.reduced_mass, sc.height_sum, a.spring[k],
      ctx.history_dt, ctx.law_parameters, law_history_of<Law>(a, k));
  store_slot<true>(a, k, m, f);
}

}  // namespace granbox::dem
