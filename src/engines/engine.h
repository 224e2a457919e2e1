#pragma once
// The engine interface. An engine owns the dynamics of one run; everything downstream sees
// only Snapshot / BodyState / ContactRecord. make_engine picks an engine by name from the
// registry (engines/registry.h).
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/packing.h"
#include "core/scene.h"
#include "core/snapshot.h"

namespace granbox {

// What the frequent runaway check needs of every body (run/runaway.h), gathered by the engine
// from its own arrays without building a Snapshot: the same quantities find_runaway computes
// from kinematics(), the kinetic energy summed in body-id order as kinetic_energy() does.
struct KinematicCheck {
  bool finite = true;    // every position, velocity, spin and force is finite
  double max_speed = 0;  // largest |v|, m/s
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;  // bounds of the centres, m
  double kinetic_energy = 0;                          // J
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string_view name() const = 0;
  virtual double dt() const = 0;           // time step, s
  virtual double time() const = 0;         // simulated time, s
  virtual std::int64_t steps() const = 0;  // steps taken
  virtual void step() = 0;                 // advance by dt()
  // The whole state. Contacts (every touching pair, with forces) only if with_contacts.
  virtual void snapshot(Snapshot& out, bool with_contacts) const = 0;
  // Positions, velocities, masses and radii of every body, without contacts; the forces may
  // be left at zero. For checks that run every few steps (runaway detection). Default: the
  // full snapshot without contacts.
  virtual void kinematics(Snapshot& out) const { snapshot(out, false); }
  // The runaway check's figures (KinematicCheck) without a snapshot; false if the engine has
  // no such shortcut (the run loop then checks kinematics()).
  virtual bool kinematic_check(KinematicCheck& /*out*/) const { return false; }
  // The intruders only (bodies[0..intruder_count)); cheap enough to call every step.
  virtual void intruders(std::vector<BodyState>& out) const = 0;

  // Checkpoints: the whole dynamic state (positions, velocities, contact history, time,
  // step count, ...) as bytes, and its restoration into an engine built from the same scene
  // and packing. What a restored run guarantees is the engine's to state (docs). Engines
  // without support keep these defaults, which throw std::runtime_error.
  virtual bool supports_checkpoints() const { return false; }
  virtual std::string save_state() const {
    throw std::runtime_error("the " + std::string(name()) + " engine cannot write checkpoints");
  }
  virtual void restore_state(const std::string& /*bytes*/) {
    throw std::runtime_error("the " + std::string(name()) + " engine cannot resume checkpoints");
  }

  // Engine-specific counters for summary.json["engine_diagnostics"] (name, value), e.g. how
  // often box2d split a step. Default: none.
  virtual std::vector<std::pair<std::string, double>> diagnostics() const { return {}; }
  // What the engine's own bookkeeping counts at this instant (name with its unit, value), one
  // row of RUN_DIR/engine.csv per sample, e.g. how many grains dem skips as held at rest. The
  // names are the same at every call. Default: none (no engine.csv).
  virtual std::vector<std::pair<std::string, double>> census() const { return {}; }
};

// Builds the engine named scene.run.engine on the given packing (its registry row's factory).
// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Engine> make_engine(const Scene& scene, const Packing& packing);

}  // namespace granbox
