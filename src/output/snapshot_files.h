#pragma once
// The run observer that writes RUN_DIR/snapshots/snap_<step>.gbs (snapshot_io.h) at the
// samples the run loop marks (output.contacts_interval and the last sample). A resume removes
// the files written after the checkpoint; they are written again as the run continues.
#include <cstdint>
#include <string>

#include "core/run_observer.h"
#include "output/snapshot_io.h"

namespace granbox {

class SnapshotFiles : public RunObserver {
 public:
  // run_dir: the run directory; its snapshots/ folder is created with the first file. Every
  // file carries `identity` (the run's).
  SnapshotFiles(std::string run_dir, SnapshotIdentity identity);

  std::string name() const override { return "snapshot_files"; }
  void on_sample(const SampleView& sample) override;
  void on_end(nlohmann::json& summary) override;  // snapshots_written
  std::string save_state() override;
  void restore_state(const std::string& bytes) override;
  // Why the checkpoint state `bytes` cannot continue the snapshot files in run_dir (some of
  // those written by then are missing); "" when it can.
  static std::string check_saved(const std::string& run_dir, const std::string& bytes);

 private:
  std::string run_dir_;
  SnapshotIdentity identity_;
  std::int32_t written_ = 0;      // snapshot files so far
  std::int64_t last_sample_ = 0;  // engine step of the last sample
};

}  // namespace granbox
