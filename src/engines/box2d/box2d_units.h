#pragma once
// Unit system inside Box2D: millimetre, gram, second. SI stays at the engine interface.
// Why: Box2D 2.4 is built with b2_lengthUnitsPerMeter = 1, so its tolerances are absolute
// numbers in its own length unit (linear slop 0.005, AABB margin 0.1, translation cap 2 per
// step). In millimetres the slop is 5 um (0.25% of a 4 mm grain) instead of 5 mm.
// The origin sits at the cell centre: float positions then carry |x| <= L/2, which halves
// the rounding step of the position integration.
#include <box2d/b2_math.h>

#include "core/vec2.h"

namespace granbox::b2units {

inline constexpr double length = 1e3;                      // Box2D length units per metre (mm)
inline constexpr double mass = 1e3;                        // Box2D mass units per kilogram (g)
inline constexpr double velocity = length;                 // (mm/s) per (m/s)
inline constexpr double force = mass * length;             // (g mm/s^2) per N = 1e6
inline constexpr double torque = force * length;           // (g mm^2/s^2) per N m = 1e9
inline constexpr double inertia = mass * length * length;  // (g mm^2) per (kg m^2)
inline constexpr double area_density = mass / (length * length);  // (g/mm^2) per (kg/m^2)

// Box2D coordinates of an SI position, for a cell centred at `centre` (m).
inline b2Vec2 to_b2_position(const Vec2& position, const Vec2& centre) {
  const Vec2 p = (position - centre) * length;
  return b2Vec2(static_cast<float>(p.x()), static_cast<float>(p.y()));
}
inline Vec2 from_b2_position(const b2Vec2& p, const Vec2& centre) {
  return Vec2(p.x, p.y) / length + centre;
}
// Any other vector quantity (velocity, force): scale only.
inline b2Vec2 to_b2(const Vec2& v, double scale) {
  return b2Vec2(static_cast<float>(v.x() * scale), static_cast<float>(v.y() * scale));
}
inline Vec2 from_b2(const b2Vec2& v, double scale) { return Vec2(v.x, v.y) / scale; }

}  // namespace granbox::b2units
