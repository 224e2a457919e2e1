// Renders small known scenes with OSMesa and checks pixels. Skips only when no OSMesa context
// can be created.
#include <gtest/gtest.h>

#include <memory>

#include "render/palette.h"
#include "render/png.h"
#include "render/renderer.h"
#include "stb_image_static.h"
#include "test_scenes.h"

namespace granbox::render {
namespace {

using testing::body;
using testing::contact;
using testing::luminance;
using testing::near;

class RenderPixels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      renderer_ = std::make_unique<Renderer>();
    } catch (const std::runtime_error& e) {
      skip_reason_ = e.what();
    }
  }
  static void TearDownTestSuite() { renderer_.reset(); }
  void SetUp() override {
    if (!renderer_) GTEST_SKIP() << "no OSMesa context: " << skip_reason_;
  }

  // A square cell of side `cell` m in a size x size frame, without overlays or chains.
  static FrameOptions bare(double cell, int size) {
    FrameOptions o;
    o.width = o.height = size;
    o.cell_length_x = o.cell_length_y = cell;
    o.chains = o.time_stamp = o.scale_bar = o.colour_bar = false;
    return o;
  }

  static inline std::unique_ptr<Renderer> renderer_;
  static inline std::string skip_reason_;
};

// 0.1 m cell in 400 px: 0.96 * 400 / 0.1 = 3840 px/m, cell centre at pixel (200, 200).
TEST_F(RenderPixels, IntruderCentreOutlineWallsAndOutside) {
  Snapshot s;
  s.bodies = {body(0, BodyKind::intruder, 0.008, 0.05, 0.05)};
  s.intruder_count = 1;
  const Image image = renderer_->render(s, bare(0.1, 400));
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 400);
  EXPECT_TRUE(near(image.pixel(200, 200), palette::intruder));
  const int edge_x = 200 + static_cast<int>(0.008 * 3840) - 1;  // last pixel inside the rim
  EXPECT_LT(luminance(image.pixel(edge_x, 200)), 40);           // black outline
  EXPECT_TRUE(near(image.pixel(100, 100), palette::plate));
  EXPECT_TRUE(near(image.pixel(6, 200), palette::wall));  // walls: 4 px just outside the cell
  EXPECT_TRUE(near(image.pixel(1, 1), palette::outside));
}

TEST_F(RenderPixels, CavityInALatticeShowsThePlate) {
  Snapshot s;
  const double r = 0.002, spacing = 0.0042;
  for (int row = 0; row * spacing * 0.866 < 0.1; ++row)
    for (int col = 0; col * spacing < 0.1; ++col) {
      const double x = 0.003 + col * spacing + (row % 2) * spacing / 2;
      const double y = 0.003 + row * spacing * 0.866;
      if (std::hypot(x - 0.05, y - 0.05) < 0.012 || x > 0.097 || y > 0.097) continue;
      s.bodies.push_back(body(static_cast<int>(s.bodies.size()), BodyKind::small_grain, r, x, y));
    }
  s.bodies[0].kind = BodyKind::large_grain;  // at (0.003, 0.003)
  s.bodies[0].radius = 0.0025;
  const Image image = renderer_->render(s, bare(0.1, 400));
  auto px = [](double m) { return static_cast<int>(200 + (m - 0.05) * 3840); };
  EXPECT_TRUE(near(image.pixel(200, 200), palette::plate));  // cavity centre
  EXPECT_TRUE(near(image.pixel(px(0.003 + 2 * 0.0042), px(0.1 - 0.003)), palette::small_grain));
  EXPECT_TRUE(near(image.pixel(px(0.003), px(0.1 - 0.003)), palette::large_grain));
  EXPECT_GT(luminance(image.pixel(200, 200)) - luminance(image.pixel(px(0.0114), px(0.097))), 60);
}

// Four touching grains in a row; contact forces 10, 1, 1 N (mean 4 N): only the first is
// load-bearing. 0.05 m cell in 400 px: 7680 px/m.
Snapshot chain_scene() {
  Snapshot s;
  const double r = 0.00225;
  for (int k = 0; k < 4; ++k)
    s.bodies.push_back(body(k, BodyKind::small_grain, r, 0.01 + k * 2 * r, 0.025));
  for (int k = 0; k < 3; ++k)
    s.contacts.push_back(contact(k, k + 1, {0.01 + (2 * k + 1) * r, 0.025}, k == 0 ? 10.0 : 1.0));
  return s;
}

int chain_width_px(const Image& image, int x) {
  int count = 0;
  for (int y = 200 - 15; y <= 200 + 15; ++y)
    if (!near(image.pixel(x, y), palette::small_grain, 6)) ++count;
  return count;
}

TEST_F(RenderPixels, LoadBearingChainBrightAndThickDissipativeDarkAndThin) {
  FrameOptions options = bare(0.05, 400);
  options.chains = true;
  const Image image = renderer_->render(chain_scene(), options);
  auto px = [](double m) { return static_cast<int>(200 + (m - 0.025) * 7680); };
  const double r = 0.00225;
  const int strong_x = px(0.01 + 0.5 * r), weak_x = px(0.01 + 2.5 * r);  // inside grains 0 and 1
  const Rgb strong = image.pixel(strong_x, 199), weak = image.pixel(weak_x, 199);
  EXPECT_GT(luminance(strong), luminance({156, 156, 156}) + 20);  // brighter than the grain
  EXPECT_GT(strong[0], strong[2] + 60);                           // yellow, not grey
  EXPECT_LT(luminance(weak), 90);                                 // darker than the grain
  EXPECT_GT(weak[2], weak[0]);                                    // dark blue
  EXPECT_TRUE(near(image.pixel(strong_x, px(0.025 + 0.6 * r)), palette::small_grain));
  EXPECT_GT(chain_width_px(image, strong_x), chain_width_px(image, weak_x) + 3);
}

