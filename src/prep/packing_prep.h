#pragma once
// Packing preparation (the paper's protocol): grains placed at random without overlap over a
// box prep.initial_spread times the cell (same centre), the intruders scaled with that box so
// they end exactly at their requested centres; the box is compressed toward its centre in
// affine steps, each followed by a soft-disk relaxation (harmonic repulsion, FIRE), until it
// is the cell (walls, or periodic along x); a final relaxation leaves no overlap.
// Deterministic for a given scene and run.seed (single-threaded, portable random numbers).
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/packing.h"
#include "core/scene.h"

namespace granbox {

// Centres of the intruders for the scene's arrangement, m, in this order (later code names
// pairs by role; x is the driving direction, so a larger x is "ahead"):
//   single:   [0] at intruders.start
//   type_I:   [0] leader (ahead, alone), [1] trailer at lower y, [2] trailer at upper y
//   type_II:  [0] front at lower y, [1] front at upper y, [2] trailer (behind, alone)
//   type_III: [0] rear at lower y, [1] front at upper y
//   type_IV:  [0] lower y, [1] upper y (side by side; dx unused)
//   list:     intruders.positions as given
// intruders.start is the centre of the group's bounding box, dx and dy its extents.
std::vector<Vec2> intruder_positions(const Scene& scene);

// Checks that the request can be met: positive sizes; grains at most a quarter of the cell's
// shorter side; intruders inside the cell, clear of the walls and not overlapping each other
// (touching allowed); phi in (0, 0.84] and above what the intruders alone cover, reachable
// within 0.002 with whole grains; or a grain count that stays below 0.84. Throws InputError
// (file = scene.source_path, line 0, the scene key at fault) otherwise.
void validate_packing_request(const Scene& scene);

// Generates the packing: disks are the intruders first (intruder_positions order), then the
// grains in random order; Packing::seed = run.seed. Grain numbers: from phi (intruders
// included) or from grains.count, split per grains.split / grains.large_fraction. After
// relaxation no disk overlaps another or a wall (all true overlaps <= 0). Validates first;
// throws InputError also when the grains jam before filling the cell (phi too near 0.84).
// progress (may be empty) receives a non-decreasing fraction in [0, 1], ending at 1.
// The final relaxation runs until no overlap is left (there is no relaxation-time key).
Packing prepare_packing(const Scene& scene, const std::function<void(double)>& progress = {});

// Saves / loads a packing file (text: a header line "granbox-packing 1 Lx Ly periodic_x seed
// intruders small large", then "kind x y radius" per disk, doubles as %.17g, lossless).
// save writes atomically (core/atomic_file.h: the file is complete or absent) and throws
// std::runtime_error when it cannot be written; load throws InputError
// (file, line, no key) for an unreadable or malformed file.
void save_packing(const Packing& packing, const std::string& path);
Packing load_packing(const std::string& path);
// The same for a packing that is to run with `scene`: its header's counts must be the scene's
// (intruders placed, small and large grains) before the rest is read, so that the file is
// read only up to what the scene's packing can be. check_packing_for_scene checks the rest.
Packing load_packing(const std::string& path, const Scene& scene);
// The same from the file's text (`path` names it in messages).
Packing read_packing_text(const std::string& text, const std::string& path);

// A loaded packing (from `path`) against the scene it is to run with: the same cell and
// periodicity, the intruders the scene places (count, radius, centres within 1e-9 of the cell
// size), the grain counts the scene asks for (grain_counts) with the scene's radii, the seed
// run.seed, every disk inside the cell, and no disk overlapping another or a wall by more than
// 1% of the smaller radius. Throws InputError (the packing file, the line of the disk or the
// header, and the scene keys to change) at the first contradiction.
void check_packing_for_scene(const Scene& scene, const Packing& packing, const std::string& path);

}  // namespace granbox
