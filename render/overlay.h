#pragma once
// Screen-space overlays (px, y down): time stamp, scale bar and colour bars, with text from
// stb_easy_font. Pure CPU work.
#include <string>
#include <vector>

#include "core/snapshot.h"
#include "render/frame_options.h"
#include "render/primitives.h"
#include "render/view.h"

namespace granbox::render {

// Integer magnification of the 1-px stb_easy_font glyphs for a frame of this height.
int text_scale(int height_px);

// Appends `text` (ASCII) with its top-left corner at (x, y) px, glyphs magnified by `scale`.
void add_text(std::vector<FlatVertex>& out, float x, float y, const std::string& text, float scale,
              Rgba colour);

// Width of `text` at `scale`, px.
float text_width(const std::string& text, float scale);

// The largest 1, 2 or 5 times a power of ten that is <= length, m.
double nice_length(double length);

// "0.5 mm", "10 mm", "5 cm", "1 m".
std::string format_length(double length);

void add_overlay(const Snapshot& snapshot, const FrameOptions& options, const View& view,
                 FrameGeometry& out);

}  // namespace granbox::render
