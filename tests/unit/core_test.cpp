#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/basal.h"
#include "core/byte_codec.h"
#include "core/packing.h"
#include "core/scene.h"
#include "measure/drag.h"

using namespace granbox;

TEST(Core, DiskMassAndInertia) {
  // A 4 mm polyurethane disk, 3.2 mm thick: m = rho pi r^2 h.
  const double m = disk_mass(1280.0, 0.002, 0.0032);
  EXPECT_NEAR(m, 1280.0 * M_PI * 4e-6 * 0.0032, 1e-15);
  EXPECT_DOUBLE_EQ(disk_inertia(m, 0.002), 0.5 * m * 4e-6);
}

TEST(Core, PairTableIsSymmetric) {
  PairTable t;
  EXPECT_EQ(&t.get(BodyClass::grain, BodyClass::intruder), &t.grain_intruder);
  EXPECT_EQ(&t.get(BodyClass::intruder, BodyClass::grain), &t.grain_intruder);
  EXPECT_EQ(&t.get(BodyClass::wall, BodyClass::grain), &t.grain_wall);
  EXPECT_EQ(&t.get(BodyClass::wall, BodyClass::intruder), &t.intruder_wall);
  EXPECT_EQ(&t.get(BodyClass::intruder, BodyClass::intruder), &t.intruder_intruder);
  EXPECT_DOUBLE_EQ(t.grain_grain.restitution, 0.30);
  EXPECT_DOUBLE_EQ(t.grain_intruder.friction, 1.80);
}

TEST(Core, BasalLimitsSwitchAtThreshold) {
  BasalSpec basal;
  basal.grain = {0.7, 0.4};
  const double m = 1e-3, r = 0.002, g = basal.gravity;
  ASSERT_EQ(basal.threshold_speed, 5e-4);
  BasalLimits slow = basal_limits(basal, false, m, r, 4.9e-4);
  BasalLimits fast = basal_limits(basal, false, m, r, 5.1e-4);
  EXPECT_FALSE(slow.sliding);
  EXPECT_TRUE(fast.sliding);
  EXPECT_DOUBLE_EQ(slow.max_force, 0.7 * m * g);
  EXPECT_DOUBLE_EQ(fast.max_force, 0.4 * m * g);
  EXPECT_DOUBLE_EQ(fast.max_torque, 0.4 * m * g * 2.0 / 3.0 * r);
}

TEST(Core, PackingFractionCountsIntruders) {
  Packing p;
  p.length_x = 1.0;
  p.length_y = 1.0;
  p.disks.push_back({{0.5, 0.5}, 0.1, BodyKind::intruder});
  p.disks.push_back({{0.2, 0.2}, 0.1, BodyKind::small_grain});
  EXPECT_NEAR(p.packing_fraction(), 2 * M_PI * 0.01, 1e-14);
}

TEST(Core, DragDefinitions) {
  BodyState b;
  b.contact_force = {-0.3, 0.4};
  b.basal_force = {-0.1, 0.0};
  DrivingSpec v;
  v.mode = DrivingMode::velocity;
  EXPECT_DOUBLE_EQ(intruder_drag(b, v), 0.4);
  DrivingSpec f;
  f.mode = DrivingMode::thrust;
  EXPECT_NEAR(intruder_drag(b, f), std::sqrt(0.16 + 0.16), 1e-15);
}

namespace granbox {
namespace {

// The one byte codec (core/byte_codec.h): a value is its bytes, a vector a uint64 count then
// its elements; a short input or an impossible count throws the reader's message.
TEST(ByteCodec, LayoutRoundTripAndTruncation) {
  ByteWriter w;
  w.value<std::int32_t>(7);
  w.vector(std::vector<double>{1.5, -2.0});
  w.vector(std::vector<Vec2>{Vec2(0.25, 0.5)});
  const std::string bytes = w.take();
  ASSERT_EQ(bytes.size(), 4u + (8 + 16) + (8 + 16));
  std::uint64_t count = 0;
  std::memcpy(&count, bytes.data() + 4, 8);
  EXPECT_EQ(count, 2u);
  ByteReader r(bytes, "short");
  EXPECT_EQ(r.value<std::int32_t>(), 7);
  std::vector<double> d;
  r.vector(d);
  EXPECT_EQ(d, (std::vector<double>{1.5, -2.0}));
  std::vector<Vec2> v;
  r.vector(v);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], Vec2(0.25, 0.5));
  EXPECT_TRUE(r.done());
  ByteReader cut(std::string_view(bytes).substr(0, bytes.size() - 1), "cut short");
  cut.value<std::int32_t>();
  cut.vector(d);
  try {
    cut.vector(v);
    ADD_FAILURE() << "a truncated vector was read";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cut short (at byte 36)");  // where the reading broke
  }
  ByteWriter huge;
  huge.value<std::uint64_t>(std::uint64_t(1) << 60);  // a count no input can hold
  const std::string h = huge.take();
  ByteReader hr(h, "too many");
  EXPECT_THROW(hr.vector(d), std::runtime_error);
}

}  // namespace
}  // namespace granbox
