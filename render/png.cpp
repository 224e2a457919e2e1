#include "render/png.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace {

thread_local int zlib_level_for_stb = 1;

// STBIW_ZLIB_COMPRESS hook: one zlib deflate; the result is freed by stb with free().
unsigned char* zlib_compress_for_stb(unsigned char* data, int length, int* out_length, int) {
  uLongf capacity = compressBound(static_cast<uLong>(length));
  auto* out = static_cast<unsigned char*>(std::malloc(capacity));
  if (!out) return nullptr;
  if (compress2(out, &capacity, data, static_cast<uLong>(length), zlib_level_for_stb) != Z_OK) {
    std::free(out);
    return nullptr;
  }
  *out_length = static_cast<int>(capacity);
  return out;
}

}  // namespace

#define STBIW_ZLIB_COMPRESS zlib_compress_for_stb
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace granbox::render {
namespace {

// Rendered frames are mostly flat colour: with no row filter, zlib's LZ77 finds the repeats
// directly; this measured both faster and smaller than stb's per-row filter search.
[[maybe_unused]] const bool png_filter_fixed = (stbi_write_force_png_filter = 0, true);

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, int zlib_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != std::size_t(image.width) * image.height * 3)
    throw std::invalid_argument("encode_png: image has no pixels or a wrong buffer size");
  zlib_level_for_stb = zlib_level;
  std::vector<std::uint8_t> out;
  out.reserve(image.rgb.size() / 8);
  if (!stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 3, image.rgb.data(),
                              image.width * 3))
    throw std::runtime_error("encode_png: PNG encoding failed");
  return out;
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f)
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno) +
                             " (choose a writable frames directory)");
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path.string() + " (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
}

void write_png(const Image& image, const std::filesystem::path& path, int zlib_level) {
  write_file_atomically(path, encode_png(image, zlib_level));
}

}  // namespace granbox::render
