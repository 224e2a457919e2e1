#include "engines/box2d/box2d_engine.h"

#include <stdexcept>

namespace granbox {

std::unique_ptr<Engine> make_box2d_engine(const Scene&, const Packing&) {
  throw std::runtime_error("the box2d engine is not built yet");
}

}  // namespace granbox
