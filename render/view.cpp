#include "render/view.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace granbox::render {

int colour_bar_strip_px(const FrameOptions& options) {
  if (!options.colour_bar) return 0;
  const int bars = (options.chains ? 1 : 0) + (options.heat_map ? 1 : 0);
  if (bars == 0) return 0;
  const int per_bar = std::max(160, options.width / 9);
  return std::min(bars * per_bar, options.width / 3);
}

std::pair<int, int> parse_frame_size(const std::string& text) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || x != 'x' ||
      width < 16 || height < 16 || width > 16384 || height > 16384)
    throw std::invalid_argument("frame size '" + text +
                                "' is not WIDTHxHEIGHT in px, each 16-16384 (e.g. 1920x1080)");
  return {width, height};
}

Vec2 intruder_centroid(const Snapshot& snapshot, const FrameOptions& options) {
  const int n = std::min<int>(snapshot.intruder_count, static_cast<int>(snapshot.bodies.size()));
  if (n <= 0) return {options.cell_length_x / 2, options.cell_length_y / 2};
  Vec2 sum(0, 0);
  for (int k = 0; k < n; ++k) sum += snapshot.bodies[k].position;
  return sum / n;
}

View make_view(const Snapshot& snapshot, const FrameOptions& options) {
  if (options.width < 16 || options.height < 16)
    throw std::invalid_argument("frame size " + std::to_string(options.width) + "x" +
                                std::to_string(options.height) + " px is too small (min 16x16)");
  View view;
  view.width = options.width;
  view.height = options.height;
  view.world_area_px = options.width - colour_bar_strip_px(options);
  const double margin = 0.96;  // leaves room for the walls' outer edge
  if (options.view == ViewMode::whole_cell) {
    view.centre = {options.cell_length_x / 2, options.cell_length_y / 2};
    view.px_per_m = margin * std::min(view.world_area_px / options.cell_length_x,
                                      options.height / options.cell_length_y);
  } else {
    if (!(options.window_size > 0)) throw std::invalid_argument("frame window_size must be > 0 m");
    view.centre = intruder_centroid(snapshot, options);
    view.px_per_m =
        std::min(view.world_area_px, static_cast<double>(options.height)) / options.window_size;
  }
  return view;
}

}  // namespace granbox::render
