#pragma once
// The run observer that appends viewer dumps (LAMMPS dump custom/local under RUN_DIR/dumps,
// VTK under RUN_DIR/dumps/vtk) every output.dump_interval. Dump files are appended frame by
// frame and cannot be cut back to a checkpoint: after a resume no more dumps are written, and
// the summary says so.
#include <cstdint>
#include <memory>
#include <string>

#include "core/run_observer.h"
#include "core/scene.h"

namespace granbox {

class LammpsDumpWriter;
class VtkDumpWriter;

class ViewerDumps : public RunObserver {
 public:
  // every: engine steps between dumps (> 0); lammps, vtk: which formats.
  ViewerDumps(const std::string& run_dir, const CellSpec& cell, std::int64_t every, bool lammps,
              bool vtk);
  ~ViewerDumps() override;

  std::string name() const override { return "viewer_dumps"; }
  void on_sample(const SampleView& sample) override;
  void on_end(nlohmann::json& summary) override;  // measures_note after a resume
  void restore_state(const std::string& bytes) override;

 private:
  std::int64_t every_ = 1;
  std::unique_ptr<LammpsDumpWriter> lammps_;
  std::unique_ptr<VtkDumpWriter> vtk_;
  bool resumed_ = false;
};

}  // namespace granbox