TEST_F(RenderPixels, CallerFlagsOverrideTheSplit) {
  FrameOptions options = bare(0.05, 400);
  options.chains = true;
  options.load_bearing = std::vector<char>{0, 0, 1};
  const Image image = renderer_->render(chain_scene(), options);
  auto px = [](double m) { return static_cast<int>(200 + (m - 0.025) * 7680); };
  EXPECT_LT(luminance(image.pixel(px(0.01 + 0.5 * 0.00225), 199)), 90);
  EXPECT_GT(luminance(image.pixel(px(0.01 + 4.5 * 0.00225), 199)), 166);
}

TEST_F(RenderPixels, FollowViewCentresTheIntruders) {
  Snapshot s;
  s.bodies = {body(0, BodyKind::intruder, 0.008, 0.28, 0.2),
              body(1, BodyKind::intruder, 0.008, 0.32, 0.2),
              body(2, BodyKind::small_grain, 0.002, 0.3, 0.2)};
  s.intruder_count = 2;
  FrameOptions options = bare(0.4, 300);
  options.width = 400;
  options.view = ViewMode::follow_intruders;
  options.window_size = 0.1;  // 300 px / 0.1 m = 3000 px/m, centroid (0.3, 0.2) at (200, 150)
  const Image image = renderer_->render(s, options);
  EXPECT_TRUE(near(image.pixel(200, 150), palette::small_grain));
  EXPECT_TRUE(near(image.pixel(200 - 60, 150), palette::intruder));
  EXPECT_TRUE(near(image.pixel(200 + 60, 150), palette::intruder));
}

TEST_F(RenderPixels, RoiOutlineAndVelocityArrow) {
  Snapshot s;
  s.bodies = {body(0, BodyKind::small_grain, 0.00225, 0.01, 0.01)};
  s.bodies[0].velocity = {0.01, 0.0};
  FrameOptions options = bare(0.05, 400);
  options.roi = Rect{0.02, 0.02, 0.03, 0.03};
  options.velocity_arrows = true;
  options.arrow_seconds = 1.0;  // 0.01 m/s -> 10 mm arrow, to (0.02, 0.01)
  const Image image = renderer_->render(s, options);
  EXPECT_TRUE(near(image.pixel(161, 200), palette::roi));       // x = 0.02 m, inside the ROI's y
  EXPECT_TRUE(near(image.pixel(200, 200), palette::plate));     // ROI interior untouched
  EXPECT_TRUE(near(image.pixel(123, 315), palette::velocity));  // shaft at x = 15 mm
}

TEST_F(RenderPixels, OpaqueHeatMapShowsTheMapEnds) {
  FrameOptions options = bare(0.1, 400);
  options.heat_map = ScalarGrid{{0.6, 0.9}, 2, 1, Rect{0, 0, 0.1, 0.1}, 0.6, 0.9, "phi"};
  options.heat_map_opacity = 1.0;
  const Image image = renderer_->render(Snapshot{}, options);
  EXPECT_TRUE(near(image.pixel(100, 200), Rgba{68, 1, 84, 255}));     // viridis(0)
  EXPECT_TRUE(near(image.pixel(300, 200), Rgba{253, 231, 36, 255}));  // viridis(1)
}

TEST_F(RenderPixels, OverlaysDrawOnTheirSide) {
  FrameOptions options = bare(0.05, 300);
  options.width = 481;  // odd on purpose
  const Image without = renderer_->render(chain_scene(), options);
  options.chains = options.time_stamp = options.scale_bar = options.colour_bar = true;
  const Image with = renderer_->render(chain_scene(), options);
  ASSERT_EQ(with.width, 481);
  ASSERT_EQ(with.height, 300);
  ASSERT_EQ(with.rgb.size(), 481u * 300u * 3u);
  EXPECT_FALSE(near(with.pixel(470, 150), palette::outside));  // colour-bar strip
  EXPECT_TRUE(near(without.pixel(470, 150), palette::outside));
}

TEST_F(RenderPixels, PngDecodesToTheSamePixels) {
  FrameOptions options = bare(0.05, 240);
  options.width = 320;
  options.chains = options.time_stamp = options.scale_bar = options.colour_bar = true;
  const Image image = renderer_->render(chain_scene(), options);
  for (int level : {0, 1, 9}) {
    const std::vector<std::uint8_t> png = encode_png(image, level);
    int w = 0, h = 0, channels = 0;
    stbi_uc* decoded =
        stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &channels, 3);
    ASSERT_NE(decoded, nullptr) << stbi_failure_reason();
    EXPECT_EQ(w, 320);
    EXPECT_EQ(h, 240);
    EXPECT_TRUE(std::equal(image.rgb.begin(), image.rgb.end(), decoded)) << "level " << level;
    stbi_image_free(decoded);
  }
}

}  // namespace
}  // namespace granbox::render
