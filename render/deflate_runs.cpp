#include "render/deflate_runs.h"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <queue>
#include <stdexcept>

namespace granbox::render {
namespace {

constexpr int kLitLen = 286;  // literal/length symbols 0-285 (256: end of block)
constexpr int kDist = 30;
constexpr int kCodeLen = 19;
constexpr std::size_t kMaxMatch = 258;
constexpr std::size_t kMaxDistance = 32768;

constexpr std::array<std::uint16_t, 29> kLengthBase = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                                       15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                                       67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<std::uint8_t, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<std::uint16_t, 30> kDistBase = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<std::uint8_t, 30> kDistExtra = {0, 0, 0,  0,  1,  1,  2,  2,  3,  3,
                                                     4, 4, 5,  5,  6,  6,  7,  7,  8,  8,
                                                     9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order in which the code-length code's lengths are sent (RFC 1951, 3.2.7).
constexpr std::array<std::uint8_t, kCodeLen> kCodeLenOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                              11, 4,  12, 3, 13, 2, 14, 1, 15};

struct Code {
  std::uint16_t bits = 0;  // bit-reversed, ready for the LSB-first stream
  std::uint8_t length = 0;
};

// A per-thread buffer that grows to the largest size asked and is never value-initialised
// (std::vector's resize would write zeros over all of it, faulting in every page).
template <typename T>
class Scratch {
 public:
  T* get(std::size_t n) {
    if (n > capacity_) {
      data_.reset(new T[n]);  // default-initialised: untouched pages stay unmapped
      capacity_ = n;
    }
    return data_.get();
  }

 private:
  std::unique_ptr<T[]> data_;
  std::size_t capacity_ = 0;
};

// Huffman code lengths for `freq` (symbols with frequency 0 get length 0), none above `limit`.
// Frequencies are halved until the tree fits, which costs a little compression only in the
// rare case where it does not fit at once. A single used symbol gets a partner, so that every
// code is complete.
void code_lengths(const std::uint32_t* freq_in, int n, int limit, std::uint8_t* lengths) {
  std::vector<std::uint64_t> freq(freq_in, freq_in + n);
  int used = 0;
  for (int s = 0; s < n; ++s) used += freq[s] > 0;
  if (used == 0) freq[0] = 1, used = 1;
  if (used == 1) {
    const int only = static_cast<int>(
        std::find_if(freq.begin(), freq.end(), [](std::uint64_t f) { return f > 0; }) -
        freq.begin());
    freq[only == 0 ? 1 : 0] = 1;
  }
  for (;;) {
    // Nodes 0..n-1 are the symbols; internal nodes follow. parent[] gives the depths.
    std::vector<int> parent(2 * n, -1);
    using Item = std::pair<std::uint64_t, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    for (int s = 0; s < n; ++s)
      if (freq[s] > 0) heap.push({freq[s], s});
    int next = n;
    while (heap.size() > 1) {
      const Item a = heap.top();
      heap.pop();
      const Item b = heap.top();
      heap.pop();
      parent[a.second] = parent[b.second] = next;
      heap.push({a.first + b.first, next++});
    }
    std::vector<int> depth(2 * n, 0);
    for (int node = next - 2; node >= 0; --node)
      if (parent[node] >= 0) depth[node] = depth[parent[node]] + 1;
    int longest = 0;
    for (int s = 0; s < n; ++s) {
      lengths[s] = freq[s] > 0 ? static_cast<std::uint8_t>(depth[s]) : 0;
      longest = std::max(longest, static_cast<int>(lengths[s]));
    }
    if (longest <= limit) return;
    for (std::uint64_t& f : freq)
      if (f > 0) f = (f + 1) / 2;
  }
}

// Canonical codes from lengths (RFC 1951, 3.2.2), bit-reversed.
void canonical_codes(const std::uint8_t* lengths, int n, Code* codes) {
  std::array<int, 16> count{};
  for (int s = 0; s < n; ++s) ++count[lengths[s]];
  count[0] = 0;
  std::array<int, 16> next{};
  int code = 0;
  for (int len = 1; len < 16; ++len) {
    code = (code + count[len - 1]) << 1;
    next[len] = code;
  }
  for (int s = 0; s < n; ++s) {
    const int len = lengths[s];
    codes[s] = {};
    if (len == 0) continue;
    int c = next[len]++, reversed = 0;
    for (int b = 0; b < len; ++b, c >>= 1) reversed = (reversed << 1) | (c & 1);
    codes[s] = {static_cast<std::uint16_t>(reversed), static_cast<std::uint8_t>(len)};
  }
}

class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* out) : out_(out), start_(out) {}
  void put(std::uint32_t bits, int count) {
    acc_ |= static_cast<std::uint64_t>(bits) << filled_;
    filled_ += count;
    if (filled_ >= 32) {
      const std::uint32_t word = static_cast<std::uint32_t>(acc_);
      const std::uint8_t le[4] = {
          static_cast<std::uint8_t>(word), static_cast<std::uint8_t>(word >> 8),
          static_cast<std::uint8_t>(word >> 16), static_cast<std::uint8_t>(word >> 24)};
      std::memcpy(out_, le, 4);
      out_ += 4;
      acc_ >>= 32;
      filled_ -= 32;
    }
  }
  void put(const Code& c) { put(c.bits, c.length); }
  // Flushes the last bits, padded with zeros to a byte; returns the bytes written.
  std::size_t finish() {
    while (filled_ > 0) {
      *out_++ = static_cast<std::uint8_t>(acc_);
      acc_ >>= 8;
      filled_ -= std::min(filled_, 8);
    }
    return static_cast<std::size_t>(out_ - start_);
  }

