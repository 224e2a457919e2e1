#pragma once
// Engine-neutral state of a simulation at one instant. Everything downstream of an
// engine (measurements, writers, renderer) sees only these types.
#include <cstdint>
#include <vector>

#include "core/vec2.h"

namespace granbox {

enum class BodyKind : std::uint8_t { small_grain = 0, large_grain = 1, intruder = 2 };

// The kind in words ("small grain", "large grain", "intruder"), for messages.
inline const char* kind_name(BodyKind k) {
  switch (k) {
    case BodyKind::small_grain:
      return "small grain";
    case BodyKind::large_grain:
      return "large grain";
    case BodyKind::intruder:
      return "intruder";
  }
  return "body";
}

// The kind as the packing file writes it ("small", "large", "intruder"; prep/packing_file.h).
inline const char* kind_token(BodyKind k) {
  switch (k) {
    case BodyKind::small_grain:
      return "small";
    case BodyKind::large_grain:
      return "large";
    case BodyKind::intruder:
      return "intruder";
  }
  return "small";
}

// Walls are identified by negative body ids in ContactRecord::j.
enum WallId : int { wall_left = -1, wall_right = -2, wall_bottom = -3, wall_top = -4 };

inline bool is_wall(int body_id) { return body_id < 0; }

// One disk. Index in Snapshot::bodies == id.
struct BodyState {
  int id = 0;                             // body index, 0-based; intruders come first
  BodyKind kind = BodyKind::small_grain;  // small/large grain or intruder
  double radius = 0.0;                    // m
  double mass = 0.0;                      // kg
  double inertia = 0.0;                   // moment of inertia about the vertical axis, kg m^2
  Vec2 position{0, 0};                    // centre, m
  double angle = 0.0;                     // rad
  Vec2 velocity{0, 0};                    // m/s
  double omega = 0.0;                     // angular velocity about the vertical axis, rad/s
  Vec2 contact_force{0, 0};               // resultant of disk-disk and disk-wall contacts, N
  Vec2 basal_force{0, 0};                 // basal (plate) friction force, N
  double contact_torque = 0.0;            // torque of contact forces about the centre, N m
  double basal_torque = 0.0;              // basal friction torque, N m
  Vec2 drive_force{0, 0};                 // force applied by the driving (thrust, or the
                                          // constraint force that imposes the velocity), N
};

// One touching contact between body i and body j (j < 0: a wall, see WallId).
struct ContactRecord {
  int i = 0;                    // body id
  int j = 0;                    // body id, or a WallId
  Vec2 point{0, 0};             // contact point, m
  Vec2 normal{1, 0};            // unit normal, pointing from i towards j
  double normal_force = 0;      // magnitude of the repulsive normal force (>= 0), N
  double tangential_force = 0;  // signed tangential force on j along t = (-n_y, n_x), N
  double overlap = 0;           // geometric overlap (>= 0 for soft contacts, ~0 for rigid), m
};

// Force on body j from the contact (body i receives the opposite).
inline Vec2 force_on_j(const ContactRecord& c) {
  const Vec2 t(-c.normal.y(), c.normal.x());
  return c.normal_force * c.normal + c.tangential_force * t;
}

struct Snapshot {
  double time = 0.0;                    // simulated time, s
  std::int64_t step = 0;                // steps taken so far
  std::vector<BodyState> bodies;        // all disks; intruders first
  std::vector<ContactRecord> contacts;  // touching contacts (empty if not requested)
  int intruder_count = 0;               // bodies[0..intruder_count) are intruders
};

}  // namespace granbox
