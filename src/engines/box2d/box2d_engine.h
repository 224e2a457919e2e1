#pragma once
// The rapid-prototyping engine: Box2D 2.4 rigid contacts + basal friction + driving.
// Choices and limitations: docs/box2d-engine.md.
#include <cstdint>
#include <memory>

#include "engines/engine.h"

namespace granbox {

// How close the run came to Box2D's per-step motion caps (b2_maxTranslation = 2 mm and
// b2_maxRotation = pi/2 per step in this build). Box2D silently scales a body's velocity
// down when it would move farther in one step; the engine counts the steps in which any body
// came within half of a cap, and warns once on stderr, so that the cap never shapes the
// dynamics unnoticed.
struct Box2dCapCounters {
  std::int64_t near_cap_steps = 0;      // steps with some body at >= 50% of a cap
  double max_translation_fraction = 0;  // largest |v| dt / b2_maxTranslation seen, non-dim.
  double max_rotation_fraction = 0;     // largest |omega| dt / b2_maxRotation seen, non-dim.
  std::int64_t substepped_steps = 0;    // steps split into more than one Box2D step
  std::int64_t substeps = 0;            // Box2D steps taken in all
  int max_substeps_used = 0;            // largest split of one step
  std::int64_t substep_cap_steps = 0;   // steps where run.box2d.max_substeps bound the split
};

// Freezing (docs/box2d-engine.md, Freezing): grains turned static while the plate holds them.
struct Box2dFreezeCounters {
  std::int64_t freezes = 0;            // grains frozen so far
  std::int64_t thaws_by_load = 0;      // thawed because contacts loaded them near the hold
  std::int64_t thaws_by_approach = 0;  // thawed because a body with enough momentum came near
  std::int64_t most_frozen = 0;        // largest number frozen at once (int64: no padding)
};

// Wall-clock time Box2D spent in each phase, summed over all steps so far (b2Profile), ms.
struct Box2dProfile {
  double step = 0;            // whole b2World::Step, ms
  double collide = 0;         // narrow phase (contact manifolds), ms
  double solve = 0;           // island building + solver + broad-phase sync, ms
  double solve_init = 0;      // solver set-up and warm starting, ms
  double solve_velocity = 0;  // velocity iterations (contacts + friction joints), ms
  double solve_position = 0;  // position iterations, ms
  double broadphase = 0;      // broad-phase update and new pairs, ms
};

// Size of the problem Box2D solves at this instant.
struct Box2dWorldStats {
  int contacts = 0;           // Box2D contacts (fattened bounding boxes overlap)
  int touching_contacts = 0;  // of which touching (solved)
  int awake_bodies = 0;       // disks not asleep and not frozen (the ones solved)
  int frozen_bodies = 0;      // disks frozen (static, held by the plate)
  int awake_static = 0;       // awake grains in the basal static regime (slip speed < v')
  int awake_held = 0;         // of which at rest and far from the plate's hold (freezable)
};

// The box2d engine as its tests, benchmarks and set-up code see it: the Engine interface plus
// Box2D's own diagnostics and two hooks. Box2dEngineImpl (box2d_engine_impl.h) implements it.
class Box2dEngine : public Engine {
 public:
  virtual Box2dCapCounters cap_counters() const = 0;
  virtual Box2dProfile profile() const = 0;
  virtual Box2dWorldStats world_stats() const = 0;
  // Sets a body's velocity (m/s) and angular velocity (rad/s) now, e.g. to launch a grain.
  virtual void set_velocity(int body, const Vec2& velocity, double omega) = 0;
  // An in-plane force (N) applied at the body's centre at every following step.
  virtual void set_external_force(int body, const Vec2& force) = 0;
};

// Throws InputError for a scene the engine cannot run (periodic cell) and
// std::invalid_argument for a packing that does not match the scene.
std::unique_ptr<Box2dEngine> make_box2d_with_diagnostics(const Scene& scene,
                                                         const Packing& packing);

// The registry's entry point (same engine, as the generic interface).
std::unique_ptr<Engine> make_box2d_engine(const Scene& scene, const Packing& packing);

}  // namespace granbox
