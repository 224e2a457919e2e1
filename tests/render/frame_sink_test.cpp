// FrameSink: numbered PNG files written off-thread, clear errors, movie through an ffmpeg pipe.
#include "render/frame_sink.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "render/ffmpeg_pipe.h"
#include "stb_image_static.h"
#include "support/readers.h"

namespace granbox::render {
namespace {

namespace fs = std::filesystem;

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("granbox_render_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image filled(int w, int h, std::uint8_t value) {
  Image image(w, h);
  for (std::size_t k = 0; k < image.rgb.size(); ++k)
    image.rgb[k] = static_cast<std::uint8_t>(value + k % 3);
  return image;
}

// Replaces PATH for the lifetime of the object.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& path)
      : old_(std::getenv("PATH") ? std::getenv("PATH") : "") {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() { ::setenv("PATH", old_.c_str(), 1); }

 private:
  std::string old_;
};

TEST(FrameSink, WritesNumberedPngFilesThatDecode) {
  const fs::path dir = fresh_directory("png") / "frames";  // created by the sink
  {
    FrameSink sink({.directory = dir});
    for (int k = 0; k < 3; ++k) sink.submit(filled(64, 48, static_cast<std::uint8_t>(40 * k)));
    sink.finish();
    EXPECT_EQ(sink.stats().frames, 3);
  }
  for (int k = 0; k < 3; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    int w = 0, h = 0, n = 0;
    stbi_uc* pixels = stbi_load((dir / name).c_str(), &w, &h, &n, 3);
    ASSERT_NE(pixels, nullptr) << name;
    EXPECT_EQ(w, 64);
    EXPECT_EQ(h, 48);
    EXPECT_EQ(pixels[0], 40 * k);
    EXPECT_EQ(pixels[4], 40 * k + 1);
    stbi_image_free(pixels);
  }
  EXPECT_FALSE(fs::exists(dir / "frame_000003.png"));
}

// take_buffer() hands back images the worker has written, so rendering the next frame into one
// cannot change a frame still queued: every file holds its own frame, however the buffers turn.
TEST(FrameSink, RecycledBuffersDoNotChangeQueuedFrames) {
  const fs::path dir = fresh_directory("recycle");
  constexpr int kFrames = 12;
  int recycled = 0;
  {
    FrameSink sink({.directory = dir, .queue_capacity = 2});
    EXPECT_TRUE(sink.take_buffer().rgb.empty());  // nothing written yet
    for (int k = 0; k < kFrames; ++k) {
      // Every third frame waits until the worker has written all before it: then a written
      // buffer must come back. The others take whatever is free at once (or a new image).
      const bool wait = k > 0 && k % 3 == 0;
      if (wait)
        while (sink.stats().frames < k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      Image image = sink.take_buffer();
      if (wait) {
        EXPECT_FALSE(image.rgb.empty()) << "frame " << k;
      }
      if (!image.rgb.empty()) {
        ++recycled;
        EXPECT_EQ(image.width, 64);  // a written frame, as it was
        EXPECT_EQ(image.height, 48);
      } else {
        image = Image(64, 48);
      }
      for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = static_cast<std::uint8_t>(10 * k + i % 3);
      sink.submit(std::move(image));
    }
    sink.finish();
    EXPECT_EQ(sink.stats().frames, kFrames);
  }
  for (int k = 0; k < kFrames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    int w = 0, h = 0, n = 0;
    stbi_uc* pixels = stbi_load((dir / name).c_str(), &w, &h, &n, 3);
    ASSERT_NE(pixels, nullptr) << name;
    EXPECT_EQ(pixels[0], 10 * k) << name;
    EXPECT_EQ(pixels[64 * 48 * 3 - 1], 10 * k + 2) << name;
    stbi_image_free(pixels);
  }
  EXPECT_GE(recycled, 3);
}

TEST(FrameSink, UnwritableDirectoryIsAClearError) {
  const fs::path file = fresh_directory("unwritable") / "a_file";
  std::ofstream(file) << "x";
  try {
    FrameSink sink({.directory = file / "frames"});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write frames to"), std::string::npos) << e.what();
  }
}

TEST(FrameSink, MovieWithoutFfmpegWarnsAndStillWritesFrames) {
  const fs::path dir = fresh_directory("no_ffmpeg");
  fs::create_directories(dir / "empty_bin");
  ScopedPath path((dir / "empty_bin").string());
  std::vector<std::string> warnings;
  FrameSink sink({.directory = dir / "frames",
                  .png = false,
                  .movie = dir / "out.mp4",
                  .warn = [&](const std::string& m) { warnings.push_back(m); }});
  sink.submit(filled(16, 16, 0));
  sink.submit(filled(16, 16, 1));
  sink.finish();
  EXPECT_FALSE(sink.movie_enabled());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("ffmpeg not found"), std::string::npos) << warnings[0];
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000001.png"));
  EXPECT_FALSE(fs::exists(dir / "out.mp4"));
}

// BT.601 limited range from the standard's equations in floating point, the reference the
// fixed-point conversion is held to (within one level).
struct Yuv {
  double y, u, v;
};
Yuv bt601(double r, double g, double b) {
  const double ey = (0.299 * r + 0.587 * g + 0.114 * b) / 255.0;
  return {16.0 + 219.0 * ey, 128.0 + 224.0 * (b / 255.0 - ey) / 1.772,
          128.0 + 224.0 * (r / 255.0 - ey) / 1.402};
}

Image uniform(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image image(w, h);
  for (std::size_t k = 0; k < image.rgb.size(); k += 3) {
    image.rgb[k] = r;
    image.rgb[k + 1] = g;
    image.rgb[k + 2] = b;
  }
  return image;
}

TEST(RgbToI420, PrimariesAndGreysMatchBt601LimitedRange) {
  // The standard's 100 % bars: white 235/128/128, black 16/128/128, red 81/90/240, green
  // 145/54/34, blue 41/240/110 (rounded); every other colour against the equations.
  struct Case {
    std::uint8_t r, g, b;
    int y, u, v;
  };
  const Case bars[] = {{255, 255, 255, 235, 128, 128},
                       {0, 0, 0, 16, 128, 128},
                       {255, 0, 0, 81, 90, 240},
                       {0, 255, 0, 145, 54, 34},
                       {0, 0, 255, 41, 240, 110}};
  std::vector<std::uint8_t> out;
  for (const Case& c : bars) {
    rgb_to_i420(uniform(4, 2, c.r, c.g, c.b), out);
    ASSERT_EQ(out.size(), 4u * 2 + 2 * 2);
    EXPECT_NEAR(out[0], c.y, 1) << int(c.r) << " " << int(c.g) << " " << int(c.b);
    EXPECT_NEAR(out[7], c.y, 1);
    EXPECT_NEAR(out[8], c.u, 1);
    EXPECT_NEAR(out[10], c.v, 1);
  }
  for (int r = 0; r < 256; r += 17)
    for (int g = 0; g < 256; g += 51)
      for (int b = 0; b < 256; b += 85) {
        rgb_to_i420(uniform(2, 2, r, g, b), out);
        const Yuv want = bt601(r, g, b);
        EXPECT_NEAR(out[0], want.y, 1.0) << r << " " << g << " " << b;
        EXPECT_NEAR(out[4], want.u, 1.0) << r << " " << g << " " << b;
        EXPECT_NEAR(out[5], want.v, 1.0) << r << " " << g << " " << b;
      }
}

TEST(RgbToI420, ChromaIsTheMeanOfEach2x2BlockAndOddSizesArePaddedBlack) {
  // 3 x 3: the top-left 2 x 2 block red and blue (a column each), the rest white; padded to
  // 4 x 4 with black, which counts in the blocks it enters (as ffmpeg's pad filter did).
  Image image = uniform(3, 3, 255, 255, 255);
  auto set = [&](int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::uint8_t* p = &image.rgb[3 * (y * 3 + x)];
    p[0] = r, p[1] = g, p[2] = b;
  };
  set(0, 0, 255, 0, 0), set(0, 1, 255, 0, 0), set(1, 0, 0, 0, 255), set(1, 1, 0, 0, 255);
  std::vector<std::uint8_t> out;
  rgb_to_i420(image, out);
  ASSERT_EQ(out.size(), 16u + 2 * 4);
  const std::uint8_t* Y = out.data();
  const std::uint8_t* U = Y + 16;
  const std::uint8_t* V = U + 4;
  EXPECT_NEAR(Y[0], 81, 1);                                   // red
  EXPECT_NEAR(Y[1], 41, 1);                                   // blue
  EXPECT_NEAR(Y[2], 235, 1);                                  // white
  EXPECT_EQ(Y[3], 16);                                        // padding column
  for (int x = 0; x < 4; ++x) EXPECT_EQ(Y[12 + x], 16) << x;  // padding row
  const Yuv purple = bt601(127.5, 0, 127.5);                  // mean of red and blue
  EXPECT_NEAR(U[0], purple.u, 1.0);
  EXPECT_NEAR(V[0], purple.v, 1.0);
  const Yuv half_white = bt601(127.5, 127.5, 127.5);  // two white, two padding black
  EXPECT_NEAR(U[1], half_white.u, 1.0);
  EXPECT_NEAR(V[1], half_white.v, 1.0);
  const Yuv quarter = bt601(63.75, 63.75, 63.75);  // one white, three black
  EXPECT_NEAR(U[3], quarter.u, 1.0);
}

TEST(RgbToI420, NoisyImagesOfEverySmallSizeMatchTheDefinitionPixelByPixel) {
  // Every plane sample of random images, 1-9 x 1-7 px, against the equations in floating
  // point: each luma from its pixel, each chroma from the mean of its 2x2 block with padding
  // pixels black, padding luma 16 (within 1 for the 8-bit fixed point).
  std::uint32_t state = 12345;
  auto next = [&] {
    return static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
  };
  std::vector<std::uint8_t> out;
  for (int w = 1; w <= 9; ++w)
    for (int h = 1; h <= 7; ++h) {
      Image image(w, h);
      for (std::uint8_t& b : image.rgb) b = next();
      rgb_to_i420(image, out);
      const int W = w + (w & 1), H = h + (h & 1);
      ASSERT_EQ(out.size(), std::size_t(W) * H * 3 / 2) << w << "x" << h;
      auto px = [&](int x, int y, int c) -> double {
        return x < w && y < h ? image.rgb[3 * (std::size_t(y) * w + x) + c] : 0.0;
      };
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const double want = x < w && y < h ? bt601(px(x, y, 0), px(x, y, 1), px(x, y, 2)).y : 16;
          ASSERT_NEAR(out[std::size_t(y) * W + x], want, 1.0)
              << w << "x" << h << " at " << x << "," << y;
        }
      const std::uint8_t* U = out.data() + std::size_t(W) * H;
      const std::uint8_t* V = U + std::size_t(W) * H / 4;
      for (int cy = 0; cy < H / 2; ++cy)
        for (int cx = 0; cx < W / 2; ++cx) {
          double m[3];
          for (int c = 0; c < 3; ++c)
            m[c] = (px(2 * cx, 2 * cy, c) + px(2 * cx + 1, 2 * cy, c) + px(2 * cx, 2 * cy + 1, c) +
                    px(2 * cx + 1, 2 * cy + 1, c)) /
                   4;
          const Yuv want = bt601(m[0], m[1], m[2]);
          const std::size_t k = std::size_t(cy) * (W / 2) + cx;
          ASSERT_NEAR(U[k], want.u, 1.0) << w << "x" << h << " block " << cx << "," << cy;
          ASSERT_NEAR(V[k], want.v, 1.0) << w << "x" << h << " block " << cx << "," << cy;
        }
    }
}

// A stand-in ffmpeg that copies its standard input to its last argument: checks that the pipe
// carries one I420 frame per frame, in order, of the (even) size it announced.
TEST(FrameSink, MoviePipeCarriesI420Frames) {
  const fs::path dir = fresh_directory("fake_ffmpeg");
  fs::create_directories(dir / "bin");
  const fs::path fake = dir / "bin" / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nfor last in \"$@\"; do :; done\necho \"$@\" > \"$last.args\"\n"
                         "exec cat > \"$last\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  ScopedPath path((dir / "bin").string() + ":/usr/bin:/bin");
  const std::uint8_t grey[3] = {0, 100, 200};
  {
    FrameSink sink({.directory = dir / "frames", .png = false, .movie = dir / "out.raw"});
    ASSERT_TRUE(sink.movie_enabled());
    for (std::uint8_t level : grey) sink.submit(uniform(10, 6, level, level, level));
    sink.finish();
  }
  std::ifstream in(dir / "out.raw", std::ios::binary);
  const std::vector<std::uint8_t> got((std::istreambuf_iterator<char>(in)), {});
  constexpr std::size_t frame = 10 * 6 + 2 * (5 * 3);
  ASSERT_EQ(got.size(), 3 * frame);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(got[k * frame], bt601(grey[k], grey[k], grey[k]).y, 1.0) << k;
    EXPECT_NEAR(got[k * frame + 59], bt601(grey[k], grey[k], grey[k]).y, 1.0) << k;
    EXPECT_EQ(got[k * frame + 60], 128) << k;  // a grey has no colour difference
    EXPECT_EQ(got[(k + 1) * frame - 1], 128) << k;
  }
  std::ifstream args_file(dir / "out.raw.args");
  std::string args((std::istreambuf_iterator<char>(args_file)), {});
  EXPECT_NE(args.find("-pix_fmt yuv420p -s 10x6"), std::string::npos) << args;
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_000000.png"));
}

