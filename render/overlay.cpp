#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/contact_forces.h"
#include "render/world_layers.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace granbox::render {
namespace {

constexpr float line_height = 12.0f;  // stb_easy_font line advance at scale 1, px

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// Splits `text` into lines no wider than `width` px at `scale`.
std::vector<std::string> wrap(const std::string& text, float width, float scale) {
  std::istringstream words(text);
  std::vector<std::string> lines;
  std::string word, line;
  while (words >> word) {
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(candidate, scale) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

float add_lines(std::vector<FlatVertex>& out, float x, float y,
                const std::vector<std::string>& lines, float scale) {
  for (const std::string& line : lines) {
    add_text(out, x, y, line, scale, palette::text);
    y += line_height * scale;
  }
  return y;
}

// A panel holding one line of text at the given corner.
void add_label_panel(std::vector<FlatVertex>& out, float x, float y, const std::string& text,
                     float scale) {
  const float pad = 3 * scale;
  add_rect(out, x, y, x + text_width(text, scale) + 2 * pad,
           y + (line_height - 2) * scale + 2 * pad, palette::panel);
  add_text(out, x + pad, y + pad, text, scale, palette::text);
}

void add_scale_bar(const View& view, std::vector<FlatVertex>& out, float scale) {
  const double length = nice_length(0.2 * view.world_area_px / view.px_per_m);
  const float bar_px = static_cast<float>(length * view.px_per_m);
  const std::string label = format_length(length);
  const float pad = 4 * scale, x = pad * 2;
  const float panel_w = std::max(bar_px, text_width(label, scale)) + 2 * pad;
  const float panel_h = (line_height + 4) * scale + 2 * pad;
  const float y = view.height - pad * 2 - panel_h;
  add_rect(out, x, y, x + panel_w, y + panel_h, palette::panel);
  add_text(out, x + pad, y + pad, label, scale, palette::text);
  const float bar_y = y + pad + line_height * scale;
  add_rect(out, x + pad, bar_y, x + pad + bar_px, bar_y + 2 * scale, palette::text);
}

struct BarLayout {
  float x = 0;      // left edge of the column, px
  float width = 0;  // column width, px
  float scale = 1;  // text magnification
};

// Vertical gradient from value_at(0) at the bottom to value_at(1) at the top, with tick labels.
template <class ColourAt>
float add_gradient(std::vector<FlatVertex>& out, const BarLayout& bar, float top, float height,
                   ColourAt colour_at, const std::vector<std::pair<double, std::string>>& ticks) {
  const float bar_w = std::max(8.0f, 0.22f * bar.width), x0 = bar.x + 4 * bar.scale;
  const int slices = 96;
  for (int k = 0; k < slices; ++k) {
    const float y1 = top + height * (1 - float(k) / slices),
                y0 = top + height * (1 - float(k + 1) / slices);
    add_rect(out, x0, y0, x0 + bar_w, y1, colour_at((k + 0.5) / slices));
  }
  for (const auto& [position, label] : ticks) {
    const float y = top + height * static_cast<float>(1 - position);
    add_rect(out, x0 + bar_w, y - bar.scale / 2, x0 + bar_w + 3 * bar.scale, y + bar.scale / 2,
             palette::text);
    add_text(out, x0 + bar_w + 5 * bar.scale, y - 3.5f * bar.scale, label, bar.scale,
             palette::text);
  }
  return top + height;
}

void add_force_bar(const Snapshot& snapshot, const FrameOptions& options, const BarLayout& bar,
                   float height, std::vector<FlatVertex>& out) {
  const float text_w = bar.width - 8 * bar.scale, x = bar.x + 4 * bar.scale;
  float y = add_lines(out, x, 0.06f * height, wrap("contact force / mean force", text_w, bar.scale),
                      bar.scale);
  const double r_max = std::max(options.force_ratio_max, 1.5);
  std::vector<std::pair<double, std::string>> ticks;
  for (int r = 0; r <= static_cast<int>(r_max); ++r)
    ticks.emplace_back(r / r_max,
                       r == static_cast<int>(r_max) ? std::to_string(r) + "+" : std::to_string(r));
  auto colour_at = [&](double position) {
    const double ratio = position * r_max;
    return cividis(chain_colour_position(ratio, ratio > 1.0, r_max));
  };
  y = add_gradient(out, bar, y + 3 * bar.scale, 0.55f * height, colour_at, ticks);
  const double mean = mean_contact_force(snapshot.contacts);
  std::vector<std::string> notes =
      wrap("above 1: load-bearing, below: dissipative", text_w, bar.scale);
  notes.push_back("mean force =");
  notes.push_back(format("%.3g N", mean));
  add_lines(out, x, y + 6 * bar.scale, notes, bar.scale);
}

void add_field_bar(const ScalarGrid& grid, const BarLayout& bar, float height,
                   std::vector<FlatVertex>& out) {
  const float x = bar.x + 4 * bar.scale;
  float y = add_lines(out, x, 0.06f * height,
                      wrap(grid.label, bar.width - 8 * bar.scale, bar.scale), bar.scale);
  const std::vector<std::pair<double, std::string>> ticks{
      {0.0, format("%.3g", grid.value_min)},
      {0.5, format("%.3g", 0.5 * (grid.value_min + grid.value_max))},
      {1.0, format("%.3g", grid.value_max)}};
  add_gradient(out, bar, y + 3 * bar.scale, 0.55f * height, viridis, ticks);
}

}  // namespace

int text_scale(int height_px) {
  return std::max(1, static_cast<int>(std::lround(height_px / 400.0)));
}

void add_text(std::vector<FlatVertex>& out, float x, float y, const std::string& text, float scale,
              Rgba colour) {
  if (text.empty()) return;
  std::vector<char> chars(text.begin(), text.end());
  chars.push_back('\0');
  std::vector<float> buffer(text.size() * 300);  // stb_easy_font: 4 vertices x 4 floats a quad
  unsigned char unused_colour[4] = {0, 0, 0, 255};
  const int quads = stb_easy_font_print(0, 0, chars.data(), unused_colour, buffer.data(),
                                        static_cast<int>(buffer.size() * sizeof(float)));
  for (int q = 0; q < quads; ++q) {
    const float* v = &buffer[static_cast<std::size_t>(q) * 16];  // x, y, z, colour per vertex
    FlatVertex corner[4];
    for (int k = 0; k < 4; ++k)
      corner[k] = {x + v[4 * k] * scale, y + v[4 * k + 1] * scale, colour};
    out.insert(out.end(), {corner[0], corner[1], corner[2], corner[0], corner[2], corner[3]});
  }
}

float text_width(const std::string& text, float scale) {
  std::vector<char> chars(text.begin(), text.end());
  chars.push_back('\0');
  return static_cast<float>(stb_easy_font_width(chars.data())) * scale;
}

double nice_length(double length) {
  if (!(length > 0)) return 0.0;
  const double power = std::pow(10.0, std::floor(std::log10(length)));
  for (double step : {5.0, 2.0, 1.0})
    if (step * power <= length * (1 + 1e-12)) return step * power;
  return power;
}

std::string format_length(double length) {
  if (length >= 1.0) return format("%g m", length);
  if (length >= 0.01 && std::fmod(std::lround(length * 1000), 10) == 0)
    return format("%g cm", std::round(length * 1e4) / 100);
  return format("%g mm", std::round(length * 1e6) / 1000);
}

void add_overlay(const Snapshot& snapshot, const FrameOptions& options, const View& view,
                 FrameGeometry& out) {
  const float scale = static_cast<float>(text_scale(options.height));
  if (options.time_stamp)
    add_label_panel(out.overlay, 8 * scale, 8 * scale,
                    options.title + format("t = %.3f s", snapshot.time), scale);
  if (options.scale_bar) add_scale_bar(view, out.overlay, scale);
  const int strip = colour_bar_strip_px(options);
  if (strip <= 0) return;
  const float left = static_cast<float>(view.world_area_px);
  add_rect(out.overlay, left, 0, static_cast<float>(options.width),
           static_cast<float>(options.height), palette::strip);
  const int bars = (options.chains ? 1 : 0) + (options.heat_map ? 1 : 0);
  const float bar_scale = scale >= 3 ? scale - 1 : scale;  // bar text fits its column
  BarLayout bar{left, static_cast<float>(strip) / bars, bar_scale};
  if (options.chains) {
    add_force_bar(snapshot, options, bar, static_cast<float>(options.height), out.overlay);
    bar.x += bar.width;
  }
  if (options.heat_map) add_field_bar(*options.heat_map, bar, options.height, out.overlay);
}

}  // namespace granbox::render
