#include <filesystem>

#include "measure/measures.h"
#include "output/snapshot_io.h"

namespace granbox {

nlohmann::json analyze_run(const Scene& scene, const std::vector<std::string>& snapshot_files,
                           const std::string& out_dir) {
  MeasureOptions options = default_measure_options(scene);
  options.field_dir = out_dir + "/fields";
  std::filesystem::create_directories(options.field_dir);
  MeasureObserver observer(scene, options);
  for (const std::string& file : snapshot_files) observer.on_sample(read_snapshot_file(file));
  nlohmann::json summary = nlohmann::json::object();
  observer.finish(summary, out_dir);
  return summary;
}

}  // namespace granbox