 private:
  std::uint8_t* out_;
  std::uint8_t* start_;
  std::uint64_t acc_ = 0;
  int filled_ = 0;
};

// Bytes from the start of a and b that are equal, at most `limit`.
std::size_t common_length(const std::uint8_t* a, const std::uint8_t* b, std::size_t limit) {
  std::size_t k = 0;
  while (k + 8 <= limit) {
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, a + k, 8);
    std::memcpy(&y, b + k, 8);
    if (x != y) return k + static_cast<std::size_t>(__builtin_ctzll(x ^ y) / 8);
    k += 8;
  }
  while (k < limit && a[k] == b[k]) ++k;
  return k;
}

struct Distance {
  int symbol = 0, extra_bits = 0;
  std::uint32_t extra = 0;
};

Distance distance_code(std::size_t d) {
  int s = 29;
  while (kDistBase[static_cast<std::size_t>(s)] > d) --s;
  return {s, kDistExtra[static_cast<std::size_t>(s)],
          static_cast<std::uint32_t>(d - kDistBase[static_cast<std::size_t>(s)])};
}

}  // namespace

void append_zlib_runs(const std::uint8_t* data, std::size_t size, std::size_t pixel,
                      std::size_t row, std::vector<std::uint8_t>& out) {
  // Length 3..258 -> symbol, extra bits, extra value.
  static const auto length_table = [] {
    std::array<std::array<std::uint16_t, 3>, kMaxMatch + 1> t{};
    for (std::size_t len = 3; len <= kMaxMatch; ++len) {
      std::size_t s = 28;
      while (kLengthBase[s] > len) --s;
      t[len] = {static_cast<std::uint16_t>(257 + s), kLengthExtra[s],
                static_cast<std::uint16_t>(len - kLengthBase[s])};
    }
    return t;
  }();
  const std::size_t distances[2] = {pixel <= kMaxDistance ? pixel : 0,
                                    row <= kMaxDistance ? row : 0};

  // 1. Tokens: a literal byte (< 256), or a match: bit 31, the length in bits 0-8, the
  // distance (0: pixel, 1: row) in bit 9. Greedy: the longer of the two candidates.
  // Written through a raw pointer into a per-thread buffer of one token per byte at most (a
  // push_back on the thread_local vector reloads it at every token).
  // Not value-initialised: a frame touches only the pages its tokens fill (a 1080p frame
  // about a fifth of the buffer), and the first frame does not fault in 25 MB of zeros.
  thread_local Scratch<std::uint32_t> token_buffer;
  std::uint32_t* const tokens = token_buffer.get(size);
  std::size_t token_count = 0;
  std::array<std::uint32_t, kLitLen> freq_ll{};
  std::array<std::uint32_t, kDist> freq_d{};
  const Distance dist_codes[2] = {distance_code(std::max<std::size_t>(distances[0], 1)),
                                  distance_code(std::max<std::size_t>(distances[1], 1))};
  for (std::size_t p = 0; p < size;) {
    const std::size_t limit = std::min(kMaxMatch, size - p);
    std::size_t best = 0;
    int which = 0;
    for (int k = 1; k >= 0; --k) {
      const std::size_t d = distances[k];
      if (d == 0 || p < d || best == limit) continue;
      const std::size_t len = common_length(data + p, data + p - d, limit);
      if (len > best) best = len, which = k;
    }
    if (best >= 3) {
      tokens[token_count++] =
          0x80000000u | static_cast<std::uint32_t>(best) | (static_cast<std::uint32_t>(which) << 9);
      ++freq_ll[length_table[best][0]];
      ++freq_d[static_cast<std::size_t>(dist_codes[which].symbol)];
      p += best;
    } else {
      // No match here: the next pixel's bytes go out as literals without trying a match at
      // each of them (a match rarely starts inside a pixel; this only costs compression).
      const std::size_t end = std::min(size, p + std::max<std::size_t>(distances[0], 1));
      for (; p < end; ++p) {
        tokens[token_count++] = data[p];
        ++freq_ll[data[p]];
      }
    }
  }
  ++freq_ll[256];

  // 2. The block's codes.
  std::array<std::uint8_t, kLitLen + kDist> lengths{};
  code_lengths(freq_ll.data(), kLitLen, 15, lengths.data());
  code_lengths(freq_d.data(), kDist, 15, lengths.data() + kLitLen);
  int hlit = kLitLen, hdist = kDist;
  while (hlit > 257 && lengths[static_cast<std::size_t>(hlit - 1)] == 0) --hlit;
  while (hdist > 1 && lengths[static_cast<std::size_t>(kLitLen + hdist - 1)] == 0) --hdist;
  std::array<Code, kLitLen> codes_ll{};
  std::array<Code, kDist> codes_d{};
  canonical_codes(lengths.data(), kLitLen, codes_ll.data());
  canonical_codes(lengths.data() + kLitLen, kDist, codes_d.data());

  // The code lengths sent (hlit literal/length ones, then hdist distance ones), run-length
  // coded with symbols 16 (repeat the previous 3-6 times), 17 (3-10 zeros), 18 (11-138 zeros).
  std::vector<std::uint8_t> sent(lengths.begin(), lengths.begin() + hlit);
  sent.insert(sent.end(), lengths.begin() + kLitLen, lengths.begin() + kLitLen + hdist);
  std::vector<std::pair<std::uint8_t, std::uint8_t>> cl_symbols;  // symbol, extra value
  std::array<std::uint32_t, kCodeLen> freq_cl{};
  for (std::size_t k = 0; k < sent.size();) {
    const std::uint8_t v = sent[k];
    std::size_t run = 1;
    while (k + run < sent.size() && sent[k + run] == v) ++run;
    std::size_t left = run;
    if (v == 0) {
      while (left >= 11) {
        const std::size_t r = std::min<std::size_t>(left, 138);
        cl_symbols.push_back({18, static_cast<std::uint8_t>(r - 11)});
        left -= r;
      }
      if (left >= 3) {
        cl_symbols.push_back({17, static_cast<std::uint8_t>(left - 3)});
        left = 0;
      }
    } else {
      cl_symbols.push_back({v, 0});
      --left;
      while (left >= 3) {
        const std::size_t r = std::min<std::size_t>(left, 6);
        cl_symbols.push_back({16, static_cast<std::uint8_t>(r - 3)});
        left -= r;
      }
    }
    for (; left > 0; --left) cl_symbols.push_back({v, 0});
    k += run;
  }
  for (const auto& s : cl_symbols) ++freq_cl[s.first];
  std::array<std::uint8_t, kCodeLen> lengths_cl{};
  code_lengths(freq_cl.data(), kCodeLen, 7, lengths_cl.data());
  std::array<Code, kCodeLen> codes_cl{};
  canonical_codes(lengths_cl.data(), kCodeLen, codes_cl.data());
  int hclen = kCodeLen;
  while (hclen > 4 && lengths_cl[kCodeLenOrder[static_cast<std::size_t>(hclen - 1)]] == 0) --hclen;

  // 3. One final dynamic block; then the stream: zlib header, the block, Adler-32.
  // The bits go to a scratch buffer kept per thread (sized above any Huffman coding of `size`
  // literals, never cleared: resizing `out` to that bound would zero 2 x size bytes).
  thread_local Scratch<std::uint8_t> scratch;
  BitWriter bits(scratch.get(2 * size + 1024));
  bits.put(1, 1);  // BFINAL
  bits.put(2, 2);  // dynamic Huffman
  bits.put(static_cast<std::uint32_t>(hlit - 257), 5);
  bits.put(static_cast<std::uint32_t>(hdist - 1), 5);
  bits.put(static_cast<std::uint32_t>(hclen - 4), 4);
  for (int k = 0; k < hclen; ++k)
    bits.put(lengths_cl[kCodeLenOrder[static_cast<std::size_t>(k)]], 3);
  for (const auto& s : cl_symbols) {
    bits.put(codes_cl[s.first]);
    if (s.first == 16) bits.put(s.second, 2);
    if (s.first == 17) bits.put(s.second, 3);
    if (s.first == 18) bits.put(s.second, 7);
  }
  for (std::size_t k = 0; k < token_count; ++k) {
    const std::uint32_t t = tokens[k];
    if (t & 0x80000000u) {
      const auto& len = length_table[t & 0x1ffu];
      bits.put(codes_ll[len[0]]);
      if (len[1]) bits.put(len[2], len[1]);
      const Distance& d = dist_codes[(t >> 9) & 1u];
      bits.put(codes_d[static_cast<std::size_t>(d.symbol)]);
      if (d.extra_bits) bits.put(d.extra, d.extra_bits);
    } else {
      bits.put(codes_ll[t]);
    }
  }
  bits.put(codes_ll[256]);
  const std::size_t produced = bits.finish();
  const std::uint32_t adler = libdeflate_adler32(1, data, size);
  out.reserve(out.size() + produced + 6);
  out.push_back(0x78);  // deflate, 32 KB window
  out.push_back(0x01);  // fastest; (0x78 * 256 + 0x01) % 31 == 0
  const std::uint8_t* const stream = scratch.get(0);
  out.insert(out.end(), stream, stream + produced);
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(adler >> (24 - 8 * k)));
}

}  // namespace granbox::render
