// End-to-end tests of granbox sweep, sweep-case, --emit and report on tiny series (0.1 m
// cell, 0.2 s runs): run directories, skipping, resuming, retrying, GNU parallel, reports.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/scene.h"
#include "scene/scene_io.h"
#include "sweep/sweep_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

const std::string kGranbox = std::string(GRANBOX_BINARY_DIR) + "/src/app/granbox";

struct Result {
  int exit_code = -1;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

fs::path temp_dir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("granbox_sweep_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs a shell command line in `dir`, capturing stderr (stdout to stderr as well).
Result shell(const std::string& command, const fs::path& dir) {
  const fs::path err = dir / ".stderr";
  const std::string cmd =
      "cd '" + dir.string() + "' && " + command + " >'" + err.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  return r;
}

Result granbox(const std::string& args, const fs::path& dir) {
  return shell(kGranbox + " " + args, dir);
}

// Two intruders side by side in a 0.1 m cell for `duration` s: a few seconds of wall time.
std::string tiny_series(const std::string& duration = "0.2", const std::string& extra = "") {
  return "name = \"tiny\"\n[cell]\nLx = 0.1\nLy = 0.1\n[intruders]\narrangement = "
         "\"type_IV\"\ndx = 0.0\ndy_d = 2.0\n[driving]\nvelocity = 7.5e-3\n[run]\nduration = " +
         duration +
         "\nsample_interval = 0.05\ndrag_skip = 0.05\n[output]\ncheckpoint_interval "
         "= 0.05\n" +
         extra;
}

const std::string kThreeGaps =
    "[sweep]\nparameter = \"intruders.dy_d\"\nvalues = [1.5, 2.0, 2.5]\n";
const std::vector<std::string> kThreeNames = {"dy_d=1.5", "dy_d=2", "dy_d=2.5"};

json read_json(const fs::path& p) { return json::parse(slurp(p)); }

bool have(const std::string& tool) {
  return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(Sweep, RunsEveryCaseInItsOwnDirectoryThenSkipsThem) {
  const fs::path dir = temp_dir("run");
  spit(dir / "series.toml", tiny_series() + kThreeGaps);
  const Result r = granbox("sweep series.toml -o out --jobs 2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json manifest = read_json(dir / "out" / "sweep.json");
  ASSERT_EQ(manifest["cases"].size(), 3u);
  const double dy_d[] = {1.5, 2.0, 2.5};
  for (int k = 0; k < 3; ++k) {
    const fs::path run = dir / "out" / kThreeNames[k];
    EXPECT_EQ(manifest["cases"][k]["name"], kThreeNames[k]);
    EXPECT_DOUBLE_EQ(manifest["cases"][k]["values"]["intruders.dy_d"].get<double>(), dy_d[k]);
    ASSERT_TRUE(fs::exists(run / "DONE")) << run;
    EXPECT_EQ(read_json(run / "summary.json")["status"], "completed");
    // The run's resolved scene is the case: its Delta y, the base's duration.
    const granbox::Scene scene = granbox::read_scene_file((run / "scene.toml").string());
    EXPECT_DOUBLE_EQ(scene.intruders.dy, dy_d[k] * 0.016);
    EXPECT_DOUBLE_EQ(scene.run.duration, 0.2);
  }
  EXPECT_THAT(r.err, HasSubstr("3 of 3 cases complete"));
  EXPECT_THAT(r.err, HasSubstr("sweep tiny: 1/3 done (0 skipped, 0 failed)"));  // progress

  // Again: nothing runs, nothing changes.
  const std::string summary = slurp(dir / "out" / "dy_d=2" / "summary.json");
  const std::string record = slurp(dir / "out" / "logs" / "dy_d=2.json");
  const Result again = granbox("sweep series.toml -o out", dir);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("3 already complete, 0 to run"));
  EXPECT_EQ(slurp(dir / "out" / "dy_d=2" / "summary.json"), summary);
  EXPECT_EQ(slurp(dir / "out" / "logs" / "dy_d=2.json"), record);

  // Another scene for the same cases (here a longer run) is refused, before any work.
  const Result other = granbox("sweep series.toml -o out --set run.duration=0.3", dir);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.err, HasSubstr("ran here with a different scene"));
  EXPECT_THAT(other.err, HasSubstr("--extend continues the case from its checkpoint"));
  EXPECT_EQ(slurp(dir / "out" / "dy_d=2" / "summary.json"), summary);
  // --extend is for a longer run.duration only: another change is still refused.
  const Result seed = granbox("sweep series.toml -o out --set run.seed=5 --extend", dir);
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_THAT(seed.err, HasSubstr("ran here with a different scene"));
  EXPECT_THAT(seed.err, Not(HasSubstr("--extend continues")));
  EXPECT_EQ(slurp(dir / "out" / "dy_d=2" / "summary.json"), summary);

  // granbox check lists the cases.
  const Result check = granbox("check series.toml", dir);
  EXPECT_EQ(check.exit_code, 0);
  for (const std::string& name : kThreeNames) EXPECT_THAT(check.err, HasSubstr(name));
  // --engine and --set reach every case.
  const Result dem = granbox("check series.toml --engine dem --set run.seed=9", dir);
  EXPECT_EQ(dem.exit_code, 0) << dem.err;
  std::size_t cases = 0;
  for (std::size_t at = 0;
       (at = dem.err.find("[engine dem, duration 0.2 s, seed 9]", at)) != std::string::npos; ++at)
    ++cases;
  EXPECT_EQ(cases, 3u) << dem.err;
  const Result one = granbox("check series.toml --case dy_d=2.5", dir);
  EXPECT_EQ(one.exit_code, 0);
  EXPECT_THAT(one.err, HasSubstr("dy = 0.04 "));
  fs::remove_all(dir);
}

// --cases runs (or emits) only the named cases; the sweep directory holds the whole series, and
// a later sweep without --cases runs the rest.
TEST(Sweep, CasesRunsOnlyTheNamedCasesOfTheSeries) {
  const fs::path dir = temp_dir("cases");
  spit(dir / "series.toml", tiny_series() + kThreeGaps);
  const Result bad = granbox("sweep series.toml -o out --cases dy_d=2,dy_d=9", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("key '--cases': series tiny has no case 'dy_d=9'; allowed: "
                                 "dy_d=1.5, dy_d=2, dy_d=2.5"));
  EXPECT_FALSE(fs::exists(dir / "out"));

  const Result some = granbox("sweep series.toml -o out --cases dy_d=2.5,dy_d=1.5 --jobs 2", dir);
  ASSERT_EQ(some.exit_code, 0) << some.err;
  EXPECT_THAT(some.err, HasSubstr("2 of 2 cases complete"));
  EXPECT_TRUE(fs::exists(dir / "out" / "dy_d=1.5" / "DONE"));
  EXPECT_FALSE(fs::exists(dir / "out" / "dy_d=2" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "dy_d=2" / "scene.toml"));  // expanded, not run
  EXPECT_TRUE(fs::exists(dir / "out" / "dy_d=2.5" / "DONE"));
  EXPECT_EQ(read_json(dir / "out" / "sweep.json")["cases"].size(), 3u);

  // The emitted jobs and array tasks are the named cases, with their series indices.
  ASSERT_EQ(
      granbox("sweep series.toml -o out --emit parallel --cases dy_d=2,dy_d=2.5", dir).exit_code,
      0);
  const std::string jobs = slurp(dir / "out" / "jobs.txt");
  EXPECT_EQ(std::count(jobs.begin(), jobs.end(), '\n'), 2) << jobs;
  EXPECT_THAT(jobs, HasSubstr(" dy_d=2\n"));
  EXPECT_THAT(jobs, HasSubstr(" dy_d=2.5\n"));
  ASSERT_EQ(
      granbox("sweep series.toml -o out --emit slurm --cases dy_d=1.5,dy_d=2.5", dir).exit_code, 0);
  EXPECT_THAT(slurp(dir / "out" / "sweep.sbatch"), HasSubstr("#SBATCH --array=1,3\n"));

  const Result rest = granbox("sweep series.toml -o out", dir);
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  EXPECT_THAT(rest.err, HasSubstr("2 already complete, 1 to run"));
  EXPECT_TRUE(fs::exists(dir / "out" / "dy_d=2" / "DONE"));
  fs::remove_all(dir);
}

// sweep --extend with a longer run.duration: every case goes on from its checkpoint and ends
// as a run of the longer duration would (dem: bit for bit); the sweep then skips them again.
TEST(Sweep, ExtendGoesOnFromEachCaseCheckpointToALongerDuration) {
  const fs::path dir = temp_dir("extend");
  const std::string dem = "[sweep]\nparameter = \"run.seed\"\nvalues = [1]\n";
  spit(dir / "series.toml", tiny_series("0.1", "") + dem);
  const std::string engine =
      " --engine dem --set run.sample_interval=0.01 --set run.drag_skip=0.02"
      " --set output.checkpoint_interval=0.03";
  ASSERT_EQ(granbox("sweep series.toml -o short -q" + engine, dir).exit_code, 0);
  ASSERT_EQ(
      granbox("sweep series.toml -o long -q" + engine + " --set run.duration=0.2", dir).exit_code,
      0);
  const Result r =
      granbox("sweep series.toml -o short -q --extend" + engine + " --set run.duration=0.2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("case seed=1: extended to run.duration = 0.2 s (goes on from "
                               "its checkpoint)"));
  const fs::path a = dir / "short" / "seed=1", b = dir / "long" / "seed=1";
  ASSERT_TRUE(fs::exists(a / "DONE"));
  EXPECT_EQ(read_json(a / "summary.json")["resumed"], true);
  EXPECT_EQ(read_json(a / "summary.json")["simulated_time_s"],
            read_json(b / "summary.json")["simulated_time_s"]);
  EXPECT_EQ(slurp(a / "intruders.csv"), slurp(b / "intruders.csv"));
  EXPECT_EQ(slurp(a / "drag.csv"), slurp(b / "drag.csv"));
  const Result again =
      granbox("sweep series.toml -o short --extend" + engine + " --set run.duration=0.2", dir);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("1 already complete, 0 to run"));
  fs::remove_all(dir);
}

// The progress of a running case (the sweep's progress line and ETA): simulated time over
// run.duration, or, for a run that stops at the far wall, the distance its leading intruder
// has covered towards Lx - far_wall_distance, whichever is further.
TEST(Sweep, ProgressFollowsTimeOrTheLeadingIntruderTowardsTheFarWall) {
  const fs::path dir = temp_dir("progress");
  granbox::Scene scene = granbox::read_scene_string(
      "[cell]\nLx = 0.4\nLy = 0.4\n[intruders]\narrangement = \"type_IV\"\ndy_d = 2.0\n"
      "[driving]\nmode = \"thrust\"\n[run]\nduration = 100.0\nstop_at_far_wall = true\n"
      "far_wall_distance = 0.032\n",
      "progress.toml");
  EXPECT_EQ(granbox::run_progress(dir.string(), scene), 0.0);  // no intruders.csv yet
  const std::string header =
      "t_s,id,x_m,y_m,vx_m_s,vy_m_s,omega_rad_s,Fx_N,Fy_N,Fdrive_x_N,drag_N,drag_mean_N\n";
  spit(dir / "intruders.csv", header);
  EXPECT_EQ(granbox::run_progress(dir.string(), scene), 0.0);  // the header only
  // Two intruders from x = 0.1; the leader (id 1) at 0.2 after 0.1 s: (0.2 - 0.1) /
  // (0.4 - 0.032 - 0.1) of the way, against 0.1 / 100 of the duration.
  std::string rows =
      header +
      "0,0,0.1,0.18,0,0,0,0,0,0.8,0,0\n0,1,0.1,0.22,0,0,0,0,0,0.8,0,0\n"
      "0.05,0,0.12,0.18,1,0,0,0,0,0.8,0.5,0.5\n0.05,1,0.15,0.22,1,0,0,0,0,0.8,0.5,0.5\n"
      "0.1,0,0.19,0.18,1,0,0,0,0,0.8,0.5,0.5\n0.1,1,0.2,0.22,1,0,0,0,0,0.8,0.5,0.5\n";
  spit(dir / "intruders.csv", rows);
  EXPECT_NEAR(granbox::run_progress(dir.string(), scene), 0.1 / 0.268, 1e-12);
  // Without the far-wall end: the time only.
  scene.run.stop_at_far_wall = false;
  EXPECT_NEAR(granbox::run_progress(dir.string(), scene), 0.1 / 100.0, 1e-12);
  // A velocity run where time is ahead of the distance; a cut last row is not read.
  scene.run.stop_at_far_wall = true;
  scene.run.duration = 0.2;
  spit(dir / "intruders.csv", rows + "0.15,0,0.2");
  EXPECT_NEAR(granbox::run_progress(dir.string(), scene), 0.5, 1e-12);
  // Past the end: 1 at most.
  spit(dir / "intruders.csv", rows + "0.3,0,0.39,0.18,1,0,0,0,0,0.8,0.5,0.5\n");
  EXPECT_EQ(granbox::run_progress(dir.string(), scene), 1.0);
  fs::remove_all(dir);
}

// A rebuild while a sweep runs replaces the granbox file: the sweep keeps starting the binary
// it began with (/proc/self/exe), so every case runs and all on one build.
TEST(Sweep, KeepsStartingItsOwnBinaryWhenTheFileIsReplaced) {
  const fs::path dir = temp_dir("rebuilt");
  spit(dir / "series.toml", tiny_series() + kThreeGaps);
  fs::copy_file(kGranbox, dir / "gb");
  const std::string cmd = "cd '" + dir.string() + "' && ./gb sweep series.toml -o out --jobs 1 " +
                          ">sweep.err 2>&1; echo $? >sweep.rc";
  std::thread sweep([&] { (void)std::system(cmd.c_str()); });
  // Once the first case has started, the file is replaced by one that cannot run granbox.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(dir / "out" / kThreeNames[0] / "intruders.csv") &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::remove(dir / "gb");
  spit(dir / "gb", "#!/bin/sh\nexit 99\n");
  fs::permissions(dir / "gb", fs::perms::owner_all);
  sweep.join();
  EXPECT_EQ(slurp(dir / "sweep.rc"), "0\n") << slurp(dir / "sweep.err");
  for (const std::string& name : kThreeNames) {
    EXPECT_TRUE(fs::exists(dir / "out" / name / "DONE")) << name;
    // The logs name the file the sweep was started as.
    EXPECT_THAT(slurp(dir / "out" / "logs" / (name + ".log")), HasSubstr((dir / "gb").string()));
  }
  fs::remove_all(dir);
}

TEST(Sweep, BadInputIsRefusedBeforeAnyDirectoryIsMade) {
  const fs::path dir = temp_dir("bad");
  // Line 20 holds the bad value (the base has 16 lines).
  const std::string base = tiny_series();
  ASSERT_EQ(std::count(base.begin(), base.end(), '\n'), 16);
  spit(dir / "series.toml",
       base + "[sweep]\nparameter = \"intruders.dy_d\"\nvalues = [2.0,\n-1.0]\n");
  const Result r = granbox("sweep series.toml -o out", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("series.toml:20: key 'intruders.dy_d': case 'dy_d=-1': "));
  EXPECT_FALSE(fs::exists(dir / "out"));
  const Result check = granbox("check series.toml", dir);
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_THAT(check.err, HasSubstr("series.toml:20: key 'intruders.dy_d'"));
  const Result emit = granbox("sweep series.toml -o out --emit slurm", dir);
  EXPECT_EQ(emit.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "out"));
  const Result what = granbox("sweep series.toml -o out2 --emit cluster", dir);
  EXPECT_EQ(what.exit_code, 2);
  EXPECT_THAT(what.err, HasSubstr("allowed: parallel, slurm"));
  fs::remove_all(dir);
}

