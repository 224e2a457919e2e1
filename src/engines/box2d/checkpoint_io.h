#pragma once
// Raw helpers for the box2d engine's checkpoint bytes: values and vectors of trivially
// copyable types as raw bytes (vectors as count, elements). Same machine and build reads what
// it wrote; every read is bounds-checked, nothing is portable.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace granbox::b2checkpoint {

class Writer {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  void vector(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto n = value<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) fail("truncated state");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  void expect_end() const {
    if (at_ != bytes_.size()) fail("trailing bytes after the state");
  }
  [[noreturn]] static void fail(const std::string& why) {
    throw std::runtime_error("box2d checkpoint: " + why);
  }

 private:
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - at_) fail("truncated state");
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace granbox::b2checkpoint
