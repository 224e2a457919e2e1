#pragma once
// Off-screen renderer of Snapshots: a top view of the cell with grains, intruders, walls,
// force chains (load-bearing bright and thick, dissipative dark and thin), optional velocity
// arrows, heat map and ROI, and a time stamp, scale bar and colour bar.
//
//   granbox::render::Renderer renderer;                 // throws if no GL context
//   Image frame = renderer.render(snapshot, options);   // then write_png / FrameSink
//
// One Renderer per thread; it makes its context current on every call.
#include <memory>
#include <string>

#include "core/snapshot.h"
#include "render/frame_options.h"
#include "render/gl_context.h"
#include "render/image.h"

namespace granbox::render {

class GlPipeline;

// Wall-clock cost of the last render() call.
struct RenderTimings {
  double build_ms = 0;     // CPU: geometry from the snapshot, ms
  double draw_ms = 0;      // GL: upload + draw until finished, ms
  double readback_ms = 0;  // GL: glReadPixels into the Image, ms
};

class Renderer {
 public:
  // Uses an OSMesa context; throws std::runtime_error (with what to do) when none is available.
  Renderer();
  explicit Renderer(std::unique_ptr<GlContext> context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const Snapshot& snapshot, const FrameOptions& options);
  // Same, reusing `image`'s storage.
  void render_into(const Snapshot& snapshot, const FrameOptions& options, Image& image);

  const RenderTimings& last_timings() const { return timings_; }
  std::string context_description() const { return context_->description(); }

 private:
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<GlPipeline> pipeline_;
  RenderTimings timings_;
};

}  // namespace granbox::render
