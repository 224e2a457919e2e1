// Packing files: lossless round trip, byte-identical for the same seed, clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "prep/packing_prep.h"
#include "prep_checks.h"
#include "support/file_size_limit.h"

namespace granbox {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("granbox_prep_" + name)).string();
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_all(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A packing with awkward doubles (not exactly representable in short decimal form).
Packing awkward_packing() {
  Packing p;
  p.length_x = 0.1;
  p.length_y = 1.0 / 3.0;
  p.periodic_x = true;
  p.seed = 18446744073709551615ull;
  p.intruder_count = 1;
  p.disks = {{Vec2(0.1 + 0.2, 1.0 / 7.0), 0.008, BodyKind::intruder},
             {Vec2(5e-324, 0.09999999999999999), 0.002, BodyKind::small_grain},
             {Vec2(3.141592653589793e-2, 2.0 / 3.0 * 0.1), 0.0025, BodyKind::large_grain}};
  return p;
}

// A packing file is complete or absent: a write that fails half way (full disk) leaves the
// earlier file as it was and no temporary file beside it.
TEST(PackingFile, FailedSaveLeavesTheEarlierFileWhole) {
  const std::string path = temp_path("atomic.txt");
  Packing small = awkward_packing();
  save_packing(small, path);
  const std::string before = read_all(path);
  Packing big = small;
  for (int k = 0; k < 200; ++k)
    big.disks.push_back({Vec2(0.01 + 0.0004 * k, 0.2), 0.002, BodyKind::small_grain});
  try {
    const test::FileSizeLimit full_disk(before.size() + 100);
    save_packing(big, path);
    ADD_FAILURE() << "the save did not fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_all(path), before);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  save_packing(big, path);  // and with room it is written
  EXPECT_EQ(load_packing(path).disks.size(), big.disks.size());
  std::filesystem::remove(path);
}

TEST(PackingFile, RoundTripIsBitExact) {
  const Packing p = awkward_packing();
  const std::string path = temp_path("round_trip.txt");
  save_packing(p, path);
  const Packing q = load_packing(path);
  EXPECT_EQ(q.length_x, p.length_x);
  EXPECT_EQ(q.length_y, p.length_y);
  EXPECT_EQ(q.periodic_x, p.periodic_x);
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_EQ(q.intruder_count, p.intruder_count);
  ASSERT_EQ(q.disks.size(), p.disks.size());
  for (std::size_t i = 0; i < p.disks.size(); ++i) {
    EXPECT_EQ(q.disks[i].position, p.disks[i].position) << i;
    EXPECT_EQ(q.disks[i].radius, p.disks[i].radius) << i;
    EXPECT_EQ(q.disks[i].kind, p.disks[i].kind) << i;
  }
  std::filesystem::remove(path);
}

TEST(PackingFile, HeaderLineNamesFormatAndCounts) {
  const std::string path = temp_path("header.txt");
  save_packing(awkward_packing(), path);
  const std::string text = read_all(path);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "granbox-packing 1 0.10000000000000001 0.33333333333333331 1 18446744073709551615 "
            "1 1 1");
  std::filesystem::remove(path);
}

TEST(PackingFile, SameSeedGivesByteIdenticalFile) {
  const std::string a = temp_path("seed_a.txt"), b = temp_path("seed_b.txt");
  save_packing(prepare_packing(test::small_cell_scene(3)), a);
  save_packing(prepare_packing(test::small_cell_scene(3)), b);
  EXPECT_EQ(read_all(a), read_all(b));
  EXPECT_GT(read_all(a).size(), 1000u);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

// The InputError raised by loading `text` from a file.
InputError load_error(const std::string& text) {
  const std::string path = temp_path("bad.txt");
  write_all(path, text);
  try {
    load_packing(path);
  } catch (const InputError& e) {
    std::filesystem::remove(path);
    return e;
  }
  std::filesystem::remove(path);
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, "", "");
}

const char* good_header = "granbox-packing 1 0.1 0.1 0 7 1 1 0\n";

TEST(PackingFile, MalformedFilesNameTheLine) {
  EXPECT_EQ(load_error("hello world\n").line(), 1);
  EXPECT_EQ(load_error("granbox-packing 2 0.1 0.1 0 7 1 1 0\n").line(), 1);
  EXPECT_EQ(load_error(std::string(good_header) + "intruder 0.05 0.05 0.008\nsmall 0.01 x 0.002\n")
                .line(),
            3);
  EXPECT_EQ(load_error(std::string(good_header) + "small 0.01 0.01 0.002\n").line(), 2);
  EXPECT_EQ(load_error(std::string(good_header) + "intruder 0.05 0.05 0.008\nhuge 1 1 1\n").line(),
            3);
  EXPECT_EQ(
      load_error(std::string(good_header) + "intruder 0.05 0.05 -0.008\nsmall 0.01 0.01 0.002\n")
          .line(),
      2);
  const InputError truncated = load_error(std::string(good_header) + "intruder 0.05 0.05 0.008\n");
  EXPECT_NE(std::string(truncated.what()).find("header announces"), std::string::npos)
      << truncated.what();
}

TEST(PackingFile, MissingFileIsInputError) {
  const std::string path = temp_path("does_not_exist.txt");
  try {
    load_packing(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
  }
}

}  // namespace
}  // namespace granbox