// ffmpeg exiting early must surface as an exception, not kill the process with SIGPIPE.
TEST(FrameSink, FfmpegDyingIsAnErrorNotACrash) {
  const fs::path dir = fresh_directory("dying_ffmpeg");
  fs::create_directories(dir / "bin");
  const fs::path fake = dir / "bin" / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nexit 3\n";
  fs::permissions(fake, fs::perms::owner_all);
  ScopedPath path((dir / "bin").string() + ":/usr/bin:/bin");
  std::string what;
  try {
    FrameSink sink({.directory = dir / "frames",
                    .png = false,
                    .movie = dir / "out.mp4",
                    .warn = [](const std::string&) {}});
    for (int k = 0; k < 6; ++k) sink.submit(filled(200, 200, static_cast<std::uint8_t>(k)));
    sink.finish();
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("ffmpeg"), std::string::npos) << "got: '" << what << "'";
}

TEST(FrameSink, RealFfmpegWritesAnMp4) {
  if (find_executable("ffmpeg").empty()) GRANBOX_READER_MISSING("ffmpeg is not installed");
  const fs::path dir = fresh_directory("mp4");
  {
    FrameSink sink({.directory = dir / "frames", .png = false, .movie = dir / "out.mp4"});
    for (int k = 0; k < 10; ++k) sink.submit(filled(65, 47, static_cast<std::uint8_t>(k * 20)));
    // Then flat colours, to see them come back through ffmpeg's decoder and its own yuv420p
    // to RGB conversion (odd size: padded to 66 x 48).
    sink.submit(uniform(65, 47, 200, 60, 30));
    sink.submit(uniform(65, 47, 20, 120, 220));
    sink.finish();
  }
  ASSERT_TRUE(fs::exists(dir / "out.mp4"));
  EXPECT_GT(fs::file_size(dir / "out.mp4"), 100u);
  const std::string decode = "ffmpeg -hide_banner -loglevel error -i " +
                             (dir / "out.mp4").string() + " -f rawvideo -pix_fmt rgb24 " +
                             (dir / "back.rgb").string();
  ASSERT_EQ(std::system(decode.c_str()), 0) << decode;
  std::ifstream in(dir / "back.rgb", std::ios::binary);
  const std::vector<std::uint8_t> back((std::istreambuf_iterator<char>(in)), {});
  constexpr std::size_t frame = 66 * 48 * 3;
  ASSERT_EQ(back.size(), 12 * frame);
  const std::uint8_t want[2][3] = {{200, 60, 30}, {20, 120, 220}};
  for (int k = 0; k < 2; ++k) {
    const std::uint8_t* p = &back[(10 + k) * frame + 3 * (20 * 66 + 30)];  // inside the frame
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(p[c], want[k][c], 6) << "frame " << 10 + k << " channel " << c;
  }
}

}  // namespace
}  // namespace granbox::render
