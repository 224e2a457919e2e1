// Answers that are never silently wrong: a resume continues exactly the run its checkpoint was
// made from, or is refused (exit 2, one line naming what differs) with the run directory left
// byte for byte as it was; a packing file says what the scene says, or the run is refused at
// the packing's line; summary.json tells the truth about checkpoints; a run whose end cannot
// be recorded leaves a note. Through the real command line, on short dem runs of
// scenes/small.toml (seconds each).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.h"

namespace {

namespace fs = std::filesystem;
using cli_test::granbox;
using cli_test::kScenes;
using cli_test::Result;
using cli_test::slurp;
using testing::HasSubstr;
using testing::MatchesRegex;

// A dem run of the small scene, 0.06 s, a checkpoint every 0.02 s, no frames.
const std::string kShortDem =
    kScenes +
    "/small.toml --engine dem --set run.duration=0.06 "
    "--set run.sample_interval=0.02 --set run.drag_skip=0 "
    "--set output.checkpoint_interval=0.02 --set output.frames_interval=0 "
    "--quiet";

void spit(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Every file under dir (relative path -> bytes): "left as it was" is a byte comparison.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// One line on stderr, "error: ...".
void expect_one_error_line(const Result& r) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
}

class Trust : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = cli_test::temp_dir(testing::UnitTest::GetInstance()->current_test_info()->name());
    run_ = dir_ / "run";
    const Result r = granbox("run " + kShortDem + " -o " + run_.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_TRUE(fs::exists(run_ / "checkpoint.bin"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Resume the completed run for longer; expect a refusal that leaves it as it was.
  Result refused_resume() {
    const auto before = contents(run_);
    const Result r = granbox("run --resume " + run_.string() + " --duration 0.1 --quiet");
    expect_one_error_line(r);
    EXPECT_TRUE(contents(run_) == before) << "a refused resume changed the run directory";
    return r;
  }

  fs::path dir_, run_;
};

TEST_F(Trust, EveryDamagedCheckpointByteIsRefusedBeforeAnythingChanges) {
  const std::string good = slurp(run_ / "checkpoint.bin");
  // The magic, the identity (scene text), the loop's state, deep in the engine state (positions,
  // contact indices) and the checksum itself.
  for (const std::size_t at : {std::size_t{3}, std::size_t{100}, good.size() / 3, good.size() / 2,
                               good.size() - 2000, good.size() - 100, good.size() - 3}) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    spit(run_ / "checkpoint.bin", bad);
    const Result r = refused_resume();
    EXPECT_THAT(r.err, MatchesRegex(".*checkpoint.bin: .*(checksum|not a granbox checkpoint).*"))
        << "byte " << at;
  }
  spit(run_ / "checkpoint.bin", good.substr(0, good.size() - 1));
  refused_resume();
  spit(run_ / "checkpoint.bin", good);
  const Result ok = granbox("run --resume " + run_.string() + " --duration 0.1 --quiet");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(run_ / "DONE"));
}

TEST_F(Trust, ACheckpointOfAnotherRunOnTheSamePackingIsRefused) {
  // A sibling: the same packing, another velocity and friction.
  const fs::path sibling = dir_ / "sibling";
  const Result s = granbox("run " + kShortDem + " --set driving.velocity=0.005 " +
                           "--set basal.grain.static=0.6 --set prep.packing_file='\"" +
                           (run_ / "packing.txt").string() + "\"' -o " + sibling.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  fs::copy_file(sibling / "checkpoint.bin", run_ / "checkpoint.bin",
                fs::copy_options::overwrite_existing);
  const Result r = refused_resume();
  EXPECT_THAT(r.err, HasSubstr("does not continue this run"));
  EXPECT_THAT(r.err, HasSubstr("driving.velocity"));
  EXPECT_THAT(r.err, HasSubstr("basal.grain.static"));
}

TEST_F(Trust, AnEditedSceneOrPackingIsRefusedNamingWhatChanged) {
  const std::string scene = slurp(run_ / "scene.toml");
  std::string edited = scene;
  const std::size_t v = edited.find("velocity = ");
  ASSERT_NE(v, std::string::npos);
  edited.replace(v, std::string("velocity = ").size(), "velocity = 0.001 #");
  const std::size_t lx = edited.find("Lx = ");
  edited.replace(lx, std::string("Lx = ").size(), "Lx = 0.12 #");
  spit(run_ / "scene.toml", edited);
  Result r = refused_resume();
  EXPECT_THAT(r.err, HasSubstr("driving.velocity"));
  EXPECT_THAT(r.err, HasSubstr("cell.Lx"));
  spit(run_ / "scene.toml", scene);

  const std::string packing = slurp(run_ / "packing.txt");
  std::string moved = packing;
  const std::size_t small = moved.find("\nsmall ");
  ASSERT_NE(small, std::string::npos);
  moved[small + 8] = moved[small + 8] == '1' ? '2' : '1';  // a digit of a grain's x
  spit(run_ / "packing.txt", moved);
  r = refused_resume();
  EXPECT_THAT(r.err, HasSubstr("packing"));
  spit(run_ / "packing.txt", packing);

  // What a resume may change: the thread count (dem is bit-identical for any) and run.duration.
  std::string threads = scene;
  const std::size_t t = threads.find("threads = 1");
  ASSERT_NE(t, std::string::npos);
  threads.replace(t, 11, "threads = 2");
  spit(run_ / "scene.toml", threads);
  const Result ok = granbox("run --resume " + run_.string() + " --duration 0.1 --quiet");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST_F(Trust, AnOlderCheckpointLayoutIsRefusedAsUnverifiable) {
  const std::string good = slurp(run_ / "checkpoint.bin");
  spit(run_ / "checkpoint.bin", "GBCKPT4\n" + good.substr(8));
  const Result r = refused_resume();
  EXPECT_THAT(r.err, HasSubstr("older granbox"));
}

TEST_F(Trust, SummaryTellsWhetherACheckpointExists) {
  const nlohmann::json with = read_json(run_ / "summary.json");
  EXPECT_EQ(with["checkpoints"], "written");
  EXPECT_NEAR(with["checkpoint_time_s"].get<double>(), 0.06, 1e-9);
  const fs::path none = dir_ / "none";
  const Result r =
      granbox("run " + kShortDem + " --set output.checkpoint_interval=0 -o " + none.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(none / "checkpoint.bin"));
  const nlohmann::json without = read_json(none / "summary.json");
  EXPECT_THAT(without["checkpoints"].get<std::string>(), HasSubstr("none"));
  EXPECT_FALSE(without.contains("checkpoint_time_s"));
  EXPECT_FALSE(fs::exists(none / "NOTE.txt")) << "a run that ended well leaves no note";
}

TEST_F(Trust, ARunWhoseEndCannotBeRecordedLeavesANoteAndNoDone) {
  // summary.json cannot be written (its temporary file's name is taken by a directory): the
  // run is not complete, says so on stderr and in NOTE.txt, and exits 1.
  fs::create_directories(run_ / "summary.json.tmp");
  const Result r = granbox("run --resume " + run_.string() + " --duration 0.1 --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOTE.txt"));
  EXPECT_FALSE(fs::exists(run_ / "DONE"));
  const std::string note = slurp(run_ / "NOTE.txt");
  EXPECT_THAT(note, HasSubstr("could not record the end of this run"));
  EXPECT_THAT(note, HasSubstr("granbox run --resume"));
}

TEST_F(Trust, ADamagedSnapshotIsRefusedByAResumeBeforeAnythingChanges) {
  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(run_ / "snapshots")) snaps.push_back(e.path());
  ASSERT_FALSE(snaps.empty());
  std::sort(snaps.begin(), snaps.end());
  std::string bytes = slurp(snaps.front());
  bytes[bytes.size() / 2] ^= 0x04;
  spit(snaps.front(), bytes);
  const Result r = refused_resume();
  EXPECT_THAT(r.err, HasSubstr(snaps.front().filename().string()));
  EXPECT_THAT(r.err, HasSubstr("checksum"));
}

TEST_F(Trust, AnEditedIntruderTableOrAMissingSnapshotIsRefused) {
  const std::string table = slurp(run_ / "intruders.csv");
  std::string edited = table;
  edited[edited.size() / 2] = edited[edited.size() / 2] == '1' ? '2' : '1';
  spit(run_ / "intruders.csv", edited);
  Result r = refused_resume();
  EXPECT_THAT(r.err, HasSubstr("intruders.csv was changed after the checkpoint"));
  spit(run_ / "intruders.csv", table.substr(0, table.size() / 2));
  r = refused_resume();
  EXPECT_THAT(r.err, HasSubstr("intruders.csv is shorter"));
  spit(run_ / "intruders.csv", table);

  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(run_ / "snapshots")) snaps.push_back(e.path());
  std::sort(snaps.begin(), snaps.end());
  ASSERT_GE(snaps.size(), 2u);
  const std::string kept = slurp(snaps[1]);
  fs::remove(snaps[1]);
  r = refused_resume();
  EXPECT_THAT(r.err, MatchesRegex(".*snapshots holds [0-9]+ of the [0-9]+ snapshot files.*"));
  spit(snaps[1], kept);
  const Result ok = granbox("run --resume " + run_.string() + " --duration 0.1 --quiet");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST_F(Trust, ADamagedSnapshotIsRefusedByAnalyzeBeforeAnythingIsWritten) {
  std::vector<fs::path> snaps;
  for (const auto& e : fs::directory_iterator(run_ / "snapshots")) snaps.push_back(e.path());
  ASSERT_FALSE(snaps.empty());
  std::sort(snaps.begin(), snaps.end());
  std::string bytes = slurp(snaps.back());
  bytes.resize(bytes.size() - 5);  // cut short
  spit(snaps.back(), bytes);
  const auto before = contents(run_);
  const Result r = granbox("analyze " + run_.string());
  expect_one_error_line(r);
  EXPECT_THAT(r.err, HasSubstr(snaps.back().filename().string()));
  EXPECT_TRUE(contents(run_) == before);
  EXPECT_FALSE(fs::exists(run_ / "analysis"));
}

// Two granbox processes never write one run directory at once: while a run writes it, a new
// run (even with --force) and a resume into it are refused.
TEST_F(Trust, ARunDirectoryBeingWrittenIsRefusedToAnotherProcess) {
  const fs::path busy = dir_ / "busy";
  const fs::path pid = dir_ / "pid";
  const std::string start = cli_test::kGranbox + " run " + kScenes +
                            "/small.toml --engine dem --set run.duration=5 "
                            "--set output.frames_interval=0 --quiet -o " +
                            busy.string() + " >/dev/null 2>&1 & echo $! > " + pid.string();
  ASSERT_EQ(std::system(start.c_str()), 0);
  for (int k = 0; k < 600 && !fs::exists(busy / "scene.toml"); ++k) usleep(50000);
  ASSERT_TRUE(fs::exists(busy / "scene.toml"));
  const Result run = granbox("run " + kShortDem + " --force -o " + busy.string());
  expect_one_error_line(run);
  EXPECT_THAT(run.err, HasSubstr("another granbox process is writing this run directory"));
  const Result resume = granbox("run --resume " + busy.string() + " --quiet");
  expect_one_error_line(resume);
  EXPECT_THAT(resume.err, HasSubstr("another granbox process is writing this run directory"));
  const std::string stop = "kill $(cat " + pid.string() + ")";
  ASSERT_EQ(std::system(stop.c_str()), 0);
  const std::string alive = "kill -0 $(cat " + pid.string() + ") 2>/dev/null";
  for (int k = 0; k < 600 && std::system(alive.c_str()) == 0; ++k) usleep(50000);
  // Once it has ended, the directory is free again.
  const Result again = granbox("run " + kShortDem + " --force -o " + busy.string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

// Packings that contradict the scene they are run with: refused at the packing file's line,
// nothing written.
class PackingTrust : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = cli_test::temp_dir(testing::UnitTest::GetInstance()->current_test_info()->name());
    const Result r = granbox("prepare " + kScenes + "/small.toml -o " + (dir_ / "p").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream in(slurp(dir_ / "p"));
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs the small scene on `lines` (with extra --set), expecting a refusal that names the
  // packing file and `line_and_message` (a regex after "p:").
  void expect_refused(const std::vector<std::string>& lines, const std::string& extra,
                      const std::string& line_and_message) {
    std::string text;
    for (const std::string& l : lines) text += l + "\n";
    spit(dir_ / "q", text);
    const fs::path out = dir_ / "out";
    const Result r = granbox("run " + kScenes + "/small.toml --set prep.packing_file='\"" +
                             (dir_ / "q").string() + "\"' " + extra + " -o " + out.string());
    expect_one_error_line(r);
    EXPECT_THAT(r.err,
                MatchesRegex("error: " + (dir_ / "q").string() + ":" + line_and_message + "\n"));
    EXPECT_FALSE(fs::exists(out)) << "a refused packing wrote the run directory";
  }
  // Line k (1-based) split into words; set word w.
  void set_word(std::vector<std::string>& lines, int k, int w, const std::string& value) {
    std::istringstream in(lines[k - 1]);
    std::vector<std::string> words;
    for (std::string x; in >> x;) words.push_back(x);
    words[w] = value;
    std::string joined;
    for (const std::string& x : words) joined += (joined.empty() ? "" : " ") + x;
    lines[k - 1] = joined;
  }
  std::string word(int k, int w) const {
    std::istringstream in(lines_[k - 1]);
    std::string x;
    for (int i = 0; i <= w; ++i) in >> x;
    return x;
  }
  int first_line_of(const std::string& kind) const {
    for (std::size_t k = 0; k < lines_.size(); ++k)
      if (lines_[k].rfind(kind + " ", 0) == 0) return static_cast<int>(k) + 1;
    return -1;
  }

  fs::path dir_;
  std::vector<std::string> lines_;
};

TEST_F(PackingTrust, TheUnchangedPackingRuns) {
  const Result r = granbox("run " + kScenes + "/small.toml --set prep.packing_file='\"" +
                           (dir_ / "p").string() + "\"' --set run.duration=0.05 " +
                           "--set run.drag_skip=0 --set output.frames_interval=0 --quiet -o " +
                           (dir_ / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(PackingTrust, AnIntruderElsewhereThanTheScenePutsItIsRefused) {
  auto lines = lines_;
  set_word(lines, 2, 1, "0.05");
  expect_refused(lines, "",
                 "2: intruder 0 at .* is not where the scene puts it.*intruders.start.*");
}

TEST_F(PackingTrust, AGrainOfTheWrongRadiusIsRefused) {
  auto lines = lines_;
  const int k = first_line_of("small");
  set_word(lines, k, 3, word(first_line_of("large"), 3));
  expect_refused(lines, "", std::to_string(k) + ": small grain .* has radius .*small_diameter.*");
}

TEST_F(PackingTrust, AGrainOutsideTheCellIsRefused) {
  auto lines = lines_;
  const int k = first_line_of("large");
  set_word(lines, k, 1, "0.5");
  expect_refused(lines, "", std::to_string(k) + ": large grain .* is not inside the .* cell.*");
}

TEST_F(PackingTrust, OverlappingGrainsAreRefused) {
  auto lines = lines_;
  const int k = first_line_of("small");
  set_word(lines, k + 1, 1, word(k, 1));
  set_word(lines, k + 1, 2, word(k, 2));
  expect_refused(lines, "", "[0-9]+: .* overlaps .* more than 1% of the smaller radius.*");
}

TEST_F(PackingTrust, APackingOfAnotherSceneIsRefusedAtItsHeader) {
  expect_refused(lines_, "--set run.seed=7",
                 "1: the packing was made with seed 1, .*run.seed = 7.*");
  expect_refused(lines_, "--set grains.packing_fraction=0.7",
                 "1: the packing has .* grains, the scene's grains section .*");
  expect_refused(lines_, "--set cell.Lx=0.12", "1: the packing's cell is 0.1 x 0.1 m.*");
}

}  // namespace
