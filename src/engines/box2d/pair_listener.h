#pragma once
// Per-pair friction and restitution (the scene's table), set on each contact when it
// starts touching. Box2D's default mixing (sqrt of the product of the fixture frictions,
// max of the restitutions) cannot represent the table, so fixtures carry none and every
// contact gets its pair's coefficients here. The values persist on the contact while it
// exists (Box2D resets them only on ResetFriction / ResetRestitution).
#include <box2d/b2_world_callbacks.h>

#include "core/scene.h"

namespace granbox {

class PairCoefficientListener : public b2ContactListener {
 public:
  // restitution_threshold: normal approach speed below which a contact is inelastic, in
  // Box2D velocity units (mm/s).
  PairCoefficientListener(const PairTable& pairs, int intruder_count, float restitution_threshold)
      : pairs_(pairs),
        intruder_count_(intruder_count),
        restitution_threshold_(restitution_threshold) {}

  void BeginContact(b2Contact* contact) override;

 private:
  PairTable pairs_;
  int intruder_count_;
  float restitution_threshold_;
};

}  // namespace granbox
