#pragma once
// Typed, checked access to one table of a parsed scene document. Every failure throws
// InputError naming the file, the line (0 for a --set override) and the dotted key.
#include <toml++/toml.h>

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/number_text.h"
#include "core/vec2.h"

namespace granbox::scene_detail {

// Source name given to --set overrides when they are parsed; marks their nodes.
inline constexpr std::string_view kOverrideSource = "--set";

// Turns a toml++ source region into the file/line of an InputError.
class Locator {
 public:
  explicit Locator(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& key, const toml::source_region& where,
                         const std::string& message) const;
  [[noreturn]] void fail(const std::string& key, int line, const std::string& message) const;

 private:
  std::string file_;
};

// An allowed interval of a floating-point value.
struct Range {
  double min = -std::numeric_limits<double>::infinity();  // lower bound
  bool min_inclusive = true;                              // lower bound allowed
  double max = std::numeric_limits<double>::infinity();   // upper bound
  bool max_inclusive = true;                              // upper bound allowed

  bool contains(double v) const;
  std::string describe() const;  // e.g. "> 0", "in (0, 1]"
};
Range positive();      // (0, inf)
Range non_negative();  // [0, inf)
Range interval(double lo, bool lo_in, double hi, bool hi_in);

// Shortest text that reads back to the same double, in TOML float syntax ("1.0", "2e-05");
// format_plain (core/number_text.h) leaves integral values bare ("1"), for messages.
std::string format_number(double v);
using granbox::format_plain;
using granbox::format_short;

// One table of the document (possibly absent: then every getter finds nothing).
class Section {
 public:
  Section(const Locator& locator, const toml::table* table, std::string path);

  const std::string& path() const { return path_; }
  std::string dotted(std::string_view key) const;
  bool has(std::string_view key) const { return node(key) != nullptr; }
  const toml::node* node(std::string_view key) const;
  Section sub(std::string_view key) const;  // a sub-table (absent: empty section)
  const toml::table* table() const { return table_; }

  // Each getter leaves `out` untouched and returns false when the key is absent.
  bool number(std::string_view key, double& out, const Range& range = {}) const;
  bool integer(std::string_view key, std::int64_t& out, std::int64_t min,
               std::int64_t max = std::numeric_limits<std::int64_t>::max()) const;
  bool integer(std::string_view key, int& out, int min,
               int max = std::numeric_limits<int>::max()) const;
  bool boolean(std::string_view key, bool& out) const;
  bool string(std::string_view key, std::string& out) const;
  // A string out of a fixed list; returns its index in `allowed`.
  bool choice(std::string_view key, const std::vector<std::string_view>& allowed,
              std::size_t& index) const;
  bool point(std::string_view key, Vec2& out) const;                    // [x, y]
  bool point_list(std::string_view key, std::vector<Vec2>& out) const;  // [[x, y], ...]

  // Refuses the key's value (or, when the key is absent, the table) with a message.
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // Refuses `reported_key` (dotted, possibly absent from the file) at the location of `key`.
  [[noreturn]] void fail_at(std::string_view key, const std::string& reported_key,
                            const std::string& message) const;

 private:
  double to_number(std::string_view key, const toml::node& n) const;
  Vec2 to_point(std::string_view key, const toml::node& n) const;
  [[noreturn]] void wrong_type(std::string_view key, const toml::node& n,
                               std::string_view expected) const;

  const Locator* locator_;
  const toml::table* table_;
  std::string path_;
};

// 'unknown <what> "name" (did you mean "x"?); allowed: "a", "b"'.
std::string unknown_name_message(std::string_view what, const std::string& name,
                                 const std::vector<std::string_view>& allowed);

// "a string", "an integer", ... for messages.
std::string describe_type(const toml::node& n);

}  // namespace granbox::scene_detail
