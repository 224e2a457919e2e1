// The run-length zlib coder (render/deflate_runs.h): every stream it writes inflates, with
// libdeflate's decoder (which checks the Adler-32 too), to exactly the bytes it was given; and
// PNG level 0 decodes with stb_image to the image's pixels.
#include "render/deflate_runs.h"

#include <gtest/gtest.h>
#include <libdeflate.h>

#include <cstdint>
#include <random>
#include <vector>

#include "render/png.h"
#include "stb_image_static.h"

namespace granbox::render {
namespace {

std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& stream, std::size_t size) {
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  std::vector<std::uint8_t> out(size + 1);
  std::size_t produced = 0;
  const libdeflate_result r = libdeflate_zlib_decompress(d, stream.data(), stream.size(),
                                                         out.data(), out.size(), &produced);
  libdeflate_free_decompressor(d);
  EXPECT_EQ(r, LIBDEFLATE_SUCCESS);
  out.resize(r == LIBDEFLATE_SUCCESS ? produced : 0);
  return out;
}

void expect_round_trip(const std::vector<std::uint8_t>& data, std::size_t pixel, std::size_t row,
                       const char* what) {
  std::vector<std::uint8_t> stream = {0xAA};  // appended after what is there
  append_zlib_runs(data.data(), data.size(), pixel, row, stream);
  ASSERT_EQ(stream.front(), 0xAA) << what;
  stream.erase(stream.begin());
  EXPECT_EQ(inflate(stream, data.size()), data) << what;
}

// Rows as a PNG encoder gives them: a filter byte 0, then 3 bytes per pixel.
std::vector<std::uint8_t> rows(int width, int height, auto&& pixel) {
  std::vector<std::uint8_t> out;
  for (int y = 0; y < height; ++y) {
    out.push_back(0);
    for (int x = 0; x < width; ++x) {
      const std::uint32_t c = pixel(x, y);
      out.insert(out.end(), {std::uint8_t(c >> 16), std::uint8_t(c >> 8), std::uint8_t(c)});
    }
  }
  return out;
}

TEST(DeflateRuns, FlatRunsRowsAndNoiseRoundTrip) {
  std::mt19937 rng(7);
  const int w = 333, h = 71;
  expect_round_trip(rows(w, h, [](int, int) { return 0x202020u; }), 3, 1 + 3 * w, "flat");
  expect_round_trip(rows(w, h, [](int x, int) { return x % 7 < 3 ? 0xff0000u : 0x00ff00u; }), 3,
                    1 + 3 * w, "stripes: rows repeat");
  expect_round_trip(rows(w, h, [](int x, int y) { return std::uint32_t(x * 977 + y * 131); }), 3,
                    1 + 3 * w, "no runs");
  expect_round_trip(rows(w, h, [&](int, int) { return rng() & 0xffffffu; }), 3, 1 + 3 * w,
                    "noise: literals only");
  expect_round_trip(rows(w, h,
                         [&](int x, int y) {
                           return (x / 40 + y / 9) % 3 ? 0x102030u : std::uint32_t(rng() % 3);
                         }),
                    3, 1 + 3 * w, "blocks and near-flat noise");
  // Rows longer than the 32 KB window: only the pixel distance is used.
  const int wide = 12000;
  expect_round_trip(rows(wide, 4, [](int x, int) { return x % 100 < 50 ? 1u : 2u; }), 3,
                    1 + 3 * wide, "row beyond the window");
}

TEST(DeflateRuns, TinyAndEmptyInputs) {
  expect_round_trip({}, 3, 4, "empty");
  expect_round_trip({0}, 3, 4, "one byte");
  expect_round_trip({0, 1, 2, 3}, 3, 4, "one row of one pixel");
  expect_round_trip(std::vector<std::uint8_t>(1000, 9), 3, 0, "no row distance");
  expect_round_trip(std::vector<std::uint8_t>(1000, 9), 0, 0, "no distance at all");
}

TEST(DeflateRuns, PngLevelZeroDecodesToThePixels) {
  std::mt19937 rng(3);
  Image image(257, 33);
  for (std::size_t k = 0; k < image.rgb.size(); ++k)
    image.rgb[k] = static_cast<std::uint8_t>((k / 300) % 5 == 0 ? rng() : 40 + (k / 3000));
  const std::vector<std::uint8_t> png = encode_png(image, 0);
  int w = 0, h = 0, channels = 0;
  stbi_uc* decoded =
      stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &channels, 3);
  ASSERT_NE(decoded, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 257);
  EXPECT_EQ(h, 33);
  EXPECT_TRUE(std::equal(image.rgb.begin(), image.rgb.end(), decoded));
  stbi_image_free(decoded);
}

}  // namespace
}  // namespace granbox::render
