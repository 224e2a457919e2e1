#include "engines/box2d/world_builder.h"

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/snapshot.h"
#include "engines/box2d/body_ids.h"
#include "engines/box2d/box2d_units.h"

namespace granbox {
namespace {

constexpr float kWallThickness = 20.0f;  // Box2D length units (mm)

// A box beyond one side of the cell. Box2D polygons carry a skin of b2_polygonRadius; the
// box is moved out by that skin so that the contact surface lies exactly on the cell edge.
void add_wall(b2Body* walls, int wall_id, b2Vec2 inner_face_centre, b2Vec2 outward,
              float face_half_length) {
  const float half_thickness = 0.5f * kWallThickness;
  const b2Vec2 centre = inner_face_centre + (half_thickness + b2_polygonRadius) * outward;
  const bool vertical = outward.x != 0.0f;  // a wall at x = const
  b2PolygonShape box;
  box.SetAsBox(vertical ? half_thickness : face_half_length,
               vertical ? face_half_length : half_thickness, centre, 0.0f);
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.userData.pointer = b2ids::encode(wall_id);
  walls->CreateFixture(&fixture);
}

void check_close(double box2d_value, double expected, const char* what, int id) {
  if (std::abs(box2d_value - expected) > 1e-5 * expected)
    throw std::logic_error("box2d engine: body " + std::to_string(id) + " " + what + " " +
                           std::to_string(box2d_value) + " differs from " +
                           std::to_string(expected));
}

DiskBody describe_disk(const Scene& scene, const Disk& disk) {
  const bool intruder = disk.kind == BodyKind::intruder;
  const Material& material = intruder ? scene.intruders.material : scene.grains.material;
  const double height = intruder ? scene.intruders.height : scene.grains.height;
  DiskBody d;
  d.kind = disk.kind;
  d.radius = disk.radius;
  d.mass = disk_mass(material.density, disk.radius, height);
  d.inertia = disk_inertia(d.mass, disk.radius);
  d.velocity_driven = intruder && scene.driving.mode == DrivingMode::velocity;
  return d;
}

// Box2D circle mass = density * pi * r^2 in its units, so the fixture's areal density is
// rho h converted to g/mm^2; its inertia is then m r^2 / 2, the flat disk's.
void add_disk_fixture(b2Body* body, const Scene& scene, const Disk& disk, int id) {
  const bool intruder = disk.kind == BodyKind::intruder;
  const Material& material = intruder ? scene.intruders.material : scene.grains.material;
  const double height = intruder ? scene.intruders.height : scene.grains.height;
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(disk.radius * b2units::length);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(material.density * height * b2units::area_density);
  fixture.friction = 0.0f;     // replaced per pair by PairCoefficientListener
  fixture.restitution = 0.0f;  // idem
  fixture.userData.pointer = b2ids::encode(id);
  body->CreateFixture(&fixture);
}

}  // namespace

b2FrictionJoint* add_basal_joint(b2World& world, b2Body* ground, b2Body* body) {
  b2FrictionJointDef joint;
  joint.bodyA = ground;
  joint.bodyB = body;
  joint.localAnchorA = body->GetPosition();  // irrelevant for a static body A
  joint.localAnchorB.SetZero();              // acts at the disk centre
  joint.collideConnected = true;             // the ground has no fixtures anyway
  return static_cast<b2FrictionJoint*>(world.CreateJoint(&joint));
}

b2Body* create_walls(b2World& world, double length_x, double length_y) {
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* walls = world.CreateBody(&def);
  const float hx = static_cast<float>(0.5 * length_x * b2units::length);
  const float hy = static_cast<float>(0.5 * length_y * b2units::length);
  const float reach = b2Max(hx, hy) + kWallThickness;  // boxes overlap at the corners
  add_wall(walls, wall_left, b2Vec2(-hx, 0), b2Vec2(-1, 0), reach);
  add_wall(walls, wall_right, b2Vec2(hx, 0), b2Vec2(1, 0), reach);
  add_wall(walls, wall_bottom, b2Vec2(0, -hy), b2Vec2(0, -1), reach);
  add_wall(walls, wall_top, b2Vec2(0, hy), b2Vec2(0, 1), reach);
  return walls;
}

std::vector<DiskBody> create_disks(b2World& world, b2Body* ground, const Scene& scene,
                                   const Packing& packing) {
  const Vec2 centre(0.5 * packing.length_x, 0.5 * packing.length_y);
  std::vector<DiskBody> disks;
  disks.reserve(packing.disks.size());
  for (std::size_t i = 0; i < packing.disks.size(); ++i) {
    const Disk& disk = packing.disks[i];
    const int id = static_cast<int>(i);
    DiskBody d = describe_disk(scene, disk);
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = b2units::to_b2_position(disk.position, centre);
    def.fixedRotation = d.velocity_driven && scene.driving.fix_rotation;
    def.userData.pointer = b2ids::encode(id);
    d.body = world.CreateBody(&def);
    add_disk_fixture(d.body, scene, disk, id);
    const double mass_units = d.mass * b2units::mass;
    check_close(d.body->GetMass(), mass_units, "mass", id);
    if (!def.fixedRotation)
      check_close(d.body->GetInertia(), d.inertia * b2units::inertia, "inertia", id);
    if (d.velocity_driven) {
      b2MassData data;
      d.body->GetMassData(&data);
      data.mass = static_cast<float>(mass_units * kDrivenMassFactor);
      d.body->SetMassData(&data);  // rotational inertia kept (ignored if fixed rotation)
    }
    d.basal = add_basal_joint(world, ground, d.body);
    disks.push_back(d);
  }
  return disks;
}

}  // namespace granbox
