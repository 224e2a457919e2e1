// The box2d engine's key table, one row per run.box2d.* key (scene/key_table.h).
#include "engines/box2d/box2d_settings.h"

#include "scene/key_table.h"

namespace granbox {
namespace {

using namespace scene_detail;

constexpr int kMaxIterations = 100000;

Table<Box2dSettings> table() {
  using S = Box2dSettings;
  const Range fraction = interval(0.0, false, 1.0, true);
  Table<S> t;
  t.keys = {
      row::number<S>("dt", &S::dt, positive(), "s", "s", "one b2World::Step"),
      row::integer<S>("velocity_iterations", &S::velocity_iterations, 1, kMaxIterations, "-",
                      "per step"),
      row::integer<S>("position_iterations", &S::position_iterations, 0, kMaxIterations, "-",
                      "per step"),
      row::number<S>("restitution_threshold", &S::restitution_threshold, non_negative(), "m/s",
                     "m/s", "approach speed below which contacts are inelastic"),
      row::number<S>("push_threshold_factor", &S::push_threshold_factor, non_negative(), "-",
                     "x F_T dt / M: a thrust intruder's contacts are inelastic below this",
                     "under thrust, a driven intruder's contacts are also inelastic below this "
                     "many times F_T dt / M, the closing speed one step of the thrust gives it "
                     "at rest (a steady push, not an impact; docs/box2d-engine.md, Pair "
                     "coefficients); 0: only restitution_threshold"),
      row::boolean<S>("warm_starting", &S::warm_starting, "", "reuse the last step's impulses"),
      row::boolean<S>("allow_sleeping", &S::allow_sleeping, "resting clusters sleep until touched",
                      "clusters at rest for 0.5 s sleep until touched (Box2D islands)"),
      row::number<S>("substep_motion", &S::substep_motion, positive(), "small-grain radii",
                     "small-grain radii the fastest body may move per Box2D step",
                     "a step is split into n Box2D steps of dt/n so that the fastest body moves "
                     "at most this far per Box2D step (bounds impact penetration; "
                     "docs/box2d-engine.md)"),
      row::integer<S>("max_substeps", &S::max_substeps, 1, 4096, "-",
                      "Box2D steps per step at most",
                      "n at most (the cap counter reports steps where it binds)"),
      row::number<S>("freeze_time", &S::freeze_time, non_negative(), "s",
                     "s a grain is held at rest before it freezes; 0 off",
                     "0: off; a grain the plate has held at rest this long becomes a static body "
                     "until a load or an approaching body could move it (docs/box2d-engine.md, "
                     "Freezing). The shipped 0.4 m constant-velocity scenes set 0.01"),
      row::number<S>("freeze_speed", &S::freeze_speed, fraction,
                     "fraction of `basal.threshold_speed`", "fraction of basal.threshold_speed",
                     "\"at rest\": slip speed \\|v\\| + \\|omega\\| r below this"),
      row::number<S>("freeze_load", &S::freeze_load, fraction, "fraction of mu_s m g",
                     "held below this fraction of the plate's hold",
                     "\"held\": the plate joint's force (and torque) below this share of its "
                     "static capacity"),
      row::number<S>("thaw_load", &S::thaw_load, fraction, "fraction of mu_s m g",
                     "thaws above this fraction of the plate's hold",
                     "a frozen grain thaws when its contacts load it above this share (or a body "
                     "whose momentum exceeds it per step comes near)"),
  };
  return t;
}

}  // namespace

std::vector<scene_detail::SceneTable> box2d_settings_tables() {
  return {scene_detail::bind(
      "run.box2d", table(), [](auto& s) -> auto& { return box2d_settings(s.run); })};
}

}  // namespace granbox
