#include "render/world_layers.h"

#include <algorithm>
#include <cmath>

#include "core/contact_forces.h"

namespace granbox::render {
namespace {

Capsule stroke(Vec2 a, Vec2 b, double half_width, Rgba colour) {
  Capsule c;
  c.ax = static_cast<float>(a.x());
  c.ay = static_cast<float>(a.y());
  c.bx = static_cast<float>(b.x());
  c.by = static_cast<float>(b.y());
  c.radius = static_cast<float>(half_width);
  c.fill = colour;
  c.edge = colour;
  return c;
}

Capsule disk(const BodyState& body, double px_per_m) {
  const bool intruder = body.kind == BodyKind::intruder;
  const Rgba fill = intruder                             ? palette::intruder
                    : body.kind == BodyKind::large_grain ? palette::large_grain
                                                         : palette::small_grain;
  Capsule c = stroke(body.position, body.position, body.radius, fill);
  const double radius_px = body.radius * px_per_m;
  c.edge = intruder ? palette::intruder_edge : palette::grain_edge;
  c.edge_px = static_cast<float>(intruder ? std::clamp(0.08 * radius_px, 1.5, 4.0)
                                          : std::clamp(0.12 * radius_px, 0.6, 1.5));
  return c;
}

// Whether a disk of `radius` m at `centre` touches the image (a cheap cull for zoomed views).
bool in_view(const View& view, const Vec2& centre, double radius) {
  const double x = view.to_px_x(centre.x()), y = view.to_px_y(centre.y());
  const double r = radius * view.px_per_m + 2;
  return x + r >= 0 && x - r <= view.width && y + r >= 0 && y - r <= view.height;
}

// Orders capsules by the 32 px screen band of their first end, then along x: spatially
// coherent disks cost llvmpipe about 10% less draw time than randomly ordered ones (measured
// with bench/render_bench), and grains do not overlap, so their drawing order does not show.
void sort_by_tile(std::vector<Capsule>::iterator first, std::vector<Capsule>::iterator last,
                  const View& view) {
  auto key = [&](const Capsule& c) {
    const double band = std::floor(view.to_px_y(c.ay) / 32.0);
    return std::pair<double, double>(band, view.to_px_x(c.ax));
  };
  std::sort(first, last, [&](const Capsule& a, const Capsule& b) { return key(a) < key(b); });
}

// Segment(s) of one contact: centre to centre, or centre to contact point for a wall (and for
// a pair whose centres are far apart, as across a periodic boundary).
void contact_segments(const Snapshot& snapshot, const ContactRecord& contact, const View& view,
                      double half_width, Rgba colour, std::vector<Capsule>& out) {
  const int n = static_cast<int>(snapshot.bodies.size());
  if (contact.i < 0 || contact.i >= n || contact.j >= n) return;
  auto add = [&](const Vec2& a, const Vec2& b) {
    if (in_view(view, 0.5 * (a + b), 0.5 * (b - a).norm() + half_width))
      out.push_back(stroke(a, b, half_width, colour));
  };
  const BodyState& a = snapshot.bodies[contact.i];
  if (is_wall(contact.j)) return add(a.position, contact.point);
  const BodyState& b = snapshot.bodies[contact.j];
  if ((b.position - a.position).norm() <= 2.0 * (a.radius + b.radius)) {
    add(a.position, b.position);
  } else {
    add(a.position, contact.point);
    add(b.position, contact.point);
  }
}

// Speed at the 95th percentile of the disks' speeds, m/s (robust to a few rattlers).
double reference_speed(const Snapshot& snapshot) {
  std::vector<double> speeds;
  speeds.reserve(snapshot.bodies.size());
  for (const BodyState& b : snapshot.bodies) speeds.push_back(b.velocity.norm());
  if (speeds.empty()) return 0.0;
  const std::size_t k = (speeds.size() - 1) * 95 / 100;
  std::nth_element(speeds.begin(), speeds.begin() + k, speeds.end());
  return speeds[k];
}

void add_rect_outline(const Rect& r, double half_width, Rgba colour, std::vector<Capsule>& out) {
  const Vec2 p00(r.x_min, r.y_min), p10(r.x_max, r.y_min);
  const Vec2 p11(r.x_max, r.y_max), p01(r.x_min, r.y_max);
  out.push_back(stroke(p00, p10, half_width, colour));
  out.push_back(stroke(p10, p11, half_width, colour));
  out.push_back(stroke(p11, p01, half_width, colour));
  out.push_back(stroke(p01, p00, half_width, colour));
}

}  // namespace

double chain_colour_position(double ratio, bool load_bearing, double ratio_max) {
  if (!load_bearing) return 0.22 * std::clamp(ratio, 0.0, 1.0);
  const double span = std::max(ratio_max - 1.0, 1e-9);
  return 0.78 + 0.22 * std::clamp((ratio - 1.0) / span, 0.0, 1.0);
}

ChainStyle chain_style(double ratio, bool load_bearing, double ratio_max) {
  const Rgba colour = cividis(chain_colour_position(ratio, load_bearing, ratio_max));
  if (!load_bearing) return {colour, 0.07};
  const double span = std::max(ratio_max - 1.0, 1e-9);
  return {colour, 0.16 + 0.22 * std::clamp((ratio - 1.0) / span, 0.0, 1.0)};
}

double mean_grain_radius(const Snapshot& snapshot) {
  double sum = 0.0;
  int count = 0;
  for (const BodyState& b : snapshot.bodies) {
    if (b.kind == BodyKind::intruder) continue;
    sum += b.radius;
    ++count;
  }
  return count > 0 ? sum / count : 2.25e-3;
}

void add_disks(const Snapshot& snapshot, const View& view, FrameGeometry& out) {
  out.disks.reserve(out.disks.size() + snapshot.bodies.size());
  for (bool intruders : {false, true}) {
    const std::size_t first = out.disks.size();
    for (const BodyState& b : snapshot.bodies)
      if ((b.kind == BodyKind::intruder) == intruders && in_view(view, b.position, b.radius))
        out.disks.push_back(disk(b, view.px_per_m));
    sort_by_tile(out.disks.begin() + first, out.disks.end(), view);
  }
}

void add_chains(const Snapshot& snapshot, const FrameOptions& options, const View& view,
                FrameGeometry& out) {
  const std::vector<ContactRecord>& contacts = snapshot.contacts;
  if (contacts.empty()) return;
  const std::vector<char> flags =
      options.load_bearing && options.load_bearing->size() == contacts.size()
          ? *options.load_bearing
          : load_bearing_flags(contacts);
  const double mean = mean_contact_force(contacts);
  const double radius = mean_grain_radius(snapshot);
  const double min_half_width = 0.6 / view.px_per_m;
  out.chains.reserve(out.chains.size() + contacts.size());
  for (bool pass_load_bearing : {false, true}) {
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      if ((flags[k] != 0) != pass_load_bearing) continue;
      const double ratio = mean > 0 ? contact_force_magnitude(contacts[k]) / mean : 0.0;
      const ChainStyle style = chain_style(ratio, flags[k], options.force_ratio_max);
      const double half_width = std::max(style.half_width * radius, min_half_width);
      contact_segments(snapshot, contacts[k], view, half_width, style.colour, out.chains);
    }
  }
}

