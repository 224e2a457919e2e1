// libFuzzer target: the scene and series readers and the validator must answer any input with a
// Scene or an InputError, never a crash, a hang or another exception. Build: scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "prep/packing_prep.h"
#include "scene/scene_io.h"
#include "scene/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const granbox::Scene scene = granbox::read_scene_string(text, "fuzz.toml");
    granbox::validate_packing_request(scene);
    (void)granbox::write_scene_toml(scene);
  } catch (const granbox::InputError&) {
    // The expected answer to bad input.
  }
  try {  // the same text as a series ([sweep] expands into cases)
    (void)granbox::read_series_string(text, "fuzz.toml");
  } catch (const granbox::InputError&) {
  }
  return 0;
}
