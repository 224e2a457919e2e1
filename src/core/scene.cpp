#include "core/scene.h"

#include "core/packing.h"

namespace granbox {

const PairCoefficients& PairTable::get(BodyClass a, BodyClass b) const {
  if (a > b) std::swap(a, b);  // order: grain < intruder < wall
  if (a == BodyClass::grain) {
    if (b == BodyClass::grain) return grain_grain;
    if (b == BodyClass::intruder) return grain_intruder;
    return grain_wall;
  }
  if (a == BodyClass::intruder && b == BodyClass::intruder) return intruder_intruder;
  return intruder_wall;  // intruder-wall (wall-wall never touches)
}

double Packing::packing_fraction() const {
  double area = 0.0;
  for (const Disk& d : disks) area += 3.14159265358979323846 * d.radius * d.radius;
  return area / (length_x * length_y);
}

}  // namespace granbox
