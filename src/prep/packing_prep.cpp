#include "prep/packing_prep.h"

#include <stdexcept>

namespace granbox {
std::vector<Vec2> intruder_positions(const Scene&) { return {}; }
void validate_packing_request(const Scene&) {}
Packing prepare_packing(const Scene&, const std::function<void(double)>&) {
  throw std::runtime_error("packing preparation is not built yet");
}
void save_packing(const Packing&, const std::string&) {}
Packing load_packing(const std::string&) { return {}; }
}  // namespace granbox
