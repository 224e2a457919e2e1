#include <gtest/gtest.h>

#include <filesystem>

#include "output/atomic_file.h"
#include "output/snapshot_io.h"

using namespace granbox;

namespace {
Snapshot sample_snapshot() {
  Snapshot s;
  s.time = 1.25;
  s.step = 6250;
  s.intruder_count = 1;
  for (int k = 0; k < 3; ++k) {
    BodyState b;
    b.id = k;
    b.kind = k == 0 ? BodyKind::intruder : BodyKind::large_grain;
    b.radius = 0.002 + 1e-4 * k;
    b.mass = 1e-4 / 3.0;
    b.position = {0.1 * k + 1.0 / 7.0, 0.2};
    b.velocity = {-1e-3, 2e-3 * k};
    b.omega = 0.3;
    b.contact_force = {0.1, -0.2};
    b.basal_force = {-0.05, 0.0};
    b.drive_force = {0.7, 0.0};
    s.bodies.push_back(b);
  }
  s.contacts.push_back({0, 1, {0.1, 0.2}, {1, 0}, 0.5, -0.1, 1e-6});
  s.contacts.push_back({2, wall_top, {0.3, 0.4}, {0, 1}, 0.25, 0.0, 0.0});
  return s;
}
}  // namespace

TEST(SnapshotIo, RoundTripIsLossless) {
  const Snapshot s = sample_snapshot();
  const Snapshot r = decode_snapshot(encode_snapshot(s), "memory");
  EXPECT_EQ(r.time, s.time);
  EXPECT_EQ(r.step, s.step);
  EXPECT_EQ(r.intruder_count, 1);
  ASSERT_EQ(r.bodies.size(), 3u);
  ASSERT_EQ(r.contacts.size(), 2u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(r.bodies[k].kind, s.bodies[k].kind);
    EXPECT_EQ(r.bodies[k].position, s.bodies[k].position);
    EXPECT_EQ(r.bodies[k].velocity, s.bodies[k].velocity);
    EXPECT_EQ(r.bodies[k].drive_force, s.bodies[k].drive_force);
  }
  EXPECT_EQ(r.contacts[1].j, wall_top);
  EXPECT_EQ(r.contacts[0].overlap, 1e-6);
  EXPECT_EQ(r.contacts[0].tangential_force, -0.1);
}

TEST(SnapshotIo, RejectsTruncatedAndForeignFiles) {
  const std::string bytes = encode_snapshot(sample_snapshot());
  EXPECT_THROW(decode_snapshot(bytes.substr(0, bytes.size() - 3), "cut"), std::runtime_error);
  EXPECT_THROW(decode_snapshot("hello world, not a snapshot", "foreign"), std::runtime_error);
  EXPECT_THROW(decode_snapshot(bytes + "x", "trailing"), std::runtime_error);
}

TEST(SnapshotIo, FilesAreListedInStepOrder) {
  const auto dir = std::filesystem::temp_directory_path() / "granbox_snapshot_io_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "snapshots");
  Snapshot s = sample_snapshot();
  for (int step : {20, 3, 100}) {
    s.step = step;
    write_snapshot_file(s, (dir / "snapshots" / snapshot_file_name(step)).string());
  }
  const auto files = list_snapshot_files(dir.string());
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(read_snapshot_file(files[0]).step, 3);
  EXPECT_EQ(read_snapshot_file(files[2]).step, 100);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, UnwritableDirectoryThrowsNamingThePath) {
  try {
    write_file_atomic("/nonexistent_dir_granbox/x.json", "{}");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_granbox/x.json"), std::string::npos);
  }
}
