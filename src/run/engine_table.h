#pragma once
// The run observer that writes RUN_DIR/engine.csv: at every sample one row of the engine's
// census (Engine::census: t_s, step, then the engine's own columns, e.g. dem's disks_at_rest,
// box2d's awake_bodies and frozen_bodies), so that what the engine skips or solves can be
// followed through the run. Resumed like intruders.csv (resumable_csv.h); a checkpoint of a
// build without engine.csv resumes with the file started afresh at the resume, said in
// summary.json's engine_csv_note.
#include <string>

#include "core/run_observer.h"
#include "engines/engine.h"
#include "run/resumable_csv.h"

namespace granbox {

class EngineTable : public RunObserver {
 public:
  EngineTable(std::string path, const Engine& engine);

  std::string name() const override { return "engine_csv"; }
  void on_sample(const SampleView& sample) override;
  void on_end(nlohmann::json& summary) override;
  std::string save_state() override { return csv_.save_state(); }
  void restore_state(const std::string& bytes) override { csv_.restore_state(bytes); }
  // A resume from a checkpoint that holds no engine.csv state (written before it existed).
  void restore_missing(double time);

  bool empty() const { return columns_.size() <= 2; }  // the engine counts nothing

 private:
  const Engine& engine_;
  std::vector<std::string> columns_;
  ResumableCsv csv_;
  std::string note_;
};

}  // namespace granbox
