// A hostile file system, as a careful user or an adversary makes one: FIFOs, devices, sparse
// files, symbolic links to places outside the run, foreign snapshots, other commands' outputs.
// granbox never hangs on what it reads, never takes memory a file's size asks for, and never
// replaces what it did not write: each case is one refusal (exit code 2) naming the file,
// with nothing written or removed. Every granbox call runs under `timeout`, so a hang fails
// the test (exit 124) instead of stalling the suite. Issue 38.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "cli_support.h"

namespace fs = std::filesystem;
using namespace cli_test;

namespace {

// 0.05 s of the small scene on dem, a snapshot every 0.01 s, a checkpoint, no frames.
const std::string kRun = kScenes +
                         "/small.toml --engine dem --set run.duration=0.05 "
                         "--set run.drag_skip=0.01 --set run.sample_interval=0.01 "
                         "--set output.frames_interval=0 --set output.checkpoint_interval=0.02 "
                         "--quiet";

// granbox under `timeout 60`: a hang is exit 124, never a stalled suite.
Result bounded(const std::string& args) { return granbox_within(60, args); }

class HostileFs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = temp_dir("hostile");
    ASSERT_EQ(granbox("run " + kRun + " -o " + (dir_ / "run").string()).exit_code, 0);
    ASSERT_EQ(
        granbox("run " + kRun + " --set run.seed=2 -o " + (dir_ / "seed2").string()).exit_code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  // A fresh copy of the finished run (not yet DONE where a resume is tried).
  static fs::path copy_run(const std::string& name, bool keep_done = true) {
    const fs::path to = dir_ / name;
    fs::remove_all(to);
    fs::copy(dir_ / "run", to, fs::copy_options::recursive);
    if (!keep_done) fs::remove(to / "DONE");
    return to;
  }
  static fs::path dir_;
};
fs::path HostileFs::dir_;

}  // namespace

