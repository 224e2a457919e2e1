// granbox never deletes or overwrites what it did not write: `run --force` and
// `compare --force` replace only what granbox wrote in a directory and refuse (exit 2, one
// line, nothing touched) one that also holds anything else; `analyze` never writes into a run's
// own outputs; two cooperating sweeps into one directory share its cases and both exit 0.
// Short runs of small scenes (0.02-0.05 s of simulated time each).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"

namespace fs = std::filesystem;
using namespace cli_test;

namespace {

// 0.05 s of the small scene, a snapshot at every sample, no frames.
const std::string kShort = kScenes +
                           "/small.toml --set run.duration=0.05 --set run.drag_skip=0.01 "
                           "--set run.sample_interval=0.01 --set output.frames_interval=0 "
                           "--quiet";

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A completed run of kShort (and `extra`) in dir/name.
fs::path make_run(const fs::path& dir, const std::string& name, const std::string& extra = "") {
  const fs::path run = dir / name;
  const Result r = granbox("run " + kShort + extra + " -o " + run.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(run / "DONE"));
  return run;
}

// A refusal is one line on stderr, "error: ...".
void expect_one_error_line(const Result& r) {
  EXPECT_EQ(count(r.err, "\n"), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
}

}  // namespace

// Issue 1: `run --force` into a run directory that also holds the user's own files.
TEST(DataSafety, RunForceRefusesADirectoryHoldingForeignFilesAndTouchesNothing) {
  const fs::path dir = temp_dir("safety_foreign");
  const fs::path run = make_run(dir, "run");
  spit(run / "notes.txt", "my notes on this run\n");
  spit(run / "analysis" / "script.py", "print('my analysis')\n");
  const auto before = contents(run);

  const Result r = granbox("run " + kShort + " --force -o " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r);
  // A folder without a record of its own is the user's as a whole (not descended).
  EXPECT_NE(r.err.find("2 entries granbox did not write, or that changed since (analysis/, "
                       "notes.txt)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("nothing was removed"), std::string::npos) << r.err;
  EXPECT_EQ(contents(run), before) << "every file, the run's and the user's, as it was";
  fs::remove_all(dir);
}

// A scene file of the user's own named scene.toml, kept where its runs go, is not a run's.
TEST(DataSafety, RunForceRefusesTheUsersOwnSceneToml) {
  const fs::path dir = temp_dir("safety_scene");
  fs::create_directories(dir / "exp");
  fs::copy_file(kScenes + "/small.toml", dir / "exp" / "scene.toml");
  const std::string mine = slurp(dir / "exp" / "scene.toml");
  const std::string scene = (dir / "exp" / "scene.toml").string();
  const std::string options = kShort.substr(kShort.find(' '));
  const Result r = granbox("run " + scene + options + " --force -o " + (dir / "exp").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r);
  EXPECT_NE(r.err.find("holds no record of what granbox wrote there (.granbox_outputs"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(dir / "exp" / "scene.toml"), mine);
  EXPECT_EQ(contents(dir / "exp").size(), 1u);
  fs::remove_all(dir);
}

// Inside the folders granbox owns only the names granbox writes there are its own.
TEST(DataSafety, RunForceRefusesAForeignFileInsideAGranboxFolder) {
  const fs::path dir = temp_dir("safety_inside");
  const fs::path run = make_run(dir, "run");
  spit(run / "snapshots" / "best_moment.gbs", "a snapshot I keep\n");
  fs::create_directories(run / "fields" / "mine");
  const auto before = contents(run);

  const Result r = granbox("run " + kShort + " --force -o " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r);
  EXPECT_NE(r.err.find("(fields/mine/, snapshots/best_moment.gbs)"), std::string::npos) << r.err;
  EXPECT_EQ(contents(run), before);

  // A symbolic link is never granbox's, whatever its name.
  fs::remove(run / "snapshots" / "best_moment.gbs");
  fs::remove(run / "fields" / "mine");
  fs::create_directory_symlink(dir, run / "render");
  const Result link = granbox("run " + kShort + " --force -o " + run.string());
  EXPECT_EQ(link.exit_code, 2) << link.err;
  EXPECT_NE(link.err.find("(render (a symbolic link or special file))"), std::string::npos)
      << link.err;
  EXPECT_TRUE(fs::is_symlink(run / "render"));
  EXPECT_TRUE(fs::exists(run / "DONE"));
  fs::remove_all(dir);
}

// A run directory holding everything granbox writes (frames, viewer dumps, an analysis, a
// rendering, what a run cut off leaves) is replaced; one more file of the user's, even among
// the frames, and it is refused.
TEST(DataSafety, RunForceReplacesWhatGranboxWroteAndOnlyThat) {
  const fs::path dir = temp_dir("safety_replace");
  const fs::path run =
      make_run(dir, "run",
               " --set output.frames_interval=0.025 --set output.frame_width=64"
               " --set output.frame_height=64 --set output.dump_interval=0.025"
               " --set output.dump_vtk=true --set output.checkpoint_interval=0.02");
  ASSERT_EQ(granbox("analyze " + run.string()).exit_code, 0);
  const Result render = granbox("render " + run.string() + " --every 0.025 --size 64x64");
  EXPECT_NE(render.exit_code, 2) << render.err;  // 1 where granbox was built without a renderer
  EXPECT_TRUE(fs::exists(run / "dumps" / "particles.dump"));
  EXPECT_FALSE(fs::is_empty(run / "dumps" / "vtk"));
  EXPECT_TRUE(fs::exists(run / "checkpoint.bin"));
  // What a run cut off mid-write leaves: its record still open (the run never closed it), and
  // the files it was writing, which the record cannot list yet.
  {
    std::string record = slurp(run / ".granbox_outputs");
    const std::size_t at = record.find("state closed");
    ASSERT_NE(at, std::string::npos) << record;
    record.replace(at, 12, "state open");
    spit(run / ".granbox_outputs", record);
  }
  spit(run / "summary.json.tmp", "{");
  spit(run / "snapshots" / "snap_000000007.gbs.tmp", "partial");
  spit(run / "NOTE.txt", "granbox is running this run\n");
  spit(run / "failed_state.gbs", "state at the failure\n");

  Result r = granbox("run " + kShort + " --force --set run.seed=3 -o " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(run / "DONE"));
  for (const char* gone : {"analysis", "render", "dumps", "frames", "summary.json.tmp", "NOTE.txt",
                           "failed_state.gbs", "snapshots/snap_000000007.gbs.tmp"})
    EXPECT_FALSE(fs::exists(run / gone)) << gone;
  EXPECT_NE(slurp(run / "scene.toml").find("seed = 3"), std::string::npos);

  // The same directory with one picture of the user's among the frames: refused.
  spit(run / "frames" / "cover.png", "my picture");
  const auto before = contents(run);
  r = granbox("run " + kShort + " --force -o " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("(frames/)"), std::string::npos) << r.err;  // the run wrote no frames
  EXPECT_EQ(contents(run), before);
  fs::remove_all(dir);
}

// compare --force prepares its directory by the same rule.
TEST(DataSafety, CompareForceReplacesAComparisonButNotTheUsersFiles) {
  const fs::path dir = temp_dir("safety_compare");
  const std::string scene = kScenes +
                            "/small.toml --set run.duration=0.02 --set run.drag_skip=0.005 "
                            "--set run.sample_interval=0.005 --set output.frames_interval=0 "
                            "--frames 0 --quiet";
  const fs::path out = dir / "cmp";
  Result r = granbox("compare " + scene + " -o " + out.string());
  ASSERT_NE(r.exit_code, 2) << r.err;
  ASSERT_TRUE(fs::exists(out / "box2d" / "summary.json")) << r.err;
  r = granbox("compare " + scene + " --force -o " + out.string());
  EXPECT_NE(r.exit_code, 2) << r.err;
  EXPECT_TRUE(fs::exists(out / "dem" / "DONE")) << r.err;

  spit(out / "notes.txt", "what I saw\n");
  const auto before = contents(out);
  r = granbox("compare " + scene + " --force -o " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("(notes.txt)"), std::string::npos) << r.err;
  EXPECT_EQ(contents(out), before);
  fs::remove_all(dir);
}

// Issue 2: analyze never writes into a run's own outputs, however the directory is spelt.
TEST(DataSafety, AnalyzeRefusesTheRunDirectoryItselfInEverySpelling) {
  const fs::path dir = temp_dir("safety_analyze_self");
  const fs::path run = make_run(dir, "run");
  fs::create_directory_symlink(run, dir / "link");
  const auto before = contents(run);
  for (const std::string& out :
       {run.string(), run.string() + "/", run.string() + "/.", run.string() + "/../run",
        (dir / "link").string(), (dir / "link").string() + "/"}) {
    const Result r = granbox("analyze " + run.string() + " -o " + out + " --force");
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.err;
    expect_one_error_line(r);
    // Through the link: refused as a link before anything else.
    const bool link = out.find("link") != std::string::npos;
    EXPECT_NE(r.err.find(link ? "is a symbolic link" : "is the run directory itself"),
              std::string::npos)
        << r.err;
  }
  // The run named through the link, and -o the run: refused too.
  const Result via_link =
      granbox("analyze " + (dir / "link").string() + " -o " + run.string() + " --force");
  EXPECT_EQ(via_link.exit_code, 2) << via_link.err;
  EXPECT_EQ(contents(run), before) << "summary.json, network.csv, DONE: as the run wrote them";
  fs::remove_all(dir);
}

TEST(DataSafety, AnalyzeRefusesAnotherRunAndTheRunsOwnFolders) {
  const fs::path dir = temp_dir("safety_analyze_other");
  const fs::path a = make_run(dir, "a");
  const fs::path b = make_run(dir, "b", " --set run.seed=2");
  const auto a_before = contents(a), b_before = contents(b);
  for (const fs::path& out : {b, a / "fields", a / "snapshots", a / "analysis" / "fields"}) {
    const Result r = granbox("analyze " + a.string() + " -o " + out.string() + " --force");
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.err;
    expect_one_error_line(r);
  }
  EXPECT_EQ(contents(a), a_before);
  EXPECT_EQ(contents(b), b_before);
  // A directory of its own inside the run, or outside it, is fine.
  EXPECT_EQ(granbox("analyze " + a.string() + " -o " + (a / "analysis_2").string()).exit_code, 0);
  EXPECT_EQ(granbox("analyze " + a.string() + " -o " + (dir / "elsewhere").string()).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "elsewhere" / "summary.json"));
  EXPECT_EQ(slurp(a / "summary.json"), a_before.at("summary.json"));
  fs::remove_all(dir);
}

// --force on an analysis directory replaces what analyze wrote there, and only that.
// `render --force` replaces an earlier render's frames and nothing else; an existing movie
// file is replaced only with --force.
TEST(DataSafety, RenderForceReplacesOnlyAnEarlierRendersFrames) {
  const fs::path dir = temp_dir("safety_render_force");
  const fs::path run = make_run(dir, "run");
  const fs::path pics = dir / "pics";
  const std::string render =
      "render " + run.string() + " --every 0.025 --size 64x64 -o " + pics.string();
  ASSERT_EQ(granbox(render).exit_code, 0);
  ASSERT_EQ(granbox(render + " --force").exit_code, 0);  // an earlier render is replaced
  spit(pics / "my_holiday.png", "the user's own picture");
  const auto before = contents(pics);
  const Result r = granbox(render + " --force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r);
  EXPECT_NE(r.err.find("my_holiday.png"), std::string::npos) << r.err;
  EXPECT_EQ(contents(pics), before);

  spit(dir / "movie.mp4", "the user's own movie");
  const Result m = granbox("render " + run.string() + " --size 64x64 -o " + (dir / "p2").string() +
                           " --movie " + (dir / "movie.mp4").string());
  EXPECT_EQ(m.exit_code, 2) << m.err;
  EXPECT_EQ(slurp(dir / "movie.mp4"), "the user's own movie");
  EXPECT_FALSE(fs::exists(dir / "p2"));
  fs::remove_all(dir);
}

TEST(DataSafety, AnalyzeForceReplacesOnlyAnEarlierAnalysis) {
  const fs::path dir = temp_dir("safety_analyze_force");
  const fs::path run = make_run(dir, "run");
  ASSERT_EQ(granbox("analyze " + run.string()).exit_code, 0);
  ASSERT_EQ(granbox("analyze " + run.string() + " --force").exit_code, 0);
  EXPECT_TRUE(fs::exists(run / "analysis" / "summary.json"));
  // A file named as analyze names its own, but not in its record, is not its own.
  spit(run / "analysis" / "fields" / "field_000999999.gbf", "a field file of the user's");
  Result named = granbox("analyze " + run.string() + " --force");
  EXPECT_EQ(named.exit_code, 2) << named.err;
  EXPECT_NE(named.err.find("(fields/field_000999999.gbf)"), std::string::npos) << named.err;
  fs::remove(run / "analysis" / "fields" / "field_000999999.gbf");
  // A file of its own that changed since is not replaced either.
  const std::string drag = slurp(run / "analysis" / "drag.csv");
  spit(run / "analysis" / "drag.csv", drag + "# my note\n");
  named = granbox("analyze " + run.string() + " --force");
  EXPECT_EQ(named.exit_code, 2) << named.err;
  EXPECT_NE(named.err.find("(drag.csv (changed since granbox wrote it))"), std::string::npos)
      << named.err;
  spit(run / "analysis" / "drag.csv", drag);
  ASSERT_EQ(granbox("analyze " + run.string() + " --force").exit_code, 0);

  spit(run / "analysis" / "script.py", "print('mine')\n");
  const auto before = contents(run);
  const Result r = granbox("analyze " + run.string() + " --force");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r);
  EXPECT_NE(r.err.find("(script.py)"), std::string::npos) << r.err;
  EXPECT_EQ(contents(run), before);
  fs::remove_all(dir);
}

namespace {

// Starts `command` (a shell command line), stdout and stderr to `log`; returns its pid.
pid_t start(const std::string& command, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = "exec " + command + " >'" + log.string() + "' 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int finish(pid_t pid) {
  int status = 0;
  if (pid <= 0 || waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A series of `n` seeds of two intruders in a 0.1 m cell, 0.05 s each.
std::string seed_series(int n) {
  std::string seeds;
  for (int k = 1; k <= n; ++k) seeds += (k > 1 ? ", " : "") + std::to_string(k);
  return "name = \"pair\"\n[cell]\nLx = 0.1\nLy = 0.1\n[intruders]\narrangement = "
         "\"type_IV\"\ndx = 0.0\ndy_d = 2.0\n[driving]\nvelocity = 7.5e-3\n[run]\nduration = "
         "0.05\nsample_interval = 0.01\ndrag_skip = 0.01\n[output]\ncheckpoint_interval = "
         "0.02\nframes_interval = 0\n[sweep]\nparameter = \"run.seed\"\nvalues = [" +
         seeds + "]\n";
}

// The case names a sweep's summary line lists after `label` ("run here", "run by another
// process"): "... 2 run here: seed=1 seed=3; ...".
std::vector<std::string> listed(const std::string& err, const std::string& label) {
  std::vector<std::string> names;
  const std::size_t at = err.find(label + ": ");
  if (at == std::string::npos) return names;
  const std::size_t from = at + label.size() + 2;
  std::istringstream words(err.substr(from, err.find_first_of(";)\n", from) - from));
  for (std::string w; words >> w;) names.push_back(w);
  return names;
}

}  // namespace

// Issue 3: two sweeps started at once into one directory (two shells, or two machines on a
// shared disk) share its cases: each case runs exactly once, both exit 0, and each says which
// cases it ran and which the other did. A case that fails still makes both exit 1.
TEST(DataSafety, TwoCooperatingSweepsShareTheCasesAndBothExit0) {
  const fs::path dir = temp_dir("safety_sweeps");
  spit(dir / "series.toml", seed_series(4));
  const std::string sweep = kGranbox + " sweep '" + (dir / "series.toml").string() + "' -o '" +
                            (dir / "out").string() + "' --jobs 1 -q";
  const pid_t a = start(sweep, dir / "a.err");
  const pid_t b = start(sweep, dir / "b.err");
  const int code_a = finish(a), code_b = finish(b);
  const std::string err_a = slurp(dir / "a.err"), err_b = slurp(dir / "b.err");
  EXPECT_EQ(code_a, 0) << err_a << "--- the other:\n" << err_b;
  EXPECT_EQ(code_b, 0) << err_b << "--- the other:\n" << err_a;
  const std::vector<std::string> ran_a = listed(err_a, "run here"),
                                 ran_b = listed(err_b, "run here");
  std::vector<std::string> ran = ran_a;
  ran.insert(ran.end(), ran_b.begin(), ran_b.end());
  std::sort(ran.begin(), ran.end());
  const std::vector<std::string> all = {"seed=1", "seed=2", "seed=3", "seed=4"};
  EXPECT_EQ(ran, all) << "each case run by one of them:\n" << err_a << err_b;
  for (const std::string& name : all) {
    EXPECT_TRUE(fs::exists(dir / "out" / name / "DONE")) << name;
    const std::string log = slurp(dir / "out" / "logs" / (name + ".log"));
    EXPECT_EQ(count(log, " attempt "), 1u) << name << " ran once: " << log;
  }
  // What one sweep names as run by another process, the other ran.
  for (const std::string& name : listed(err_a, "run by another process"))
    EXPECT_NE(std::find(ran_b.begin(), ran_b.end(), name), ran_b.end()) << name << err_a << err_b;
  for (const std::string& name : listed(err_b, "run by another process"))
    EXPECT_NE(std::find(ran_a.begin(), ran_a.end(), name), ran_a.end()) << name << err_a << err_b;

  // A case that fails (here: refused, its run directory holds a file of the user's) still
  // fails both sweeps, whichever ran it.
  spit(dir / "series.toml", seed_series(2));
  ASSERT_EQ(granbox("sweep " + (dir / "series.toml").string() + " -o " + (dir / "bad").string() +
                    " --emit parallel")
                .exit_code,
            0);
  spit(dir / "bad" / "seed=2" / "notes.txt", "mine\n");
  const std::string bad = kGranbox + " sweep '" + (dir / "series.toml").string() + "' -o '" +
                          (dir / "bad").string() + "' --jobs 1 -q";
  const pid_t c = start(bad, dir / "c.err");
  const pid_t d = start(bad, dir / "d.err");
  const int code_c = finish(c), code_d = finish(d);
  EXPECT_EQ(code_c, 1) << slurp(dir / "c.err");
  EXPECT_EQ(code_d, 1) << slurp(dir / "d.err");
  EXPECT_TRUE(fs::exists(dir / "bad" / "seed=1" / "DONE"));
  EXPECT_FALSE(fs::exists(dir / "bad" / "seed=2" / "DONE"));
  EXPECT_EQ(slurp(dir / "bad" / "seed=2" / "notes.txt"), "mine\n");
  fs::remove_all(dir);
}
