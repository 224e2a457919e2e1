#pragma once
// The scene's [basal] section: the plate's friction (src/core/basal.h is the rule that reads
// it). Its own header, so that what reads only the plate includes only this.
#include "core/material.h"

namespace granbox {

struct BasalSpec {
  BasalFriction grain{0.70, 0.40};
  BasalFriction intruder{0.70, 0.70};
  double threshold_speed = 5e-4;  // v': static regime below, dynamic above, m/s
  double gravity = 9.81;          // g, only loads the basal friction, m/s^2

  bool operator==(const BasalSpec&) const = default;  // every field
};

}  // namespace granbox
