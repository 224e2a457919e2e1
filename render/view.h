#pragma once
// Maps cell coordinates (m, y up) to image pixels (x right, y down).
#include "core/snapshot.h"
#include "render/frame_options.h"

namespace granbox::render {

struct View {
  int width = 0;             // image width, px
  int height = 0;            // image height, px
  double px_per_m = 1.0;     // scale, px/m
  Vec2 centre{0, 0};         // cell point drawn at the centre of the world area, m
  double world_area_px = 0;  // width of the world area from the left edge, px (strip beyond)

  double to_px_x(double x) const { return world_area_px / 2 + (x - centre.x()) * px_per_m; }
  double to_px_y(double y) const { return height / 2.0 - (y - centre.y()) * px_per_m; }
};

// Width of the strip on the right that holds the colour bars, px (0 when none are drawn).
int colour_bar_strip_px(const FrameOptions& options);

// Centroid of bodies[0, intruder_count); the cell centre when there are no intruders, m.
Vec2 intruder_centroid(const Snapshot& snapshot, const FrameOptions& options);

View make_view(const Snapshot& snapshot, const FrameOptions& options);

}  // namespace granbox::render
