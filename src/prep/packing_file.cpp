// Packing file, text:
//   line 1: granbox-packing 1 <Lx m> <Ly m> <periodic_x 0|1> <seed> <intruders> <small> <large>
//   then one line per disk, intruders first: <kind> <x m> <y m> <radius m>
//   with kind one of "intruder", "small", "large"; doubles written with %.17g (lossless).
// GCC 12 gives a false -Wrestrict warning when it inlines InputError's message formatting
// (`":" + std::to_string(line)` with a variable line; GCC bug 105651). It is reported at the
// standard library's lines, so it is silenced before they are included.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "prep/grain_counts.h"
#include "prep/packing_prep.h"

namespace granbox {
namespace {

constexpr const char* format_name = "granbox-packing";
constexpr int format_version = 1;
constexpr long long kMaxDisks = 100000000;  // of each kind; far beyond what memory allows
// A disk line: its kind and three numbers of at most 25 characters each (number() below),
// with room to spare for spaces and a CR.
constexpr std::uint64_t kMaxDiskLineBytes = 160;

// A packing file error names no scene key.
[[noreturn]] void file_error(const std::string& path, int line, const std::string& message) {
  throw InputError(path, line, std::string(), message);
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// Splits a line into whitespace-separated words; reads numbers strictly.
class LineReader {
 public:
  LineReader(const std::string& path, int line, const std::string& text)
      : path_(path), line_(line), words_(split(text)) {}
  std::size_t size() const { return words_.size(); }
  const std::string& word(std::size_t i) const { return words_.at(i); }
  double real(std::size_t i, const char* what) const {
    const char* s = words_.at(i).c_str();
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    // ERANGE alone is no error: strtod reports it for subnormals, which it reads exactly.
    if (end == s || *end != '\0' || !std::isfinite(v))
      fail(std::string("bad ") + what + " '" + words_[i] + "' (expected a finite number)");
    return v;
  }
  long long integer(std::size_t i, const char* what, long long lo) const {
    const char* s = words_.at(i).c_str();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE || v < lo)
      fail(std::string("bad ") + what + " '" + words_[i] +
           "' (expected an integer >= " + std::to_string(lo) + ")");
    return v;
  }
  std::uint64_t seed(std::size_t i) const {
    const char* s = words_.at(i).c_str();
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE || s[0] == '-')
      fail("bad seed '" + words_[i] + "' (expected an unsigned integer)");
    return v;
  }
  [[noreturn]] void fail(const std::string& message) const { file_error(path_, line_, message); }

 private:
  static std::vector<std::string> split(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    return words;
  }
  std::string path_;
  int line_;
  std::vector<std::string> words_;
};

struct Header {
  Packing packing;  // sizes, periodicity, seed, intruder count (no disks yet)
  long long small;  // number of small grains
  long long large;  // number of large grains
};

Header read_header(const LineReader& in) {
  if (in.size() != 9 || in.word(0) != format_name)
    in.fail(std::string("not a packing file: expected the header '") + format_name +
            " 1 Lx Ly periodic_x seed intruders small large'");
  if (in.integer(1, "format version", 0) != format_version)
    in.fail("unsupported packing format version " + in.word(1) + " (this build reads " +
            std::to_string(format_version) + ")");
  Header h;
  h.packing.length_x = in.real(2, "Lx");
  h.packing.length_y = in.real(3, "Ly");
  if (h.packing.length_x <= 0.0 || h.packing.length_y <= 0.0) in.fail("cell sizes must be > 0");
  const long long periodic = in.integer(4, "periodic_x flag", 0);
  if (periodic > 1) in.fail("periodic_x flag must be 0 or 1, got " + in.word(4));
  h.packing.periodic_x = periodic == 1;
  h.packing.seed = in.seed(5);
  const long long intruders = in.integer(6, "intruder count", 0);
  if (intruders > kMaxDisks) in.fail("intruder count " + in.word(6) + " is beyond any packing");
  h.packing.intruder_count = static_cast<int>(intruders);
  h.small = in.integer(7, "small grain count", 0);
  h.large = in.integer(8, "large grain count", 0);
  return h;
}

BodyKind read_kind(const LineReader& in, bool intruder_expected) {
  const std::string& w = in.word(0);
  BodyKind k;
  if (w == "intruder") {
    k = BodyKind::intruder;
  } else if (w == "small") {
    k = BodyKind::small_grain;
  } else if (w == "large") {
    k = BodyKind::large_grain;
  } else {
    in.fail("unknown disk kind '" + w + "' (expected intruder, small or large)");
  }
  if ((k == BodyKind::intruder) != intruder_expected)
    in.fail(intruder_expected ? "expected an intruder line (intruders come first)"
                              : "more intruder lines than the header's intruder count");
  return k;
}

Disk read_disk(const LineReader& in, bool intruder_expected) {
  if (in.size() != 4) in.fail("expected 'kind x y radius'");
  Disk d;
  d.kind = read_kind(in, intruder_expected);
  d.position = Vec2(in.real(1, "x"), in.real(2, "y"));
  d.radius = in.real(3, "radius");
  if (d.radius <= 0.0) in.fail("radius must be > 0, got " + in.word(3));
  return d;
}

}  // namespace

