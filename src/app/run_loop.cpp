#include "app/run_loop.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/rayleigh.h"
#include "measure/drag.h"
#include "measure/statistics.h"
#include "output/atomic_file.h"
#include "output/snapshot_io.h"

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

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::vector<std::string> kIntruderColumns = {
    "t_s",         "id",   "x_m",  "y_m",        "vx_m_s", "vy_m_s",
    "omega_rad_s", "Fx_N", "Fy_N", "Fdrive_x_N", "drag_N", "drag_mean_N"};

}  // namespace

RunLoop::RunLoop(const Scene& scene, const Packing& packing, std::string out_dir, bool quiet,
                 const std::atomic<int>* signal)
    : scene_(scene),
      packing_(packing),
      out_dir_(std::move(out_dir)),
      quiet_(quiet),
      signal_(signal) {
  engine_ = make_engine(scene_, packing_);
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
  MeasureOptions measure_options = default_measure_options(scene_);
  measure_options.field_dir = out_dir_ + "/fields";
  measures_ = std::make_unique<MeasureObserver>(scene_, measure_options);
  if (scene_.output.dump_interval > 0) {
    dumps_every_ = sample_every_ * steps_for(scene_.output.dump_interval, sample_dt);
    std::filesystem::create_directories(out_dir_ + "/dumps/vtk");
    if (scene_.output.dump_lammps)
      lammps_dump_ = std::make_unique<LammpsDumpWriter>(out_dir_ + "/dumps", scene_.cell);
    if (scene_.output.dump_vtk)
      vtk_dump_ = std::make_unique<VtkDumpWriter>(out_dir_ + "/dumps/vtk");
  }
  if (scene_.output.frames_interval > 0) {
    // Frames are optional: without a renderer the run goes on and says why in the summary.
    try {
      frames_ =
          std::make_unique<FrameRecorder>(scene_, frame_settings_from_scene(scene_, out_dir_));
    } catch (const std::exception& e) {
      frames_note_ = std::string("frames disabled: ") + e.what();
      std::fprintf(stderr, "warning: %s\n", frames_note_.c_str());
    }
  }
  const std::size_t n = static_cast<std::size_t>(packing_.intruder_count);
  state_.drag_sum.assign(n, 0.0);
  state_.drag_series.assign(n, {});
}

RunLoop::~RunLoop() = default;

void RunLoop::resume_from_checkpoint() {
  const std::string path = out_dir_ + "/checkpoint.bin";
  std::string engine_state;
  decode_checkpoint(read_file(path), path, state_, engine_state);
  engine_->restore_state(engine_state);
  if (engine_->steps() != state_.step)
    throw std::runtime_error("checkpoint '" + path + "' is inconsistent (step count)");
  intruder_csv_ = std::make_unique<CsvWriter>(out_dir_ + "/intruders.csv", kIntruderColumns.size(),
                                              state_.intruder_csv_bytes);
  // Snapshot files from after the checkpoint are written again as the run continues.
  for (const std::string& f : list_snapshot_files(out_dir_)) {
    const std::string name = std::filesystem::path(f).filename().string();
    if (std::stoll(name.substr(5, 9)) > state_.step) std::filesystem::remove(f);
  }
  std::filesystem::remove(out_dir_ + "/summary.json");
  // The measures before the checkpoint are rebuilt from the snapshot files saved so far.
  for (const std::string& f : list_snapshot_files(out_dir_))
    measures_->on_sample(read_snapshot_file(f), true);
  if (dumps_every_ > 0) {
    // Dump files are appended frame by frame and cannot be cut back to the checkpoint.
    lammps_dump_.reset();
    vtk_dump_.reset();
    measures_note_ += std::string(measures_note_.empty() ? "" : "; ") +
                      "viewer dumps are not continued after --resume";
  }
  if (contacts_every_ != sample_every_)
    measures_note_ =
        "resumed run: measures before the resume come from the saved snapshots "
        "(output.contacts_interval), after it from every sample";
  if (frames_) {
    frames_.reset();
    frames_note_ = "frames are not continued after --resume; draw them with granbox render";
  }
  resumed_ = true;
}

