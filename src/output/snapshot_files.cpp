#include "output/snapshot_files.h"

#include <filesystem>

#include "core/byte_codec.h"
#include "output/snapshot_io.h"

namespace granbox {

SnapshotFiles::SnapshotFiles(std::string run_dir, SnapshotIdentity identity)
    : run_dir_(std::move(run_dir)), identity_(std::move(identity)) {}

void SnapshotFiles::on_sample(const SampleView& sample) {
  last_sample_ = sample.step;
  if (!sample.save_contacts) return;
  if (written_ == 0) std::filesystem::create_directories(run_dir_ + "/snapshots");
  write_snapshot_file(*sample.snapshot, run_dir_ + "/snapshots/" + snapshot_file_name(sample.step),
                      identity_);
  ++written_;
}

void SnapshotFiles::on_end(nlohmann::json& summary) { summary["snapshots_written"] = written_; }

std::string SnapshotFiles::save_state() {
  ByteWriter out;
  out.value(written_);
  out.value(last_sample_);
  return out.take();
}

std::string SnapshotFiles::check_saved(const std::string& run_dir, const std::string& bytes) {
  try {
    ByteReader r(bytes, "the snapshot files' state is truncated");
    const auto written = r.value<std::int32_t>();
    const auto last = r.value<std::int64_t>();
    std::int32_t kept = 0;
    for (const std::string& f : list_snapshot_files(run_dir)) {
      const std::string name = std::filesystem::path(f).filename().string();
      kept += std::stoll(name.substr(5, 9)) <= last;
    }
    if (kept != written)
      return run_dir + "/snapshots holds " + std::to_string(kept) + " of the " +
             std::to_string(written) +
             " snapshot files written by the checkpoint; the measures of a resumed run are "
             "rebuilt from them";
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

void SnapshotFiles::restore_state(const std::string& bytes) {
  ByteReader r(bytes, "checkpoint: the snapshot files' state is truncated");
  written_ = r.value<std::int32_t>();
  last_sample_ = r.value<std::int64_t>();
  // Snapshot files from after the checkpoint are written again as the run continues.
  for (const std::string& f : list_snapshot_files(run_dir_)) {
    const std::string name = std::filesystem::path(f).filename().string();
    if (std::stoll(name.substr(5, 9)) > last_sample_) std::filesystem::remove(f);
  }
}

}  // namespace granbox
