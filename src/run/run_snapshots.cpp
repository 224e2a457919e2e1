#include "run/run_snapshots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/bounded_read.h"
#include "core/error.h"
#include "output/snapshot_io.h"
#include "run/checkpoint.h"
#include "run/run_loop.h"
#include "scene/engine_catalogue.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

std::int64_t steps_for(double interval, double dt) {
  return std::max<std::int64_t>(1, std::llround(interval / dt));
}

// Engine steps between saved snapshots (RunLoop's rule); 0 when it cannot be known.
std::int64_t snapshot_every(const Scene& scene) {
  const EngineRow* row = find_engine(scene.run.engine);
  if (row == nullptr || row->time_step == nullptr) return 0;
  const double dt = row->time_step(scene);
  if (!(dt > 0) || !std::isfinite(dt)) return 0;
  const std::int64_t sample = steps_for(scene.run.sample_interval, dt);
  const double interval = scene.output.contacts_interval > 0 ? scene.output.contacts_interval
                                                             : scene.run.sample_interval;
  return sample * steps_for(interval, static_cast<double>(sample) * dt);
}

// summary.json's snapshots_written for a completed run (DONE), or -1.
long long snapshots_written(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir / "DONE", ec)) return -1;
  try {
    const nlohmann::json s = nlohmann::json::parse(read_bounded(
        (dir / "summary.json").string(), "a run summary", kJsonFileLimit, "a summary.json"));
    if (s.contains("snapshots_written") && s["snapshots_written"].is_number_integer())
      return s["snapshots_written"].get<long long>();
  } catch (const std::exception&) {
  }
  return -1;
}

}  // namespace

std::vector<std::string> checked_run_snapshots(const std::string& run_dir, const Scene& scene,
                                               const Packing& packing) {
  const std::vector<std::string> files = list_snapshot_files(run_dir);
  const SnapshotIdentity run = snapshot_identity(run_identity(scene, packing));
  std::vector<std::string> bad;  // "name: why"
  const auto name_of = [](const std::string& f) { return fs::path(f).filename().string(); };
  std::vector<std::int64_t> steps;
  int with_identity = 0, without = 0;
  for (const std::string& f : files) {
    try {
      const SnapshotHeader h = read_snapshot_header(f);
      (h.has_identity ? with_identity : without) += 1;
      std::string why;
      if (h.has_identity) why = snapshot_identity_mismatch(h.identity, run);
      if (why.empty() && (h.body_count != static_cast<std::int64_t>(packing.disks.size()) ||
                          h.intruder_count != packing.intruder_count))
        why = "it holds " + std::to_string(h.body_count) + " bodies (" +
              std::to_string(h.intruder_count) + " intruders) where the run's packing has " +
              std::to_string(packing.disks.size()) + " (" + std::to_string(packing.intruder_count) +
              ")";
      if (why.empty() && name_of(f) != snapshot_file_name(h.step))
        why = "it holds step " + std::to_string(h.step) + ", not the step its name gives";
      if (why.empty()) {
        // Whole and undamaged (the checksum), and its disks the packing's.
        const Snapshot s = read_snapshot_file(f);
        for (std::size_t k = 0; k < s.bodies.size() && why.empty(); ++k) {
          const double a = s.bodies[k].radius, b = packing.disks[k].radius;
          if (s.bodies[k].kind != packing.disks[k].kind || !(std::abs(a - b) <= 1e-6 * b))
            why = "its body " + std::to_string(k) + " is not the packing's disk " +
                  std::to_string(k) + " (another kind or radius)";
        }
      }
      if (!why.empty()) bad.push_back(name_of(f) + ": " + why);
      steps.push_back(h.step);
    } catch (const std::exception& e) {
      std::string what = e.what();
      if (what.rfind(f, 0) == 0) what = what.substr(f.size() + 2);  // drop "path: "
      bad.push_back(name_of(f) + ": " + what);
    }
  }
  if (with_identity > 0 && without > 0)
    bad.insert(bad.begin(), "the snapshots mix layouts: " + std::to_string(with_identity) +
                                " carry the run's identity, " + std::to_string(without) +
                                " (an older layout) do not");
  if (bad.empty() && !steps.empty()) {
    // None missing: every snapshot step from 0 up to the last on the grid (only the last may
    // fall between, the final sample), and as many as the completed run wrote.
    const std::int64_t every = snapshot_every(scene);
    if (every > 0) {
      const std::int64_t last = steps.back();
      std::vector<std::int64_t> missing;
      std::size_t at = 0;
      for (std::int64_t s = 0; s <= last && missing.size() < 5; s += every) {
        while (at < steps.size() && steps[at] < s) ++at;
        if (at == steps.size() || steps[at] != s) missing.push_back(s);
      }
      for (std::size_t k = 0; k + 1 < steps.size(); ++k)
        if (steps[k] % every != 0)
          bad.push_back(name_of(files[k]) + ": step " + std::to_string(steps[k]) +
                        " is not a saved sample of this run (every " + std::to_string(every) +
                        " steps)");
      if (!missing.empty()) {
        std::string list;
        for (const std::int64_t s : missing)
          list += (list.empty() ? "" : ", ") + snapshot_file_name(s);
        bad.push_back("missing: " + list + " (the run saves one every " + std::to_string(every) +
                      " steps from step 0)");
      }
    }
    const long long written = snapshots_written(run_dir);
    if (bad.empty() && written >= 0 && written != static_cast<long long>(files.size()))
      bad.push_back("the completed run wrote " + std::to_string(written) +
                    " snapshots (summary.json), snapshots/ holds " + std::to_string(files.size()));
  }
  if (bad.empty()) return files;
  std::string list;
  for (std::size_t k = 0; k < bad.size() && k < 4; ++k) list += (k ? "; " : "") + bad[k];
  if (bad.size() > 4) list += "; and " + std::to_string(bad.size() - 4) + " more";
  throw InputError(run_dir + "/snapshots", 0, "",
                   "the snapshots are not all this run's own, whole and in order (" + list +
                       "); refused before anything was written");
}

}  // namespace granbox
