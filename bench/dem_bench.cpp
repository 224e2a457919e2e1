// dem engine throughput: particle-steps per CPU-second and per wall-second on the paper's
// 0.4 m x 0.4 m cell at phi ~ 0.76 with basal friction and one intruder driven at V, for 1 and
// 2 threads in one run, plus the engine's memory per particle.
//   dem_bench [steps=3000] [warmup=1000] [cell_m=0.4] [threads=12: 1 and 2; or 1; or 2]
// The packing is a jittered bidisperse triangular lattice built here (4 and 5 mm grains,
// N_large / N_small ~ 0.64); the warm-up lets its initial overlaps relax before timing.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "core/packing.h"
#include "core/scene.h"
#include "core/snapshot.h"
#include "engines/dem/dem_engine.h"

namespace {

using namespace granbox;

double cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
         1e-6 * u.ru_stime.tv_usec;
}

Packing lattice(const Scene& s, double spacing, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing p;
  p.length_x = s.cell.length_x, p.length_y = s.cell.length_y, p.intruder_count = 1;
  const Vec2 intruder = s.intruders.start;
  const double ri = 0.5 * s.intruders.diameter;
  p.disks.push_back({intruder, ri, BodyKind::intruder});
  const double row = spacing * std::sqrt(3.0) / 2;
  for (int j = 0; (j + 1) * row <= s.cell.length_y; ++j)
    for (int i = 0; (i + 1) * spacing <= s.cell.length_x; ++i) {
      const Vec2 c((i + 0.5 + 0.5 * (j % 2)) * spacing + 0.2e-3 * (u(rng) - 0.5),
                   (j + 0.5) * row + 0.2e-3 * (u(rng) - 0.5) + 0.25 * spacing);
      if (c.x() > s.cell.length_x - 0.5 * spacing || c.y() > s.cell.length_y - 0.5 * spacing)
        continue;
      if ((c - intruder).norm() < ri + 0.5 * spacing) continue;
      const bool large = u(rng) < 0.39;
      p.disks.push_back(
          {c, large ? 0.0025 : 0.002, large ? BodyKind::large_grain : BodyKind::small_grain});
    }
  return p;
}

// Lets the lattice's overlaps relax with strongly damped contacts (e = 0.05), so that the
// timed run starts from a quiet packing like a prepared one.
Packing relaxed(const Scene& scene, Packing packing, int steps, int threads) {
  Scene damped = scene;
  damped.pairs.grain_grain.restitution = damped.pairs.grain_wall.restitution = 0.05;
  damped.pairs.grain_intruder.restitution = 0.05;
  damped.driving.velocity = 0.0;
  damped.run.threads = threads;
  auto engine = make_dem_engine(damped, packing);
  for (int n = 0; n < steps; ++n) engine->step();
  Snapshot s;
  engine->snapshot(s, false);
  for (std::size_t i = 0; i < packing.disks.size(); ++i)
    packing.disks[i].position = s.bodies[i].position;
  return packing;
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
  const Packing packing = relaxed(scene, lattice(scene, 4.78e-3, 1), 3000, which == 1 ? 1 : 2);
  const double n = packing.disks.size();
  std::printf("dem_bench: %.0f disks, phi = %.3f, dt = %g s, %d timed steps after %d warm-up\n", n,
              packing.packing_fraction(), scene.run.dem.dt, steps, warmup);
  std::printf(
      "| threads | wall s | CPU s | particle-steps / wall s | particle-steps / CPU s | "
      "rebuilds | memory B/particle |\n|---|---|---|---|---|---|---|\n");
  Timing one;
  for (int threads : {1, 2}) {
    if (which != 12 && which != threads) continue;
    const Timing t = time_run(scene, packing, threads, warmup, steps);
    if (threads == 1) one = t;
    std::printf("| %d | %.2f | %.2f | %.3g | %.3g | %lld | %.0f |\n", threads, t.wall, t.cpu,
                n * steps / t.wall, n * steps / t.cpu, static_cast<long long>(t.rebuilds),
                t.memory_per_particle);
    if (threads == which || threads == 2)
      std::printf("Verlet-list slots per disk: %.2f\n", t.slots_per_particle);
    if (threads == 2 && which == 12)
      std::printf("speed-up on 2 threads (wall): %.2fx\n", one.wall / t.wall);
  }
  return 0;
}
