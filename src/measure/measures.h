#pragma once
// The measurements of granbox in one header: every measure (drag, contact network, force
// chains, trajectories and patterns, cavity, coarse-grained fields), the observer a run
// calls at each sample, and the offline analysis of saved snapshots (`granbox analyze`).
// Definitions, rules and thresholds: docs/measurements.md.
#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/run_observer.h"
#include "core/scene.h"
#include "core/snapshot.h"
#include "measure/cavity.h"
#include "measure/chains.h"
#include "measure/csv.h"
#include "measure/drag.h"
#include "measure/fields.h"
#include "measure/network.h"
#include "measure/statistics.h"
#include "measure/trajectories.h"

namespace granbox {

struct MeasureOptions {
  double t_skip = 0.0;               // start of the averaging window, s (scene run.drag_skip)
  double t_end = -1.0;               // end of the averaging window, s (< 0: the last sample)
  Vec2 roi_centre{0.2, 0.2};         // fixed region of interest: centre, m (cell centre)
  double roi_side = 0.16;            // fixed region of interest: side, m
  double moving_roi_dy = 0.0;        // Dy entering the moving ROI side Dy + 3 d_int, m
  double intruder_diameter = 0.016;  // d_int, m
  NetworkOptions network;            // rattler and wall-contact rules
  CavityOptions cavity;              // occupancy grid of the cavity measure
  int cavity_every = 1;              // cavity every this many samples (0: never)
  FieldOptions field;                // coarse-grained fields
  int field_every = 10;              // fields every this many samples (0: never)
  std::string field_dir;             // fields are written there as they come; created if
                                     // missing ("": not written)
  PatternThresholds pattern;         // pattern classifier thresholds (measure.pattern.*)
  bool summarise_drag = true;        // summary "drag_at_snapshots" entry and text line from
                                     // the samples' instantaneous drag (analyze); a run leaves
                                     // it to DragMeasure (drag_measure.h), its one drag figure
  // As a run observer: the tables are written into table_dir at the end ("": none); a
  // resume rebuilds the measures from the saved snapshots, in time order (next_saved fills
  // the next one, false after the last), and says resume_note in summary.json.
  std::string table_dir;
  std::function<bool(Snapshot&)> next_saved;
  std::string resume_note;
};

// Options resolved from a scene: window from run.drag_skip, fixed ROI of side 0.16 m at the
// cell centre, moving-ROI Dy = intruders.dy, d_int = intruders.diameter, classifier
// thresholds from measure.pattern.
MeasureOptions default_measure_options(const Scene& scene);

// Everything measured at one sample.
struct SampleRecord {
  double time = 0.0;                     // s
  std::int64_t step = 0;                 // engine step
  std::vector<double> drag;              // per intruder, N (drag.h intruder_drag)
  bool has_contacts = false;             // network and chains are valid
  std::array<NetworkStats, 3> network;   // whole cell, fixed ROI, moving ROI
  ChainStats chains;                     // force chains
  std::vector<Vec2> positions;           // intruder centres, m
  std::vector<Vec2> velocities;          // intruder velocities, m/s
  std::vector<PairSeparation> pairs;     // per intruder pair (pair order of pairs())
  bool has_cavity = false;               // cavities valid
  std::vector<IntruderCavity> cavities;  // per intruder
};

// Computes one sample's measures (no fields). with_contacts: the snapshot's contact list is
// valid (the engine was asked for contacts), even if empty.
SampleRecord measure_sample(const Snapshot& snapshot, const Scene& scene,
                            const MeasureOptions& options, const std::vector<IntruderPair>& pairs,
                            bool with_cavity, bool with_contacts);

// Accumulates the measures during a run (a run observer) or over saved snapshots.
class MeasureObserver : public RunObserver {
 public:
  explicit MeasureObserver(const Scene& scene);
  MeasureObserver(const Scene& scene, MeasureOptions options);

  // Call at every sample, in time order. with_contacts: the engine was asked for contacts at
  // this sample (an empty list then means no contact); the one-argument form takes an empty
  // list to mean "no contact data".
  void on_sample(const Snapshot& snapshot, bool with_contacts);
  void on_sample(const Snapshot& snapshot) { on_sample(snapshot, !snapshot.contacts.empty()); }

  // The run observer: every sample (contacts valid); at the end the tables into
  // options.table_dir and summary["measures"] (a failure there is summary["measures_error"],
  // the summary is still written); the state a checkpoint keeps is the saved snapshots.
  std::string name() const override { return "measures"; }
  void on_sample(const SampleView& sample) override { on_sample(*sample.snapshot, true); }
  void on_end(nlohmann::json& summary) override;
  std::string end_text() const override { return summary_text(); }
  void restore_state(const std::string& bytes) override;
  // Writes drag.csv, network.csv, chains.csv, trajectories.csv, cavity.csv into out_dir
  // (which must exist) and adds summary["measures"] (every time average and the pattern).
  void finish(nlohmann::json& summary, const std::string& out_dir) const;

  nlohmann::json summary_json() const;            // what finish adds under "measures"
  std::string summary_text() const;               // a few human-readable lines for the end of a run
  std::vector<CsvTable> tables() const;           // drag, network, chains, trajectories, cavity
  static std::vector<std::string> table_names();  // their file names, same order

  const std::vector<SampleRecord>& records() const { return records_; }
  const std::vector<std::string>& roles() const { return roles_; }
  const std::vector<IntruderPair>& pairs() const { return pairs_; }
  GroupOutcome pattern() const;

 private:
  Scene scene_;
  MeasureOptions options_;
  std::vector<std::string> roles_;
  std::vector<IntruderPair> pairs_;
  std::vector<SampleRecord> records_;
  bool resumed_ = false;  // restore_state was called
};

// `granbox analyze`: recomputes every measure from a run's snapshots in time order
// (next_snapshot fills the next one, false after the last; the app reads them from the
// snapshot files), writes the same files as a run into out_dir (fields under out_dir/fields)
// and returns the summary object with its "measures" entry.
nlohmann::json analyze_snapshots(const Scene& scene,
                                 const std::function<bool(Snapshot&)>& next_snapshot,
                                 const std::string& out_dir);

}  // namespace granbox
