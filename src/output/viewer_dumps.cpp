#include "output/viewer_dumps.h"

#include <filesystem>

#include "output/lammps_dump.h"
#include "output/vtk_dump.h"

namespace granbox {

ViewerDumps::ViewerDumps(const std::string& run_dir, const CellSpec& cell, std::int64_t every,
                         bool lammps, bool vtk)
    : every_(every) {
  std::filesystem::create_directories(run_dir + "/dumps/vtk");
  if (lammps) lammps_ = std::make_unique<LammpsDumpWriter>(run_dir + "/dumps", cell);
  if (vtk) vtk_ = std::make_unique<VtkDumpWriter>(run_dir + "/dumps/vtk");
}

ViewerDumps::~ViewerDumps() = default;

void ViewerDumps::on_sample(const SampleView& sample) {
  if (sample.step % every_ != 0) return;
  if (lammps_) lammps_->write(*sample.snapshot);
  if (vtk_) vtk_->write(*sample.snapshot);
}

void ViewerDumps::on_end(nlohmann::json& summary) {
  if (resumed_)
    add_summary_note(summary, "measures_note", "viewer dumps are not continued after --resume");
}

void ViewerDumps::restore_state(const std::string&) {
  lammps_.reset();
  vtk_.reset();
  resumed_ = true;
}

}  // namespace granbox
