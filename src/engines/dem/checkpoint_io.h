#pragma once
// Raw little helpers for the dem engine's checkpoint bytes: a magic string, then vectors as
// (count, raw elements). Same machine and build reads what it wrote; checked, not portable.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace granbox::dem {

class StateWriter {
 public:
  template <class T>
  void value(const T& v) {
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    value<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T value() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  template <class T>
  void vector(std::vector<T>& v) {
    const auto n = value<std::uint64_t>();
    need(n * sizeof(T));
    v.resize(n);
    std::memcpy(static_cast<void*>(v.data()), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (at_ + n > bytes_.size()) throw std::runtime_error("dem checkpoint: truncated state");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace granbox::dem
