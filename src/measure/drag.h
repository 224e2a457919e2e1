#pragma once
// Drag on an intruder (docs/physical-setup.md, "Driving").
#include "core/scene.h"
#include "core/snapshot.h"

namespace granbox {

// Constant velocity: the force the grains, walls and plate exert against the imposed motion,
//   drag = -(F_contact,x + F_basal,x).
// Constant thrust: F_D = sqrt((F_x - F_T)^2 + F_y^2), F = F_contact + F_basal + F_T x_hat the
// resultant on the intruder, i.e. the magnitude of the contact + basal force.
inline double intruder_drag(const BodyState& intruder, const DrivingSpec& driving) {
  const Vec2 medium = intruder.contact_force + intruder.basal_force;
  if (driving.mode == DrivingMode::velocity) return -medium.x();
  return medium.norm();
}

}  // namespace granbox
