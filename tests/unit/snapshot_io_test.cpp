#include "output/snapshot_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/byte_codec.h"
#include "measure/csv.h"
#include "support/file_size_limit.h"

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

// A snapshot file is sealed by its checksum: a change of any one byte is refused, as are a cut
// and an added byte; a wrong structure under a good checksum (layout 1, unsealed) is refused
// at the byte where it breaks.
TEST(SnapshotIo, RefusesEveryDamagedByte) {
  const std::string good = encode_snapshot(sample_snapshot(), {1, 2, "dem", 3});
  ASSERT_EQ(good.substr(0, 8), std::string("GBSNAP3\n"));
  for (std::size_t at = 0; at < good.size(); ++at) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x20);
    EXPECT_THROW(decode_snapshot(bad, "flip"), std::runtime_error) << "byte " << at;
  }
  EXPECT_THROW(decode_snapshot(good + "x", "longer"), std::runtime_error);
  EXPECT_THROW(decode_snapshot(good.substr(0, good.size() - 1), "cut"), std::runtime_error);
  // Layout 1 (no checksum) with a body kind of 7: refused, naming the byte.
  constexpr std::size_t kIdentity = 8 + 8 + 16 + 8;  // layout 3's identity after the magic
  std::string v1 = "GBSNAP1\n" + good.substr(8 + kIdentity, good.size() - 16 - kIdentity);
  const std::size_t kind_at = 8 + 8 + 8 + 4 + 4 + 4 + 4;  // header, then body 0's id
  v1[kind_at] = 7;
  try {
    decode_snapshot(v1, "v1");
    ADD_FAILURE() << "a bad body kind was read";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("invalid body kind 7 (at byte " +
                                             std::to_string(kind_at + 4) + ")"));
  }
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

#include "output/run_output.h"
#include "run/checkpoint.h"

TEST(Checkpoint, RoundTripIsLossless) {
  RunLoopState s;
  s.step = 123456;
  s.time = 0.395;
  s.wall_time = 12.5;
  s.stalled_since = 0.25;
  s.energy.initial = 1.5e-4;
  s.energy.drive_work = 0.0375;
  s.max_overlap_ratio = 0.037;
  s.max_energy_ratio = 0.75;
  s.observers = {{"drag", std::string("\0\1drag", 6)}, {"empty", ""}, {"csv", "4096"}};
  s.identity = {"name = \"x\"\n\n[cell]\nLx = 0.4\n", 0x1234567890abcdefull, "dem",
                checkpoint_build_format()};
  const std::string engine_state("\0\1binary engine bytes", 21);
  RunLoopState r;
  std::string e;
  decode_checkpoint(encode_checkpoint(s, engine_state), "mem", r, e);
  EXPECT_EQ(r.identity, s.identity);
  EXPECT_EQ(r.energy.initial, s.energy.initial);
  EXPECT_EQ(r.energy.drive_work, s.energy.drive_work);
  EXPECT_EQ(r.step, s.step);
  EXPECT_EQ(r.time, s.time);
  EXPECT_EQ(r.wall_time, s.wall_time);
  EXPECT_EQ(r.stalled_since, s.stalled_since);
  EXPECT_EQ(r.max_overlap_ratio, s.max_overlap_ratio);
  EXPECT_EQ(r.max_energy_ratio, s.max_energy_ratio);
  ASSERT_EQ(r.observers.size(), s.observers.size());
  for (std::size_t k = 0; k < s.observers.size(); ++k) {
    EXPECT_EQ(r.observers[k].name, s.observers[k].name);
    EXPECT_EQ(r.observers[k].bytes, s.observers[k].bytes);
  }
  EXPECT_EQ(e, engine_state);
  const std::string bytes = encode_checkpoint(s, engine_state);
  EXPECT_THROW(decode_checkpoint(bytes.substr(0, bytes.size() - 1), "cut", r, e),
               std::runtime_error);
  EXPECT_THROW(decode_checkpoint("GBSNAP1\nxxxx", "foreign", r, e), std::runtime_error);
}

