#include "measure/fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/byte_codec.h"

namespace granbox {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr char kMagic[8] = {'G', 'B', 'F', 'I', 'E', 'L', 'D', '1'};

}  // namespace

CoarseField coarse_grain(const Snapshot& s, const CellSpec& cell, const FieldOptions& o) {
  CoarseField f;
  f.time = s.time;
  f.step = s.step;
  f.nx = std::max(1, static_cast<int>(std::lround(cell.length_x / o.spacing)));
  f.ny = std::max(1, static_cast<int>(std::lround(cell.length_y / o.spacing)));
  f.hx = cell.length_x / f.nx;
  f.hy = cell.length_y / f.ny;
  f.x0 = 0.5 * f.hx;
  f.y0 = 0.5 * f.hy;
  const std::size_t nodes = static_cast<std::size_t>(f.nx) * f.ny;
  std::vector<double> area(nodes, 0.0), grain(nodes, 0.0), px(nodes, 0.0), py(nodes, 0.0);
  const double w = o.kernel_width, rc = o.cutoff * w;
  // Truncated, renormalised 2D Gaussian: its integral over the disk |r| < rc is 1.
  const double norm = 1.0 / (2.0 * kPi * w * w * (1.0 - std::exp(-0.5 * o.cutoff * o.cutoff)));
  for (const BodyState& b : s.bodies) {
    const double a = kPi * b.radius * b.radius;
    const bool is_grain = b.kind != BodyKind::intruder;
    const int i0 = std::max(0, static_cast<int>(std::ceil((b.position.x() - rc - f.x0) / f.hx)));
    const int i1 =
        std::min(f.nx - 1, static_cast<int>(std::floor((b.position.x() + rc - f.x0) / f.hx)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((b.position.y() - rc - f.y0) / f.hy)));
    const int j1 =
        std::min(f.ny - 1, static_cast<int>(std::floor((b.position.y() + rc - f.y0) / f.hy)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double dx = f.x0 + i * f.hx - b.position.x(), dy = f.y0 + j * f.hy - b.position.y();
        const double r2 = dx * dx + dy * dy;
        if (r2 >= rc * rc) continue;
        const double g = a * norm * std::exp(-0.5 * r2 / (w * w));
        const std::size_t k = static_cast<std::size_t>(j) * f.nx + i;
        area[k] += g;
        if (!is_grain) continue;
        grain[k] += g;
        px[k] += g * b.velocity.x();
        py[k] += g * b.velocity.y();
      }
  }
  f.packing.resize(nodes);
  f.vx.resize(nodes);
  f.vy.resize(nodes);
  for (std::size_t k = 0; k < nodes; ++k) {
    f.packing[k] = static_cast<float>(area[k]);
    f.vx[k] = grain[k] > 0 ? static_cast<float>(px[k] / grain[k]) : 0.0f;
    f.vy[k] = grain[k] > 0 ? static_cast<float>(py[k] / grain[k]) : 0.0f;
  }
  return f;
}

std::string encode_field(const CoarseField& f) {
  ByteWriter out;
  out.raw(std::string_view(kMagic, sizeof(kMagic)));
  out.value(f.time);
  out.value<std::int64_t>(f.step);
  out.value<std::int32_t>(f.nx);
  out.value<std::int32_t>(f.ny);
  for (double v : {f.x0, f.y0, f.hx, f.hy}) out.value(v);
  for (const std::vector<float>* a : {&f.packing, &f.vx, &f.vy}) out.elements(*a);
  return out.take();
}

CoarseField decode_field(const std::string& in, const std::string& source) {
  ByteReader r(in, "field file '" + source + "' is truncated");
  if (!r.skip_prefix(std::string_view(kMagic, sizeof(kMagic))))
    throw std::runtime_error("'" + source + "' is not a granbox field file");
  CoarseField f;
  f.time = r.value<double>();
  f.step = r.value<std::int64_t>();
  f.nx = r.value<std::int32_t>();
  f.ny = r.value<std::int32_t>();
  f.x0 = r.value<double>();
  f.y0 = r.value<double>();
  f.hx = r.value<double>();
  f.hy = r.value<double>();
  const std::size_t nodes = static_cast<std::size_t>(f.nx) * f.ny;
  if (f.nx < 0 || f.ny < 0 || r.left() != 3 * nodes * sizeof(float))
    throw std::runtime_error("field file '" + source + "' has the wrong size");
  for (std::vector<float>* a : {&f.packing, &f.vx, &f.vy}) r.elements(*a, nodes);
  return f;
}

void write_field_file(const CoarseField& field, const std::string& path) {
  write_file_atomic(path, encode_field(field));
}

std::string field_file_name(std::int64_t step) {
  char name[64];
  std::snprintf(name, sizeof(name), "field_%09lld.gbf", static_cast<long long>(step));
  return name;
}

}  // namespace granbox
