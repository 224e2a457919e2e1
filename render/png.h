#pragma once
// PNG encoding (8-bit RGB, unfiltered rows, one zlib stream: render/deflate_runs.h at level 0,
// libdeflate at levels 1-9).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/image.h"

namespace granbox::render {

// PNG bytes of `image`; zlib_level 0 (the run-length coder: fastest, files ~13 % larger than
// level 1's), 1 (libdeflate, fast) to 9 (small). The pixels are the same at every level.
std::vector<std::uint8_t> encode_png(const Image& image, int zlib_level = 0);

// Writes `image` to `path` atomically (core/atomic_file.h); throws std::runtime_error naming
// the path when it cannot.
void write_png(const Image& image, const std::filesystem::path& path, int zlib_level = 0);

// Writes `bytes` to `path` with core's write_file_atomic (temporary file, fsync, rename).
void write_bytes_atomic(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);

}  // namespace granbox::render
