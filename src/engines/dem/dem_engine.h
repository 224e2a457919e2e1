#pragma once
#include <memory>

#include "engines/engine.h"

namespace granbox {

// The reference engine: soft-disk Hertz-Mindlin DEM with tangential history.
std::unique_ptr<Engine> make_dem_engine(const Scene& scene, const Packing& packing);

}  // namespace granbox
