// `granbox analyze`'s measuring half: the run's saved snapshots (read by the caller) through a
// fresh observer. Reading snapshot files is the app's (src/app/analyze_command.cpp).
#include <filesystem>

#include "measure/measures.h"

namespace granbox {

nlohmann::json analyze_snapshots(const Scene& scene,
                                 const std::function<bool(Snapshot&)>& next_snapshot,
                                 const std::string& out_dir) {
  MeasureOptions options = default_measure_options(scene);
  options.field_dir = out_dir + "/fields";
  std::filesystem::create_directories(options.field_dir);
  MeasureObserver observer(scene, options);
  Snapshot snapshot;
  while (next_snapshot(snapshot)) observer.on_sample(snapshot);
  nlohmann::json summary = nlohmann::json::object();
  observer.finish(summary, out_dir);
  return summary;
}

}  // namespace granbox
