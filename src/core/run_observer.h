#pragma once
// What consumes a run as it goes. The run loop (src/run/run_loop.cpp) steps the engine and
// calls every observer, in the order they were added: on_step after every engine step,
// on_sample at every sample, on_end once when the run ends (completed, interrupted or failed).
// Measures (drag, the sample measures), writers (intruders.csv, snapshot files, viewer dumps)
// and the frame recorder are observers; the loop itself keeps stepping, end conditions,
// signals, checkpoints and the runaway check.
//
// Checkpoints: save_state returns what an observer has accumulated (bytes of its own format,
// core/byte_codec.h), restore_state takes them back after a resume, so a resumed run continues
// exactly as an uninterrupted one. An observer that cannot continue says so in on_end.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/snapshot.h"

namespace granbox {

// After one engine step.
struct StepView {
  std::int64_t step = 0;                              // engine steps so far
  double time = 0.0;                                  // simulated time, s
  double dt = 0.0;                                    // the step, s
  const std::vector<BodyState>* intruders = nullptr;  // the intruders after the step
};

// At one sample.
struct SampleView {
  std::int64_t step = 0;                              // engine steps so far
  double time = 0.0;                                  // simulated time, s
  double dt = 0.0;                                    // the step, s
  const Snapshot* snapshot = nullptr;                 // bodies and contacts (list valid)
  const std::vector<BodyState>* intruders = nullptr;  // the intruders (Engine::intruders)
  bool save_contacts = false;                         // a snapshot file is due at this sample
                               // (output.contacts_interval, or the run's last sample)
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Names the observer's section of a checkpoint (unique within a run).
  virtual std::string name() const = 0;
  virtual void on_step(const StepView&) {}
  virtual void on_sample(const SampleView&) {}
  // Flushes and closes what it writes; adds its entries to summary.json.
  virtual void on_end(nlohmann::json& /*summary*/) {}
  // Lines printed on stderr at the end of a run without --quiet ("" for none).
  virtual std::string end_text() const { return ""; }
  // What a checkpoint keeps (called after the run loop's own state is taken); may flush.
  virtual std::string save_state() { return ""; }
  // Called on a resume with what save_state returned, before the run continues.
  virtual void restore_state(const std::string& /*bytes*/) {}
};

// Appends `note` to the string summary[key] ("; " between notes).
inline void add_summary_note(nlohmann::json& summary, const std::string& key,
                             const std::string& note) {
  if (note.empty()) return;
  if (summary.contains(key) && summary[key].is_string())
    summary[key] = summary[key].get<std::string>() + "; " + note;
  else
    summary[key] = note;
}

}  // namespace granbox
