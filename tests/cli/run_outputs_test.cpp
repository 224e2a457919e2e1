// End-to-end tests of what a run writes and prints: one drag figure, the progress line and
// --quiet, the periodic checkpoint and a resume from it, the end conditions, a packing reused
// through prep.packing_file. Short runs of scenes/small.toml (seconds each).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.h"

namespace fs = std::filesystem;
using namespace cli_test;

namespace {

// 0.3 s of the small scene (box2d), no frames.
const std::string kShort = kScenes +
                           "/small.toml --set run.duration=0.3 --set run.drag_skip=0.1 "
                           "--set output.frames_interval=0";
// 0.1 s of the small scene on the dem engine (bit-identical after a resume), no frames.
const std::string kShortDem = kScenes +
                              "/small.toml --engine dem --set run.duration=0.1 "
                              "--set run.drag_skip=0.02 --set run.sample_interval=0.01 "
                              "--set output.frames_interval=0";

nlohmann::json summary_of(const fs::path& run) {
  return nlohmann::json::parse(slurp(run / "summary.json"));
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A completed run directory made resumable from its last periodic checkpoint, as a run cut
// off after that checkpoint leaves it: a copy without DONE, summary.json and with a
// half-written row after the checkpoint's rows.
fs::path cut_after_last_checkpoint(const fs::path& run, const fs::path& copy) {
  fs::copy(run, copy, fs::copy_options::recursive);
  fs::remove(copy / "DONE");
  fs::remove(copy / "summary.json");
  std::ofstream(copy / "intruders.csv", std::ios::app) << "0.123,0,half a row";
  return copy;
}

}  // namespace

// The drag is measured once (every step, drag_measure.h): the figure printed at the end is
// the summary's drag_mean_over_intruders_N, and the summary holds no second one.
TEST(RunOutputs, OneDragFigureTheSameOnStderrAndInTheSummary) {
  const fs::path dir = temp_dir("one_drag");
  const Result r = granbox("run " + kShort + " -o " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.err, "drag ("), 1u) << r.err;
  const std::string label = "drag (mean over intruders): ";
  const auto at = r.err.find(label);
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::string printed =
      r.err.substr(at + label.size(), r.err.find(' ', at + label.size()) - at - label.size());
  const auto s = summary_of(dir / "run");
  char expected[64];
  std::snprintf(expected, sizeof expected, "%.4g", s["drag_mean_over_intruders_N"].get<double>());
  EXPECT_EQ(printed, expected) << r.err;
  // One intruder: its mean is the mean over the intruders.
  EXPECT_EQ(s["intruder"][0]["drag_mean_N"], s["drag_mean_over_intruders_N"]);
  EXPECT_FALSE(s["measures"].contains("drag")) << "a second drag figure in summary.json";
  EXPECT_TRUE(fs::exists(dir / "run" / "drag.csv")) << "the per-sample drag series stays";
  fs::remove_all(dir);
}

