#pragma once
// Turning a Scene and a Packing into the dem engine's arrays and constants, and checking the
// time step against the Rayleigh time.
#include "core/packing.h"
#include "core/scene.h"
#include "engines/dem/force_kernel.h"
#include "engines/dem/particles.h"

namespace granbox::dem {

// Rayleigh time of a disk of the given material and radius, s:
// T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)).
double rayleigh_time(const Material& material, double radius);

// The smallest Rayleigh time over the scene's grains (small diameter) and intruders, s.
double scene_rayleigh_time(const Scene& scene);

// Throws InputError (key run.dem.dt) when dt is not positive or above 20% of the Rayleigh
// time; writes a warning to stderr above 10%. Also checks skin, inertia factor, threads.
void check_dem_settings(const Scene& scene);

// Masses m = rho pi r^2 h, inertia I = inertia_factor m r^2, positions from the packing.
Particles make_particles(const Scene& scene, const Packing& packing);

// table[a][b] for a, b in {grain, intruder, wall}: effective moduli, damping beta, friction.
void make_pair_table(const Scene& scene, PairConstants (&table)[3][3]);

}  // namespace granbox::dem
