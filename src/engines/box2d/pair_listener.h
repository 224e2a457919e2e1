#pragma once
// Per-pair friction and restitution (the scene's table), set on each contact when it
// starts touching. Box2D's default mixing (sqrt of the product of the fixture frictions,
// max of the restitutions) cannot represent the table, so fixtures carry none and every
// contact gets its pair's coefficients here. The values persist on the contact while it
// exists (Box2D resets them only on ResetFriction / ResetRestitution).
#include <box2d/b2_world_callbacks.h>

#include <cstdint>
#include <vector>

#include "core/scene.h"
#include "engines/box2d/contact_impulses.h"

namespace granbox {

class PairCoefficientListener : public b2ContactListener {
 public:
  // restitution_threshold: normal approach speed below which a contact is inelastic, in
  // Box2D velocity units (mm/s).
  PairCoefficientListener(const PairTable& pairs, int intruder_count, float restitution_threshold)
      : pairs_(pairs),
        intruder_count_(intruder_count),
        restitution_threshold_(restitution_threshold) {}

  // The threshold of contacts that involve an intruder (mm/s), when larger than the one above
  // (engine constructor: the thrust's push per step, docs/box2d-engine.md).
  void set_intruder_threshold(float threshold) { intruder_threshold_ = threshold; }
  float intruder_threshold() const { return intruder_threshold_; }

  void BeginContact(b2Contact* contact) override;
  // While a table is set (the first step after a checkpoint restore), every contact about
  // to be solved gets its saved impulses as the solver's start. nullptr: none.
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;
  void set_warm_start(const ImpulseTable* table) { warm_start_ = table; }
  // Impulses carried over contacts that Box2D destroyed and re-created (a body changed type:
  // freezing): a contact touching a flagged body (flags by granbox id) takes its saved
  // impulses if the table has them; other contacts are left alone. nullptr: none.
  void set_carried(const ImpulseTable* table, const std::vector<std::uint8_t>* flags) {
    carried_ = table;
    carried_flags_ = flags;
  }

 private:
  PairTable pairs_;
  int intruder_count_;
  float restitution_threshold_;
  float intruder_threshold_ = 0.0f;
  const ImpulseTable* warm_start_ = nullptr;
  const ImpulseTable* carried_ = nullptr;
  const std::vector<std::uint8_t>* carried_flags_ = nullptr;
};

}  // namespace granbox