void save_packing(const Packing& p, const std::string& path) {
  long long small = 0, large = 0;
  for (const Disk& d : p.disks) {
    small += d.kind == BodyKind::small_grain;
    large += d.kind == BodyKind::large_grain;
  }
  std::ostringstream out;
  out << format_name << ' ' << format_version << ' ' << number(p.length_x) << ' '
      << number(p.length_y) << ' ' << (p.periodic_x ? 1 : 0) << ' ' << p.seed << ' '
      << p.intruder_count << ' ' << small << ' ' << large << '\n';
  for (const Disk& d : p.disks)
    out << kind_token(d.kind) << ' ' << number(d.position.x()) << ' ' << number(d.position.y())
        << ' ' << number(d.radius) << '\n';
  write_file_atomic(path, out.str());  // complete or absent, never half a packing
}

namespace {

// The file's header, then the file up to what the header's counts allow (a disk line is at
// most kMaxDiskLineBytes); `scene`, when given, must ask for the same counts.
Packing load_bounded(const std::string& path, const Scene* scene) {
  // The one reader rule (core/bounded_read.h): a regular file, never read past its bound.
  const InputFile file(path, "a packing file");
  const std::string head = file.read_prefix(4096);
  const std::size_t eol = head.find('\n');
  if (eol == std::string::npos) return read_packing_text(head, path);  // refused at its header
  const Header h = read_header(LineReader(path, 1, head.substr(0, eol)));
  const std::uint64_t disks = static_cast<std::uint64_t>(h.packing.intruder_count) +
                              static_cast<std::uint64_t>(std::max(0LL, h.small)) +
                              static_cast<std::uint64_t>(std::max(0LL, h.large));
  if (scene != nullptr) {  // more disks than the scene's packing holds: not read further
    const prep::GrainCounts want = prep::grain_counts(*scene);
    const std::size_t intruders = intruder_positions(*scene).size();
    const std::uint64_t expected = intruders + static_cast<std::uint64_t>(want.small + want.large);
    if (disks > expected && static_cast<std::size_t>(h.packing.intruder_count) != intruders)
      file_error(path, 1,
                 "the packing has " + std::to_string(h.packing.intruder_count) +
                     " intruders, the scene's intruders.arrangement places " +
                     std::to_string(intruders) + " (its header says so; not read further)");
    if (disks > expected)
      file_error(path, 1,
                 "the packing has " + std::to_string(h.small) + " small and " +
                     std::to_string(h.large) +
                     " large grains, the scene's grains section (packing_fraction or count, "
                     "split, large_fraction) asks for " +
                     std::to_string(want.small) + " and " + std::to_string(want.large) +
                     " (its header says so; not read further)");
  }
  const std::uint64_t limit = eol + 1 + disks * kMaxDiskLineBytes;
  return read_packing_text(
      file.read_all(limit, "a packing of its header's " + std::to_string(disks) + " disks"), path);
}

}  // namespace

Packing load_packing(const std::string& path) { return load_bounded(path, nullptr); }

Packing load_packing(const std::string& path, const Scene& scene) {
  return load_bounded(path, &scene);
}

Packing read_packing_text(const std::string& bytes, const std::string& path) {
  std::istringstream file(bytes);
  std::string text;
  if (!std::getline(file, text)) file_error(path, 0, "empty packing file");
  Header h = read_header(LineReader(path, 1, text));
  if (h.packing.intruder_count < 0 || h.small > kMaxDisks || h.large > kMaxDisks ||
      h.packing.intruder_count > kMaxDisks)
    file_error(path, 1,
               "the header announces more disks than a packing holds (at most " +
                   std::to_string(static_cast<long long>(kMaxDisks)) + " of a kind)");
  const long long total = h.packing.intruder_count + h.small + h.large;
  long long small = 0, large = 0;
  int line = 1;
  while (std::getline(file, text)) {
    const LineReader in(path, ++line, text);
    if (static_cast<long long>(h.packing.disks.size()) == total)
      in.fail("more disk lines than the header's counts (" + std::to_string(total) + ")");
    const bool intruder_expected =
        static_cast<int>(h.packing.disks.size()) < h.packing.intruder_count;
    const Disk d = read_disk(in, intruder_expected);
    small += d.kind == BodyKind::small_grain;
    large += d.kind == BodyKind::large_grain;
    h.packing.disks.push_back(d);
  }
  if (static_cast<long long>(h.packing.disks.size()) != total || small != h.small ||
      large != h.large)
    file_error(path, line,
               "the file has " + std::to_string(h.packing.disks.size()) + " disks (" +
                   std::to_string(small) + " small, " + std::to_string(large) +
                   " large) but its header announces " + std::to_string(total) + " (" +
                   std::to_string(h.small) + " small, " + std::to_string(h.large) + " large)");
  return std::move(h.packing);
}

}  // namespace granbox
