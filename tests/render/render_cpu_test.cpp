// Renderer pieces that need no GL context: chain split, frame schedule, view, labels, colours.
#include <gtest/gtest.h>

#include "core/contact_forces.h"
#include "render/frame_schedule.h"
#include "render/overlay.h"
#include "render/palette.h"
#include "render/view.h"
#include "render/world_layers.h"
#include "test_scenes.h"

namespace granbox::render {
namespace {

using testing::contact;
using testing::luminance;

TEST(ChainSplit, LoadBearingAboveMeanForceMagnitude) {
  std::vector<ContactRecord> contacts = {contact(0, 1, {0, 0}, 1.0), contact(1, 2, {0, 0}, 2.0),
                                         contact(2, 3, {0, 0}, 3.0), contact(3, -1, {0, 0}, 6.0)};
  // mean |f| = 3 N: only the 6 N contact is above it; 3 N is not strictly above.
  EXPECT_DOUBLE_EQ(mean_contact_force(contacts), 3.0);
  EXPECT_EQ(load_bearing_flags(contacts), (std::vector<char>{0, 0, 0, 1}));
  contacts[0].normal_force = 3.0;
  contacts[0].tangential_force = -4.0;  // |f| = 5 N; mean becomes 4 N
  EXPECT_DOUBLE_EQ(contact_force_magnitude(contacts[0]), 5.0);
  EXPECT_EQ(load_bearing_flags(contacts), (std::vector<char>{1, 0, 0, 1}));
  EXPECT_TRUE(load_bearing_flags({}).empty());
}

TEST(FrameSchedule, OneFrameEveryHalfSecondOfSamples) {
  FrameSchedule schedule(0.5);
  std::vector<double> frame_times;
  double t = 0.0;
  for (int k = 0; k <= 100; ++k, t += 0.1)  // accumulated sums: 0.1 is not exact in binary
    if (schedule.due(t)) frame_times.push_back(t);
  ASSERT_EQ(frame_times.size(), 21u);  // 0, 0.5, ..., 10 s
  for (std::size_t k = 0; k < frame_times.size(); ++k) EXPECT_NEAR(frame_times[k], 0.5 * k, 1e-9);
}

TEST(FrameSchedule, ASampleThatSkipsIntervalsGivesOneFrame) {
  FrameSchedule schedule(0.5);
  const std::vector<double> samples = {0.0, 0.2, 1.3, 1.4, 1.6, 1.7, 2.0};
  std::vector<double> frames;
  for (double t : samples)
    if (schedule.due(t)) frames.push_back(t);
  EXPECT_EQ(frames, (std::vector<double>{0.0, 1.3, 1.6, 2.0}));
  EXPECT_THROW(FrameSchedule(0.0), std::invalid_argument);
}

TEST(View, WholeCellIsCentredAndFitsTheHeight) {
  FrameOptions options;
  options.width = 400;
  options.height = 200;
  options.colour_bar = false;
  options.cell_length_x = 0.1;
  options.cell_length_y = 0.1;
  const View view = make_view(Snapshot{}, options);
  EXPECT_NEAR(view.px_per_m, 0.96 * 200 / 0.1, 1e-9);
  EXPECT_NEAR(view.to_px_x(0.05), 200.0, 1e-9);
  EXPECT_NEAR(view.to_px_y(0.05), 100.0, 1e-9);
  EXPECT_LT(view.to_px_y(0.06), 100.0);  // y up in the cell, down in the image
}

TEST(View, FrameSizeText) {
  EXPECT_EQ(parse_frame_size("1920x1080"), (std::pair<int, int>{1920, 1080}));
  EXPECT_EQ(parse_frame_size("64x48"), (std::pair<int, int>{64, 48}));
  for (const char* bad : {"1920", "1920x", "x1080", "1920X1080", "1920x1080p", "8x8", "-5x100"})
    EXPECT_THROW(parse_frame_size(bad), std::invalid_argument) << bad;
}

TEST(Labels, ScaleBarLengthsAreRound) {
  EXPECT_DOUBLE_EQ(nice_length(0.08), 0.05);
  EXPECT_DOUBLE_EQ(nice_length(0.013), 0.01);
  EXPECT_DOUBLE_EQ(nice_length(0.0023), 0.002);
  EXPECT_DOUBLE_EQ(nice_length(0.2), 0.2);
  EXPECT_EQ(format_length(0.05), "5 cm");
  EXPECT_EQ(format_length(0.002), "2 mm");
  EXPECT_EQ(format_length(0.0005), "0.5 mm");
  EXPECT_EQ(format_length(2.0), "2 m");
}

TEST(Palette, ForceMapBrightensMonotonicallyAndSplitsAtTheMean) {
  double previous = -1;
  for (int k = 0; k <= 100; ++k) {
    const Rgba c = cividis(k / 100.0);
    const double y = luminance({c.r, c.g, c.b});
    EXPECT_GE(y, previous) << "at t = " << k / 100.0;
    previous = y;
  }
  const Rgba grain = palette::small_grain;
  const double grain_luminance = luminance({grain.r, grain.g, grain.b});
  const ChainStyle weak = chain_style(0.99, false, 4.0), strong = chain_style(1.01, true, 4.0);
  EXPECT_LT(luminance({weak.colour.r, weak.colour.g, weak.colour.b}), grain_luminance - 60);
  EXPECT_GT(luminance({strong.colour.r, strong.colour.g, strong.colour.b}), grain_luminance);
  EXPECT_GT(strong.half_width, 2 * weak.half_width);
  EXPECT_GT(chain_style(4.0, true, 4.0).half_width, strong.half_width);
}

}  // namespace
}  // namespace granbox::render

namespace granbox::render {
namespace {

TEST(ChainGeometry, WallContactsEndAtTheContactPointAndLoadBearingIsDrawnLast) {
  Snapshot s;
  s.bodies = {testing::body(0, BodyKind::small_grain, 0.002, 0.010, 0.020),
              testing::body(1, BodyKind::small_grain, 0.002, 0.014, 0.020),
              testing::body(2, BodyKind::small_grain, 0.002, 0.090, 0.020)};
  s.contacts = {contact(0, 1, {0.012, 0.020}, 6.0),  // load-bearing (mean 3 N)
                contact(0, wall_left, {0.008, 0.020}, 1.0),
                contact(1, 2, {0.052, 0.020}, 2.0)};  // centres 76 mm apart: drawn in halves
  FrameOptions options;
  options.cell_length_x = options.cell_length_y = 0.1;
  const View view = make_view(s, options);
  FrameGeometry g;
  add_chains(s, options, view, g);
  ASSERT_EQ(g.chains.size(), 4u);
  EXPECT_FLOAT_EQ(g.chains[0].ax, 0.010f);  // wall contact: centre -> contact point
  EXPECT_FLOAT_EQ(g.chains[0].bx, 0.008f);
  EXPECT_FLOAT_EQ(g.chains[1].bx, 0.052f);  // far pair: each centre -> contact point
  EXPECT_FLOAT_EQ(g.chains[2].ax, 0.090f);
  EXPECT_FLOAT_EQ(g.chains[2].bx, 0.052f);
  EXPECT_FLOAT_EQ(g.chains[3].ax, 0.010f);  // the load-bearing contact comes last
  EXPECT_FLOAT_EQ(g.chains[3].bx, 0.014f);
  EXPECT_GT(g.chains[3].radius, g.chains[0].radius);
}

}  // namespace
}  // namespace granbox::render
