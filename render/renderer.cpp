#include "render/renderer.h"

#include <chrono>

#include "render/gl_pipeline.h"
#include "render/overlay.h"
#include "render/view.h"
#include "render/world_layers.h"

namespace granbox::render {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Cell metres to clip space, y flipped so that GL row 0 is the image's top row.
ClipTransform world_to_clip(const View& v) {
  const float sx = static_cast<float>(2 * v.px_per_m / v.width);
  const float sy = static_cast<float>(2 * v.px_per_m / v.height);
  const double centre_px = v.world_area_px / 2;  // world centre's x in px
  const float ox = static_cast<float>(2 * centre_px / v.width - 1 - sx * v.centre.x());
  return {sx, -sy, ox, static_cast<float>(sy * v.centre.y())};
}

// Overlay pixels (y down) to clip space, with the same flip.
ClipTransform pixels_to_clip(const View& v) {
  return {2.0f / v.width, 2.0f / v.height, -1.0f, -1.0f};
}

FrameGeometry build_geometry(const Snapshot& snapshot, const FrameOptions& options,
                             const View& view) {
  FrameGeometry g;
  add_outside_and_heat_map(options, g);
  add_disks(snapshot, view, g);
  if (options.chains) add_chains(snapshot, options, view, g);
  if (options.velocity_arrows) add_velocity_arrows(snapshot, options, view, g);
  add_outlines(options, view, g);
  add_overlay(snapshot, options, view, g);
  return g;
}

}  // namespace

Renderer::Renderer() : Renderer(make_osmesa_context()) {}

Renderer::Renderer(std::unique_ptr<GlContext> context) : context_(std::move(context)) {
  context_->make_current();
  pipeline_ = std::make_unique<GlPipeline>();
}

Renderer::~Renderer() {
  context_->make_current();
  pipeline_.reset();
}

Image Renderer::render(const Snapshot& snapshot, const FrameOptions& options) {
  Image image;
  render_into(snapshot, options, image);
  return image;
}

void Renderer::render_into(const Snapshot& snapshot, const FrameOptions& options, Image& image) {
  auto start = Clock::now();
  const View view = make_view(snapshot, options);
  const FrameGeometry g = build_geometry(snapshot, options, view);
  timings_.build_ms = ms_since(start);

  start = Clock::now();
  context_->make_current();
  const ClipTransform world = world_to_clip(view);
  const float px_per_m = static_cast<float>(view.px_per_m);
  pipeline_->begin(options.width, options.height, palette::plate);
  pipeline_->draw_triangles(g.outside, world);
  pipeline_->draw_disks(g.disks, world, px_per_m);
  pipeline_->draw_triangles(g.heat_map, world);
  pipeline_->draw_capsules(g.chains, world, px_per_m);
  pipeline_->draw_capsules(g.strokes, world, px_per_m);
  pipeline_->draw_triangles(g.overlay, pixels_to_clip(view));
  pipeline_->finish();
  timings_.draw_ms = ms_since(start);

  start = Clock::now();
  pipeline_->read(image);
  timings_.readback_ms = ms_since(start);
}

}  // namespace granbox::render
