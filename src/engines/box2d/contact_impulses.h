#pragma once
// The solver's accumulated contact impulses (Box2D's warm-start cache), saved per touching
// contact and written back into the manifolds of a rebuilt world. Box2D matches manifold
// points of consecutive steps by feature id in b2Contact::Update and starts the next solve
// from their impulses; writing them into b2Contact::GetManifold() before the solve (at the
// restore for contacts that exist, in PreSolve for contacts created in the first step) gives
// the solver the same start as in the saved run. Box2D units throughout.
#include <box2d/b2_contact.h>

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace granbox {

struct SavedImpulses {
  std::int32_t id_a = 0;                         // granbox id of fixture A's body (or WallId)
  std::int32_t id_b = 0;                         // granbox id of fixture B's body (or WallId)
  std::int32_t count = 0;                        // manifold points, 1 or 2
  std::uint32_t key[b2_maxManifoldPoints] = {};  // feature id of each point
  float normal[b2_maxManifoldPoints] = {};       // normal impulse, Box2D impulse units
  float tangent[b2_maxManifoldPoints] = {};      // tangent impulse, Box2D impulse units
};

using ImpulseTable = std::map<std::pair<int, int>, SavedImpulses>;  // by (id_a, id_b)

// Every contact with manifold points, in world contact-list order.
std::vector<SavedImpulses> save_impulses(const b2Contact* contact_list);

// Sets the contact's manifold impulses from the table (matched by fixture pair and feature
// id); points without a saved value get zero, as a new contact in Box2D does.
void apply_impulses(b2Contact& contact, const ImpulseTable& table);

// Adds the impulses of the contact (if it has manifold points) to the table.
void save_contact_impulses(const b2Contact& contact, ImpulseTable& table);

// Like apply_impulses, but only a contact found in the table (in either fixture order: a
// reversed pair takes the tangent impulse with the opposite sign) is changed.
void apply_found_impulses(b2Contact& contact, const ImpulseTable& table);

}  // namespace granbox
