// Renderer benchmark on a synthetic dense packing (bidisperse grains relaxed to small overlaps,
// three intruders with cavities behind them, random exponential contact forces).
//   render_bench [--grains N] [--contacts N] [--size WxH] [--frames N] [--out DIR]
//                [--movie out.mp4] [--example frame.png] [--window m] [--arrows 1]
//                [--extras 1] [--snapshot run/snapshots/snap_X.gbs --cell 0.1x0.1
//                [--fake-contacts 1]] [--png-level L]
// Prints ms per frame for each stage and end-to-end frames/s through FrameSink.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "output/snapshot_io.h"
#include "render/frame_sink.h"
#include "render/png.h"
#include "render/renderer.h"
#include "render/view.h"

namespace {

using namespace granbox;
using namespace granbox::render;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the whole process (all threads, llvmpipe's included) or of this thread, ms.
double cpu_ms(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

struct Settings {
  int grains = 10000;                       // number of grains
  int contacts = 15000;                     // chain segments drawn
  int width = 1920;                         // px
  int height = 1080;                        // px
  int frames = 30;                          // frames per timed loop
  std::string out = "bench_render_frames";  // PNG directory
  std::string movie;                        // optional mp4
  std::string example;                      // optional single PNG
  double window = 0;                  // > 0: follow the intruders with a window of this side, m
  bool arrows = false;                // velocity arrows
  bool extras = false;                // packing-fraction heat map and an ROI outline
  std::string snapshot;               // a run's .gbs file instead of the synthetic scene
  bool fake_contacts = false;         // --snapshot: replace its contacts by --contacts ones
  int png_level = 1;                  // --png-level: the FrameSink's level (0: run-length coder)
  double cell_x = 0.4, cell_y = 0.4;  // cell of --snapshot, m
};

// Pushes overlapping disks apart on a cell list; intruders (first bodies) stay fixed.
void relax(std::vector<BodyState>& bodies, int fixed, double lx, double ly, int sweeps) {
  const double cell = 2 * 0.008;
  const int nx = static_cast<int>(lx / cell) + 1, ny = static_cast<int>(ly / cell) + 1;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nx) * ny);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (auto& g : grid) g.clear();
    for (int k = 0; k < static_cast<int>(bodies.size()); ++k) {
      const auto& p = bodies[k].position;
      grid[std::clamp(int(p.y() / cell), 0, ny - 1) * nx + std::clamp(int(p.x() / cell), 0, nx - 1)]
          .push_back(k);
    }
    for (int k = fixed; k < static_cast<int>(bodies.size()); ++k) {
      BodyState& a = bodies[k];
      const int cx = std::clamp(int(a.position.x() / cell), 0, nx - 1);
      const int cy = std::clamp(int(a.position.y() / cell), 0, ny - 1);
      for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, ny - 1); ++gy)
        for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, nx - 1); ++gx)
          for (int m : grid[gy * nx + gx]) {
            if (m == k) continue;
            const Vec2 d = a.position - bodies[m].position;
            const double dist = d.norm(), overlap = a.radius + bodies[m].radius - dist;
            if (overlap > 0 && dist > 0) a.position += (m < fixed ? 1.0 : 0.5) * overlap * d / dist;
          }
      a.position.x() = std::clamp(a.position.x(), a.radius, lx - a.radius);
      a.position.y() = std::clamp(a.position.y(), a.radius, ly - a.radius);
    }
  }
}

// Contacts between disks closer than a small gap, found on a cell list, with exponentially
// distributed normal forces (mean 0.01 N), up to `limit` of them.
void add_contacts(Snapshot& snap, double lx, double ly, int limit, std::mt19937_64& rng) {
  const double cell = 0.0055;
  const int nx = static_cast<int>(lx / cell) + 1, ny = static_cast<int>(ly / cell) + 1;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nx) * ny);
  auto index = [&](const Vec2& p) {
    return std::clamp(int(p.y() / cell), 0, ny - 1) * nx + std::clamp(int(p.x() / cell), 0, nx - 1);
  };
  for (int k = 0; k < static_cast<int>(snap.bodies.size()); ++k)
    grid[index(snap.bodies[k].position)].push_back(k);
  std::exponential_distribution<double> force(100.0);
  for (int a = 0; a < static_cast<int>(snap.bodies.size()); ++a) {
    const BodyState& p = snap.bodies[a];
    const int cx = std::clamp(int(p.position.x() / cell), 0, nx - 1);
    const int cy = std::clamp(int(p.position.y() / cell), 0, ny - 1);
    for (int gy = std::max(cy - 3, 0); gy <= std::min(cy + 3, ny - 1); ++gy)
      for (int gx = std::max(cx - 3, 0); gx <= std::min(cx + 3, nx - 1); ++gx)
        for (int b : grid[gy * nx + gx]) {
          if (b <= a) continue;
          const Vec2 d = snap.bodies[b].position - p.position;
          if (d.norm() - p.radius - snap.bodies[b].radius > 0.0004) continue;
          ContactRecord c;
          c.i = a;
          c.j = b;
          c.normal = d.normalized();
          c.point = p.position + p.radius * c.normal;
          c.normal_force = force(rng);
          snap.contacts.push_back(c);
          if (static_cast<int>(snap.contacts.size()) >= limit) return;
        }
  }
}

