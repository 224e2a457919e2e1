#pragma once
// Which granbox body a Box2D fixture belongs to. Disks carry their packing index (>= 0),
// wall fixtures their WallId (< 0); stored in the fixture's user data.
#include <box2d/b2_fixture.h>

#include <cstdint>

#include "core/material.h"

namespace granbox::b2ids {

inline constexpr int offset = 16;  // keeps wall ids (-1..-4) positive in the user data

inline std::uintptr_t encode(int id) { return static_cast<std::uintptr_t>(id + offset); }

// Box2D 2.4 offers only a non-const accessor; the user data is not modified here.
inline int of(const b2Fixture* fixture) {
  return static_cast<int>(const_cast<b2Fixture*>(fixture)->GetUserData().pointer) - offset;
}

inline BodyClass body_class(int id, int intruder_count) {
  if (id < 0) return BodyClass::wall;
  return id < intruder_count ? BodyClass::intruder : BodyClass::grain;
}

}  // namespace granbox::b2ids
