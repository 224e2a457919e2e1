// End-to-end tests of the granbox command line: exit codes, messages, run outputs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.h"

namespace fs = std::filesystem;
using namespace cli_test;

namespace {

// Waits (up to 30 s) until a run has written more than `bytes` to `path`.
void wait_for_file_size(const fs::path& path, std::uintmax_t bytes) {
  std::error_code ec;
  for (int k = 0; k < 1500; ++k) {
    const auto size = fs::file_size(path, ec);
    if (!ec && size > bytes) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// Starts `granbox run ARGS -o OUT`, waits until OUT/intruders.csv holds more than `bytes`,
// sends `sig`, and returns the exit code (-1 if it did not exit normally).
int run_until_signalled(const std::string& args, const fs::path& out, std::uintmax_t bytes,
                        int sig) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const std::string cmd = "exec " + kGranbox + " run " + args + " -o " + out.string();
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  wait_for_file_size(out / "intruders.csv", bytes);
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A fast variant of the small scene for tests.
const std::string kShortRun =
    kScenes + "/small.toml --set run.duration=0.3 --set run.drag_skip=0.1 --quiet";

}  // namespace

TEST(Cli, CheckPrintsTheResolvedScene) {
  const Result r = granbox("check " + kScenes + "/small.toml");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("packing_fraction"), std::string::npos);
  EXPECT_NE(r.out.find("[run]"), std::string::npos);
}

TEST(Cli, BadInputExitsWithCode2AndNamesFileLineKey) {
  const fs::path dir = temp_dir("bad");
  const fs::path scene = dir / "typo.toml";
  std::ofstream(scene) << "[grains]\npacking_fracton = 0.7\n";
  const fs::path out = dir / "run";
  const Result r = granbox("run " + scene.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(scene.string() + ":2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("packing_fraction"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "bad input must not create the output directory";
  fs::remove_all(dir);
}

TEST(Cli, MissingSceneFileExitsWithCode2) {
  const Result r = granbox("check /nonexistent/scene.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scene.toml"), std::string::npos) << r.err;
}

TEST(Cli, UnknownOptionExitsWithCode2) {
  EXPECT_EQ(granbox("run --no-such-flag x.toml").exit_code, 2);
}

TEST(Cli, ShortRunWritesEveryOutputAndAPositiveDrag) {
  const fs::path dir = temp_dir("run");
  const fs::path out = dir / "run";
  const Result r = granbox("run " + kShortRun + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"scene.toml", "packing.txt", "intruders.csv", "summary.json", "DONE"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::is_empty(out / "snapshots"));
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  const double drag = summary["intruder"][0]["drag_mean_N"];
  EXPECT_TRUE(std::isfinite(drag));
  EXPECT_GT(drag, 0.0);
  const std::string csv = slurp(out / "intruders.csv");
  EXPECT_EQ(csv.rfind("t_s,id,x_m,y_m,vx_m_s,vy_m_s", 0), 0u) << "header with units";
  fs::remove_all(dir);
}

TEST(Cli, NonEmptyOutputDirectoryIsRefusedUnlessForce) {
  const fs::path dir = temp_dir("force");
  std::ofstream(dir / "precious.txt") << "user data";
  Result r = granbox("run " + kShortRun + " -o " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
  r = granbox("run " + kShortRun + " -o " + dir.string() + " --force");
  EXPECT_EQ(r.exit_code, 2) << "--force must not delete a directory that holds no run";
  EXPECT_TRUE(fs::exists(dir / "precious.txt"));
  fs::remove_all(dir);
}

TEST(Cli, SameSeedGivesIdenticalOutputs) {
  const fs::path dir = temp_dir("det");
  ASSERT_EQ(granbox("run " + kShortRun + " -o " + (dir / "a").string()).exit_code, 0);
  ASSERT_EQ(granbox("run " + kShortRun + " -o " + (dir / "b").string()).exit_code, 0);
  EXPECT_EQ(slurp(dir / "a" / "intruders.csv"), slurp(dir / "b" / "intruders.csv"));
  EXPECT_EQ(slurp(dir / "a" / "packing.txt"), slurp(dir / "b" / "packing.txt"));
  ASSERT_EQ(granbox("run " + kShortRun + " --force --set run.seed=7 -o " + (dir / "b").string())
                .exit_code,
            0);
  EXPECT_NE(slurp(dir / "a" / "packing.txt"), slurp(dir / "b" / "packing.txt"));
  fs::remove_all(dir);
}

TEST(Cli, SigtermStopsCleanlyWithOutputsFlushed) {
  const fs::path dir = temp_dir("sig");
  const fs::path out = dir / "run";
  // Wait until the run has started writing samples, then ask it to stop.
  const int code = run_until_signalled(kScenes + "/small.toml --set run.duration=1000 --quiet", out,
                                       400, SIGTERM);
  EXPECT_EQ(code, 128 + SIGTERM);
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_FALSE(fs::exists(out / "DONE"));
  const std::string csv = slurp(out / "intruders.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n') << "last CSV row complete";
  fs::remove_all(dir);
}

namespace {
int count_files(const fs::path& dir, const std::string& ext) {
  int n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ext;
  return n;
}
}  // namespace

TEST(Cli, RunWritesFramesAtTheFrameIntervalAndAnalyzeAndRenderReadTheSnapshots) {
  const fs::path dir = temp_dir("frames");
  const fs::path out = dir / "run";
  // 0.3 s at one frame per 0.1 s: frames at 0, 0.1, 0.2, 0.3 s.
  Result r =
      granbox("run " + kShortRun + " --set output.frames_interval=0.1 " +
              "--set output.frame_width=200 --set output.frame_height=160 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_files(out / "frames", ".png"), 4);
  for (const char* f : {"network.csv", "chains.csv", "trajectories.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  r = granbox("analyze " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto run_summary = nlohmann::json::parse(slurp(out / "summary.json"));
  const auto analysis = nlohmann::json::parse(slurp(out / "analysis" / "summary.json"));
  EXPECT_TRUE(analysis.contains("measures"));
  // Every sample was saved (contacts_interval = sample interval), so the offline analysis
  // reproduces the run's own contact-network averages.
  EXPECT_EQ(analysis["measures"]["network"].dump(), run_summary["measures"]["network"].dump());

  r = granbox("render " + out.string() + " --every 0.15 --size 120x100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_files(out / "render", ".png"), 3);  // 0, 0.15, 0.3 s
  EXPECT_EQ(granbox("render " + out.string() + " --size 12by10 --force").exit_code, 2);
  fs::remove_all(dir);
}

TEST(Cli, DemRunResumedAfterSigtermIsBitIdenticalToAnUninterruptedRun) {
  const fs::path dir = temp_dir("resume");
  const std::string scene = kScenes + "/small.toml";
  const std::string common =
      "--engine dem --set run.duration=0.25 --set run.drag_skip=0.05 "
      "--set run.sample_interval=0.005 --set output.frames_interval=0 "
      "--set output.contacts_interval=0.05 --quiet";
  ASSERT_EQ(granbox("run " + scene + " " + common + " -o " + (dir / "whole").string()).exit_code,
            0);

  const fs::path cut = dir / "cut";
  // Stop it somewhere in the middle: after a few samples have been written.
  const int code = run_until_signalled(scene + " " + common, cut, 1500, SIGTERM);
  if (code == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  ASSERT_EQ(code, 128 + SIGTERM);
  ASSERT_TRUE(fs::exists(cut / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(cut / "DONE"));

  EXPECT_EQ(granbox("run --resume " + cut.string() + " --set run.seed=2").exit_code, 2)
      << "a resume takes the run as it was";
  const Result r = granbox("run --resume " + cut.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(cut / "DONE"));
  EXPECT_EQ(slurp(dir / "whole" / "intruders.csv"), slurp(cut / "intruders.csv"));
  const auto a = nlohmann::json::parse(slurp(dir / "whole" / "summary.json"));
  const auto b = nlohmann::json::parse(slurp(cut / "summary.json"));
  EXPECT_EQ(a["intruder"].dump(), b["intruder"].dump());
  EXPECT_EQ(b["resumed"], true);
  EXPECT_EQ(granbox("run --resume " + cut.string()).exit_code, 2) << "already completed";
  fs::remove_all(dir);
}

// run.dem.sleeping is exact: a dem run gives the same bytes in every output with it on and
// off (scene.toml records the key; summary.json differs in its wall time only), under
// constant velocity and under thrust, and the census saw grains at rest.
TEST(Cli, DemSleepingOnAndOffWriteTheSameBytes) {
  const fs::path dir = temp_dir("sleeping");
  for (const std::string mode : {"velocity", "thrust"}) {
    const std::string common = kScenes + "/small.toml --engine dem --set 'driving.mode=\"" + mode +
                               "\"' --set driving.thrust=0.1 --set run.duration=0.15 "
                               "--set run.drag_skip=0.05 --set run.sample_interval=0.01 "
                               "--set output.frames_interval=0 --set output.contacts_interval=0.05 "
                               "--quiet";
    const fs::path on = dir / (mode + "_on"), off = dir / (mode + "_off");
    ASSERT_EQ(granbox("run " + common + " -o " + on.string()).exit_code, 0);
    ASSERT_EQ(
        granbox("run " + common + " --set run.dem.sleeping=false -o " + off.string()).exit_code, 0);
    int compared = 0;
    for (const auto& e : fs::recursive_directory_iterator(on)) {
      if (!e.is_regular_file()) continue;
      const fs::path rel = fs::relative(e.path(), on);
      // The scene (and so its identity, which snapshots carry) differs by run.dem.sleeping;
      // the output record lists the files with their checksums.
      if (rel == "scene.toml" || rel == "summary.json" || rel == ".granbox_outputs") continue;
      if (rel.extension() == ".gbs") {  // the same bytes after the identity
        constexpr std::size_t kAfterIdentity = 8 + 40;
        const std::string a = slurp(e.path()), b = slurp(off / rel);
        ASSERT_GT(a.size(), kAfterIdentity + 8);
        EXPECT_EQ(a.substr(kAfterIdentity, a.size() - kAfterIdentity - 8),
                  b.substr(kAfterIdentity, b.size() - kAfterIdentity - 8))
            << mode << ": " << rel;
        ++compared;
        continue;
      }
      EXPECT_EQ(slurp(e.path()), slurp(off / rel)) << mode << ": " << rel;
      ++compared;
    }
    EXPECT_GT(compared, 5);
    auto a = nlohmann::json::parse(slurp(on / "summary.json"));
    auto b = nlohmann::json::parse(slurp(off / "summary.json"));
    a.erase("wall_time_s"), b.erase("wall_time_s");
    EXPECT_NE(a["scene_identity"], b["scene_identity"]) << mode;  // the scenes differ
    a.erase("scene_identity"), b.erase("scene_identity");
    EXPECT_EQ(a.dump(), b.dump()) << mode;
    EXPECT_GT(a["engine_diagnostics"]["disks_at_rest_mean"].get<double>(), 100.0) << mode;
  }
  fs::remove_all(dir);
}

// engine.csv: one row per sample of the engine's census, the columns each engine names, the
// same sample times as intruders.csv; dem counts grains at rest, box2d its awake ones.
TEST(Cli, EngineCsvHoldsTheCensusOfEverySample) {
  const fs::path dir = temp_dir("engine_csv");
  const std::string common =
      kScenes +
      "/small.toml --set run.duration=0.1 --set run.drag_skip=0 "
      "--set run.sample_interval=0.02 --set output.frames_interval=0 --quiet";
  const std::map<std::string, std::string> columns = {
      {"dem", "t_s,step,disks_at_rest,disks,contact_slots,list_rebuilds"},
      {"box2d", "t_s,step,awake_bodies,frozen_bodies,disks,touching_contacts,awake_held"}};
  for (const auto& [engine, header] : columns) {
    const fs::path out = dir / engine;
    ASSERT_EQ(granbox("run " + common + " --engine " + engine + " -o " + out.string()).exit_code,
              0);
    std::istringstream rows(slurp(out / "engine.csv"));
    std::string line;
    std::getline(rows, line);
    EXPECT_EQ(line, header) << engine;
    std::set<std::string> times;
    double most = 0.0;
    while (std::getline(rows, line)) {
      times.insert(line.substr(0, line.find(',')));
      std::istringstream cells(line);
      std::vector<double> v;
      for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
      ASSERT_EQ(v.size(),
                static_cast<std::size_t>(std::count(header.begin(), header.end(), ',') + 1));
      EXPECT_EQ(v[engine == "dem" ? 3 : 4], 484.0) << engine << ": disks";  // small.toml's cell
      most = std::max(most, v[2]);
    }
    std::set<std::string> sampled;
    std::istringstream intruders(slurp(out / "intruders.csv"));
    std::getline(intruders, line);
    while (std::getline(intruders, line)) sampled.insert(line.substr(0, line.find(',')));
    EXPECT_EQ(times, sampled) << engine;
    EXPECT_GT(most, 100.0) << engine;  // dem: grains at rest; box2d: awake grains
  }
  fs::remove_all(dir);
}

TEST(Cli, Box2dRunResumesAfterSigintAndCompletes) {
  // box2d continues from exact bodies and warm-started contacts, but Box2D rebuilds its
  // broad phase, so the continuation is not bit-identical (docs/box2d-engine.md): check that
  // the resumed run completes, keeps every row, and its drag stays finite and positive.
  const fs::path dir = temp_dir("resume_box2d");
  const fs::path cut = dir / "cut";
  const int code = run_until_signalled(
      kScenes + "/small.toml --set output.frames_interval=0 --set run.duration=1.0 --quiet", cut,
      800, SIGINT);
  if (code == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  ASSERT_EQ(code, 128 + SIGINT);
  const Result r = granbox("run --resume " + cut.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(slurp(cut / "summary.json"));
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["resumed"], true);
  const double drag = s["intruder"][0]["drag_mean_N"];
  EXPECT_TRUE(std::isfinite(drag));
  EXPECT_GT(drag, 0.0);
  // One row per sample from 0 to 1 s at 0.05 s, nothing lost or doubled by the resume.
  const std::string csv = slurp(cut / "intruders.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 21);
  fs::remove_all(dir);
}

// --quiet drops the progress and completion lines, never the reason a run failed.
TEST(Cli, QuietRunStillPrintsWhyItFailed) {
  const fs::path out = temp_dir("quiet_failure");
  const Result r = granbox(
      "run " + kScenes +
      "/small.toml --engine dem --set driving.mode='\"thrust\"' --set driving.thrust=500 "
      "--set run.duration=0.05 --set run.drag_skip=0 --set output.frames_interval=0 --quiet -o " +
      out.string() + " --force");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("run failed: runaway"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "failed_state.gbs"));
  EXPECT_FALSE(fs::exists(out / "DONE"));
  fs::remove_all(out);
}

// compare checks the scene for both engines before anything is written.
TEST(Cli, CompareRefusesAPeriodicCellBeforeWritingAnything) {
  const fs::path out = temp_dir("compare_periodic");
  fs::remove_all(out);
  const Result r =
      granbox("compare " + kScenes + "/small.toml --set cell.periodic_x=true -o " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cell.periodic_x"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const Result e = granbox("compare " + kScenes + "/small.toml --engine dem -o " + out.string());
  EXPECT_EQ(e.exit_code, 2) << e.err;
  EXPECT_FALSE(fs::exists(out));
}