// A checkpoint is sealed by its checksum: a change of any one byte, a cut or an added byte is
// refused before anything is decoded; so are the older layouts (no checksum, no identity)
// and a checkpoint of another build format.
TEST(Checkpoint, RefusesEveryDamagedByteOlderLayoutsAndOtherFormats) {
  RunLoopState s;
  s.step = 42;
  s.time = 0.5;
  s.observers = {{"drag", "bytes"}};
  s.identity = {"[run]\nengine = \"dem\"\n", 7, "dem", checkpoint_build_format()};
  const std::string good = encode_checkpoint(s, "engine");
  ASSERT_EQ(good.substr(0, 8), std::string("GBCKPT5\n"));
  RunLoopState r;
  std::string e;
  for (std::size_t at = 0; at < good.size(); ++at) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x01);
    EXPECT_THROW(decode_checkpoint(bad, "flip", r, e), std::runtime_error) << "byte " << at;
  }
  try {
    std::string bad = good;
    bad[good.size() / 2] ^= 0x40;
    decode_checkpoint(bad, "flip", r, e);
    ADD_FAILURE() << "a damaged checkpoint was read";
  } catch (const std::runtime_error& err) {
    EXPECT_THAT(err.what(), testing::HasSubstr("checksum does not match"));
  }
  EXPECT_THROW(decode_checkpoint(good + "x", "longer", r, e), std::runtime_error);
  for (const char* older : {"GBCKPT4\n", "GBCKPT3\n"}) {
    try {
      decode_checkpoint(older + good.substr(8), "old", r, e);
      ADD_FAILURE() << older;
    } catch (const std::runtime_error& err) {
      EXPECT_THAT(err.what(), testing::HasSubstr("older granbox"));
    }
  }
  s.identity.format = "granbox checkpoint layout 5; big-endian";
  try {
    decode_checkpoint(encode_checkpoint(s, "engine"), "other", r, e);
    ADD_FAILURE() << "another build format was read";
  } catch (const std::runtime_error& err) {
    EXPECT_THAT(err.what(), testing::HasSubstr("another byte format"));
  }
}

// What a resume may change and what it refuses, named by key.
TEST(Checkpoint, IdentityMismatchNamesTheKeysThatChanged) {
  const std::string scene =
      "name = \"a\"\n\n[driving]\nvelocity = 0.0027  # m/s\n\n[run]\nduration = 10  # s\n"
      "threads = 1\n\n[output]\ncheckpoint_interval = 1\ncontacts_interval = 0.5\n";
  const CheckpointIdentity saved{scene, 1, "dem", checkpoint_build_format()};
  EXPECT_EQ(checkpoint_identity_mismatch(saved, saved), "");
  CheckpointIdentity allowed = saved;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"duration = 10", "duration = 200"},
           {"threads = 1", "threads = 2"},
           {"checkpoint_interval = 1", "checkpoint_interval = 5"},
           {"name = \"a\"", "name = \"b\""}})
    allowed.scene.replace(allowed.scene.find(from), from.size(), to);
  EXPECT_EQ(checkpoint_identity_mismatch(saved, allowed), "");
  CheckpointIdentity edited = saved;
  edited.scene.replace(edited.scene.find("0.0027"), 6, "0.0075");
  edited.scene.replace(edited.scene.find("contacts_interval = 0.5"), 23, "contacts_interval = 1");
  const std::string why = checkpoint_identity_mismatch(saved, edited);
  EXPECT_THAT(why, testing::StartsWith("the scene differs from the one it continues in "
                                       "driving.velocity, output.contacts_interval ("));
  CheckpointIdentity other = saved;
  other.packing = 2;
  other.engine = "box2d";
  EXPECT_THAT(checkpoint_identity_mismatch(saved, other), testing::HasSubstr("packing"));
  EXPECT_THAT(checkpoint_identity_mismatch(saved, other), testing::HasSubstr("box2d"));
}

TEST(CsvWriter, ContinuesFromARecordedRowBoundary) {
  const auto path = std::filesystem::temp_directory_path() / "granbox_csv_resume_test.csv";
  long long mark = 0;
  {
    CsvWriter w(path.string(), {"t_s", "x_m"});
    w.row({0.0, 1.5});
    w.flush();
    mark = w.bytes_written();
    w.row({0.1, 2.5});  // written after the "checkpoint": must be cut back
    w.flush();
  }
  {
    CsvWriter w(path.string(), 2, mark);
    w.row({0.1, 9.5});
    w.flush();
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "t_s,x_m\n0,1.5\n0.1,9.5\n");
  std::filesystem::remove(path);
}

