#pragma once
// PNG encoding (8-bit RGB, unfiltered rows, one zlib stream at a fast level).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/image.h"

namespace granbox::render {

// PNG bytes of `image`; zlib_level 1 (fast) to 9 (small).
std::vector<std::uint8_t> encode_png(const Image& image, int zlib_level = 1);

// Writes `image` to `path` (through a temporary file renamed into place); throws
// std::runtime_error naming the path when it cannot.
void write_png(const Image& image, const std::filesystem::path& path, int zlib_level = 1);

// Writes `bytes` to `path` through `path`.tmp and a rename.
void write_file_atomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes);

}  // namespace granbox::render
