#pragma once
// What one frame shows and how large it is. Lengths in metres, sizes in pixels.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace granbox::render {

// Axis-aligned rectangle in the cell's coordinates.
struct Rect {
  double x_min = 0.0;  // m
  double y_min = 0.0;  // m
  double x_max = 0.0;  // m
  double y_max = 0.0;  // m
};

enum class ViewMode {
  whole_cell,        // the whole cell, walls included
  follow_intruders,  // a square window centred on the intruders' centroid
};

// A scalar field on a regular grid (e.g. the local packing fraction), drawn as a heat map.
struct ScalarGrid {
  std::vector<double> values;  // nx * ny values, values[iy * nx + ix], iy = 0 at y_min; NaN = none
  int nx = 0;                  // cells along x
  int ny = 0;                  // cells along y
  Rect bounds;                 // area the grid covers, m
  double value_min = 0.60;     // value at the bottom of the colour map (same unit as values)
  double value_max = 0.90;     // value at the top of the colour map (same unit as values)
  std::string label = "packing fraction";  // colour-bar title (ASCII)
};

struct FrameOptions {
  int width = 1920;                      // image width, px
  int height = 1080;                     // image height, px
  double cell_length_x = 0.4;            // L_x of the cell, m
  double cell_length_y = 0.4;            // L_y of the cell, m
  ViewMode view = ViewMode::whole_cell;  // what part of the cell is shown
  double window_size = 0.15;             // follow_intruders: side of the square kept in view, m
  bool chains = true;                    // force chains between contacting disks
  bool velocity_arrows = false;          // one arrow per disk, from its centre
  double arrow_seconds = 0.0;            // arrow length per speed, m per (m/s) = s; 0: automatic
  bool time_stamp = true;                // "t = ... s" in the top-left corner
  std::string title;                     // text before the time stamp, e.g. "box2d  " (ASCII)
  bool scale_bar = true;                 // length scale in the bottom-left corner
  bool colour_bar = true;   // force colour bar (and heat-map bar) in a strip on the right
  std::optional<Rect> roi;  // region-of-interest outline, m
  std::optional<ScalarGrid> heat_map;  // e.g. packing fraction, drawn translucent over grains
  double heat_map_opacity = 0.55;      // opacity of the heat map, 0-1
  std::optional<std::vector<char>> load_bearing;  // per contact (1: load-bearing); unset:
                                                  // |f| > mean |f| (core/contact_forces.h)
  double force_ratio_max = 4.0;  // |f| / mean |f| at the top of the force colour bar, -
};

// "1920x1080" -> {1920, 1080}; throws std::invalid_argument naming the text otherwise.
std::pair<int, int> parse_frame_size(const std::string& text);

}  // namespace granbox::render