// One CSV format (core/csv.h): the run's rows and the measures' tables print a value alike,
// with 10 significant digits.
TEST(CsvFormat, RunRowsAndMeasureTablesAreTheSameFormat) {
  const auto path = std::filesystem::temp_directory_path() / "granbox_csv_format_test.csv";
  const std::vector<double> row = {0.1, 1.0 / 3.0, 12345.6789012345, -2e-7};
  {
    CsvWriter w(path.string(), {"a_s", "b_m", "c_N", "d_1"});
    w.row(row);
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string expected = "a_s,b_m,c_N,d_1\n0.1,0.3333333333,12345.6789,-2e-07\n";
  EXPECT_EQ(text.str(), expected);
  EXPECT_EQ((CsvTable{{"a_s", "b_m", "c_N", "d_1"}, {row}}.text()), expected);
  std::filesystem::remove(path);
}

// On a full disk the file is cut back to its last complete row, not only reported.
TEST(CsvWriter, FullDiskCutsTheFileBackToTheLastCompleteRow) {
  const auto path = std::filesystem::temp_directory_path() / "granbox_csv_full_disk_test.csv";
  std::string written;
  {
    CsvWriter w(path.string(), {"t_s", "x_m"});
    w.row({0.0, 1.5});
    w.flush();
    {
      std::ifstream in(path);
      std::stringstream text;
      text << in.rdbuf();
      written = text.str();
    }
    for (int k = 0; k < 50; ++k) w.row({0.1 * k, 2.5});
    const test::FileSizeLimit full_disk(written.size() + 20);  // room for part of the rows
    EXPECT_THROW(w.flush(), std::runtime_error);
    EXPECT_EQ(w.bytes_written(), static_cast<long long>(written.size()));
    EXPECT_EQ(std::filesystem::file_size(path), written.size());
  }  // with room again, the writer's destructor writes the rows it still holds
  std::filesystem::remove(path);
}

TEST(CsvWriter, FullDiskIsReportedNamingTheFile) {
  // /dev/full answers every write with ENOSPC, as a full disk does.
  try {
    CsvWriter w("/dev/full", {"t_s"});
    w.row({1.0});
    w.flush();
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/dev/full"), std::string::npos) << what;
    EXPECT_NE(what.find("No space left"), std::string::npos) << what;
  }
}

// Layout 3 carries the run's identity; the header alone tells it, the counts and the size the
// file must have; layout 2 (no identity) is still read, with an empty identity.
TEST(SnapshotIo, CarriesTheRunsIdentityAndItsHeaderGivesTheFileSize) {
  const granbox::SnapshotIdentity id{0x1234, 0x5678, "box2d", 0x9abc};
  const std::string bytes = encode_snapshot(sample_snapshot(), id);
  granbox::SnapshotIdentity back;
  const Snapshot s = decode_snapshot(bytes, "memory", &back);
  EXPECT_EQ(back, id);
  const granbox::SnapshotHeader h = granbox::decode_snapshot_header(bytes, "memory");
  EXPECT_EQ(h.layout, 3);
  EXPECT_TRUE(h.has_identity);
  EXPECT_EQ(h.identity, id);
  EXPECT_EQ(h.step, s.step);
  EXPECT_EQ(h.body_count, static_cast<int>(s.bodies.size()));
  EXPECT_EQ(h.file_size, bytes.size());
  // Layout 2: the same without the identity (written by granbox before it).
  std::string v2 = "GBSNAP2\n" + bytes.substr(8 + 40, bytes.size() - 8 - 40 - 8);
  const std::uint64_t sum = granbox::fnv1a64(v2);
  v2.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  const granbox::SnapshotHeader h2 = granbox::decode_snapshot_header(v2, "v2");
  EXPECT_FALSE(h2.has_identity);
  EXPECT_EQ(h2.file_size, v2.size());
  granbox::SnapshotIdentity none{7, 7, "x", 7};
  EXPECT_EQ(decode_snapshot(v2, "v2", &none).bodies.size(), s.bodies.size());
  EXPECT_EQ(none, granbox::SnapshotIdentity{});
}

// A header announcing more contacts than bodies can have is refused before anything else is
// read (no allocation follows a header's counts unchecked).
TEST(SnapshotIo, AHeaderAnnouncingImpossibleCountsIsRefused) {
  std::string bytes = encode_snapshot(sample_snapshot());
  const std::size_t contacts_at = 8 + 40 + 8 + 8 + 4 + 4;
  const std::int32_t huge = 2000000000;
  std::memcpy(bytes.data() + contacts_at, &huge, sizeof huge);
  EXPECT_THROW(granbox::decode_snapshot_header(bytes, "huge"), std::runtime_error);
}