Snapshot synthetic_snapshot(const Settings& s, double& lx, double& ly) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uniform(0, 1);
  Snapshot snap;
  snap.time = 12.5;
  const double large_fraction = 0.64 / 1.64;  // N_large / N_small = 0.64
  const double mean_area = M_PI * ((1 - large_fraction) * 4e-6 + large_fraction * 6.25e-6);
  const double area = (s.grains * mean_area + 3 * M_PI * 0.008 * 0.008) / 0.76;
  ly = std::sqrt(area / 1.0);
  lx = ly;
  const Vec2 intruders[3] = {{0.35 * lx, 0.5 * ly}, {0.25 * lx, 0.42 * ly}, {0.25 * lx, 0.58 * ly}};
  for (int k = 0; k < 3; ++k) {
    BodyState b;
    b.id = k;
    b.kind = BodyKind::intruder;
    b.radius = 0.008;
    b.position = intruders[k];
    b.velocity = {0.0027, 0};
    snap.bodies.push_back(b);
  }
  snap.intruder_count = 3;
  for (int k = 0; k < s.grains; ++k) {
    BodyState b;
    b.id = 3 + k;
    const bool large = uniform(rng) < large_fraction;
    b.kind = large ? BodyKind::large_grain : BodyKind::small_grain;
    b.radius = large ? 0.0025 : 0.002;
    for (;;) {  // leave a cavity behind (at lower x than) each intruder
      b.position = {uniform(rng) * lx, uniform(rng) * ly};
      bool in_cavity = false;
      for (const Vec2& c : intruders) {
        const Vec2 d = b.position - c;
        in_cavity |= (d.x() < 0 && d.x() > -0.05 && std::abs(d.y()) < 0.008 * (1 + d.x() / 0.05)) ||
                     d.norm() < 0.0105;
      }
      if (!in_cavity) break;
    }
    b.velocity = {0.0027 * std::exp(-8 * uniform(rng)), 0.001 * (uniform(rng) - 0.5)};
    snap.bodies.push_back(b);
  }
  relax(snap.bodies, 3, lx, ly, 200);
  add_contacts(snap, lx, ly, s.contacts, rng);
  return snap;
}

// Crude local packing fraction: disk area whose centre lies in each cell / cell area.
ScalarGrid packing_fraction_grid(const Snapshot& snap, double lx, double ly, int n) {
  ScalarGrid grid;
  grid.nx = grid.ny = n;
  grid.bounds = {0, 0, lx, ly};
  grid.values.assign(static_cast<std::size_t>(n) * n, 0.0);
  for (const BodyState& b : snap.bodies) {
    const int ix = std::clamp(int(b.position.x() / lx * n), 0, n - 1);
    const int iy = std::clamp(int(b.position.y() / ly * n), 0, n - 1);
    grid.values[iy * n + ix] += M_PI * b.radius * b.radius / (lx * ly / (n * n));
  }
  return grid;
}

Settings parse(int argc, char** argv) {
  Settings s;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string key = argv[k], value = argv[k + 1];
    if (key == "--grains")
      s.grains = std::stoi(value);
    else if (key == "--contacts")
      s.contacts = std::stoi(value);
    else if (key == "--frames")
      s.frames = std::stoi(value);
    else if (key == "--out")
      s.out = value;
    else if (key == "--movie")
      s.movie = value;
    else if (key == "--example")
      s.example = value;
    else if (key == "--window")
      s.window = std::stod(value);
    else if (key == "--arrows")
      s.arrows = value == "1";
    else if (key == "--extras")
      s.extras = value == "1";
    else if (key == "--png-level")
      s.png_level = std::stoi(value);
    else if (key == "--fake-contacts")
      s.fake_contacts = value == "1";
    else if (key == "--snapshot")
      s.snapshot = value;
    else if (key == "--cell")
      std::sscanf(value.c_str(), "%lfx%lf", &s.cell_x, &s.cell_y);
    else if (key == "--size")
      std::sscanf(value.c_str(), "%dx%d", &s.width, &s.height);
    else
      throw std::invalid_argument("render_bench: unknown option " + key);
  }
  return s;
}

