#pragma once
// Colours of a frame, chosen for colour-blind readers: Okabe-Ito hues for object kinds,
// luminance steps for grain sizes, and perceptually uniform maps (cividis for forces,
// viridis for scalar fields), both readable without red-green discrimination.
#include <cstdint>

namespace granbox::render {

struct Rgba {
  std::uint8_t r = 0;    // red, 0-255
  std::uint8_t g = 0;    // green, 0-255
  std::uint8_t b = 0;    // blue, 0-255
  std::uint8_t a = 255;  // opacity, 0-255
};

namespace palette {
inline constexpr Rgba outside{58, 58, 62, 255};         // beyond the cell walls
inline constexpr Rgba plate{246, 246, 242, 255};        // the bare plate: cavities read as this
inline constexpr Rgba small_grain{156, 156, 156, 255};  // light grey
inline constexpr Rgba large_grain{114, 114, 114, 255};  // darker grey
inline constexpr Rgba grain_edge{72, 72, 72, 255};      // thin outline that separates grains
inline constexpr Rgba intruder{213, 94, 0, 255};        // Okabe-Ito vermillion
inline constexpr Rgba intruder_edge{0, 0, 0, 255};      // black
inline constexpr Rgba wall{0, 0, 0, 255};               // black
inline constexpr Rgba velocity{0, 158, 115, 255};       // Okabe-Ito bluish green
inline constexpr Rgba roi{86, 180, 233, 255};           // Okabe-Ito sky blue
inline constexpr Rgba text{0, 0, 0, 255};               // overlay text
inline constexpr Rgba panel{255, 255, 255, 215};        // translucent box behind overlays
inline constexpr Rgba strip{250, 250, 250, 255};        // opaque colour-bar strip
}  // namespace palette

// Cividis at t in [0, 1] (clamped): dark blue -> grey -> yellow.
Rgba cividis(double t);

// Viridis at t in [0, 1] (clamped): purple -> teal -> yellow.
Rgba viridis(double t);

}  // namespace granbox::render
