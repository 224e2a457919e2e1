#pragma once
// The one byte codec of granbox's binary files (run and engine checkpoints, snapshot and field
// files): a value of a trivially copyable type is its raw bytes, a vector a uint64 count then
// its elements. The same machine and build reads what it wrote (no byte-order conversion, not
// portable); every read is bounds-checked, and a short input throws std::runtime_error with
// the reader's message. Files that must not be read when damaged end with a checksum
// (fnv1a64 of every byte before it; seal / unseal below).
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
    if (v.empty()) return;  // data() may be null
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
    if (n > left() / sizeof(T)) fail();
    elements(v, static_cast<std::size_t>(n));
  }
  // n elements (the count is known from elsewhere).
  template <class T>
  void elements(std::vector<T>& v, std::size_t n) {
    static_assert(kStoredAsBytes<T>);
    if (n > left() / sizeof(T)) fail();
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  std::string_view raw(std::size_t n) {
    if (n > left()) fail();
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
  std::size_t offset() const { return at_; }  // bytes read so far
  bool done() const { return at_ == bytes_.size(); }

 private:
  void take(void* out, std::size_t n) {
    if (n > left()) fail();
    if (n == 0) return;  // an empty vector's data() may be null: no memcpy from or to it
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  [[noreturn]] void fail() const {
    throw std::runtime_error(truncated_ + " (at byte " + std::to_string(at_) + ")");
  }
  std::string_view bytes_;
  std::string truncated_;
  std::size_t at_ = 0;
};

// FNV-1a, 64 bit, over bytes (h: the running value; start from kFnvOffset). Every step is a
// bijection of the running value, so a change of any single byte always changes the result.
inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnvOffset) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// Appends the checksum of everything written so far.
inline void seal(ByteWriter& out, std::string& bytes) {
  bytes = out.take();
  const std::uint64_t sum = fnv1a64(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
}

// The bytes before a trailing checksum, after checking it; throws std::runtime_error with
// `what` + why when the input is too short or the checksum differs.
inline std::string_view unseal(std::string_view bytes, const std::string& what) {
  if (bytes.size() < sizeof(std::uint64_t))
    throw std::runtime_error(what + " is truncated (" + std::to_string(bytes.size()) + " bytes)");
  const std::string_view body = bytes.substr(0, bytes.size() - sizeof(std::uint64_t));
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body.size(), sizeof stored);
  if (stored != fnv1a64(body))
    throw std::runtime_error(what +
                             " is damaged: its checksum does not match its contents (changed "
                             "or cut short after it was written)");
  return body;
}

}  // namespace granbox
