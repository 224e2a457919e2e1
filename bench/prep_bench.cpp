// Packing preparation timing: the 0.4 m x 0.4 m cell (single intruder) and the 0.8 m x 0.4 m
// cell (type I trio), phi = 0.76, each prepared `repeats` times (argument 1, default 3);
// prints every wall time, the median wall time and the median CPU time (std::clock, this
// process), in seconds. CPU time shows the cost when other jobs share the cores.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "prep/packing_prep.h"

namespace {

granbox::Scene single_cell() {
  granbox::Scene s;
  s.name = "single_0.4x0.4";
  s.intruders.arrangement = granbox::Arrangement::single;
  s.intruders.start = granbox::Vec2(0.1, 0.2);
  return s;
}

granbox::Scene trio_cell() {
  granbox::Scene s;
  s.name = "trio_type_I_0.8x0.4";
  s.cell.length_x = 0.8;
  s.intruders.arrangement = granbox::Arrangement::type_I;
  s.intruders.dx = 5.00 * s.intruders.diameter;
  s.intruders.dy = 1.88 * s.intruders.diameter;
  s.intruders.start = granbox::Vec2(0.2, 0.2);
  return s;
}

struct Timing {
  double wall = 0.0;  // s
  double cpu = 0.0;   // s
};

Timing time_preparation(const granbox::Scene& scene, granbox::Packing& packing) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  packing = granbox::prepare_packing(scene);
  const std::clock_t c1 = std::clock();
  const auto t1 = std::chrono::steady_clock::now();
  return {std::chrono::duration<double>(t1 - t0).count(),
          static_cast<double>(c1 - c0) / CLOCKS_PER_SEC};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void run(const granbox::Scene& scene, int repeats) {
  std::vector<double> wall, cpu;
  granbox::Packing packing;
  for (int i = 0; i < repeats; ++i) {
    const Timing t = time_preparation(scene, packing);
    wall.push_back(t.wall);
    cpu.push_back(t.cpu);
    std::printf("%s run %d: %.2f s wall, %.2f s CPU\n", scene.name.c_str(), i + 1, t.wall, t.cpu);
    std::fflush(stdout);
  }
  std::printf("%s: %zu disks, phi = %.4f, median %.2f s wall, %.2f s CPU over %d runs\n",
              scene.name.c_str(), packing.disks.size(), packing.packing_fraction(), median(wall),
              median(cpu), repeats);
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  run(single_cell(), repeats);
  run(trio_cell(), repeats);
  return 0;
}
