#include "engines/dem/dem_engine.h"

#include <stdexcept>

namespace granbox {

std::unique_ptr<Engine> make_dem_engine(const Scene&, const Packing&) {
  throw std::runtime_error("the dem engine is not built yet");
}

}  // namespace granbox
