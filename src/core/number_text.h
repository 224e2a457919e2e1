#pragma once
// Numbers in messages: the shortest text that reads back to the same double, and a short
// form (4 significant digits) for derived values. Used by every layer that refuses input.
#include <charconv>
#include <string>

namespace granbox {

// Shortest text that reads back to the same double (std::to_chars): "1", "2e-05", "0.76".
inline std::string format_plain(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

// 4 significant digits, for derived values in messages: "8.717e-05".
inline std::string format_short(double v) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 4);
  return std::string(buffer, result.ptr);
}

}  // namespace granbox
