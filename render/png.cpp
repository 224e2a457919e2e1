#include "render/png.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/atomic_file.h"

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
  const uLong crc = crc32(0L, out.data() + start + 4, static_cast<uInt>(data_length + 4));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

std::size_t begin_chunk(std::vector<std::uint8_t>& out, const char type[4]) {
  const std::size_t start = out.size();
  put_u32(out, 0);
  out.insert(out.end(), type, type + 4);
  return start;
}

// Appends the zlib stream of the image rows, each preceded by filter type 0 (none). Rendered
// frames are mostly flat colour, so LZ77 finds the repeats without a row filter; this measured
// both faster and smaller than per-row filter selection (bench/RESULTS.md, "renderer").
void append_image_data(std::vector<std::uint8_t>& out, const Image& image, int level) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, 15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("encode_png: zlib initialisation failed");
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 3;
  const std::size_t start = out.size();
  out.resize(start + deflateBound(&z, static_cast<uLong>((row_bytes + 1) * image.height)));
  z.next_out = out.data() + start;
  z.avail_out = static_cast<uInt>(out.size() - start);
  std::uint8_t filter_none = 0;
  int status = Z_OK;
  for (int y = 0; y < image.height && status == Z_OK; ++y) {
    z.next_in = &filter_none;
    z.avail_in = 1;
    status = deflate(&z, Z_NO_FLUSH);
    z.next_in = const_cast<std::uint8_t*>(image.rgb.data() + y * row_bytes);
    z.avail_in = static_cast<uInt>(row_bytes);
    if (status == Z_OK) status = deflate(&z, Z_NO_FLUSH);
  }
  if (status == Z_OK) status = deflate(&z, Z_FINISH);
  const std::size_t produced = z.total_out;
  deflateEnd(&z);
  if (status != Z_STREAM_END) throw std::runtime_error("encode_png: zlib compression failed");
  out.resize(start + produced);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, int zlib_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != std::size_t(image.width) * image.height * 3)
    throw std::invalid_argument("encode_png: image has no pixels or a wrong buffer size");
  if (zlib_level < 1 || zlib_level > 9)
    throw std::invalid_argument("encode_png: zlib level must be 1-9");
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
