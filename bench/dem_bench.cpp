// dem engine throughput: particle-steps per CPU-second and per wall-second on the paper's
// 0.4 m x 0.4 m cell at phi ~ 0.76 with basal friction and one intruder driven at V, for 1 and
// 2 threads in one run, plus the engine's memory per particle.
//   dem_bench [steps=3000] [warmup=1000] [cell_m=0.4] [threads=12: 1 and 2; or 1; or 2]
//             [rounds=1] [packing=lattice | paper | FILE] [sleeping=0 | 1]
// sleeping: run.dem.sleeping; 0 (default) evaluates every disk and contact at every step,
// the kernel's own speed.
// lattice: a jittered bidisperse triangular lattice built here (4 and 5 mm grains,
// N_large / N_small ~ 0.64, the packing the LIGGGHTS side of bench/peers runs), relaxed first;
// the warm-up lets its remaining overlaps relax before timing.
// paper: the paper's protocol (src/prep, granbox prepare) for the cell, phi = 0.76, seed 1:
// grains in random order, as a user's run gets them. FILE: a packing saved by granbox prepare.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/packing.h"
#include "core/scene.h"
#include "core/snapshot.h"
#include "engines/dem/dem_engine.h"
#include "engines/dem/dem_settings.h"
#include "peers/lattice_packing.h"
#include "prep/packing_prep.h"

namespace {

using namespace granbox;

double cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
         1e-6 * u.ru_stime.tv_usec;
}

struct Timing {
  double wall = 0, cpu = 0;        // s
  double memory_per_particle = 0;  // bytes
  std::int64_t rebuilds = 0;
  double slots_per_particle = 0;  // Verlet-list pair slots (disk-disk + disk-wall) per disk
};

Timing time_run(Scene scene, const Packing& packing, int threads, int warmup, int steps) {
  scene.run.threads = threads;
  auto engine = make_dem_engine(scene, packing);
  for (int n = 0; n < warmup; ++n) engine->step();
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  const std::int64_t r0 = dem_engine_info(*engine).list_rebuilds;
  for (int n = 0; n < steps; ++n) engine->step();
  Timing t;
  t.cpu = cpu_seconds() - c0;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const DemEngineInfo info = dem_engine_info(*engine);
  t.memory_per_particle = double(info.memory_bytes) / packing.disks.size();
  t.rebuilds = info.list_rebuilds - r0;
  t.slots_per_particle = double(info.list_pairs) / packing.disks.size();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 3000;
  const int warmup = argc > 2 ? std::atoi(argv[2]) : 1000;
  const double cell = argc > 3 ? std::atof(argv[3]) : 0.4;
  const int which = argc > 4 ? std::atoi(argv[4]) : 12;
  Scene scene;
  scene.run.engine = "dem";
  scene.cell = {cell, cell, false};
  scene.intruders.start = Vec2(cell / 4, cell / 2);
  const std::string source = argc > 6 ? argv[6] : "lattice";
  scene.grains.packing_fraction = 0.76;
  scene.run.seed = 1;
  dem_settings(scene.run).sleeping = argc > 7 && std::atoi(argv[7]) != 0;
  const Packing packing =
      source == "lattice"
          ? dem_bench::relaxed(scene, dem_bench::lattice_at_fraction(scene, 0.76, 1), 3000,
                               which == 1 ? 1 : 2)
      : source == "paper" ? prepare_packing(scene)
                          : load_packing(source);
  const double n = packing.disks.size();
  std::printf(
      "dem_bench: %s packing, %.0f disks, phi = %.3f, dt = %g s, %d timed steps after %d "
      "warm-up, sleeping %s\n",
      source.c_str(), n, packing.packing_fraction(), dem_settings(scene.run).dt, steps, warmup,
      dem_settings(scene.run).sleeping ? "on" : "off");
  std::printf(
      "| threads | wall s | CPU s | particle-steps / wall s | particle-steps / CPU s | "
      "rebuilds | memory B/particle |\n|---|---|---|---|---|---|---|\n");
  // Rounds alternate 1 and 2 threads; the best round of each is reported (on a shared
  // machine the best round is the one least disturbed by other processes).
  const int rounds = argc > 5 ? std::atoi(argv[5]) : 1;
  Timing best[3];
  for (int round = 0; round < rounds; ++round)
    for (int threads : {1, 2}) {
      if (which != 12 && which != threads) continue;
      const Timing t = time_run(scene, packing, threads, warmup, steps);
      std::printf("| %d | %.2f | %.2f | %.3g | %.3g | %lld | %.0f |\n", threads, t.wall, t.cpu,
                  n * steps / t.wall, n * steps / t.cpu, static_cast<long long>(t.rebuilds),
                  t.memory_per_particle);
      if (round == 0 && (threads == which || threads == 2))
        std::printf("Verlet-list slots per disk: %.2f\n", t.slots_per_particle);
      if (best[threads].wall == 0 || t.wall < best[threads].wall) best[threads] = t;
    }
  if (which == 12)
    std::printf(
        "best of %d rounds: 1 thread %.3g particle-steps/CPU s; speed-up on 2 threads "
        "(wall, best vs best): %.2fx\n",
        rounds, n * steps / best[1].cpu, best[1].wall / best[2].wall);
  return 0;
}