// Without --quiet: the progress line and the end lines; with it: nothing on a good run (a
// failed run still says why: Cli.QuietRunStillPrintsWhyItFailed).
TEST(RunOutputs, ProgressLineIsPrintedWithoutQuietAndNotWithIt) {
  const fs::path dir = temp_dir("progress");
  const Result loud = granbox("run " + kShort + " -o " + (dir / "loud").string());
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_NE(loud.err.find("steps/s"), std::string::npos) << loud.err;
  EXPECT_NE(loud.err.find("ETA"), std::string::npos) << loud.err;
  EXPECT_NE(loud.err.find("t = 0.3 s (100.0%)"), std::string::npos) << loud.err;
  EXPECT_NE(loud.err.find("completed (duration)"), std::string::npos) << loud.err;
  const Result quiet = granbox("run " + kShort + " --quiet -o " + (dir / "quiet").string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  fs::remove_all(dir);
}

// Every output.checkpoint_interval the run writes checkpoint.bin (no signal needed), and a
// run resumed from it continues exactly: the half row after it is cut, the rest rewritten.
TEST(RunOutputs, PeriodicCheckpointIsWrittenAndAResumeFromItContinuesExactly) {
  const fs::path dir = temp_dir("periodic_checkpoint");
  const std::string args = kShortDem + " --set output.checkpoint_interval=0.03 --quiet";
  const Result none =
      granbox("run " + kShortDem + " --set output.checkpoint_interval=0 --quiet -o " +
              (dir / "none").string());
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_FALSE(fs::exists(dir / "none" / "checkpoint.bin")) << "0: only on a signal";
  const Result whole = granbox("run " + args + " -o " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  ASSERT_TRUE(fs::exists(dir / "whole" / "checkpoint.bin"));
  // The checkpoint at 0.09 s: the rows after it are written again by the resume.
  const fs::path cut = cut_after_last_checkpoint(dir / "whole", dir / "cut");
  const Result r = granbox("run --resume " + cut.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(cut / "intruders.csv"), slurp(dir / "whole" / "intruders.csv"));
  EXPECT_EQ(slurp(cut / "intruders.csv"), slurp(dir / "none" / "intruders.csv"));
  const auto a = summary_of(dir / "whole");
  const auto b = summary_of(cut);
  EXPECT_EQ(b["resumed"], true);
  EXPECT_EQ(a["intruder"].dump(), b["intruder"].dump());
  EXPECT_EQ(a["drag_mean_over_intruders_N"], b["drag_mean_over_intruders_N"]);
  EXPECT_EQ(a["snapshots_written"], b["snapshots_written"]);
  EXPECT_EQ(a["runaway_margins"].dump(), b["runaway_margins"].dump())
      << "the margins cover the whole run, not only the part after the resume";
  fs::remove_all(dir);
}

// The scene text without its comment lines (the first names the file it was read from).
static std::string without_comment_lines(const std::string& text) {
  std::string out, line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line.substr(0, line.find('#')) + "\n";
  return out;
}

// --resume RUN --duration T runs a run that completed by its duration on to T: the same
// outputs and summary as a run of T from the start (dem resumes bit for bit), and the run
// directory describes the longer run (scene.toml, DONE).
TEST(RunOutputs, CompletedRunIsExtendedWithDurationAsIfItHadRunThatLong) {
  const fs::path dir = temp_dir("extend");
  const std::string args = kShortDem + " --set output.checkpoint_interval=0.03 --quiet";
  ASSERT_EQ(granbox("run " + args + " -o " + (dir / "whole").string()).exit_code, 0);
  const fs::path part = dir / "part";
  ASSERT_EQ(granbox("run " + args + " --set run.duration=0.06 -o " + part.string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(part / "DONE"));
  const Result r = granbox("run --resume " + part.string() + " --duration 0.1 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(part / "DONE"));
  for (const char* f : {"intruders.csv", "drag.csv", "network.csv", "trajectories.csv"})
    EXPECT_EQ(slurp(part / f), slurp(dir / "whole" / f)) << f;
  EXPECT_EQ(without_comment_lines(slurp(part / "scene.toml")),
            without_comment_lines(slurp(dir / "whole" / "scene.toml")));
  const auto a = summary_of(dir / "whole");
  const auto b = summary_of(part);
  EXPECT_EQ(b["resumed"], true);
  EXPECT_EQ(b["simulated_time_s"], a["simulated_time_s"]);
  EXPECT_EQ(a["drag_mean_over_intruders_N"], b["drag_mean_over_intruders_N"]);
  EXPECT_EQ(a["intruder"].dump(), b["intruder"].dump());
  EXPECT_EQ(a["runaway_margins"].dump(), b["runaway_margins"].dump());
  // Once is enough: the run is complete at 0.1 s now.
  const Result again = granbox("run --resume " + part.string() + " --quiet");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--duration T"), std::string::npos) << again.err;
  fs::remove_all(dir);
}

// What --duration refuses, each with exit code 2 and before anything is changed: a shorter or
// equal duration, a run that ended at the far wall, a run without a checkpoint, and
// --duration on a new run.
TEST(RunOutputs, ExtendingRefusesWhatCannotGoOn) {
  const fs::path dir = temp_dir("extend_refused");
  const fs::path run = dir / "run";
  ASSERT_EQ(
      granbox("run " + kShort + " --set output.checkpoint_interval=0.1 --quiet -o " + run.string())
          .exit_code,
      0);
  const std::string scene_before = slurp(run / "scene.toml");
  const Result shorter = granbox("run --resume " + run.string() + " --duration 0.3 --quiet");
  EXPECT_EQ(shorter.exit_code, 2);
  EXPECT_NE(shorter.err.find("run.duration"), std::string::npos) << shorter.err;
  EXPECT_NE(shorter.err.find("must be longer than the run's run.duration = 0.3 s"),
            std::string::npos)
      << shorter.err;
  EXPECT_EQ(slurp(run / "scene.toml"), scene_before);
  EXPECT_TRUE(fs::exists(run / "DONE"));

  const fs::path wall = dir / "wall";
  ASSERT_EQ(granbox("run " + kShort +
                    " --set run.duration=1 --set run.stop_at_far_wall=true "
                    "--set run.far_wall_distance=0.074 --set output.checkpoint_interval=0.1 "
                    "--quiet -o " +
                    wall.string())
                .exit_code,
            0);
  ASSERT_EQ(summary_of(wall)["end_reason"], "far_wall");
  const Result ended = granbox("run --resume " + wall.string() + " --duration 1 --quiet");
  EXPECT_EQ(ended.exit_code, 2);
  EXPECT_NE(ended.err.find("ended by 'far_wall'"), std::string::npos) << ended.err;

  const fs::path none = dir / "none";
  ASSERT_EQ(
      granbox("run " + kShort + " --set output.checkpoint_interval=0 --quiet -o " + none.string())
          .exit_code,
      0);
  const Result no_checkpoint = granbox("run --resume " + none.string() + " --duration 1 --quiet");
  EXPECT_EQ(no_checkpoint.exit_code, 2);
  EXPECT_NE(no_checkpoint.err.find("no checkpoint.bin"), std::string::npos) << no_checkpoint.err;

  const Result fresh =
      granbox("run " + kShort + " --duration 1 --quiet -o " + (dir / "fresh").string());
  EXPECT_EQ(fresh.exit_code, 2);
  EXPECT_NE(fresh.err.find("--duration goes with --resume"), std::string::npos) << fresh.err;
  EXPECT_FALSE(fs::exists(dir / "fresh"));
  fs::remove_all(dir);
}

// A resume says every output it did not continue: the viewer dumps and the measures rebuilt
// from sparser snapshots (the second note once overwrote the first).
TEST(RunOutputs, ResumedRunKeepsEveryNoteOnWhatItDidNotContinue) {
  const fs::path dir = temp_dir("resume_notes");
  const Result whole =
      granbox("run " + kShortDem +
              " --set output.checkpoint_interval=0.03 --set output.contacts_interval=0.02 "
              "--set output.dump_interval=0.02 --quiet -o " +
              (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_FALSE(summary_of(dir / "whole").contains("measures_note"));
  const fs::path cut = cut_after_last_checkpoint(dir / "whole", dir / "cut");
  const Result r = granbox("run --resume " + cut.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string note = summary_of(cut).value("measures_note", "");
  EXPECT_NE(note.find("viewer dumps are not continued after --resume"), std::string::npos) << note;
  EXPECT_NE(note.find("measures before the resume come from the saved snapshots"),
            std::string::npos)
      << note;
  fs::remove_all(dir);
}

// run.stop_at_far_wall: the intruder (from x = 25 mm at 7.5 mm/s) is 74 mm from the far wall
// of the 0.1 m cell after ~0.13 s; the run ends there, completed, with its reason.
TEST(RunOutputs, FarWallEndsTheRunWithItsReasonInTheSummary) {
  const fs::path dir = temp_dir("far_wall");
  const Result r = granbox("run " + kShort +
                           " --set run.duration=1 --set run.stop_at_far_wall=true "
                           "--set run.far_wall_distance=0.074 --quiet -o " +
                           (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = summary_of(dir / "run");
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["end_reason"], "far_wall");
  EXPECT_GE(s["intruder"][0]["final_x_m"].get<double>(), 0.1 - 0.074);
  EXPECT_LT(s["simulated_time_s"].get<double>(), 0.2);
  EXPECT_TRUE(fs::exists(dir / "run" / "DONE"));
  fs::remove_all(dir);
}

// run.stop_when_stalled: with a stall speed above the driving speed the intruder counts as
// stalled from run.drag_skip on, and the run ends stall_time later.
TEST(RunOutputs, StallEndsTheRunWithItsReasonInTheSummary) {
  const fs::path dir = temp_dir("stalled");
  const Result r = granbox("run " + kShort +
                           " --set run.duration=1 --set run.stop_when_stalled=true "
                           "--set run.stall_speed=1 --set run.stall_time=0.05 --quiet -o " +
                           (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = summary_of(dir / "run");
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["end_reason"], "stalled");
  EXPECT_NEAR(s["simulated_time_s"].get<double>(), 0.15, 0.01);
  EXPECT_TRUE(fs::exists(dir / "run" / "DONE"));
  fs::remove_all(dir);
}

// prep.packing_file: the run starts from the saved packing (no preparation), and runs as a
// run that prepared the same packing itself.
TEST(RunOutputs, RunReusesAPackingThroughPrepPackingFile) {
  const fs::path dir = temp_dir("packing_file");
  const fs::path packing = dir / "saved.packing";
  const Result p = granbox("prepare " + kScenes + "/small.toml -o " + packing.string());
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const Result fresh = granbox("run " + kShort + " --quiet -o " + (dir / "fresh").string());
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  const Result reused = granbox("run " + kShort + " --set prep.packing_file='\"" +
                                packing.string() + "\"' -o " + (dir / "reused").string());
  ASSERT_EQ(reused.exit_code, 0) << reused.err;
  EXPECT_EQ(reused.err.find("preparing packing"), std::string::npos) << reused.err;
  EXPECT_EQ(slurp(dir / "reused" / "packing.txt"), slurp(packing));
  EXPECT_EQ(slurp(dir / "reused" / "packing.txt"), slurp(dir / "fresh" / "packing.txt"));
  EXPECT_EQ(slurp(dir / "reused" / "intruders.csv"), slurp(dir / "fresh" / "intruders.csv"));
  fs::remove_all(dir);
}
