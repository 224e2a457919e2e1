// libFuzzer target: the checkpoint reader (fuzz/readers.h) must answer any input with a value or
// its documented refusal. Build and run: scripts/fuzz.sh checkpoint.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/readers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  granbox::fuzz::checkpoint_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
