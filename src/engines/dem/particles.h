#pragma once
// Structure-of-arrays state of the dem engine's disks, laid out for the step loop.
// Index = the engine's internal index: intruders first (as in the packing), then the grains in
// locality order (dem_setup.h locality_order), not the body id; the engine maps the two.
#include <cstdint>
#include <vector>

namespace granbox::dem {

// Class of a disk in the pair-coefficient table; walls use the third row.
enum PartnerClass : std::uint8_t { grain_class = 0, intruder_class = 1, wall_class = 2 };

struct Particles {
  int count = 0;  // number of disks
  // Kinematics.
  std::vector<double> x, y;    // centre, m
  std::vector<double> vx, vy;  // velocity, m/s (half-step value inside a step)
  std::vector<double> angle;   // rad
  std::vector<double> omega;   // angular velocity, rad/s
  // Forces of the last evaluation.
  std::vector<double> fx, fy;              // total in-plane force, N (drives the opening half kick)
  std::vector<double> torque;              // total torque, N m
  std::vector<double> basal_fx, basal_fy;  // plate friction, N
  std::vector<double> basal_torque;        // N m
  // Constants.
  std::vector<double> radius;               // m
  std::vector<double> height;               // disk thickness, m
  std::vector<double> mass;                 // kg
  std::vector<double> inertia;              // kg m^2
  std::vector<double> inv_mass;             // 1 / mass, 1/kg
  std::vector<double> inv_inertia;          // 1 / inertia, 1/(kg m^2)
  std::vector<std::uint8_t> partner_class;  // PartnerClass of the disk
  std::vector<std::uint8_t> kind;           // BodyKind of the disk (small/large grain, intruder)

  void resize(int n) {
    count = n;
    for (auto* v : {&x, &y, &vx, &vy, &angle, &omega, &fx, &fy, &torque, &basal_fx, &basal_fy,
                    &basal_torque, &radius, &height, &mass, &inertia, &inv_mass, &inv_inertia})
      v->assign(n, 0.0);
    partner_class.assign(n, grain_class);
    kind.assign(n, 0);
  }
};

// The simulation box: walls on the sides that are not periodic.
struct Box {
  double length_x = 0.0;    // m
  double length_y = 0.0;    // m
  bool periodic_x = false;  // periodic along x (no left/right walls)

  // x-separation with the minimum-image convention when periodic, m.
  double wrap_dx(double dx) const {
    if (!periodic_x) return dx;
    return dx - length_x * __builtin_nearbyint(dx / length_x);
  }
};

}  // namespace granbox::dem