// Waits (up to 60 s) until a file holds more than `bytes`.
bool wait_for_size(const fs::path& path, std::uintmax_t bytes) {
  std::error_code ec;
  for (int k = 0; k < 3000; ++k) {
    const auto size = fs::file_size(path, ec);
    if (!ec && size > bytes) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

TEST(Sweep, AnInterruptedSweepResumesItsCaseFromTheCheckpoint) {
  const fs::path dir = temp_dir("resume");
  spit(dir / "series.toml",
       tiny_series("1.5") + "[sweep]\nparameter = \"run.seed\"\nvalues = [5]\n");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    freopen("sweep.err", "w", stderr);
    execl(kGranbox.c_str(), kGranbox.c_str(), "sweep", "series.toml", "-o", "out",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path run = dir / "out" / "seed=5";
  ASSERT_TRUE(wait_for_size(run / "intruders.csv", 1500));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(dir / "sweep.err");
  EXPECT_FALSE(fs::exists(run / "DONE"));
  ASSERT_TRUE(fs::exists(run / "checkpoint.bin"));
  const json first = read_json(dir / "out" / "logs" / "seed=5.json");
  EXPECT_EQ(first["status"], "interrupted");
  EXPECT_EQ(first["attempts"].size(), 1u);  // an interruption is not retried

  const Result r = granbox("sweep series.toml -o out", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(run / "DONE"));
  const json record = read_json(dir / "out" / "logs" / "seed=5.json");
  EXPECT_THAT(record["attempts"][0]["command"].get<std::string>(), HasSubstr("run --resume"));
  const json summary = read_json(run / "summary.json");
  EXPECT_EQ(summary["resumed"], true);
  EXPECT_NEAR(summary["simulated_time_s"].get<double>(), 1.5, 1e-6);
  fs::remove_all(dir);
}

TEST(Sweep, AFailedCaseIsRetriedOnceAndReported) {
  const fs::path dir = temp_dir("retry");
  // Case "broken": a thrust of 500 N on dem takes the intruders past the wave speed within
  // 1 ms (the run fails, a runaway, every time). Case "resumable": a corrupt checkpoint (the
  // resume is refused; the retry starts afresh).
  const std::string series = tiny_series() +
                             "[[sweep.case]]\nname = \"broken\"\nrun.engine = \"dem\"\n"
                             "driving.mode = \"thrust\"\ndriving.thrust = 500.0\n"
                             "[[sweep.case]]\nname = \"resumable\"\n";
  spit(dir / "series.toml", tiny_series());
  ASSERT_EQ(granbox("prepare series.toml -o good.packing", dir).exit_code, 0);
  spit(dir / "series.toml", series);
  ASSERT_EQ(granbox("sweep series.toml -o out --emit parallel", dir).exit_code, 0);
  fs::copy_file(dir / "good.packing", dir / "out" / "resumable" / "packing.txt");
  spit(dir / "out" / "resumable" / "checkpoint.bin", "not a checkpoint");
  // As a run killed while it wrote them leaves it: its record open (a closed one would list
  // the files with their checksums, and --force would refuse these as changed since).
  spit(dir / "out" / "resumable" / ".granbox_outputs",
       "granbox outputs 1\ncommand run\nstate open\nsource \n");

  const Result r = granbox("sweep series.toml -o out --jobs 1", dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("broken: failed (exit 1, 2 attempts); log "));
  EXPECT_THAT(r.err, HasSubstr("resumable: complete in"));
  EXPECT_THAT(r.err, HasSubstr("(after a retry)"));
  EXPECT_THAT(r.err, HasSubstr("failed: broken"));
  const json broken = read_json(dir / "out" / "logs" / "broken.json");
  EXPECT_EQ(broken["status"], "failed");
  ASSERT_EQ(broken["attempts"].size(), 2u);
  EXPECT_EQ(broken["attempts"][1]["exit_code"], 1);
  EXPECT_THAT(slurp(dir / "out" / "logs" / "broken.log"), HasSubstr("runaway"));
  const json resumable = read_json(dir / "out" / "logs" / "resumable.json");
  ASSERT_EQ(resumable["attempts"].size(), 2u);
  EXPECT_THAT(resumable["attempts"][0]["command"].get<std::string>(), HasSubstr("--resume"));
  EXPECT_EQ(resumable["attempts"][0]["exit_code"], 2);  // the damaged checkpoint is refused
  EXPECT_THAT(slurp(dir / "out" / "logs" / "resumable.log"),
              HasSubstr("is not a granbox checkpoint"));
  EXPECT_THAT(resumable["attempts"][1]["command"].get<std::string>(), HasSubstr("--force"));
  EXPECT_EQ(resumable["status"], "completed");
  EXPECT_TRUE(fs::exists(dir / "out" / "resumable" / "DONE"));

  // The report lists the failed case.
  const Result report = granbox("report out -o rep", dir);
  EXPECT_EQ(report.exit_code, 0) << report.err;
  const std::string md = slurp(dir / "rep" / "report.md");
  EXPECT_THAT(md, HasSubstr("## Cases not complete"));
  EXPECT_THAT(md, HasSubstr("`broken`: failed after 2 attempt(s)"));
  EXPECT_THAT(md, Not(HasSubstr("`resumable`:")));
  fs::remove_all(dir);
}

TEST(Sweep, EmitParallelJobsRunWithGnuParallelAndItsResume) {
  if (!have("parallel"))
    GTEST_SKIP() << "GNU parallel not installed (Debian package parallel; "
                    "scripts/install-test-tools.sh installs it)";
  const fs::path dir = temp_dir("parallel");
  spit(dir / "series.toml", tiny_series() + kThreeGaps);
  const Result emit = granbox("sweep series.toml -o out --emit parallel --jobs 2", dir);
  ASSERT_EQ(emit.exit_code, 0) << emit.err;
  EXPECT_THAT(emit.err, HasSubstr("--joblog"));
  const std::string jobs = slurp(dir / "out" / "jobs.txt");
  EXPECT_EQ(std::count(jobs.begin(), jobs.end(), '\n'), 3);
  for (const std::string& name : kThreeNames) EXPECT_FALSE(fs::exists(dir / "out" / name / "DONE"));

  const std::string run =
      "parallel --will-cite --jobs 2 --joblog out/joblog --resume < out/jobs.txt";
  const Result r = shell(run, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& name : kThreeNames)
    EXPECT_TRUE(fs::exists(dir / "out" / name / "DONE")) << name;
  const std::string joblog = slurp(dir / "out" / "joblog");
  EXPECT_EQ(std::count(joblog.begin(), joblog.end(), '\n'), 4) << joblog;  // header + 3 jobs

  // --resume: the joblog says every job ran, so parallel starts none.
  const Result again = shell(run, dir);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp(dir / "out" / "joblog"), joblog);
  // Without the joblog, every job starts and finds its case complete.
  const std::string summary = slurp(dir / "out" / "dy_d=2" / "summary.json");
  const Result fresh = shell("parallel --will-cite --jobs 2 < out/jobs.txt", dir);
  EXPECT_EQ(fresh.exit_code, 0) << fresh.err;
  EXPECT_THAT(fresh.err, HasSubstr("dy_d=2: complete (DONE), skipped"));
  EXPECT_EQ(slurp(dir / "out" / "dy_d=2" / "summary.json"), summary);
  fs::remove_all(dir);
}

TEST(Sweep, ACaseRunsInOneProcessAtATime) {
  const fs::path dir = temp_dir("lock");
  spit(dir / "series.toml", tiny_series() + kThreeGaps);
  ASSERT_EQ(granbox("sweep series.toml -o out --emit parallel", dir).exit_code, 0);
  // Another process (here: this test) holds the case's lock.
  fs::create_directories(dir / "out" / "logs");
  const int fd = ::open((dir / "out" / "logs" / "dy_d=2.lock").c_str(), O_WRONLY | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const Result busy = granbox("sweep-case out dy_d=2", dir);
  EXPECT_EQ(busy.exit_code, 3);
  EXPECT_THAT(busy.err, HasSubstr("dy_d=2: running elsewhere"));
  EXPECT_FALSE(fs::exists(dir / "out" / "dy_d=2" / "summary.json"));
  const Result sweep = granbox("sweep series.toml -o out --jobs 2", dir);
  EXPECT_EQ(sweep.exit_code, 1);
  EXPECT_THAT(sweep.err, HasSubstr("dy_d=2: running elsewhere"));
  EXPECT_TRUE(fs::exists(dir / "out" / "dy_d=1.5" / "DONE"));
  ::close(fd);  // released: the case runs
  const Result after = granbox("sweep-case out dy_d=2", dir);
  EXPECT_EQ(after.exit_code, 0) << after.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "dy_d=2" / "DONE"));
  fs::remove_all(dir);
}

TEST(Sweep, EmitSlurmWritesAJobArrayWhoseTaskRunsItsCase) {
  const fs::path dir = temp_dir("slurm_script");
  spit(dir / "series.toml", tiny_series() + kThreeGaps);
  const Result emit = granbox(
      "sweep series.toml -o out --emit slurm --slurm-time 00:10:00 --slurm-partition short "
      "--slurm-max-running 2 --slurm-option=--account=granular",
      dir);
  ASSERT_EQ(emit.exit_code, 0) << emit.err;
  const std::string script = slurp(dir / "out" / "sweep.sbatch");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=1-3%2\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --cpus-per-task=1\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --time=00:10:00\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --partition=short\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --account=granular\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --output=" + (dir / "out" / "logs").string()));
  // Array task 2 is the second case, and only that one.
  const Result task = shell("SLURM_ARRAY_TASK_ID=2 bash out/sweep.sbatch", dir);
  EXPECT_EQ(task.exit_code, 0) << task.err;
  EXPECT_FALSE(fs::exists(dir / "out" / kThreeNames[0] / "DONE"));
  EXPECT_TRUE(fs::exists(dir / "out" / kThreeNames[1] / "DONE"));
  EXPECT_FALSE(fs::exists(dir / "out" / kThreeNames[2] / "DONE"));
  const Result outside = shell("SLURM_ARRAY_TASK_ID=4 bash out/sweep.sbatch", dir);
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_THAT(outside.err, HasSubstr("case index 4 is outside 1-3"));
  fs::remove_all(dir);
}

// Splits a CSV line (granbox's CSV has no quoted fields).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) out.push_back(f);
  return out;
}

