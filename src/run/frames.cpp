#include "run/frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#ifdef GRANBOX_HAVE_RENDER
#include "measure/fields.h"
#include "render/frame_options.h"
#include "render/frame_schedule.h"
#include "render/frame_sink.h"
#include "render/png.h"
#include "render/renderer.h"
#endif

namespace granbox {

FrameSettings frame_settings_from_scene(const Scene& scene, const std::string& run_dir) {
  FrameSettings f;
  f.every = scene.output.frames_interval;
  f.width = scene.output.frame_width;
  f.height = scene.output.frame_height;
  f.directory = run_dir + "/frames";
  if (scene.output.movie) f.movie = run_dir + "/frames.mp4";
  return f;
}

FrameObserver::FrameObserver(const Scene& scene, const FrameSettings& settings) {
  try {
    recorder_ = std::make_unique<FrameRecorder>(scene, settings);
  } catch (const std::exception& e) {
    stop(std::string("frames disabled: ") + e.what());
  }
}

FrameObserver::~FrameObserver() = default;

void FrameObserver::stop(const std::string& note) {
  note_ = note;
  std::fprintf(stderr, "warning: %s\n", note_.c_str());
  recorder_.reset();
}

void FrameObserver::on_sample(const SampleView& sample) {
  if (!recorder_) return;
  try {
    recorder_->on_sample(*sample.snapshot);
  } catch (const std::exception& e) {
    stop(std::string("frames stopped at t = ") + std::to_string(sample.snapshot->time) +
         " s: " + e.what());
  }
}

void FrameObserver::on_end(nlohmann::json& summary) {
  if (recorder_) {
    try {
      recorder_->finish();
    } catch (const std::exception& e) {
      note_ = std::string("frame writing failed: ") + e.what();
      std::fprintf(stderr, "warning: %s\n", note_.c_str());
    }
  }
  summary["frames_written"] = recorder_ ? recorder_->frames() : 0;
  if (!note_.empty()) summary["frames_note"] = note_;
}

void FrameObserver::restore_state(const std::string&) {
  if (!recorder_) return;
  recorder_.reset();
  note_ = "frames are not continued after --resume; draw them with granbox render";
}

#ifdef GRANBOX_HAVE_RENDER

namespace {

render::FrameOptions frame_options(const Scene& scene, const FrameSettings& settings) {
  render::FrameOptions o;
  o.width = settings.width;
  o.height = settings.height;
  o.cell_length_x = scene.cell.length_x;
  o.cell_length_y = scene.cell.length_y;
  o.view =
      scene.output.frame_follow ? render::ViewMode::follow_intruders : render::ViewMode::whole_cell;
  o.window_size = scene.output.frame_window;
  o.chains = scene.output.frame_chains;
  o.velocity_arrows = scene.output.frame_velocity;
  if (scene.output.frame_roi) {
    // The fixed region of interest of the measurements.
    const Vec2 c = scene.measure.roi_centre;
    const double h = 0.5 * scene.measure.roi_side;
    o.roi = render::Rect{c.x() - h, c.y() - h, c.x() + h, c.y() + h};
  }
  return o;
}

render::ScalarGrid packing_grid(const Snapshot& snapshot, const Scene& scene) {
  const CoarseField field = coarse_grain(snapshot, scene.cell);
  render::ScalarGrid grid;
  grid.nx = field.nx;
  grid.ny = field.ny;
  grid.values.assign(field.packing.begin(), field.packing.end());
  grid.bounds = {field.x0 - 0.5 * field.hx, field.y0 - 0.5 * field.hy,
                 field.x0 + (field.nx - 0.5) * field.hx, field.y0 + (field.ny - 0.5) * field.hy};
  return grid;
}

}  // namespace

struct FrameRecorder::Impl {
  Impl(const Scene& s, const FrameSettings& settings)
      : scene(s), options(frame_options(s, settings)), schedule(settings.every), sink([&] {
          render::FrameSinkOptions o;
          o.directory = settings.directory;
          o.movie = settings.movie;
          o.movie_fps = 10.0;
          return o;
        }()) {}
  const Scene& scene;
  render::FrameOptions options;
  render::FrameSchedule schedule;
  render::Renderer renderer;
  render::FrameSink sink;
  int frames = 0;
};

FrameRecorder::FrameRecorder(const Scene& scene, const FrameSettings& settings)
    : impl_(std::make_unique<Impl>(scene, settings)) {}

FrameRecorder::~FrameRecorder() = default;

void FrameRecorder::on_sample(const Snapshot& snapshot) {
  if (!impl_->schedule.due(snapshot.time)) return;
  if (impl_->scene.output.frame_packing_map)
    impl_->options.heat_map = packing_grid(snapshot, impl_->scene);
  render::Image image = impl_->sink.take_buffer();
  impl_->renderer.render_into(snapshot, impl_->options, image);
  impl_->sink.submit(std::move(image));
  ++impl_->frames;
}

void FrameRecorder::finish() { impl_->sink.finish(); }

void write_frame_pair(const Scene& scene, const Snapshot& left, const Snapshot& right,
                      const std::string& left_title, const std::string& right_title,
                      const std::string& png_path, int width) {
  FrameSettings settings;
  settings.width = width;
  settings.height =
      std::max(1, static_cast<int>(std::lround(width * scene.cell.length_y / scene.cell.length_x)));
  render::FrameOptions options = frame_options(scene, settings);
  render::Renderer renderer;
  options.title = left_title;
  const render::Image a = renderer.render(left, options);
  options.title = right_title;
  const render::Image b = renderer.render(right, options);
  const int gap = 12;  // px
  render::Image pair(a.width + gap + b.width, std::max(a.height, b.height));
  std::fill(pair.rgb.begin(), pair.rgb.end(), std::uint8_t{255});
  const auto blit = [&pair](const render::Image& img, int x0) {
    for (int y = 0; y < img.height; ++y)
      std::copy_n(img.rgb.begin() + static_cast<std::ptrdiff_t>(y) * img.width * 3, img.width * 3,
                  pair.rgb.begin() + (static_cast<std::ptrdiff_t>(y) * pair.width + x0) * 3);
  };
  blit(a, 0);
  blit(b, a.width + gap);
  render::write_png(pair, png_path);
}

int FrameRecorder::frames() const { return impl_->frames; }

#else  // built without render/

struct FrameRecorder::Impl {};

FrameRecorder::FrameRecorder(const Scene&, const FrameSettings&) {
  throw std::runtime_error(
      "this granbox was built without the renderer (GRANBOX_BUILD_RENDER=OFF); "
      "rebuild with it to write frames");
}
FrameRecorder::~FrameRecorder() = default;
void FrameRecorder::on_sample(const Snapshot&) {}
void write_frame_pair(const Scene&, const Snapshot&, const Snapshot&, const std::string&,
                      const std::string&, const std::string&, int) {
  throw std::runtime_error("this granbox was built without the renderer");
}
void FrameRecorder::finish() {}
int FrameRecorder::frames() const { return 0; }

#endif

}  // namespace granbox
