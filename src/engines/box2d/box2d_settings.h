#pragma once
// The box2d engine's settings (scene keys run.box2d.*): the struct, held in RunSpec::engines, and
// its key table (box2d_settings.cpp), which the engine's row registers with the scene format.
#include <vector>

#include "core/scene.h"

namespace granbox {

namespace scene_detail {
struct SceneTable;
}

struct Box2dSettings {
  double dt = 2.0e-4;                   // Box2D step (one b2World::Step), s
  int velocity_iterations = 30;         // velocity-solver iterations per step
  int position_iterations = 10;         // position-correction iterations per step
  double restitution_threshold = 1e-3;  // normal approach speed below which contacts are
                                        // inelastic (Box2D restitution threshold), m/s
  // Under thrust, contacts of a driven intruder are inelastic below push_threshold_factor x
  // F_T dt / M as well: the closing speed that one step of the steady thrust gives a resting
  // intruder (a push, not an impact; Box2D would bounce it every step). 0: only the above.
  double push_threshold_factor = 2.0;  // non-dimensional
  bool warm_starting = true;           // reuse last step's impulses as the solver's start
  bool allow_sleeping = true;          // clusters at rest for 0.5 s sleep until touched
                                       // (Box2D islands; exact for bodies held at rest)
  // Sub-steps: a step is split into n equal Box2D steps so that the fastest body moves at
  // most substep_motion small-grain radii per Box2D step (a rigid contact is found only once
  // the disks overlap, so this bounds the penetration of an impact). n <= max_substeps.
  double substep_motion = 0.1;  // small-grain radii per Box2D step, non-dimensional
  int max_substeps = 64;        // upper bound of n per step
  // Freezing (docs/box2d-engine.md, Freezing): a grain that the plate has held at rest for
  // freeze_time (slip speed below freeze_speed v', basal joint below freeze_load of its static
  // capacity) becomes a static body and leaves the solve; it thaws as soon as its contacts
  // load it above freeze_load of that capacity, or a body whose momentum could exceed it
  // comes near. Box2D's own sleeping needs a whole island at rest, which the region connected
  // to a moving intruder never is. freeze_time = 0 turns freezing off.
  double freeze_time = 0.0;   // s
  double freeze_speed = 0.1;  // fraction of basal.threshold_speed, non-dimensional
  double freeze_load = 0.99;  // held: plate joint below this fraction of mu_s m g, non-dim.
  double thaw_load = 1.0;     // thaw: contacts above this fraction of mu_s m g, non-dim.

  bool operator==(const Box2dSettings&) const = default;  // every field
};

inline Box2dSettings& box2d_settings(RunSpec& run) { return run.engines.get<Box2dSettings>(); }
inline const Box2dSettings& box2d_settings(const RunSpec& run) {
  return run.engines.get<Box2dSettings>();
}

// The key table of run.box2d.*, bound to RunSpec::engines (the engine row's settings_tables).
std::vector<scene_detail::SceneTable> box2d_settings_tables();

}  // namespace granbox