TEST_F(HostileFs, ACheckpointThatIsADeviceAFifoOrASparseGiantIsRefusedAtOnce) {
  const fs::path run = copy_run("ck", false);
  const fs::path ck = run / "checkpoint.bin";
  fs::remove(ck);
  fs::create_symlink("/dev/zero", ck);
  Result r = bounded("run --resume " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a character device, not a regular file"), std::string::npos) << r.err;

  fs::remove(ck);
  ASSERT_EQ(mkfifo(ck.c_str(), 0644), 0);
  r = bounded("run --resume " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a FIFO, not a regular file"), std::string::npos) << r.err;

  fs::remove(ck);
  { std::ofstream(ck, std::ios::binary) << "x"; }
  fs::resize_file(ck, 30ull << 30);  // sparse: no disk used
  r = bounded("run --resume " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("where a checkpoint of this run (484 disks"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not read"), std::string::npos) << r.err;
  fs::remove(ck);
}

TEST_F(HostileFs, ASceneOrAPackingThatIsAFifoIsRefused) {
  const fs::path fifo = dir_ / "scene_fifo.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  Result r = bounded("check " + fifo.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  const fs::path packing = dir_ / "packing_fifo.txt";
  ASSERT_EQ(mkfifo(packing.c_str(), 0644), 0);
  r = bounded("check " + kScenes + "/small.toml --set 'prep.packing_file=\"" + packing.string() +
              "\"'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a FIFO"), std::string::npos) << r.err;
}

TEST_F(HostileFs, ForeignMissingOrDamagedSnapshotsAreRefusedBeforeAnyOutput) {
  // Another seed's snapshot among the run's own: analyze and render refuse, naming it.
  const fs::path run = copy_run("snaps");
  const std::string name = "snap_000003125.gbs";  // 0.01 s on dem's step
  ASSERT_TRUE(fs::exists(run / "snapshots" / name)) << "the dem step changed: update the name";
  fs::copy_file(dir_ / "seed2" / "snapshots" / name, run / "snapshots" / name,
                fs::copy_options::overwrite_existing);
  Result r = bounded("analyze " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(name + ": its scene differs"), std::string::npos) << r.err;  // run.seed
  EXPECT_NE(r.err.find("its packing differs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(run / "analysis"));
  r = bounded("render " + run.string() + " --size 64x64");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(run / "render")) << "no frame drawn before the refusal";

  // A damaged one in the middle (one byte changed): refused before the first frame.
  fs::copy_file(dir_ / "run" / "snapshots" / name, run / "snapshots" / name,
                fs::copy_options::overwrite_existing);
  {
    std::fstream f(run / "snapshots" / name, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x7f');
  }
  r = bounded("render " + run.string() + " --size 64x64");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("damaged"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(run / "render"));

  // A missing one, and one that is a device.
  fs::remove(run / "snapshots" / name);
  r = bounded("analyze " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("missing: " + name), std::string::npos) << r.err;
  fs::create_symlink("/dev/zero", run / "snapshots" / name);
  r = bounded("analyze " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("character device"), std::string::npos) << r.err;

  // Another cell's snapshots under this run: refused as another scene's.
  const fs::path other = dir_ / "cell";
  ASSERT_EQ(granbox("run " + kRun + " --set cell.Lx=0.12 -o " + other.string()).exit_code, 0);
  const fs::path run2 = copy_run("snaps2");
  fs::remove_all(run2 / "snapshots");
  fs::copy(other / "snapshots", run2 / "snapshots");
  r = bounded("analyze " + run2.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("its scene differs"), std::string::npos) << r.err;
}

TEST_F(HostileFs, OutputFoldersThatAreLinksAndOtherRunsFoldersAreRefused) {
  const fs::path run = copy_run("links");
  const fs::path mine = dir_ / "mine";
  spit(mine / "drag.csv", "my own drag\n");
  fs::create_directory_symlink(mine, run / "analysis");
  Result r = bounded("analyze " + run.string() + " --force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a symbolic link"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(mine / "drag.csv"), "my own drag\n");
  fs::remove(run / "analysis");

  // analyze A -o B/analysis: B's folders are B's.
  const fs::path b = copy_run("links_b");
  ASSERT_EQ(granbox("analyze " + b.string()).exit_code, 0);
  const auto before = contents(b);
  r = bounded("analyze " + run.string() + " -o " + (b / "analysis").string() + " --force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is inside another run"), std::string::npos) << r.err;
  // ... and an analysis elsewhere is replaced only by one of the same run.
  const fs::path elsewhere = dir_ / "an_elsewhere";
  ASSERT_EQ(granbox("analyze " + b.string() + " -o " + elsewhere.string()).exit_code, 0);
  r = bounded("analyze " + run.string() + " -o " + elsewhere.string() + " --force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("holds the analysis of another run"), std::string::npos) << r.err;
  EXPECT_EQ(contents(b), before);

  // compare --force on a run (not a comparison): the run stays whole.
  const auto run_before = contents(run);
  r = bounded("compare " + kScenes +
              "/small.toml --set run.duration=0.05 --set run.drag_skip=0.01 -q -o " + run.string() +
              " --force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("holds the outputs of granbox run, not of a granbox compare"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(contents(run), run_before);
}

TEST_F(HostileFs, AUsersFilesNamedAsGranboxNamesItsOwnAreNeverReplaced) {
  // render's frames folder with a picture of the user's named like a frame.
  const fs::path run = copy_run("names");
  spit(run / "render" / "frame_000000.png", "my picture");
  Result r = bounded("render " + run.string() + " --size 64x64 --force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(slurp(run / "render" / "frame_000000.png"), "my picture");
  // A report folder with the user's report.md: refused without and with --force.
  spit(run / "report" / "report.md", "my report");
  r = bounded("report " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = bounded("report " + run.string() + " --force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("holds no record of what granbox wrote"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(run / "report" / "report.md"), "my report");
}

TEST_F(HostileFs, ASweepOfAnotherSeriesIsRefused) {
  const fs::path d = dir_ / "sweeps";
  const std::string base = kScenes + "/small.toml";
  spit(d / "a.toml",
       "name = \"series_a\"\n[cell]\nLx = 0.1\nLy = 0.1\n[run]\nduration = 0.02\n"
       "sample_interval = 0.01\ndrag_skip = 0.0\n[output]\nframes_interval = 0\n"
       "[sweep]\nparameter = \"run.seed\"\nvalues = [1, 2]\n");
  spit(d / "b.toml",
       "name = \"series_b\"\n[cell]\nLx = 0.1\nLy = 0.1\n[run]\nduration = 0.02\n"
       "sample_interval = 0.01\ndrag_skip = 0.0\n[output]\nframes_interval = 0\n"
       "[sweep]\nparameter = \"run.seed\"\nvalues = [3]\n");
  ASSERT_EQ(granbox("sweep " + (d / "a.toml").string() + " -o " + (d / "out").string() +
                    " --emit parallel")
                .exit_code,
            0);
  const std::string manifest = slurp(d / "out" / "sweep.json");
  Result r = bounded("sweep " + (d / "b.toml").string() + " -o " + (d / "out").string() +
                     " --emit parallel");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("holds the sweep of series 'series_a', not of 'series_b'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(d / "out" / "sweep.json"), manifest);
}

TEST_F(HostileFs, EveryNumericOptionIsCheckedTheSameWayOnEveryVerb) {
  const std::string run = (dir_ / "run").string();
  for (const auto& [args, option] : std::map<std::string, std::string>{
           {"sweep " + kScenes + "/paper/duo_velocity_dy.toml --jobs 0 --emit parallel -o " +
                (dir_ / "never").string(),
            "--jobs"},
           {"render " + run + " --every -1", "--every"},
           {"render " + run + " --every nan", "--every"},
           {"compare " + kScenes + "/small.toml --frames -1 -o " + (dir_ / "never").string(),
            "--frames"},
           {"compare " + kScenes + "/small.toml --jobs 0 -o " + (dir_ / "never").string(),
            "--jobs"},
           {"run --resume " + run + " --duration -5", "--duration"},
           {"sweep-case " + run + " --index 0", "--index"}}) {
    const Result r = bounded(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind(option + ": ", 0), 0u) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "never"));
}

TEST_F(HostileFs, AMessageQuotingANulKeepsItsReason) {
  spit(dir_ / "nul.toml", "name = \"small\"\n[run]\nengine = \"bo\\u0000x\"\n");
  const Result r = bounded("check " + (dir_ / "nul.toml").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("\"bo\\u0000x\"; allowed: \"box2d\", \"dem\""), std::string::npos) << r.err;
}

TEST_F(HostileFs, ACheckpointOfANewerLayoutIsCalledNewer) {
  const fs::path run = copy_run("newer", false);
  std::string ck = slurp(run / "checkpoint.bin");
  ASSERT_EQ(ck.substr(0, 8), "GBCKPT5\n");
  ck[6] = '9';
  spit(run / "checkpoint.bin", ck);
  const Result r = bounded("run --resume " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("was written by a newer granbox (layout 9"), std::string::npos) << r.err;
}

TEST_F(HostileFs, AReadOnlyOutputParentIsRefusedBeforeAnyWork) {
  if (geteuid() == 0) GTEST_SKIP() << "root writes into a read-only directory";
  const fs::path ro = dir_ / "readonly";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  const Result r = bounded("run " + kRun + " -o " + (ro / "run").string());
  fs::permissions(ro, fs::perms::owner_all);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
}

// A run written before output records, resumed: what the user left in it never becomes the
// run's (the record lists only the names a run writes), so a later --force still refuses it.
TEST_F(HostileFs, AResumedRunWithoutARecordNeverAdoptsTheUsersFiles) {
  const fs::path run = copy_run("legacy", false);
  fs::remove(run / ".granbox_outputs");
  spit(run / "notes.txt", "my notes\n");
  Result r = bounded("run --resume " + run.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string record = slurp(run / ".granbox_outputs");
  EXPECT_NE(record.find("state closed"), std::string::npos) << record;
  EXPECT_NE(record.find(" summary.json\n"), std::string::npos) << record;
  EXPECT_EQ(record.find("notes.txt"), std::string::npos) << record;
  r = bounded("run " + kRun + " --force -o " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("(notes.txt)"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(run / "notes.txt"), "my notes\n");
}