double RunLoop::wall_time() const { return state_.wall_time + (wall_seconds() - wall_start_); }

void RunLoop::accumulate_step() {
  engine_->intruders(intruders_);
  for (std::size_t k = 0; k < intruders_.size(); ++k)
    state_.drag_sum[k] += intruder_drag(intruders_[k], scene_.driving);
  ++state_.drag_steps;
  state_.energy.add_drive_power(intruders_, engine_->dt());
  if (engine_->steps() % check_every_ == 0) {
    engine_->snapshot(check_snapshot_, false);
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

void RunLoop::sample(bool write_contacts) {
  const double t = engine_->time();
  engine_->snapshot(snapshot_, true);
  if (write_contacts) {
    write_snapshot_file(snapshot_, out_dir_ + "/snapshots/" + snapshot_file_name(engine_->steps()));
    ++state_.snapshots_written;
  }
  engine_->intruders(intruders_);
  const double steps = static_cast<double>(state_.drag_steps);
  for (std::size_t k = 0; k < intruders_.size(); ++k) {
    const BodyState& b = intruders_[k];
    const Vec2 medium = b.contact_force + b.basal_force;
    const double drag = intruder_drag(b, scene_.driving);
    const double mean = state_.drag_steps > 0 ? state_.drag_sum[k] / steps : drag;
    intruder_csv_->row({t, static_cast<double>(b.id), b.position.x(), b.position.y(),
                        b.velocity.x(), b.velocity.y(), b.omega, medium.x(), medium.y(),
                        b.drive_force.x(), drag, mean});
    // Interval means over the window after the start-up transient enter the time average.
    const double interval_start = t - steps * engine_->dt();
    if (state_.drag_steps > 0 && interval_start >= scene_.run.drag_skip - 1e-12)
      state_.drag_series[k].push_back(mean);
    state_.drag_sum[k] = 0.0;
  }
  state_.drag_steps = 0;
  intruder_csv_->flush();
  measures_->on_sample(snapshot_, true);
  record_frame();
  if (dumps_every_ > 0 && engine_->steps() % dumps_every_ == 0) {
    if (lammps_dump_) lammps_dump_->write(snapshot_);
    if (vtk_dump_) vtk_dump_->write(snapshot_);
  }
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

void RunLoop::record_frame() {
  if (!frames_) return;
  try {
    frames_->on_sample(snapshot_);
  } catch (const std::exception& e) {
    frames_note_ =
        std::string("frames stopped at t = ") + std::to_string(snapshot_.time) + " s: " + e.what();
    std::fprintf(stderr, "warning: %s\n", frames_note_.c_str());
    frames_.reset();
  }
}

void RunLoop::finish_frames() {
  if (!frames_) return;
  try {
    frames_->finish();
  } catch (const std::exception& e) {
    frames_note_ = std::string("frame writing failed: ") + e.what();
    std::fprintf(stderr, "warning: %s\n", frames_note_.c_str());
  }
}

void RunLoop::write_checkpoint() {
  if (!engine_->supports_checkpoints()) return;
  intruder_csv_->flush();
  RunLoopState s = state_;
  s.step = engine_->steps();
  s.time = engine_->time();
  s.wall_time = wall_time();
  s.intruder_csv_bytes = intruder_csv_->bytes_written();
  write_file_atomic(out_dir_ + "/checkpoint.bin", encode_checkpoint(s, engine_->save_state()));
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
  RunOutcome outcome;
  try {
    if (!resumed_) {
      intruder_csv_ = std::make_unique<CsvWriter>(out_dir_ + "/intruders.csv", kIntruderColumns);
      if (scene_.output.contacts) std::filesystem::create_directories(out_dir_ + "/snapshots");
      engine_->intruders(intruders_);
      engine_->snapshot(snapshot_, true);
      state_.energy.initial = kinetic_energy(snapshot_) + elastic_energy_bound(snapshot_);
      sample(scene_.output.contacts);
    }
    first_step_ = engine_->steps();
    std::string reason;
    while (engine_->steps() < total_steps_) {
      engine_->step();
      accumulate_step();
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
      if (intruder_csv_) intruder_csv_->flush();
      // The engine's state when the run failed (the step a runaway was found), for diagnosis.
      Snapshot failed;
      engine_->snapshot(failed, true);
      write_snapshot_file(failed, out_dir_ + "/failed_state.gbs");
    } catch (const std::exception&) {
      // Already failing; the summary below still records the first error.
    }
  }
  finish_frames();
  write_summary(outcome);
  if (!quiet_) std::fprintf(stderr, "%s", measures_->summary_text().c_str());
  if (outcome.status == "completed") write_file_atomic(out_dir_ + "/DONE", "completed\n");
  return outcome;
}

void RunLoop::write_summary(const RunOutcome& outcome) {
  using nlohmann::json;
  json s;
  s["granbox_version"] = "0.1.0";
  s["scene"] = scene_.name;
  s["scene_file"] = scene_.source_path;
  s["engine"] = std::string(engine_->name());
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
  s["snapshots_written"] = state_.snapshots_written;
  s["checkpoints"] = checkpoint_note_.empty() ? "written" : checkpoint_note_;
  s["grains"] = static_cast<int>(packing_.disks.size()) - packing_.intruder_count;
  s["intruders"] = packing_.intruder_count;
  s["packing_fraction"] = packing_.packing_fraction();
  s["drag_window_start_s"] = scene_.run.drag_skip;

  json per_intruder = json::array();
  engine_->intruders(intruders_);
  for (std::size_t k = 0; k < intruders_.size(); ++k) {
    const BlockingResult m = blocking_standard_error(state_.drag_series[k]);
    per_intruder.push_back({{"id", intruders_[k].id},
                            {"drag_mean_N", m.mean},
                            {"drag_stderr_N", m.standard_error},
                            {"drag_stderr_converged", m.plateau_found},
                            {"samples", state_.drag_series[k].size()},
                            {"final_x_m", intruders_[k].position.x()},
                            {"final_y_m", intruders_[k].position.y()}});
  }
  s["intruder"] = per_intruder;
  // Mean over intruders of the per-sample group mean, with its own blocked error.
  std::vector<double> group;
  if (!state_.drag_series.empty()) {
    for (std::size_t i = 0; i < state_.drag_series[0].size(); ++i) {
      double sum = 0.0;
      for (const auto& series : state_.drag_series) sum += series[i];
      group.push_back(sum / static_cast<double>(state_.drag_series.size()));
    }
  }
  const BlockingResult g = blocking_standard_error(group);
  s["drag_mean_over_intruders_N"] = g.mean;
  s["drag_mean_over_intruders_stderr_N"] = g.standard_error;
  if (!measures_note_.empty()) s["measures_note"] = measures_note_;
  // How close the run came to the runaway limits (docs: "Runaway detection").
  s["runaway_margins"] = {{"max_overlap_ratio", max_overlap_ratio_},
                          {"overlap_limit_ratio", runaway_limits_.max_overlap_ratio},
                          {"max_kinetic_over_supplied_energy", max_energy_ratio_},
                          {"energy_limit_ratio", runaway_limits_.energy_factor},
                          {"energy_supplied_J", state_.energy.supplied()}};
  json diagnostics = json::object();
  for (const auto& [name, value] : engine_->diagnostics()) diagnostics[name] = value;
  s["engine_diagnostics"] = diagnostics;
  s["frames_written"] = frames_ ? frames_->frames() : 0;
  if (!frames_note_.empty()) s["frames_note"] = frames_note_;
  try {
    measures_->finish(s, out_dir_);
  } catch (const std::exception& e) {
    s["measures_error"] = e.what();  // the summary itself must still be written
  }
  write_file_atomic(out_dir_ + "/summary.json", s.dump(2) + "\n");
}

}  // namespace granbox
