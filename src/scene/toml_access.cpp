#include "scene/toml_access.h"

#include <charconv>
#include <cmath>

#include "scene/nearest_name.h"

namespace granbox::scene_detail {

void Locator::fail(const std::string& key, const toml::source_region& where,
                   const std::string& message) const {
  if (where.path && *where.path == kOverrideSource) {
    fail(key, 0, message + " (given by --set)");
  }
  fail(key, static_cast<int>(where.begin.line), message);
}

void Locator::fail(const std::string& key, int line, const std::string& message) const {
  throw InputError(file_, line, key, message);
}

bool Range::contains(double v) const {
  const bool above = min_inclusive ? v >= min : v > min;
  const bool below = max_inclusive ? v <= max : v < max;
  return above && below;  // false for NaN
}

std::string Range::describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    return std::string("in ") + (min_inclusive ? "[" : "(") + format_plain(min) + ", " +
           format_plain(max) + (max_inclusive ? "]" : ")");
  }
  if (has_min) return (min_inclusive ? ">= " : "> ") + format_plain(min);
  if (has_max) return (max_inclusive ? "<= " : "< ") + format_plain(max);
  return "a finite number";
}

Range positive() { return interval(0.0, false, std::numeric_limits<double>::infinity(), true); }
Range non_negative() { return interval(0.0, true, std::numeric_limits<double>::infinity(), true); }
Range interval(double lo, bool lo_in, double hi, bool hi_in) { return {lo, lo_in, hi, hi_in}; }

std::string format_number(double v) {
  std::string text = format_plain(v);
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";  // keep it a TOML float
  return text;
}

std::string unknown_name_message(std::string_view what, const std::string& name,
                                 const std::vector<std::string_view>& allowed) {
  std::string message = "unknown " + std::string(what) + " \"" + name + "\"";
  const std::string suggestion = nearest_name(name, allowed);
  if (!suggestion.empty()) message += " (did you mean \"" + suggestion + "\"?)";
  message += "; allowed: ";
  for (std::size_t k = 0; k < allowed.size(); ++k) {
    message += (k ? ", \"" : "\"") + std::string(allowed[k]) + "\"";
  }
  return message;
}

std::string describe_type(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

Section::Section(const Locator& locator, const toml::table* table, std::string path)
    : locator_(&locator), table_(table), path_(std::move(path)) {}

std::string Section::dotted(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const toml::node* Section::node(std::string_view key) const {
  return table_ ? table_->get(key) : nullptr;
}

Section Section::sub(std::string_view key) const {
  const toml::node* n = node(key);
  if (n && !n->is_table()) wrong_type(key, *n, "a table");
  return Section(*locator_, n ? n->as_table() : nullptr, dotted(key));
}

void Section::fail(std::string_view key, const std::string& message) const {
  fail_at(key, dotted(key), message);
}

void Section::fail_at(std::string_view key, const std::string& reported_key,
                      const std::string& message) const {
  if (const toml::node* n = node(key)) locator_->fail(reported_key, n->source(), message);
  if (table_) locator_->fail(reported_key, table_->source(), message);
  locator_->fail(reported_key, 0, message);
}

void Section::wrong_type(std::string_view key, const toml::node& n,
                         std::string_view expected) const {
  locator_->fail(dotted(key), n.source(),
                 "expected " + std::string(expected) + ", got " + describe_type(n));
}

double Section::to_number(std::string_view key, const toml::node& n) const {
  double v = 0.0;
  if (const auto* f = n.as_floating_point()) {
    v = f->get();
  } else if (const auto* i = n.as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    wrong_type(key, n, "a number (float or integer)");
  }
  if (!std::isfinite(v)) locator_->fail(dotted(key), n.source(), "must be a finite number");
  return v;
}

bool Section::number(std::string_view key, double& out, const Range& range) const {
  const toml::node* n = node(key);
  if (!n) return false;
  const double v = to_number(key, *n);
  if (!range.contains(v)) {
    locator_->fail(dotted(key), n->source(),
                   "must be " + range.describe() + " (got " + format_plain(v) + ")");
  }
  out = v;
  return true;
}

bool Section::integer(std::string_view key, std::int64_t& out, std::int64_t min,
                      std::int64_t max) const {
  const toml::node* n = node(key);
  if (!n) return false;
  const auto* i = n->as_integer();
  if (!i) wrong_type(key, *n, "an integer");
  const std::int64_t v = i->get();
  if (v < min || v > max) {
    std::string bounds = ">= " + std::to_string(min);
    if (v > max || max < std::numeric_limits<int>::max()) {
      bounds = "in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    }
    locator_->fail(dotted(key), n->source(),
                   "must be " + bounds + " (got " + std::to_string(v) + ")");
  }
  out = v;
  return true;
}

bool Section::integer(std::string_view key, int& out, int min, int max) const {
  std::int64_t v = 0;
  if (!integer(key, v, min, max)) return false;
  out = static_cast<int>(v);
  return true;
}

bool Section::boolean(std::string_view key, bool& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  const auto* b = n->as_boolean();
  if (!b) wrong_type(key, *n, "a boolean (true or false)");
  out = b->get();
  return true;
}

bool Section::string(std::string_view key, std::string& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  const auto* s = n->as_string();
  if (!s) wrong_type(key, *n, "a string");
  out = s->get();
  return true;
}

bool Section::choice(std::string_view key, const std::vector<std::string_view>& allowed,
                     std::size_t& index) const {
  std::string value;
  if (!string(key, value)) return false;
  for (std::size_t k = 0; k < allowed.size(); ++k) {
    if (allowed[k] == value) {
      index = k;
      return true;
    }
  }
  fail(key, unknown_name_message("value", value, allowed));
}

Vec2 Section::to_point(std::string_view key, const toml::node& n) const {
  const auto* a = n.as_array();
  if (!a || a->size() != 2) {
    locator_->fail(dotted(key), n.source(),
                   "expected a point [x, y] (two numbers, m), got " +
                       (a ? "an array of " + std::to_string(a->size()) : describe_type(n)));
  }
  return {to_number(key, *a->get(0)), to_number(key, *a->get(1))};
}

bool Section::point(std::string_view key, Vec2& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  out = to_point(key, *n);
  return true;
}

bool Section::point_list(std::string_view key, std::vector<Vec2>& out) const {
  const toml::node* n = node(key);
  if (!n) return false;
  const auto* a = n->as_array();
  if (!a) wrong_type(key, *n, "an array of points [[x, y], ...]");
  std::vector<Vec2> points;
  for (const toml::node& element : *a) points.push_back(to_point(key, element));
  out = std::move(points);
  return true;
}

}  // namespace granbox::scene_detail
