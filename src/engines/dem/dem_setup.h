#pragma once
// Turning a Scene and a Packing into the dem engine's arrays and constants, and checking the
// scene's dem settings (the time step against the Rayleigh time).
#include <vector>

#include "core/packing.h"
#include "core/scene.h"
#include "engines/dem/force_kernel.h"
#include "engines/dem/particles.h"

namespace granbox::dem {

// Throws InputError (the key at fault) for settings the engine cannot run: dt not positive or
// refused by check_dem_scene (the registry's check, which the scene reader already ran for a
// scene read from a file), skin, inertia factor, threads.
void check_dem_settings(const Scene& scene);

// The order the engine keeps the disks in (internal index -> packing index): intruders first as
// in the packing, then the grains by cells of one grain diameter, row by row along the longer
// side of the cell (ties by packing index). Neighbours then sit close in memory, and the
// threads' contiguous index ranges are compact regions that share only their border: a
// packing in random order would make every contact read the other thread's freshly written
// data (measured: 2 threads 2.2x slower than 1 on the paper's prepared packing).
std::vector<int> locality_order(const Packing& packing);

// Masses m = rho pi r^2 h, inertia I = inertia_factor m r^2, positions from the packing.
Particles make_particles(const Scene& scene, const Packing& packing);

// table[3 a + b] for a, b in {grain, intruder, wall}: effective moduli, damping beta, friction.
void make_pair_table(const Scene& scene, PairConstants (&table)[9]);

}  // namespace granbox::dem
