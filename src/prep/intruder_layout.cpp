// Intruder arrangements of Carvalho & Franklin (2022). s = intruders.start is the centroid of
// the group's bounding box; dx, dy are the centre-centre separations along x and y. The
// driving is along +x, so a larger x is "ahead" (upstream).
//
// Order of the returned centres (later code names pairs by this role order):
//   single:   [0] the intruder, at s.
//   type_I:   [0] leader (ahead, alone)  (s.x + dx/2, s.y)
//             [1] trailer, lower y       (s.x - dx/2, s.y - dy/2)
//             [2] trailer, upper y       (s.x - dx/2, s.y + dy/2)
//   type_II:  [0] front, lower y         (s.x + dx/2, s.y - dy/2)
//             [1] front, upper y         (s.x + dx/2, s.y + dy/2)
//             [2] trailer (behind, alone) (s.x - dx/2, s.y)
//   type_III: [0] rear, lower y          (s.x - dx/2, s.y - dy/2)
//             [1] front, upper y         (s.x + dx/2, s.y + dy/2)
//   type_IV:  [0] lower y                (s.x, s.y - dy/2)
//             [1] upper y                (s.x, s.y + dy/2)
//   list:     intruders.positions, in the scene's order.
#include "prep/packing_prep.h"

namespace granbox {

std::vector<Vec2> intruder_positions(const Scene& scene) {
  const IntruderSpec& in = scene.intruders;
  const Vec2 s = in.start;
  const double hx = 0.5 * in.dx;
  const double hy = 0.5 * in.dy;
  switch (in.arrangement) {
    case Arrangement::single:
      return {s};
    case Arrangement::type_I:
      return {Vec2(s.x() + hx, s.y()), Vec2(s.x() - hx, s.y() - hy), Vec2(s.x() - hx, s.y() + hy)};
    case Arrangement::type_II:
      return {Vec2(s.x() + hx, s.y() - hy), Vec2(s.x() + hx, s.y() + hy), Vec2(s.x() - hx, s.y())};
    case Arrangement::type_III:
      return {Vec2(s.x() - hx, s.y() - hy), Vec2(s.x() + hx, s.y() + hy)};
    case Arrangement::type_IV:
      return {Vec2(s.x(), s.y() - hy), Vec2(s.x(), s.y() + hy)};
    case Arrangement::list:
      return in.positions;
  }
  return {};
}

}  // namespace granbox
