#pragma once
// The one byte codec of granbox's binary files (run and engine checkpoints, snapshot and field
// files): a value of a trivially copyable type is its raw bytes, a vector a uint64 count then
// its elements. The same machine and build reads what it wrote (no byte-order conversion, not
// portable); every read is bounds-checked, and a short input throws std::runtime_error with
// the reader's message.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/vec2.h"

namespace granbox {

// Types stored as their bytes: trivially copyable ones, and Vec2 (two doubles and nothing
// else; Eigen declares a copy constructor, so the standard trait alone refuses it).
template <class T>
inline constexpr bool kStoredAsBytes = std::is_trivially_copyable_v<T>;
template <>
inline constexpr bool kStoredAsBytes<Vec2> = sizeof(Vec2) == 2 * sizeof(double);

class ByteWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(kStoredAsBytes<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  // A uint64 count, then the elements.
  template <class T>
  void vector(const std::vector<T>& v) {
    value<std::uint64_t>(v.size());
    elements(v);
  }
  // The elements alone (the count is known from elsewhere).
  template <class T>
  void elements(const std::vector<T>& v) {
    static_assert(kStoredAsBytes<T>);
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void raw(std::string_view bytes) { bytes_.append(bytes); }
  std::size_t size() const { return bytes_.size(); }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  // truncated_message: the std::runtime_error's message when the input ends too soon.
  ByteReader(std::string_view bytes, std::string truncated_message)
      : bytes_(bytes), truncated_(std::move(truncated_message)) {}
  template <class T>
  T value() {
    static_assert(kStoredAsBytes<T>);
    T v;
    take(&v, sizeof(T));
    return v;
  }
  // A uint64 count, then the elements.
  template <class T>
  void vector(std::vector<T>& v) {
    const auto n = value<std::uint64_t>();
    if (n > left() / sizeof(T)) throw std::runtime_error(truncated_);
    elements(v, static_cast<std::size_t>(n));
  }
  // n elements (the count is known from elsewhere).
  template <class T>
  void elements(std::vector<T>& v, std::size_t n) {
    static_assert(kStoredAsBytes<T>);
    if (n > left() / sizeof(T)) throw std::runtime_error(truncated_);
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  std::string_view raw(std::size_t n) {
    if (n > left()) throw std::runtime_error(truncated_);
    const std::string_view out = bytes_.substr(at_, n);
    at_ += n;
    return out;
  }
  // Whether the next bytes are `prefix` (consumed if so).
  bool skip_prefix(std::string_view prefix) {
    if (bytes_.substr(at_, prefix.size()) != prefix) return false;
    at_ += prefix.size();
    return true;
  }
  std::size_t left() const { return bytes_.size() - at_; }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void take(void* out, std::size_t n) {
    if (n > left()) throw std::runtime_error(truncated_);
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string_view bytes_;
  std::string truncated_;
  std::size_t at_ = 0;
};

}  // namespace granbox
