#pragma once
// Two-dimensional vector type used everywhere outside the Box2D adapter (SI units).
#include <Eigen/Core>

namespace granbox {

using Vec2 = Eigen::Vector2d;

}  // namespace granbox
