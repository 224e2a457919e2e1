#pragma once
// The densest packing a scene may ask for: random close packing of bidisperse disks; no
// zero-overlap state exists above it. The scene reader's range for grains.packing_fraction
// (and so docs/scene-format.md) and the preparation's check share it.
namespace granbox {

inline constexpr double kMaxPackingFraction = 0.84;

}  // namespace granbox
