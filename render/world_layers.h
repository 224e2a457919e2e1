#pragma once
// Builds the cell-space layers of a frame (disks, chains, arrows, walls, ROI, heat map) from a
// Snapshot. Pure CPU work, testable without a GL context.
#include "core/snapshot.h"
#include "render/frame_options.h"
#include "render/palette.h"
#include "render/primitives.h"
#include "render/view.h"

namespace granbox::render {

// Colour and half-width of one chain segment: load-bearing bright and thick (widening with
// force), dissipative dark and thin. `ratio` is |f| / mean |f|; widths in units of the mean
// grain radius.
struct ChainStyle {
  Rgba colour;        // segment colour
  double half_width;  // in mean grain radii, -
};
ChainStyle chain_style(double ratio, bool load_bearing, double ratio_max);

// Position on the force colour map (0-1) used for |f| / mean |f| = ratio.
double chain_colour_position(double ratio, bool load_bearing, double ratio_max);

// Mean radius of the grains (intruders excluded), m; 2.25 mm when there are none.
double mean_grain_radius(const Snapshot& snapshot);

void add_disks(const Snapshot& snapshot, const View& view, FrameGeometry& out);
void add_chains(const Snapshot& snapshot, const FrameOptions& options, const View& view,
                FrameGeometry& out);
void add_velocity_arrows(const Snapshot& snapshot, const FrameOptions& options, const View& view,
                         FrameGeometry& out);
void add_outlines(const FrameOptions& options, const View& view, FrameGeometry& out);
void add_outside_and_heat_map(const FrameOptions& options, FrameGeometry& out);

}  // namespace granbox::render
