#pragma once
// Contact forces from Box2D's solver: the normal and tangent impulses the velocity solver
// stores in each manifold point at the end of a step (the same values PostSolve reports),
// divided by the step. The directions are rebuilt from the manifold with the transforms of
// the start of the step, the ones the solver used: the transforms after the step (moved by
// the integration and by position correction) would tilt each force by up to ~1e-3 rad.
// Box2D units throughout; conversion is the caller's.
#include <box2d/b2_contact.h>

#include <vector>

namespace granbox {

struct ContactReading {
  int id_a = 0;          // granbox id of fixture A's body (or WallId)
  int id_b = 0;          // granbox id of fixture B's body (or WallId)
  b2Vec2 point;          // mean manifold point, Box2D length units
  b2Vec2 normal;         // unit normal from A to B
  b2Vec2 force_on_b;     // contact force on B over the last step, Box2D force units
  float separation = 0;  // smallest manifold separation (< 0: overlap), Box2D length units
};

// False when the contact is not touching (no manifold point). start_transforms[id]: each
// disk's transform at the start of the last step; walls have the identity.
bool read_contact(const b2Contact& contact, float inv_dt,
                  const std::vector<b2Transform>& start_transforms, ContactReading& out);

}  // namespace granbox
