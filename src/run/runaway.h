#pragma once
// Runaway detection: a state no physical run of this system reaches (docs/box2d-engine.md and
// docs/dem-engine.md, "Runaway detection", give the rule and why). The run stops with a message
// naming the body, the step and the likely cause.
//
// What is checked, and how often (RunLoop):
// - every `check_every` steps, on the bodies (cheap): NaN/inf, a centre outside the cell, a
//   speed above the grains' elastic wave speed, and the energy balance: the kinetic energy may
//   not exceed `energy_factor` times what the run has been given (initial kinetic + elastic
//   energy plus the positive work of the driving so far). A true blow-up (dt above the
//   stability limit, an absurd thrust that tunnels through grains) creates energy from nothing
//   and grows exponentially; physics, however violent, stays inside the balance.
// - at every sample, on the contacts: overlap above `max_overlap_ratio` of the smaller radius,
//   where a disk pair stops being two disks (the contact normal and every contact law lose
//   their meaning). Physical overlaps stay far below it: Hertz gives about 12 % of a grain
//   radius for a 16 mm steel intruder hitting a grain at 2 m/s, ~10 % for a grain pressed by
//   the 0.8 N thrust; rigid (box2d) penetration is bounded by the engine's sub-steps.
#include <optional>
#include <string>
#include <vector>

#include "core/scene.h"
#include "core/snapshot.h"
#include "engines/engine.h"

namespace granbox {

struct RunawayLimits {
  double max_speed = 0.0;          // m/s: the grain material's elastic wave speed sqrt(E/rho)
  double max_overlap_ratio = 0.5;  // overlap / smaller radius of the pair, non-dimensional
  double outside_margin = 0.0;     // how far a centre may leave the cell, m (one grain diameter)
  double energy_factor = 2.0;      // kinetic energy / energy supplied allowed, non-dimensional
  double energy_floor = 0.0;       // J: added to the supplied energy (a run at rest has none)
};

RunawayLimits runaway_limits(const Scene& scene);

// Kinetic energy of every body, translation and rotation, J.
double kinetic_energy(const Snapshot& snapshot);
// Largest overlap / smaller radius of the pair over the snapshot's contacts, non-dimensional.
double max_overlap_ratio(const Snapshot& snapshot);
// Upper bound of the elastic energy stored in the contacts, sum of F_n * overlap, J
// (Hertz stores 2/5 of it, a linear spring 1/2).
double elastic_energy_bound(const Snapshot& snapshot);

// What the run has been given so far, for the energy balance. Carried by checkpoints.
struct EnergyLedger {
  double initial = 0.0;     // kinetic + elastic bound at the start, J
  double drive_work = 0.0;  // sum over steps of max(0, F_drive . v) dt over the intruders, J
  void add_drive_power(const std::vector<BodyState>& intruders, double dt);
  double supplied() const { return initial + drive_work; }
};

// The first problem found, or nothing. Contacts are checked when the snapshot has them; the
// energy balance when a ledger is given.
// What find_runaway checks on a snapshot without contacts, on an engine's own figures
// (Engine::kinematic_check): true when none of the limits is crossed.
bool within_runaway_limits(const KinematicCheck& k, const Scene& scene, const RunawayLimits& limits,
                           const EnergyLedger& energy);

std::optional<std::string> find_runaway(const Snapshot& snapshot, const Scene& scene,
                                        const RunawayLimits& limits,
                                        const EnergyLedger* energy = nullptr);

}  // namespace granbox