// Renders `frames` frames into a FrameSink; returns frames per second, wall clock.
double end_to_end_fps(Renderer& renderer, const Snapshot& snap, const FrameOptions& options,
                      FrameSinkOptions sink_options, int frames, FrameSinkStats& stats) {
  const auto start = Clock::now();
  FrameSink sink(std::move(sink_options));
  for (int k = 0; k < frames; ++k) {
    Image image = sink.take_buffer();
    renderer.render_into(snap, options, image);
    sink.submit(std::move(image));
  }
  sink.finish();
  stats = sink.stats();
  return frames / (ms_since(start) / 1000.0);
}

}  // namespace

int main(int argc, char** argv) {
  const Settings s = parse(argc, argv);
  double lx = 0, ly = 0;
  auto start = Clock::now();
  Snapshot snap =
      s.snapshot.empty() ? synthetic_snapshot(s, lx, ly) : read_snapshot_file(s.snapshot);
  if (!s.snapshot.empty()) lx = s.cell_x, ly = s.cell_y;
  if (!s.snapshot.empty() && s.fake_contacts) {  // the run's packing, a full chain network
    std::mt19937_64 rng(7);
    snap.contacts.clear();
    add_contacts(snap, lx, ly, s.contacts, rng);
  }
  std::printf("scene: %zu disks, %zu contacts, cell %.3f x %.3f m (built in %.0f ms)\n",
              snap.bodies.size(), snap.contacts.size(), lx, ly, ms_since(start));
  start = Clock::now();
  Renderer renderer;
  std::printf("context: %s (created in %.0f ms); hardware threads %u\n",
              renderer.context_description().c_str(), ms_since(start),
              std::thread::hardware_concurrency());
  FrameOptions options;
  options.width = s.width;
  options.height = s.height;
  options.cell_length_x = lx;
  options.cell_length_y = ly;
  options.velocity_arrows = s.arrows;
  if (s.window > 0) {
    options.view = ViewMode::follow_intruders;
    options.window_size = s.window;
  }
  if (s.extras) {
    options.heat_map = packing_fraction_grid(snap, lx, ly, 24);
    const Vec2 c = intruder_centroid(snap, options);
    options.roi = Rect{c.x() - 0.08, c.y() - 0.08, c.x() + 0.08, c.y() + 0.08};
  }
  Image image = renderer.render(snap, options);  // warm-up
  if (!s.example.empty()) write_png(image, s.example, 9);

  RenderTimings sum;
  const double cpu_start = cpu_ms(CLOCK_PROCESS_CPUTIME_ID);
  for (int k = 0; k < s.frames; ++k) {
    renderer.render_into(snap, options, image);
    sum.build_ms += renderer.last_timings().build_ms;
    sum.draw_ms += renderer.last_timings().draw_ms;
    sum.readback_ms += renderer.last_timings().readback_ms;
  }
  const double n = s.frames;
  const double render_cpu = (cpu_ms(CLOCK_PROCESS_CPUTIME_ID) - cpu_start) / n;
  std::printf(
      "render %dx%d: build %.1f ms, draw %.1f ms, readback %.1f ms per frame (wall);"
      " %.1f ms CPU per frame, all threads\n",
      s.width, s.height, sum.build_ms / n, sum.draw_ms / n, sum.readback_ms / n, render_cpu);
  for (int level : {0, 1, 6}) {
    start = Clock::now();
    const double thread_start = cpu_ms(CLOCK_THREAD_CPUTIME_ID);
    std::size_t bytes = 0;
    for (int k = 0; k < 5; ++k) bytes = encode_png(image, level).size();
    std::printf("PNG encode zlib level %d: %.1f ms per frame (wall), %.1f ms CPU, %.0f KB\n", level,
                ms_since(start) / 5, (cpu_ms(CLOCK_THREAD_CPUTIME_ID) - thread_start) / 5,
                bytes / 1024.0);
  }
  FrameSinkStats stats;
  const double png_fps = end_to_end_fps(
      renderer, snap, options, {.directory = s.out, .zlib_level = s.png_level}, s.frames, stats);
  std::printf(
      "end to end, PNG via FrameSink worker: %.1f frames/s (encode %.1f ms, write %.1f ms,"
      " submit blocked %.1f ms per frame)\n",
      png_fps, stats.encode_ms / n, stats.write_ms / n, stats.blocked_ms / n);
  if (!s.movie.empty()) {
    FrameSinkOptions movie{.directory = s.out, .png = false, .movie = s.movie};
    const double movie_fps = end_to_end_fps(renderer, snap, options, movie, s.frames, stats);
    std::printf("end to end, mp4 via ffmpeg pipe: %.1f frames/s (pipe %.1f ms per frame)%s\n",
                movie_fps, stats.movie_ms / n,
                stats.movie_ms > 0 ? "" : " [ffmpeg missing: PNGs written instead]");
  }
  return 0;
}
