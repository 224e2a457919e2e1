#pragma once
// The box2d engine's implementation class (internal to src/engines/box2d).
#include <box2d/b2_world.h>

#include <memory>
#include <string>
#include <vector>

#include "core/snapshot.h"
#include "engines/box2d/box2d_engine.h"
#include "engines/box2d/box2d_settings.h"
#include "engines/box2d/checkpoint_io.h"
#include "engines/box2d/contact_readout.h"
#include "engines/box2d/pair_listener.h"
#include "engines/box2d/world_builder.h"

namespace granbox {

class Box2dEngineImpl final : public Box2dEngine {
 public:
  Box2dEngineImpl(const Scene& scene, const Packing& packing);

  std::string_view name() const override { return "box2d"; }
  double dt() const override { return settings_.dt; }
  double time() const override { return static_cast<double>(steps_) * settings_.dt; }
  std::int64_t steps() const override { return steps_; }
  void step() override;
  void snapshot(Snapshot& out, bool with_contacts) const override;
  void kinematics(Snapshot& out) const override;
  void intruders(std::vector<BodyState>& out) const override;

  Box2dCapCounters cap_counters() const override { return caps_; }
  std::vector<std::pair<std::string, double>> diagnostics() const override;
  std::vector<std::pair<std::string, double>> census() const override;
  Box2dProfile profile() const override { return profile_; }
  Box2dWorldStats world_stats() const override;
  void set_velocity(int body, const Vec2& velocity, double omega) override;
  void set_external_force(int body, const Vec2& force) override;

  // Checkpoints (box2d_checkpoint.cpp; guarantees in docs/box2d-engine.md, Checkpoints).
  bool supports_checkpoints() const override { return true; }
  std::string save_state() const override;
  void restore_state(const std::string& bytes) override;

 private:
  // The readout of the last step before a restore. Its impulses live in Box2D contacts and
  // joints that a rebuilt world does not have; snapshots use these until the next step.
  struct RestoredReadout {
    std::vector<ContactReading> contacts;                // touching, world contact-list order
    std::vector<std::vector<ContactReading>> intruders;  // per intruder, its contact-edge order
    std::vector<b2Vec2> basal_impulse;                   // per disk, Box2D impulse units
    std::vector<float> basal_angular_impulse;            // per disk, Box2D angular impulse units
    std::vector<SavedImpulses> impulses;  // warm-start cache, world contact-list order
  };
  void prime_solver(double previous_step);  // s
  void save_readout(b2checkpoint::Writer& out) const;
  b2Vec2 basal_impulse(int id) const;         // last step's basal joint impulse, Box2D units
  float basal_angular_impulse(int id) const;  // idem, angular
  void apply_forces();
  void impose_driven_velocities(double t);  // on the path x0 + V t at simulated time t, s
  void update_basal_limits(const DiskBody& disk);
  void check_caps(double h);
  int substeps_for_fastest_body() const;
  void accumulate_profile();
  void record_start_transforms();
  BodyState kinematic_state(int id) const;  // everything but the forces
  void add_contact_force(BodyState& body, const ContactReading& contact, bool on_b) const;
  void finish_forces(BodyState& body) const;  // basal and drive force, once contacts are in
  ContactRecord to_record(const ContactReading& contact) const;
  // Freezing (box2d_freeze.cpp; docs/box2d-engine.md, Freezing).
  void set_up_freezing(const BasalSpec& basal);
  void manage_freezing(double h);  // before each Box2D step of length h, s
  void survey_contacts(double h, bool with_loads);
  bool overloaded(int id, double h_last) const;
  bool held_at_rest(int id, double h_last) const;
  void freeze(int id);
  void thaw(int id);
  void frozen_contacts(std::vector<ContactReading>& out) const;  // for snapshots
  bool is_frozen(int id) const { return frozen_[id] != 0; }

  Box2dSettings settings_;
  DrivingSpec driving_;
  BasalSpec basal_;  // the plate (the scene's [basal]; its rule: core/basal.h)
  int intruder_count_;
  Vec2 centre_;  // cell centre = Box2D origin, m
  std::unique_ptr<b2World> world_;
  b2Body* ground_ = nullptr;  // static anchor of the basal joints
  PairCoefficientListener listener_;
  std::vector<DiskBody> disks_;                // packing order
  std::vector<Vec2> start_positions_;          // initial centres, m (velocity drive)
  std::vector<Vec2> external_forces_;          // N, per body
  std::vector<b2Transform> start_transforms_;  // each disk's at the start of the last step
  std::int64_t steps_ = 0;
  double substep_ = 0.0;     // length of the last Box2D step, s (dt / its sub-step count)
  double min_radius_ = 0.0;  // small-grain radius, m (sub-step rule)
  Box2dCapCounters caps_;
  Box2dProfile profile_;
  bool cap_warned_ = false;
  bool readout_restored_ = false;  // no step since restore_state: snapshots use restored_
  RestoredReadout restored_;
  ImpulseTable warm_start_;  // saved contact impulses for the first step after a restore
  // Freezing state, per disk (packing order).
  std::vector<std::uint8_t> frozen_;     // 1: a static body held by the plate
  std::vector<double> held_time_;        // s held at rest so far (freezes at freeze_time)
  std::vector<double> capacity_force_;   // mu_s m g, Box2D force units
  std::vector<double> capacity_torque_;  // mu_s m g 2r/3, Box2D torque units
  Box2dFreezeCounters freeze_counts_;
  // survey_contacts' scratch, per disk, reset after each use.
  std::vector<std::uint8_t> surveyed_;    // 1: an entry below was set
  std::vector<std::uint8_t> approached_;  // 1: a body with enough momentum is near
  std::vector<Vec2> load_;                // contact impulse on a frozen grain, Box2D units
  std::vector<double> angular_load_;      // its angular impulse, Box2D units
  std::vector<int> surveyed_ids_;
  // Impulses of the contacts of grains that changed type before the coming step; the
  // listener gives them to the re-created contacts (box2d_freeze.cpp).
  ImpulseTable carried_;
  std::vector<std::uint8_t> carried_flags_;  // per disk: 1 if it changed type
  std::vector<int> carried_ids_;             // the flagged disks
  void carry_contacts(int id);               // before a type change
  void clear_carried();                      // after the step
};

}  // namespace granbox
