// Peer comparison, granbox side: builds the 0.1 m x 0.1 m, phi ~ 0.76 packing with one
// intruder driven at V = 2.7 mm/s, writes it as a LIGGGHTS data file, and runs the dem engine
// for the same 0.2 s with the peer's conventions (sphere inertia I = 0.4 m r^2, no basal
// torque), writing the intruder's drive force every 100 steps.
//   dem_peer OUT_DIR [duration_s=0.2] [cell_m=0.1]
// (duration 0 writes the packing only, e.g. the 0.4 m cell for the LIGGGHTS throughput run.)
// Writes OUT_DIR/packing.data (LIGGGHTS read_data) and OUT_DIR/granbox_drag.csv.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/scene.h"
#include "engines/dem/dem_engine.h"
#include "engines/dem/dem_settings.h"
#include "peers/lattice_packing.h"

namespace {

using namespace granbox;

Scene peer_scene(double cell) {
  Scene s;
  s.run.engine = "dem";
  s.cell = {cell, cell, false};
  s.intruders.start = Vec2(cell / 4, cell / 2);
  s.driving = {DrivingMode::velocity, 2.7e-3, 0.8, true};
  dem_settings(s.run).inertia_factor = 0.4;  // LIGGGHTS integrates spheres
  return s;
}

// LIGGGHTS atom_style granular, 2D: "id type diameter density x y z", areal density rho h.
void write_liggghts_data(const Scene& s, const Packing& p, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "granbox dem peer packing\n\n%zu atoms\n3 atom types\n\n", p.disks.size());
  std::fprintf(f, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n-0.005 0.005 zlo zhi\n\nAtoms\n\n",
               s.cell.length_x, s.cell.length_y);
  for (std::size_t i = 0; i < p.disks.size(); ++i) {
    const Disk& d = p.disks[i];
    const bool intruder = d.kind == BodyKind::intruder;
    const double areal = intruder ? s.intruders.material.density * s.intruders.height
                                  : s.grains.material.density * s.grains.height;
    std::fprintf(f, "%zu %d %.17g %.17g %.17g %.17g 0\n", i + 1, intruder ? 2 : 1, 2 * d.radius,
                 areal, d.position.x(), d.position.y());
  }
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: dem_peer OUT_DIR [duration_s]\n");
    return 2;
  }
  const std::string out = argv[1];
  const double duration = argc > 2 ? std::atof(argv[2]) : 0.2;
  const Scene scene = peer_scene(argc > 3 ? std::atof(argv[3]) : 0.1);
  const Packing packing =
      dem_bench::relaxed(scene, dem_bench::lattice_at_fraction(scene, 0.76, 1), 3000, 1);
  write_liggghts_data(scene, packing, out + "/packing.data");
  std::printf("dem_peer: %zu disks, phi = %.3f\n", packing.disks.size(),
              packing.packing_fraction());
  if (duration <= 0) return 0;
  auto engine = make_dem_engine(scene, packing);
  set_dem_basal_torque(*engine, false);
  FILE* csv = std::fopen((out + "/granbox_drag.csv").c_str(), "w");
  std::fprintf(csv, "step,t_s,contact_fx_N,contact_fy_N,drive_fx_N\n");
  std::vector<BodyState> b;
  const auto steps = static_cast<long>(duration / engine->dt() + 0.5);
  for (long n = 0; n <= steps; ++n) {
    if (n > 0) engine->step();
    if (n % 100) continue;
    engine->intruders(b);
    std::fprintf(csv, "%ld,%.9g,%.9g,%.9g,%.9g\n", n, engine->time(), b[0].contact_force.x(),
                 b[0].contact_force.y(), b[0].drive_force.x());
  }
  std::fclose(csv);
  return 0;
}
