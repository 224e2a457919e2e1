#pragma once
// Building the Box2D world of a scene: walls, disks, one basal friction joint per disk.
#include <box2d/b2_body.h>
#include <box2d/b2_friction_joint.h>
#include <box2d/b2_world.h>

#include <cmath>
#include <vector>

#include "core/basal.h"
#include "core/packing.h"
#include "core/scene.h"
#include "engines/box2d/box2d_units.h"

namespace granbox {

// One disk and what the engine needs to know about it, in SI units.
struct DiskBody {
  b2Body* body = nullptr;            // the Box2D body
  b2FrictionJoint* basal = nullptr;  // friction joint to the static ground body
  BodyKind kind = BodyKind::small_grain;
  double radius = 0;             // m
  double mass = 0;               // rho pi r^2 h, kg
  double inertia = 0;            // m r^2 / 2, kg m^2
  bool velocity_driven = false;  // its velocity is imposed (driving.mode velocity)
};

// The speed that selects the basal regime, m/s: that of the fastest point of the disk's face
// relative to the plate, |v| + |omega| r. A disk spinning in place slides on the plate
// (dynamic regime) although its centre is at rest.
inline double basal_slip_speed(const DiskBody& disk) {
  return slip_speed(disk.body->GetLinearVelocity().Length() / b2units::velocity,
                    disk.body->GetAngularVelocity(), disk.radius);
}

// Solver mass of a velocity-driven intruder, as a multiple of its true mass: large enough
// that no contact changes its velocity measurably (an imposed velocity is the infinite-mass
// limit, like LIGGGHTS' fix move), small enough for float arithmetic.
inline constexpr double kDrivenMassFactor = 1e9;

// A basal friction joint between `ground` (static, no fixtures) and the disk body, acting at
// the disk's centre; its force and torque limits are set by the engine every step.
b2FrictionJoint* add_basal_joint(b2World& world, b2Body* ground, b2Body* body);

// Four static boxes whose inner faces lie at x = 0, Lx (unless periodic) and y = 0, Ly.
b2Body* create_walls(b2World& world, double length_x, double length_y);

// The disks of the packing in packing order (intruders first), each with its basal joint
// to `ground`. Throws std::logic_error if Box2D's mass or inertia misses rho pi r^2 h or
// m r^2 / 2.
std::vector<DiskBody> create_disks(b2World& world, b2Body* ground, const Scene& scene,
                                   const Packing& packing);

}  // namespace granbox
