#pragma once
// The GL side of the renderer: one framebuffer object, three shader programs (flat triangles,
// anti-aliased capsules drawn as instanced triangles, and the same for disks) and the
// read-back. Needs a current context.
#include <cstddef>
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
  // The same for capsules with a == b (disks), through a cheaper program: the same pixels.
  void draw_disks(const std::vector<Capsule>& disks, const ClipTransform& transform,
                  float px_per_m);
  // Waits for the drawing to complete.
  void finish();
  // Copies the target into `image` (resized), top row first.
  void read(Image& image);

 private:
  // A vertex array with its own vertex (flat) or instance (capsule) buffer. Each draw of a
  // frame takes a slot of its own: re-filling a buffer that a draw of the same frame still
  // reads makes llvmpipe rasterise everything queued so far and wait for it (a flush per
  // layer), while distinct buffers keep the whole frame in one batch. Same pixels.
  struct Slot {
    unsigned vao = 0, buffer = 0;
  };
  Slot& next_slot(std::vector<Slot>& slots, std::size_t& used, bool capsule);
  void draw_instances(unsigned program, const std::vector<Capsule>& capsules,
                      const ClipTransform& transform, float px_per_m);
  void resize_target(int width, int height);
  unsigned flat_program_ = 0, capsule_program_ = 0, disk_program_ = 0;
  unsigned corner_buffer_ = 0;
  std::vector<Slot> flat_slots_, capsule_slots_;
  std::size_t flat_used_ = 0, capsule_used_ = 0;
  unsigned framebuffer_ = 0, colour_target_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace granbox::render
