// FrameSink: numbered PNG files written off-thread, clear errors, movie through an ffmpeg pipe.
#include "render/frame_sink.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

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

// A stand-in ffmpeg that copies its standard input to its last argument: checks that the pipe
// carries exactly the raw RGB frames, in order.
TEST(FrameSink, MoviePipeCarriesRawRgbFrames) {
  const fs::path dir = fresh_directory("fake_ffmpeg");
  fs::create_directories(dir / "bin");
  const fs::path fake = dir / "bin" / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nfor last in \"$@\"; do :; done\nexec cat > \"$last\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  ScopedPath path((dir / "bin").string() + ":/usr/bin:/bin");
  std::vector<std::uint8_t> expected;
  {
    FrameSink sink({.directory = dir / "frames", .png = false, .movie = dir / "out.raw"});
    ASSERT_TRUE(sink.movie_enabled());
    for (int k = 0; k < 3; ++k) {
      Image frame = filled(10, 6, static_cast<std::uint8_t>(k * 50));
      expected.insert(expected.end(), frame.rgb.begin(), frame.rgb.end());
      sink.submit(std::move(frame));
    }
    sink.finish();
  }
  std::ifstream in(dir / "out.raw", std::ios::binary);
  const std::vector<std::uint8_t> got((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(got.size(), 3u * 10 * 6 * 3);
  EXPECT_EQ(got, expected);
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
    sink.finish();
  }
  ASSERT_TRUE(fs::exists(dir / "out.mp4"));
  EXPECT_GT(fs::file_size(dir / "out.mp4"), 100u);
}

}  // namespace
}  // namespace granbox::render
