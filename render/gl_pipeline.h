#pragma once
// The GL side of the renderer: one framebuffer object, two shader programs (flat triangles and
// anti-aliased capsules drawn as instanced quads) and the read-back. Needs a current context.
#include <vector>

#include "render/image.h"
#include "render/primitives.h"

namespace granbox::render {

// clip = position * scale + offset, for positions in m or px.
struct ClipTransform {
  float scale_x = 1, scale_y = 1;    // clip units per position unit
  float offset_x = 0, offset_y = 0;  // clip units
};

class GlPipeline {
 public:
  GlPipeline();
  ~GlPipeline();
  GlPipeline(const GlPipeline&) = delete;
  GlPipeline& operator=(const GlPipeline&) = delete;

  // Binds a width x height colour target and clears it.
  void begin(int width, int height, Rgba clear);
  void draw_triangles(const std::vector<FlatVertex>& vertices, const ClipTransform& transform);
  // px_per_m converts distances in the capsules' unit to pixels (for the smooth edge).
  void draw_capsules(const std::vector<Capsule>& capsules, const ClipTransform& transform,
                     float px_per_m);
  // Waits for the drawing to complete.
  void finish();
  // Copies the target into `image` (resized), top row first.
  void read(Image& image);

 private:
  void resize_target(int width, int height);
  unsigned flat_program_ = 0, capsule_program_ = 0;
  unsigned flat_vao_ = 0, flat_buffer_ = 0;
  unsigned capsule_vao_ = 0, corner_buffer_ = 0, instance_buffer_ = 0;
  unsigned framebuffer_ = 0, colour_target_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace granbox::render
