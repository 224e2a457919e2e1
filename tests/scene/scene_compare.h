#pragma once
// Field-by-field comparison of two Scenes (exact: the writer must be lossless).
#include <gtest/gtest.h>

#include "core/scene.h"

namespace granbox::testing {

inline void expect_same_material(const Material& a, const Material& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.youngs_modulus, b.youngs_modulus) << a.name;
  EXPECT_EQ(a.poisson_ratio, b.poisson_ratio) << a.name;
  EXPECT_EQ(a.density, b.density) << a.name;
}

inline void expect_same_pair(const PairCoefficients& a, const PairCoefficients& b) {
  EXPECT_EQ(a.restitution, b.restitution);
  EXPECT_EQ(a.friction, b.friction);
}

inline void expect_same_basal(const BasalFriction& a, const BasalFriction& b) {
  EXPECT_EQ(a.static_coefficient, b.static_coefficient);
  EXPECT_EQ(a.dynamic_coefficient, b.dynamic_coefficient);
}

inline void expect_same_geometry(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.cell.length_x, b.cell.length_x);
  EXPECT_EQ(a.cell.length_y, b.cell.length_y);
  EXPECT_EQ(a.cell.periodic_x, b.cell.periodic_x);
  expect_same_material(a.wall_material, b.wall_material);
  EXPECT_EQ(a.grains.small_diameter, b.grains.small_diameter);
  EXPECT_EQ(a.grains.large_diameter, b.grains.large_diameter);
  EXPECT_EQ(a.grains.height, b.grains.height);
  expect_same_material(a.grains.material, b.grains.material);
  EXPECT_EQ(a.grains.split, b.grains.split);
  EXPECT_EQ(a.grains.large_fraction, b.grains.large_fraction);
  EXPECT_EQ(a.grains.packing_fraction, b.grains.packing_fraction);
  EXPECT_EQ(a.grains.count, b.grains.count);
  EXPECT_EQ(a.intruders.diameter, b.intruders.diameter);
  EXPECT_EQ(a.intruders.height, b.intruders.height);
  expect_same_material(a.intruders.material, b.intruders.material);
  EXPECT_EQ(a.intruders.arrangement, b.intruders.arrangement);
  EXPECT_EQ(a.intruders.dx, b.intruders.dx);
  EXPECT_EQ(a.intruders.dy, b.intruders.dy);
  EXPECT_EQ(a.intruders.start, b.intruders.start);
  EXPECT_EQ(a.intruders.positions, b.intruders.positions);
}

inline void expect_same_physics(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.driving.mode, b.driving.mode);
  EXPECT_EQ(a.driving.velocity, b.driving.velocity);
  EXPECT_EQ(a.driving.thrust, b.driving.thrust);
  EXPECT_EQ(a.driving.fix_rotation, b.driving.fix_rotation);
  expect_same_pair(a.pairs.grain_grain, b.pairs.grain_grain);
  expect_same_pair(a.pairs.grain_intruder, b.pairs.grain_intruder);
  expect_same_pair(a.pairs.grain_wall, b.pairs.grain_wall);
  expect_same_pair(a.pairs.intruder_intruder, b.pairs.intruder_intruder);
  expect_same_pair(a.pairs.intruder_wall, b.pairs.intruder_wall);
  expect_same_basal(a.basal.grain, b.basal.grain);
  expect_same_basal(a.basal.intruder, b.basal.intruder);
  EXPECT_EQ(a.basal.threshold_speed, b.basal.threshold_speed);
  EXPECT_EQ(a.basal.gravity, b.basal.gravity);
}

inline void expect_same_run(const RunSpec& a, const RunSpec& b) {
  EXPECT_EQ(a.engine, b.engine);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.stop_at_far_wall, b.stop_at_far_wall);
  EXPECT_EQ(a.far_wall_distance, b.far_wall_distance);
  EXPECT_EQ(a.stop_when_stalled, b.stop_when_stalled);
  EXPECT_EQ(a.stall_speed, b.stall_speed);
  EXPECT_EQ(a.stall_time, b.stall_time);
  EXPECT_EQ(a.sample_interval, b.sample_interval);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.threads, b.threads);
  EXPECT_EQ(a.drag_skip, b.drag_skip);
  EXPECT_EQ(a.box2d.dt, b.box2d.dt);
  EXPECT_EQ(a.box2d.velocity_iterations, b.box2d.velocity_iterations);
  EXPECT_EQ(a.box2d.position_iterations, b.box2d.position_iterations);
  EXPECT_EQ(a.box2d.restitution_threshold, b.box2d.restitution_threshold);
  EXPECT_EQ(a.box2d.warm_starting, b.box2d.warm_starting);
  EXPECT_EQ(a.box2d.allow_sleeping, b.box2d.allow_sleeping);
  EXPECT_EQ(a.dem.dt, b.dem.dt);
  EXPECT_EQ(a.dem.normal_law, b.dem.normal_law);
  EXPECT_EQ(a.dem.skin, b.dem.skin);
  EXPECT_EQ(a.dem.sleeping, b.dem.sleeping);
  EXPECT_EQ(a.dem.inertia_factor, b.dem.inertia_factor);
}

inline void expect_same_io(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.prep.initial_spread, b.prep.initial_spread);
  EXPECT_EQ(a.prep.packing_file, b.prep.packing_file);
  EXPECT_EQ(a.output.contacts, b.output.contacts);
  EXPECT_EQ(a.output.contacts_interval, b.output.contacts_interval);
  EXPECT_EQ(a.output.frames_interval, b.output.frames_interval);
  EXPECT_EQ(a.output.frame_width, b.output.frame_width);
  EXPECT_EQ(a.output.frame_height, b.output.frame_height);
  EXPECT_EQ(a.output.frame_follow, b.output.frame_follow);
  EXPECT_EQ(a.output.frame_window, b.output.frame_window);
  EXPECT_EQ(a.output.frame_chains, b.output.frame_chains);
  EXPECT_EQ(a.output.frame_velocity, b.output.frame_velocity);
  EXPECT_EQ(a.output.frame_packing_map, b.output.frame_packing_map);
  EXPECT_EQ(a.output.frame_roi, b.output.frame_roi);
  EXPECT_EQ(a.output.movie, b.output.movie);
  EXPECT_EQ(a.output.dump_interval, b.output.dump_interval);
  EXPECT_EQ(a.output.dump_lammps, b.output.dump_lammps);
  EXPECT_EQ(a.output.dump_vtk, b.output.dump_vtk);
  EXPECT_EQ(a.measure.roi_centre, b.measure.roi_centre);
  EXPECT_EQ(a.measure.roi_side, b.measure.roi_side);
  EXPECT_EQ(a.measure.pattern.contact_gap, b.measure.pattern.contact_gap);
  EXPECT_EQ(a.measure.pattern.kept_tolerance, b.measure.pattern.kept_tolerance);
  EXPECT_EQ(a.measure.pattern.settle_tolerance, b.measure.pattern.settle_tolerance);
  EXPECT_EQ(a.measure.pattern.final_fraction, b.measure.pattern.final_fraction);
  EXPECT_EQ(a.output.checkpoint_interval, b.output.checkpoint_interval);
}

// Every field except source_path.
inline void expect_same_scene(const Scene& a, const Scene& b) {
  expect_same_geometry(a, b);
  expect_same_physics(a, b);
  expect_same_run(a.run, b.run);
  expect_same_io(a, b);
}

}  // namespace granbox::testing
