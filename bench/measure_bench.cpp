// Cost of the measurements per sample on a snapshot the size of the paper's 0.4 m cell at
// phi ~ 0.76 (about 7,900 grains): a jittered square lattice of 4 and 5 mm grains with
// nearest-neighbour contacts and random forces, and two intruders. Prints the median
// CPU time of each stage over several repetitions, in ms per sample.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <random>
#include <vector>

#include "measure/measures.h"
#include "output/lammps_dump.h"
#include "output/vtk_dump.h"

namespace granbox {
namespace {

Snapshot lattice_snapshot(int n, double cell) {
  Snapshot s;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.0002, 0.0002), force(0.0, 1.0);
  std::bernoulli_distribution large(0.39);
  const double a = cell / n;
  s.intruder_count = 2;
  for (int k = 0; k < 2; ++k) {
    BodyState b;
    b.id = k;
    b.kind = BodyKind::intruder;
    b.radius = 0.008;
    b.position = Vec2(0.1, 0.18 + 0.04 * k);
    s.bodies.push_back(b);
  }
  std::vector<int> grid(n * n, -1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 p(a * (i + 0.5) + jitter(rng), a * (j + 0.5) + jitter(rng));
      if ((p - s.bodies[0].position).norm() < 0.011 || (p - s.bodies[1].position).norm() < 0.011)
        continue;
      BodyState b;
      b.id = static_cast<int>(s.bodies.size());
      b.kind = large(rng) ? BodyKind::large_grain : BodyKind::small_grain;
      b.radius = b.kind == BodyKind::large_grain ? 0.0025 : 0.002;
      b.position = p;
      b.velocity = Vec2(force(rng) * 1e-3, force(rng) * 1e-3);
      grid[j * n + i] = b.id;
      s.bodies.push_back(b);
    }
  auto link = [&](int i, int j, const Vec2& normal) {
    if (i < 0 || j < 0) return;
    ContactRecord c;
    c.i = i;
    c.j = j;
    c.normal = normal;
    c.point = 0.5 * (s.bodies[i].position + s.bodies[j].position);
    c.normal_force = force(rng);
    c.tangential_force = 0.3 * (force(rng) - 0.5);
    s.contacts.push_back(c);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n) link(grid[j * n + i], grid[j * n + i + 1], Vec2(1, 0));
      if (j + 1 < n) link(grid[j * n + i], grid[(j + 1) * n + i], Vec2(0, 1));
    }
  return s;
}

// Median CPU time of f over reps calls, ms (CPU time: the machine may be shared).
double median_ms(int reps, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const std::clock_t c0 = std::clock();
    f();
    t.push_back(1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace
}  // namespace granbox

int main() {
  using namespace granbox;
  Scene scene;
  scene.intruders.arrangement = Arrangement::type_IV;
  scene.intruders.dy = 0.04;
  const Snapshot s = lattice_snapshot(89, 0.4);
  std::printf("snapshot: %zu bodies, %zu contacts\n", s.bodies.size(), s.contacts.size());
  const MeasureOptions o = default_measure_options(scene);
  const std::vector<IntruderPair> pairs =
      intruder_pairs(intruder_roles(scene.intruders.arrangement, s));
  const int reps = 15;
  double sink = 0;
  const double network = median_ms(reps, [&] {
    const ContactGraph g = build_contact_graph(s, o.network);
    sink += network_stats(s, g, Region::cell()).coordination;
    sink += network_stats(s, g, Region::square(o.roi_centre, o.roi_side)).coordination;
    sink += network_stats(s, g, moving_roi(s, o.moving_roi_dy, o.intruder_diameter)).coordination;
  });
  const double chains = median_ms(reps, [&] { sink += chain_stats(s).mean_force; });
  const double cavity =
      median_ms(reps, [&] { sink += intruder_cavities(s, scene.cell, o.cavity)[0].cavity_area; });
  const double sample =
      median_ms(reps, [&] { sink += measure_sample(s, scene, o, pairs, true, true).drag.size(); });
  const double field =
      median_ms(reps, [&] { sink += coarse_grain(s, scene.cell, o.field).packing[0]; });
  const double lammps = median_ms(5, [&] {
    sink +=
        lammps_particle_frame(s, scene.cell).size() + lammps_contact_frame(s, scene.cell).size();
  });
  const double vtk =
      median_ms(5, [&] { sink += vtp_particles(s).size() + vtp_contacts(s).size(); });
  std::printf("network (3 regions, rattlers): %8.3f ms\n", network);
  std::printf("force chains + percolation   : %8.3f ms\n", chains);
  std::printf("cavity + front (2 intruders) : %8.3f ms\n", cavity);
  std::printf("measure_sample (all above)   : %8.3f ms/sample\n", sample);
  std::printf("coarse-grained fields        : %8.3f ms (every %d samples by default)\n", field,
              o.field_every);
  std::printf("per sample, fields amortised : %8.3f ms/sample\n", sample + field / o.field_every);
  std::printf("LAMMPS dump frame (text)     : %8.3f ms/frame\n", lammps);
  std::printf("VTK .vtp frame (text)        : %8.3f ms/frame\n", vtk);
  std::printf("(checksum %g)\n", sink);
  return 0;
}
