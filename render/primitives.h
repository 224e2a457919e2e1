#pragma once
// The two primitives the GL pipeline draws. Plain data, built on the CPU, uploaded as is.
#include <vector>

#include "render/palette.h"

namespace granbox::render {

// A disk (a == b) or a stroke with round caps, in cell coordinates; 32 bytes.
struct Capsule {
  float ax = 0, ay = 0;  // first end (disk centre), m
  float bx = 0, by = 0;  // second end (== first for a disk), m
  float radius = 0;      // disk radius or stroke half-width, m
  float edge_px = 0;     // width of the outline drawn inside the boundary, px
  Rgba fill;             // interior colour
  Rgba edge;             // outline colour
};

// A vertex of flat-shaded triangles (three per triangle); coordinates in m or px by layer.
struct FlatVertex {
  float x = 0, y = 0;  // m (world layers) or px from the top-left corner (overlay)
  Rgba colour;         // vertex colour
};

// Two triangles covering [x0, x1] x [y0, y1].
void add_rect(std::vector<FlatVertex>& out, float x0, float y0, float x1, float y1, Rgba colour);

// Everything one frame draws, in drawing order.
struct FrameGeometry {
  std::vector<FlatVertex> outside;   // area beyond the walls (the frame is cleared to the plate), m
  std::vector<Capsule> disks;        // grains, then intruders
  std::vector<FlatVertex> heat_map;  // translucent grid cells, m
  std::vector<Capsule> chains;       // dissipative first, load-bearing on top
  std::vector<Capsule> strokes;      // velocity arrows, walls, ROI outline
  std::vector<FlatVertex> overlay;   // panels, text, bars, px (y down)
};

}  // namespace granbox::render
