#pragma once
// An 8-bit RGB raster, top row first: what the renderer returns and the PNG/movie writers take.
#include <array>
#include <cstdint>
#include <vector>

namespace granbox::render {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0;                  // px
  int height = 0;                 // px
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row-major, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}

  // Pixel (x, y), x to the right and y downwards from the top-left corner.
  Rgb pixel(int x, int y) const {
    const std::size_t k = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

}  // namespace granbox::render
