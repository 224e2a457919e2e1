#include "engines/box2d/pair_listener.h"

#include <box2d/b2_contact.h>

#include <algorithm>

#include "engines/box2d/body_ids.h"

namespace granbox {

void PairCoefficientListener::BeginContact(b2Contact* contact) {
  const BodyClass a = b2ids::body_class(b2ids::of(contact->GetFixtureA()), intruder_count_);
  const BodyClass b = b2ids::body_class(b2ids::of(contact->GetFixtureB()), intruder_count_);
  const PairCoefficients& pair = pairs_.get(a, b);
  contact->SetFriction(static_cast<float>(pair.friction));
  contact->SetRestitution(static_cast<float>(pair.restitution));
  const bool intruder = a == BodyClass::intruder || b == BodyClass::intruder;
  contact->SetRestitutionThreshold(intruder ? std::max(restitution_threshold_, intruder_threshold_)
                                            : restitution_threshold_);
}

void PairCoefficientListener::PreSolve(b2Contact* contact, const b2Manifold*) {
  if (warm_start_) apply_impulses(*contact, *warm_start_);
  if (carried_) {
    const int a = b2ids::of(contact->GetFixtureA()), b = b2ids::of(contact->GetFixtureB());
    const auto flagged = [&](int id) { return id >= 0 && (*carried_flags_)[id] != 0; };
    if (flagged(a) || flagged(b)) apply_found_impulses(*contact, *carried_);
  }
}

}  // namespace granbox
