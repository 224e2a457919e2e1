#include "render/png.h"

#include <libdeflate.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/atomic_file.h"
#include "render/deflate_runs.h"

namespace granbox::render {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  const std::uint8_t bytes[4] = {static_cast<std::uint8_t>(v >> 24),
                                 static_cast<std::uint8_t>(v >> 16),
                                 static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
  out.insert(out.end(), bytes, bytes + 4);
}

// Closes a chunk whose 4-byte length and type start at `start`: fills in the length and
// appends the CRC of type + data.
void end_chunk(std::vector<std::uint8_t>& out, std::size_t start) {
  const std::size_t data_length = out.size() - start - 8;
  for (int k = 0; k < 4; ++k)
    out[start + k] = static_cast<std::uint8_t>(data_length >> (24 - 8 * k));
  put_u32(out, libdeflate_crc32(0, out.data() + start + 4, data_length + 4));
}

std::size_t begin_chunk(std::vector<std::uint8_t>& out, const char type[4]) {
  const std::size_t start = out.size();
  put_u32(out, 0);
  out.insert(out.end(), type, type + 4);
  return start;
}

// Appends the zlib stream of the image rows, each preceded by filter type 0 (none), made by
// the run-length coder (level 0, render/deflate_runs.h: the previous pixel and the pixel above
// as the only matches, about 1.4x faster than libdeflate at level 1 on a 1080p frame) or by
// libdeflate in one call (levels 1-9). Rendered frames are mostly flat colour, so LZ77 finds the
// repeats without a row filter; this measured both faster and smaller than per-row filter
// selection, and libdeflate at level 1 takes about half zlib's time at level 1 for a file 5 %
// larger (bench/RESULTS.md, "renderer").
void append_image_data(std::vector<std::uint8_t>& out, const Image& image, int level) {
  // The rows with their filter bytes, and one compressor per level, kept per thread: a
  // FrameSink worker encodes frame after frame of one size without allocating again.
  thread_local std::vector<std::uint8_t> rows;
  thread_local std::vector<libdeflate_compressor*> compressors(10, nullptr);
  thread_local struct Release {
    ~Release() {
      for (libdeflate_compressor*& c : compressors)
        if (c) libdeflate_free_compressor(c);
    }
  } release;
  (void)release;
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 3;
  rows.resize((row_bytes + 1) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* row = rows.data() + static_cast<std::size_t>(y) * (row_bytes + 1);
    row[0] = 0;
    std::memcpy(row + 1, image.rgb.data() + static_cast<std::size_t>(y) * row_bytes, row_bytes);
  }
  if (level == 0) {
    append_zlib_runs(rows.data(), rows.size(), 3, row_bytes + 1, out);
    return;
  }
  libdeflate_compressor*& compressor = compressors[static_cast<std::size_t>(level)];
  if (!compressor) compressor = libdeflate_alloc_compressor(level);
  if (!compressor) throw std::runtime_error("encode_png: cannot allocate a compressor");
  const std::size_t start = out.size();
  out.resize(start + libdeflate_zlib_compress_bound(compressor, rows.size()));
  const std::size_t produced = libdeflate_zlib_compress(compressor, rows.data(), rows.size(),
                                                        out.data() + start, out.size() - start);
  if (produced == 0) throw std::runtime_error("encode_png: compression failed");
  out.resize(start + produced);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, int zlib_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != std::size_t(image.width) * image.height * 3)
    throw std::invalid_argument("encode_png: image has no pixels or a wrong buffer size");
  if (zlib_level < 0 || zlib_level > 9)
    throw std::invalid_argument("encode_png: zlib level must be 0-9");
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::size_t chunk = begin_chunk(out, "IHDR");
  put_u32(out, static_cast<std::uint32_t>(image.width));
  put_u32(out, static_cast<std::uint32_t>(image.height));
  out.insert(out.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, no filter set, no interlace
  end_chunk(out, chunk);
  chunk = begin_chunk(out, "IDAT");
  append_image_data(out, image, zlib_level);
  end_chunk(out, chunk);
  end_chunk(out, begin_chunk(out, "IEND"));
  return out;
}

void write_bytes_atomic(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  write_file_atomic(path.string(),
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void write_png(const Image& image, const std::filesystem::path& path, int zlib_level) {
  write_bytes_atomic(path, encode_png(image, zlib_level));
}

}  // namespace granbox::render
