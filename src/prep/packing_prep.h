#pragma once
// Packing preparation (the paper's protocol): random placement over an area larger than the
// cell, compression toward the centre until the grains fill the cell, relaxation; then the
// intruders are inserted. Deterministic for a given scene and seed.
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/packing.h"
#include "core/scene.h"

namespace granbox {

// Centres of the intruders for the scene's arrangement (single, type_I..IV, list).
std::vector<Vec2> intruder_positions(const Scene& scene);

// Checks that the request can be met (packing fraction reachable, intruders inside the cell
// and not overlapping each other); throws InputError naming the scene key otherwise.
void validate_packing_request(const Scene& scene);

// Generates the packing. progress (may be empty) receives a fraction in [0, 1].
Packing prepare_packing(const Scene& scene, const std::function<void(double)>& progress = {});

// Saves / loads a packing file (text, lossless doubles). load throws InputError.
void save_packing(const Packing& packing, const std::string& path);
Packing load_packing(const std::string& path);

}  // namespace granbox
