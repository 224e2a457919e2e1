#pragma once
// Small hand-built scenes for the renderer tests, and a pixel comparison helper.
#include <cmath>
#include <cstdlib>

#include "core/snapshot.h"
#include "render/image.h"
#include "render/palette.h"

namespace granbox::render::testing {

inline BodyState body(int id, BodyKind kind, double radius, double x, double y) {
  BodyState b;
  b.id = id;
  b.kind = kind;
  b.radius = radius;
  b.position = {x, y};
  return b;
}

inline ContactRecord contact(int i, int j, Vec2 point, double normal_force) {
  ContactRecord c;
  c.i = i;
  c.j = j;
  c.point = point;
  c.normal_force = normal_force;
  return c;
}

inline bool near(const Rgb& pixel, const Rgba& expected, int tolerance = 3) {
  return std::abs(pixel[0] - expected.r) <= tolerance &&
         std::abs(pixel[1] - expected.g) <= tolerance &&
         std::abs(pixel[2] - expected.b) <= tolerance;
}

inline double luminance(const Rgb& p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; }

}  // namespace granbox::render::testing
