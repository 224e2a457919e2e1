#pragma once
// The dem engine's class, shared by the files that implement it by role (internal to this
// folder; the rest of granbox sees engines/dem/dem_engine.h):
//   dem_engine.cpp      construction, the step, the Verlet-list rebuild, facts, diagnostics,
//                       the registry's factory
//   dem_integrator.cpp  forces, kicks and drifts (velocity Verlet), the two parallel loops,
//                       sleeping (what each pass evaluates, marks.h)
//   dem_threading.cpp   how those loops share the disks and slots between threads (run on the
//                       engine's ThreadTeam, thread_team.h)
//   dem_readout.cpp     Snapshot / BodyState / ContactRecord for the rest of granbox, and the
//                       runaway check's figures (kinematic_check)
//   dem_checkpoint.cpp  save_state / restore_state
//   dem_test_hooks.cpp  set_dem_body_velocity, set_dem_basal_torque, dem_engine_info
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/basal.h"
#include "core/packing.h"
#include "core/scene.h"
#include "engines/dem/contact_list.h"
#include "engines/dem/dem_engine.h"
#include "engines/dem/force_kernel.h"
#include "engines/dem/law_registry.h"
#include "engines/dem/marks.h"
#include "engines/dem/particles.h"
#include "engines/dem/thread_team.h"

namespace granbox::dem {

class DemEngine final : public Engine {
 public:
  DemEngine(const Scene &scene, const Packing &packing);
  std::string_view name() const override { return "dem"; }
  double dt() const override { return dt_; }
  double time() const override { return time_; }
  std::int64_t steps() const override { return steps_; }
  void step() override;
  void snapshot(Snapshot &out, bool with_contacts) const override;
  bool kinematic_check(KinematicCheck &out) const override;
  void intruders(std::vector<BodyState> &out) const override;
  bool supports_checkpoints() const override { return true; }
  std::string save_state() const override;
  void restore_state(const std::string &bytes) override;
  DemEngineInfo info() const;
  void set_basal_torque(bool enabled) { basal_torque_ = enabled, full_pass_ = true; }
  std::vector<std::pair<std::string, double>> diagnostics() const override;
  std::vector<std::pair<std::string, double>> census() const override;
  // Sets v_n; stored is v_{n+1/2} = v_n + (dt/2) F_n / m.
  void set_velocity(int body_id, const Vec2 &velocity, double omega);

 private:
  bool imposed(int i) const { return velocity_mode_ && i < intruder_count_; }
  struct BodyPass;  // a body update's arrays and constants as a local (dem_integrator.cpp)
  struct PlateConstants;
  BodyPass body_pass();
  void predict_all();
  void rebuild();
  void evaluate_forces(double history_dt, double kick, double angle_dt);
  void split_slots();  // slot_split_ from contact_split_ and the current list
  void rebalance();
  // Disk i's contact slots summed in list order (readout; the pass does the same sums).
  void gather_contacts(int i, double &fx, double &fy, double &torque) const;
  // Sleeping: marks the slots and disks this pass must evaluate; returns the grains at rest.
  std::int64_t mark_awake();
  void list_from_flags();  // moving_ and unsteady_ from still_ and list_.steady
  BodyState body_state(int i) const;
  struct Motion {
    double vx, vy, omega;  // v_n, omega_n: m/s, rad/s
  };
  Motion reported_motion(int i) const;  // from the half-step values (dem_readout.cpp)
  void append_contact(int k, std::vector<ContactRecord> &out) const;

  double dt_ = 0.0;
  double inverse_dt_ = 0.0;  // 1/s
  double skin_ = 0.0;        // m
  int threads_ = 1;
  int intruder_count_ = 0;
  bool velocity_mode_ = true;
  double imposed_velocity_ = 0.0;  // m/s
  double thrust_ = 0.0;            // N
  bool fix_rotation_ = true;
  bool basal_torque_ = true;    // false: no plate torque (peer comparisons only)
  BasalSpec basal_;             // the plate (the scene's [basal]; its rule: core/basal.h)
  double rayleigh_time_ = 0.0;  // s
  const NormalLawEntry *law_ = nullptr;
  EngineSettings law_settings_;  // a copy of run.dem's law parameters (law_->parameters)
  PairConstants table_[9];       // [3 * class_i + class_j]
  Box box_;
  Particles p_;  // in locality order (locality_order)
  // Per disk, fixed for the run: what the plate can give it in each regime (basal_limits_in),
  // and m / dt, I / dt; formed once with the arithmetic a pass would use.
  struct PlateConstants {
    // basal_limits_in(.., false) and (.., true): N, N m.
    double holding_force = 0.0, holding_torque = 0.0;
    double sliding_force = 0.0, sliding_torque = 0.0;
    double mass_per_dt = 0.0;     // kg/s
    double inertia_per_dt = 0.0;  // kg m^2/s
  };
  std::vector<PlateConstants> plate_;
  std::vector<int> order_;     // internal index -> body id (packing index)
  std::vector<int> index_of_;  // body id -> internal index
  ContactList list_;
  std::vector<double> ref_x_, ref_y_;    // positions at the last rebuild, m
  std::vector<double> next_x_, next_y_;  // x_{n+1} = x_n + dt v_{n+1/2}, m
  double next_move2_ = 0.0;              // largest squared move of next_ since the rebuild, m^2
  std::vector<Vec2> drive_force_;        // per intruder, N
  std::int64_t rebuilds_ = 0;
  mutable std::vector<double> energy_;  // kinematic_check's scratch, per disk, J
  // Sleeping (dem_integrator.cpp). A disk is still when its last update left its position,
  // velocity, spin and angle the same bits. A slot is evaluated when its history moved last
  // time or one of its disks is not still; a disk is updated when it is not still or one of
  // its slots is evaluated; the rest have the inputs of their last evaluation and keep its
  // bits. full_pass_: the last pass cannot stand for this one (construction, rebuild, a hook)
  // and everything is evaluated; so is a dense pass (a quarter of the disks moving). The census
  // (grains that could keep their state) is the same with sleeping on or off.
  bool sleeping_ = true;
  bool full_pass_ = true;
  std::vector<std::uint8_t> still_;         // per disk
  std::vector<std::vector<int>> moving_;    // per range: disks not still after its last pass
  std::vector<std::vector<int>> unsteady_;  // per range: slots whose history moved
  Marks slot_marks_, body_marks_;           // what this pass evaluates
  std::int64_t at_rest_last_ = 0;           // disks that could keep their state, last pass
  std::int64_t at_rest_max_ = 0;            // the most in one pass
  std::int64_t at_rest_sum_ = 0;            // summed over the passes inside steps
  std::int64_t census_passes_ = 0;          // those passes
  // Work sharing (work_split.h, dem_threading.cpp): thread t takes the disks
  // [body_split_[t], body_split_[t+1]) and the slots whose first disk is among
  // them, a contiguous, spatially compact range each; the split follows the
  // threads' measured speed every 32 steps.
  // The slots follow a split of their own over their first disks (contact_split_), balanced
  // by the neighbour loop's time alone, so that each of the two loops is balanced, not only
  // their sum (the barrier between them waits for the slower thread of each).
  std::vector<int> body_split_;
  std::vector<int> contact_split_;
  std::vector<int> slot_split_;
  std::vector<double> busy_;          // per thread, s of body work since the last rebalance
  std::vector<double> contact_busy_;  // per thread, s of neighbour loop since then
  std::vector<double> range_move2_;   // per range, its largest squared move of the pass
  std::unique_ptr<ThreadTeam> team_;  // runs the ranges (member t: range t)
  int balance_steps_ = 0;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace granbox::dem
