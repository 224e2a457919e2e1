#pragma once
// Coarse-grained fields on a grid over the cell: packing fraction (compaction) and the
// grains' velocity, with a truncated Gaussian kernel. File format: docs/measurements.md,
// "Fields".
#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.h"
#include "core/snapshot.h"

namespace granbox {

struct FieldOptions {
  double spacing = 0.0045;       // target grid spacing, m (d_g); adjusted to divide the cell
  double kernel_width = 0.0045;  // Gaussian standard deviation w, m
  double cutoff = 4.0;           // kernel truncated at cutoff * w (and renormalised), 1
};

// Values at the nodes (i, j) = (x0 + i hx, y0 + j hy), x fastest: index j * nx + i.
struct CoarseField {
  double time = 0.0;           // s
  std::int64_t step = 0;       // engine step
  int nx = 0, ny = 0;          // nodes along x and y
  double x0 = 0, y0 = 0;       // first node (a cell centre), m
  double hx = 0, hy = 0;       // node spacing, m
  std::vector<float> packing;  // coarse-grained disk area fraction (all disks), 1
  std::vector<float> vx, vy;   // area-weighted grain velocity (intruders excluded), m/s
};

CoarseField coarse_grain(const Snapshot& snapshot, const CellSpec& cell,
                         const FieldOptions& options = {});

// Binary "GBFIELD1" file (see docs); decode throws std::runtime_error when malformed.
std::string encode_field(const CoarseField& field);
CoarseField decode_field(const std::string& bytes, const std::string& source);
void write_field_file(const CoarseField& field, const std::string& path);

// "field_000012345.gbf" for step 12345.
std::string field_file_name(std::int64_t step);

}  // namespace granbox
