#pragma once
// Bit sets over the disks and the pair slots, for sleeping (dem_integrator.cpp): which of them
// the force pass evaluates. Ascending iteration, so each thread visits its own range in order.
#include <cstdint>
#include <vector>

namespace granbox::dem {

struct Marks {
  std::vector<std::uint64_t> words;

  void clear(int size) { words.assign((static_cast<std::size_t>(size) + 63) / 64, 0); }
  // Sets bit i; false if it was set already.
  bool set(int i) {
    std::uint64_t& w = words[static_cast<std::size_t>(i) >> 6];
    const std::uint64_t bit = std::uint64_t{1} << (i & 63);
    if (w & bit) return false;
    w |= bit;
    return true;
  }
  // Calls f(i) for every set bit i in [begin, end), ascending.
  template <class F>
  void for_each(int begin, int end, F&& f) const {
    if (begin >= end) return;
    const int first = begin >> 6, last = (end - 1) >> 6;
    for (int w = first; w <= last; ++w) {
      std::uint64_t bits = words[w];
      if (w == first) bits &= ~std::uint64_t{0} << (begin & 63);
      if (w == last) {
        const int n = ((end - 1) & 63) + 1;
        if (n < 64) bits &= (std::uint64_t{1} << n) - 1;
      }
      while (bits) {
        f((w << 6) + __builtin_ctzll(bits));
        bits &= bits - 1;
      }
    }
  }
};

}  // namespace granbox::dem