TEST(Sweep, ReportTablesEveryCaseAndListsMissingOnes) {
  const fs::path dir = temp_dir("report");
  spit(dir / "series.toml", tiny_series() + kThreeGaps);
  ASSERT_EQ(granbox("sweep series.toml -o out", dir).exit_code, 0);
  fs::remove_all(dir / "out" / "dy_d=2.5");  // as if never run
  const Result r = granbox("report out", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(dir / "out" / "report" / "cases.csv"));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = fields(line);
  const auto column = [&](const std::string& name) -> std::size_t {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) ADD_FAILURE() << "no column " << name;
    return at == header.end() ? 0 : at - header.begin();
  };
  EXPECT_GT(column("intruders.dy_d"), 0u);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(fields(line));
  ASSERT_EQ(rows.size(), 3u);
  for (int k = 0; k < 2; ++k) ASSERT_EQ(rows[k].size(), header.size()) << k;
  for (int k = 0; k < 2; ++k) {
    const json summary = read_json(dir / "out" / kThreeNames[k] / "summary.json");
    EXPECT_EQ(rows[k][column("case")], kThreeNames[k]);
    EXPECT_EQ(rows[k][column("status")], "completed");
    EXPECT_DOUBLE_EQ(std::stod(rows[k][column("drag_mean_N")]),
                     summary["drag_mean_over_intruders_N"].get<double>());
    EXPECT_DOUBLE_EQ(std::stod(rows[k][column("wall_time_s")]),
                     summary["wall_time_s"].get<double>());
    EXPECT_DOUBLE_EQ(std::stod(rows[k][column("Z_cell")]),
                     summary["measures"]["network"]["cell"]["Z"]["mean"].get<double>());
  }
  EXPECT_EQ(rows[2][column("status")], "not started");
  const std::string md = slurp(dir / "out" / "report" / "report.md");
  EXPECT_THAT(md, HasSubstr("`dy_d=2.5`: not started"));
  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") == 0) {
    for (const char* png : {"drag_vs_separation.png", "network_vs_separation.png",
                            "drag_time_series.png", "frames_dy_d=1.5.png"})
      EXPECT_GT(fs::file_size(dir / "out" / "report" / png), 10000u) << png;
  }
  // Without matplotlib: the tables, a warning, no failure.
  fs::create_directories(dir / "nompl" / "matplotlib");
  spit(dir / "nompl" / "matplotlib" / "__init__.py", "raise ImportError('blocked by the test')\n");
  const Result blocked = shell("PYTHONPATH=nompl " + kGranbox + " report out -o bare", dir);
  EXPECT_EQ(blocked.exit_code, 0) << blocked.err;
  EXPECT_THAT(blocked.err, HasSubstr("warning: no plots: matplotlib is not importable"));
  EXPECT_TRUE(fs::exists(dir / "bare" / "cases.csv"));
  EXPECT_FALSE(fs::exists(dir / "bare" / "drag_vs_separation.png"));
  // Not a sweep: refused.
  const Result none = granbox("report series.toml", dir);
  EXPECT_EQ(none.exit_code, 2);
  fs::remove_all(dir);
}

}  // namespace
