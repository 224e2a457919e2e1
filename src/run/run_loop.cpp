#include "run/run_loop.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/rayleigh.h"
#include "core/version.h"
#include "measure/drag_measure.h"
#include "measure/measures.h"
#include "output/snapshot_files.h"
#include "output/snapshot_io.h"
#include "output/viewer_dumps.h"
#include "run/engine_table.h"
#include "run/frames.h"
#include "run/intruder_table.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

double wall_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

std::int64_t steps_for(double interval, double dt) {
  return std::max<std::int64_t>(1, std::llround(interval / dt));
}

std::string format_hms(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const long s = std::lround(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

}  // namespace

CheckpointIdentity run_identity(const Scene& scene, const Packing& packing) {
  CheckpointIdentity id;
  id.scene = without_comments(write_scene_toml(scene));
  id.packing = packing_fingerprint(packing);
  id.engine = scene.run.engine;
  id.format = checkpoint_build_format();
  return id;
}

RunLoop::RunLoop(const Scene& scene, const Packing& packing, std::string out_dir, bool quiet,
                 const std::atomic<int>* signal)
    : scene_(scene),
      packing_(packing),
      out_dir_(std::move(out_dir)),
      quiet_(quiet),
      signal_(signal) {
  engine_ = make_engine(scene_, packing_);
  state_.identity = run_identity(scene_, packing_);
  runaway_limits_ = runaway_limits(scene_);
  const double dt = engine_->dt();
  total_steps_ = std::llround(scene_.run.duration / dt);
  sample_every_ = steps_for(scene_.run.sample_interval, dt);
  // The bodies are checked for a runaway every 0.1 ms of simulated time (every step for
  // box2d's steps, every 31 for dem's 3.2 us): a numerical blow-up grows by orders of
  // magnitude within tens of steps, so it is caught within that many of its start.
  check_every_ = std::min(sample_every_, steps_for(1e-4, dt));
  const double sample_dt = static_cast<double>(sample_every_) * dt;
  const double contacts_interval = scene_.output.contacts_interval > 0
                                       ? scene_.output.contacts_interval
                                       : scene_.run.sample_interval;
  contacts_every_ = sample_every_ * steps_for(contacts_interval, sample_dt);
  if (scene_.output.checkpoint_interval > 0) {
    if (engine_->supports_checkpoints())
      checkpoint_every_ = sample_every_ * steps_for(scene_.output.checkpoint_interval, sample_dt);
    else
      checkpoint_note_ = "the " + std::string(engine_->name()) + " engine cannot checkpoint";
  }
  const int intruders = packing_.intruder_count;
  auto drag = std::make_unique<DragMeasure>(scene_.driving, intruders, scene_.run.drag_skip);
  const DragMeasure& drag_measure = *drag;
  observers_.push_back(std::move(drag));
  observers_.push_back(
      std::make_unique<SnapshotFiles>(out_dir_, snapshot_identity(state_.identity)));
  observers_.push_back(std::make_unique<IntruderTable>(out_dir_ + "/intruders.csv", drag_measure));
  observers_.push_back(std::make_unique<EngineTable>(out_dir_ + "/engine.csv", *engine_));
  MeasureOptions measure_options = default_measure_options(scene_);
  measure_options.field_dir = out_dir_ + "/fields";
  measure_options.table_dir = out_dir_;
  measure_options.summarise_drag = false;  // the drag is DragMeasure's
  if (contacts_every_ != sample_every_)
    measure_options.resume_note =
        "resumed run: measures before the resume come from the saved snapshots "
        "(output.contacts_interval), after it from every sample";
  // After a resume the measures are rebuilt from the snapshot files kept by then.
  measure_options.next_saved = [this, files = std::vector<std::string>(), next = std::size_t{0},
                                listed = false](Snapshot& s) mutable {
    if (!listed) files = list_snapshot_files(out_dir_);
    listed = true;
    if (next >= files.size()) return false;
    s = read_snapshot_file(files[next++]);
    return true;
  };
  observers_.push_back(std::make_unique<MeasureObserver>(scene_, measure_options));
  // Frames are optional: without a renderer the run goes on and says why in the summary.
  if (scene_.output.frames_interval > 0)
    observers_.push_back(
        std::make_unique<FrameObserver>(scene_, frame_settings_from_scene(scene_, out_dir_)));
  if (scene_.output.dump_interval > 0)
    observers_.push_back(std::make_unique<ViewerDumps>(
        out_dir_, scene_.cell, sample_every_ * steps_for(scene_.output.dump_interval, sample_dt),
        scene_.output.dump_lammps, scene_.output.dump_vtk));
}

RunLoop::~RunLoop() = default;

void RunLoop::resume_from_checkpoint() {
  const std::string path = out_dir_ + "/checkpoint.bin";
  std::string engine_state;
  const CheckpointIdentity now = state_.identity;
  decode_checkpoint(read_checkpoint_file(path, scene_, packing_), path, state_, engine_state);
  if (const std::string why = checkpoint_identity_mismatch(state_.identity, now); !why.empty())
    throw std::runtime_error("checkpoint '" + path + "' does not continue this run: " + why);
  state_.identity = now;
  engine_->restore_state(engine_state);
  if (engine_->steps() != state_.step)
    throw std::runtime_error("checkpoint '" + path + "' is inconsistent (step count)");
  max_overlap_ratio_ = state_.max_overlap_ratio;
  max_energy_ratio_ = state_.max_energy_ratio;
  std::filesystem::remove(out_dir_ + "/summary.json");
  // The observers' states in order; engine.csv's may be missing (a checkpoint written before
  // it existed), and then it starts afresh at the resume.
  std::size_t saved = 0;
  for (const auto& observer : observers_) {
    const bool has =
        saved < state_.observers.size() && state_.observers[saved].name == observer->name();
    if (!has) {
      if (auto* table = dynamic_cast<EngineTable*>(observer.get())) {
        table->restore_missing(state_.time);
        continue;
      }
      throw std::runtime_error("checkpoint '" + path + "' is inconsistent (" +
                               (saved < state_.observers.size() ? state_.observers[saved].name
                                                                : std::string("nothing")) +
                               " where " + observer->name() + " was expected)");
    }
    observer->restore_state(state_.observers[saved++].bytes);
  }
  if (saved != state_.observers.size())
    throw std::runtime_error("checkpoint '" + path + "' is inconsistent (outputs of the run)");
  state_.observers.clear();
  last_checkpoint_time_ = state_.time;
  resumed_ = true;
}

double RunLoop::wall_time() const { return state_.wall_time + (wall_seconds() - wall_start_); }

void RunLoop::step_observers() {
  engine_->intruders(intruders_);
  StepView view;
  view.step = engine_->steps();
  view.time = engine_->time();
  view.dt = engine_->dt();
  view.intruders = &intruders_;
  for (const auto& o : observers_) o->on_step(view);
  state_.energy.add_drive_power(intruders_, engine_->dt());
  if (engine_->steps() % check_every_ == 0) {
    // The engine's own figures when it has them; a snapshot, and find_runaway's message, only
    // when they show something (or the engine has none).
    KinematicCheck k;
    if (engine_->kinematic_check(k) &&
        within_runaway_limits(k, scene_, runaway_limits_, state_.energy)) {
      const double supplied = state_.energy.supplied() + runaway_limits_.energy_floor;
      max_energy_ratio_ = std::max(max_energy_ratio_, k.kinetic_energy / supplied);
      return;
    }
    engine_->kinematics(check_snapshot_);
    check_runaway(check_snapshot_);
  }
}

void RunLoop::check_runaway(const Snapshot& snapshot) {
  const double supplied = state_.energy.supplied() + runaway_limits_.energy_floor;
  max_energy_ratio_ = std::max(max_energy_ratio_, kinetic_energy(snapshot) / supplied);
  max_overlap_ratio_ = std::max(max_overlap_ratio_, max_overlap_ratio(snapshot));
  if (auto problem = find_runaway(snapshot, scene_, runaway_limits_, &state_.energy))
    throw std::runtime_error("runaway: " + *problem);
}

void RunLoop::sample(bool save_contacts) {
  engine_->snapshot(snapshot_, true);
  engine_->intruders(intruders_);
  SampleView view;
  view.step = engine_->steps();
  view.time = engine_->time();
  view.dt = engine_->dt();
  view.snapshot = &snapshot_;
  view.intruders = &intruders_;
  view.save_contacts = save_contacts;
  for (const auto& o : observers_) o->on_sample(view);
  check_runaway(snapshot_);
}

std::string RunLoop::check_end_conditions() {
  if (signal_ && signal_->load() != 0) return "signal";
  const RunSpec& run = scene_.run;
  if (run.stop_at_far_wall) {
    for (const BodyState& b : intruders_)
      if (b.position.x() >= scene_.cell.length_x - run.far_wall_distance) return "far_wall";
  }
  if (run.stop_when_stalled && engine_->time() >= run.drag_skip) {
    bool all_slow = true;
    for (const BodyState& b : intruders_)
      all_slow = all_slow && b.velocity.norm() < run.stall_speed;
    if (!all_slow) {
      state_.stalled_since = -1.0;
    } else {
      if (state_.stalled_since < 0) state_.stalled_since = engine_->time();
      if (engine_->time() - state_.stalled_since >= run.stall_time) return "stalled";
    }
  }
  return "";
}

void RunLoop::write_checkpoint() {
  if (!engine_->supports_checkpoints()) return;
  RunLoopState s = state_;
  s.step = engine_->steps();
  s.time = engine_->time();
  s.wall_time = wall_time();
  s.max_overlap_ratio = max_overlap_ratio_;
  s.max_energy_ratio = max_energy_ratio_;
  s.observers.clear();
  for (const auto& o : observers_) s.observers.push_back({o->name(), o->save_state()});
  write_file_atomic(out_dir_ + "/checkpoint.bin", encode_checkpoint(s, engine_->save_state()));
  last_checkpoint_time_ = s.time;
}

void RunLoop::progress_line(bool final_line) {
  if (quiet_) return;
  const double now = wall_seconds();
  if (!final_line && now - last_progress_ < 1.0) return;
  last_progress_ = now;
  const double elapsed = now - wall_start_;
  const double done = static_cast<double>(engine_->steps()) / static_cast<double>(total_steps_);
  const double stepped = static_cast<double>(engine_->steps() - first_step_);
  const double steps_per_s = stepped / std::max(elapsed, 1e-9);
  const double eta =
      steps_per_s > 0 ? static_cast<double>(total_steps_ - engine_->steps()) / steps_per_s : -1;
  std::fprintf(stderr, "%st = %.4g s (%5.1f%%)  %.0f steps/s  elapsed %s  ETA %s%s",
               isatty(2) ? "\r" : "", engine_->time(), 100.0 * done, steps_per_s,
               format_hms(elapsed).c_str(), format_hms(eta).c_str(),
               isatty(2) && !final_line ? "   " : "\n");
  std::fflush(stderr);
}

RunOutcome RunLoop::run() {
  wall_start_ = wall_seconds();
  // Reserved now, while the disk has room: what is left to say if the end cannot be written.
  ReservedNote note(out_dir_ + "/NOTE.txt",
                    "granbox is running this run (pid " + std::to_string(::getpid()) +
                        "), or was stopped without ending it (killed, or the machine stopped).\n"
                        "Continue it from its last checkpoint: granbox run --resume " +
                        out_dir_ + "\n");
  RunOutcome outcome;
  try {
    if (!resumed_) {
      engine_->intruders(intruders_);
      engine_->snapshot(snapshot_, true);
      state_.energy.initial = kinetic_energy(snapshot_) + elastic_energy_bound(snapshot_);
      sample(scene_.output.contacts);
    }
    first_step_ = engine_->steps();
    std::string reason;
    while (engine_->steps() < total_steps_) {
      engine_->step();
      step_observers();
      const std::int64_t n = engine_->steps();
      reason = check_end_conditions();
      // A signal stops between samples (the checkpoint keeps the partial interval, so a
      // resumed run samples exactly as an uninterrupted one); other ends sample the final state.
      const bool final_sample = !reason.empty() && reason != "signal";
      if (n % sample_every_ == 0 || final_sample)
        sample(scene_.output.contacts && (n % contacts_every_ == 0 || final_sample));
      if (!reason.empty()) break;
      if (checkpoint_every_ > 0 && n % checkpoint_every_ == 0) write_checkpoint();
      progress_line(false);
    }
    progress_line(true);
    if (reason.empty()) reason = "duration";
    outcome.reason = reason;
    if (reason == "signal") {
      const int sig = signal_->load();
      write_checkpoint();
      outcome.status = "interrupted";
      outcome.exit_code = 128 + sig;
      outcome.message =
          "interrupted by signal " + std::to_string(sig) +
          " at t = " + std::to_string(engine_->time()) + " s; outputs in " + out_dir_ +
          (engine_->supports_checkpoints() ? "; continue with: granbox run --resume " + out_dir_
                                           : "");
    } else {
      outcome.status = "completed";
      outcome.message = "completed (" + reason + ") at t = " + std::to_string(engine_->time()) +
                        " s; outputs in " + out_dir_;
    }
  } catch (const std::exception& e) {
    outcome.status = "failed";
    outcome.reason = e.what();
    outcome.exit_code = 1;
    outcome.message = std::string("run failed: ") + e.what();
    try {
      // The engine's state when the run failed (the step a runaway was found), for diagnosis.
      Snapshot failed;
      engine_->snapshot(failed, true);
      write_snapshot_file(failed, out_dir_ + "/failed_state.gbs", snapshot_identity(state_.identity));
    } catch (const std::exception&) {
      // Already failing; the summary below still records the first error.
    }
  }
  try {
    write_summary(outcome);
    if (outcome.status == "completed") write_file_atomic(out_dir_ + "/DONE", "completed\n");
  } catch (const std::exception& e) {
    // The run's end cannot be recorded (a full disk, most often): it is not complete, and the
    // reserved note says what happened.
    note.write("granbox could not record the end of this run: " + std::string(e.what()) +
               "\nThe run ended " + outcome.status + " (" + outcome.reason +
               ") at t = " + std::to_string(engine_->time()) +
               " s; summary.json and DONE are missing or out of date. The other outputs hold "
               "what was written before. Free space and continue from the last checkpoint: "
               "granbox run --resume " +
               out_dir_ + "\n");
    outcome.exit_code = 1;
    outcome.message = outcome.message + "; but the run's end could not be recorded (" + e.what() +
                      "): see " + out_dir_ + "/NOTE.txt";
    outcome.status = "failed";
    return outcome;
  }
  note.discard();
  if (!quiet_)
    for (const auto& o : observers_) std::fprintf(stderr, "%s", o->end_text().c_str());
  return outcome;
}

void RunLoop::write_summary(const RunOutcome& outcome) {
  using nlohmann::json;
  json s;
  s["granbox_version"] = granbox_version();
  s["scene"] = scene_.name;
  s["scene_file"] = scene_.source_path;
  s["engine"] = std::string(engine_->name());
  s["scene_identity"] = scene_identity_hex(scene_);  // the report checks it against its sweep
  s["driving_mode"] = scene_.driving.mode == DrivingMode::thrust ? "thrust" : "velocity";
  s["status"] = outcome.status;
  s["end_reason"] = outcome.reason;
  s["resumed"] = resumed_;
  s["dt_s"] = engine_->dt();
  s["rayleigh_time_s"] = scene_rayleigh_time(scene_);
  s["steps"] = engine_->steps();
  s["simulated_time_s"] = engine_->time();
  s["wall_time_s"] = wall_time();
  s["sample_interval_s"] = static_cast<double>(sample_every_) * engine_->dt();
  // What checkpoint.bin holds now, if anything.
  if (!checkpoint_note_.empty()) {
    s["checkpoints"] = checkpoint_note_;
  } else if (last_checkpoint_time_ >= 0) {
    s["checkpoints"] = "written";
    s["checkpoint_time_s"] = last_checkpoint_time_;
  } else if (!engine_->supports_checkpoints()) {
    s["checkpoints"] = "none: the " + std::string(engine_->name()) + " engine cannot checkpoint";
  } else {
    s["checkpoints"] = checkpoint_every_ > 0
                           ? "none: the run ended before its first checkpoint"
                           : "none: output.checkpoint_interval = 0 (one is written only on "
                             "SIGINT/SIGTERM)";
  }
  s["grains"] = static_cast<int>(packing_.disks.size()) - packing_.intruder_count;
  s["intruders"] = packing_.intruder_count;
  s["packing_fraction"] = packing_.packing_fraction();

  json per_intruder = json::array();
  engine_->intruders(intruders_);
  for (const BodyState& b : intruders_)
    per_intruder.push_back(
        {{"id", b.id}, {"final_x_m", b.position.x()}, {"final_y_m", b.position.y()}});
  s["intruder"] = per_intruder;
  // How close the run came to the runaway limits (docs: "Runaway detection").
  s["runaway_margins"] = {{"max_overlap_ratio", max_overlap_ratio_},
                          {"overlap_limit_ratio", runaway_limits_.max_overlap_ratio},
                          {"max_kinetic_over_supplied_energy", max_energy_ratio_},
                          {"energy_limit_ratio", runaway_limits_.energy_factor},
                          {"energy_supplied_J", state_.energy.supplied()}};
  json diagnostics = json::object();
  for (const auto& [name, value] : engine_->diagnostics()) diagnostics[name] = value;
  s["engine_diagnostics"] = diagnostics;
  s["frames_written"] = 0;
  // Each observer closes its outputs and adds its entries (drag, measures, notes, ...); one
  // that fails here is named in the summary, which is still written.
  for (const auto& o : observers_) {
    try {
      o->on_end(s);
    } catch (const std::exception& e) {
      add_summary_note(s, "output_errors", o->name() + ": " + e.what());
    }
  }
  write_file_atomic(out_dir_ + "/summary.json", s.dump(2) + "\n");
}

}  // namespace granbox