void add_velocity_arrows(const Snapshot& snapshot, const FrameOptions& options, const View& view,
                         FrameGeometry& out) {
  const double radius = mean_grain_radius(snapshot);
  double seconds = options.arrow_seconds;
  if (!(seconds > 0)) {
    const double speed = reference_speed(snapshot);
    if (!(speed > 0)) return;
    seconds = 4.0 * radius / speed;  // the 95th-percentile speed draws two grain diameters
  }
  const double half_width = std::max(0.08 * radius, 0.5 / view.px_per_m);
  for (const BodyState& b : snapshot.bodies) {
    const Vec2 shaft = b.velocity * seconds;
    const double length = shaft.norm();
    if (length * view.px_per_m < 1.5) continue;
    const Vec2 tip = b.position + shaft;
    const Vec2 back = -shaft / length * std::min(0.35 * length, 1.2 * radius);
    const double c = std::cos(0.5), s = std::sin(0.5);  // head half-angle, rad
    const Vec2 left(c * back.x() - s * back.y(), s * back.x() + c * back.y());
    const Vec2 right(c * back.x() + s * back.y(), -s * back.x() + c * back.y());
    out.strokes.push_back(stroke(b.position, tip, half_width, palette::velocity));
    out.strokes.push_back(stroke(tip, tip + left, half_width, palette::velocity));
    out.strokes.push_back(stroke(tip, tip + right, half_width, palette::velocity));
  }
}

void add_outlines(const FrameOptions& options, const View& view, FrameGeometry& out) {
  const double wall_half = 2.0 / view.px_per_m;  // 4 px wide, drawn just outside the cell
  const Rect walls{-wall_half, -wall_half, options.cell_length_x + wall_half,
                   options.cell_length_y + wall_half};
  add_rect_outline(walls, wall_half, palette::wall, out.strokes);
  if (options.roi) add_rect_outline(*options.roi, 1.5 / view.px_per_m, palette::roi, out.strokes);
}

void add_outside_and_heat_map(const FrameOptions& options, FrameGeometry& out) {
  // The frame is cleared to the plate colour; only the area beyond the walls is painted.
  const float lx = static_cast<float>(options.cell_length_x);
  const float ly = static_cast<float>(options.cell_length_y);
  const float far = 4 * (lx + ly) + 1.0f;  // m, beyond any view
  add_rect(out.outside, -far, -far, far, 0.0f, palette::outside);
  add_rect(out.outside, -far, ly, far, far, palette::outside);
  add_rect(out.outside, -far, 0.0f, 0.0f, ly, palette::outside);
  add_rect(out.outside, lx, 0.0f, far, ly, palette::outside);
  if (!options.heat_map) return;
  const ScalarGrid& grid = *options.heat_map;
  if (grid.nx <= 0 || grid.ny <= 0 || grid.values.size() != std::size_t(grid.nx) * grid.ny) return;
  const double dx = (grid.bounds.x_max - grid.bounds.x_min) / grid.nx;
  const double dy = (grid.bounds.y_max - grid.bounds.y_min) / grid.ny;
  const double span = grid.value_max - grid.value_min;
  const auto alpha =
      static_cast<std::uint8_t>(std::lround(255 * std::clamp(options.heat_map_opacity, 0.0, 1.0)));
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      const double v = grid.values[std::size_t(iy) * grid.nx + ix];
      if (!std::isfinite(v)) continue;
      Rgba colour = viridis(span > 0 ? (v - grid.value_min) / span : 0.5);
      colour.a = alpha;
      const double x0 = grid.bounds.x_min + ix * dx, y0 = grid.bounds.y_min + iy * dy;
      add_rect(out.heat_map, static_cast<float>(x0), static_cast<float>(y0),
               static_cast<float>(x0 + dx), static_cast<float>(y0 + dy), colour);
    }
  }
}

void add_rect(std::vector<FlatVertex>& out, float x0, float y0, float x1, float y1, Rgba colour) {
  const FlatVertex a{x0, y0, colour}, b{x1, y0, colour}, c{x1, y1, colour}, d{x0, y1, colour};
  out.insert(out.end(), {a, b, c, a, c, d});
}

}  // namespace granbox::render
