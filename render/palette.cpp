#include "render/palette.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace granbox::render {
namespace {

using Anchors = std::array<std::array<double, 3>, 6>;

// Six evenly spaced samples of each published map, interpolated linearly in sRGB.
constexpr Anchors cividis_anchors{{{0, 34, 78},
                                   {53, 69, 108},
                                   {102, 105, 112},
                                   {148, 142, 119},
                                   {200, 184, 102},
                                   {254, 232, 56}}};
constexpr Anchors viridis_anchors{
    {{68, 1, 84}, {64, 67, 135}, {41, 120, 142}, {34, 167, 132}, {121, 209, 81}, {253, 231, 36}}};

Rgba interpolate(const Anchors& anchors, double t) {
  if (!(t >= 0.0)) t = 0.0;  // also catches NaN
  t = std::min(t, 1.0);
  const double s = t * (anchors.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(s), anchors.size() - 2);
  const double w = s - static_cast<double>(k);
  Rgba out;
  std::uint8_t* channels[3] = {&out.r, &out.g, &out.b};
  for (int c = 0; c < 3; ++c) {
    const double v = anchors[k][c] * (1 - w) + anchors[k + 1][c] * w;
    *channels[c] = static_cast<std::uint8_t>(std::lround(v));
  }
  return out;
}

}  // namespace

Rgba cividis(double t) { return interpolate(cividis_anchors, t); }
Rgba viridis(double t) { return interpolate(viridis_anchors, t); }

}  // namespace granbox::render
