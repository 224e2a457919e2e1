#pragma once
#include <memory>

#include "engines/engine.h"

namespace granbox {

// The rapid-prototyping engine: Box2D 2.4 rigid contacts + basal friction + driving.
std::unique_ptr<Engine> make_box2d_engine(const Scene& scene, const Packing& packing);

}  // namespace granbox
