// Requests that cannot be met are refused up front, naming the scene key.
#include <gtest/gtest.h>

#include "prep/packing_prep.h"
#include "prep_checks.h"

namespace granbox {
namespace {

Scene scene_from_file() {
  Scene s;  // the paper's 0.4 m cell, phi = 0.76, one intruder at (0.1, 0.2)
  s.source_path = "scenes/example.toml";
  return s;
}

// The key of the InputError the request raises ("" if none).
std::string refused_key(const Scene& s) {
  try {
    validate_packing_request(s);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), s.source_path);
    EXPECT_EQ(e.line(), 0);
    return e.key();
  }
  return "";
}

TEST(ValidatePackingRequest, PaperDefaultsAndSmallCellAreAccepted) {
  EXPECT_NO_THROW(validate_packing_request(scene_from_file()));
  EXPECT_NO_THROW(validate_packing_request(test::small_cell_scene()));
}

TEST(ValidatePackingRequest, IntruderOutsideCell) {
  Scene s = scene_from_file();
  s.intruders.start = Vec2(0.5, 0.2);
  EXPECT_EQ(refused_key(s), "intruders.start");
  s.intruders.start = Vec2(0.1, -0.01);
  EXPECT_EQ(refused_key(s), "intruders.start");
}

TEST(ValidatePackingRequest, IntruderTouchingWall) {
  Scene s = scene_from_file();
  s.intruders.start = Vec2(0.008, 0.2);  // radius 8 mm: touches the left wall
  EXPECT_EQ(refused_key(s), "intruders.start");
  s.intruders.start = Vec2(0.1, 0.4 - 0.008);  // touches the top wall
  EXPECT_EQ(refused_key(s), "intruders.start");
}

TEST(ValidatePackingRequest, SeparationPushesIntruderOutOfCell) {
  Scene s = scene_from_file();
  s.intruders.arrangement = Arrangement::type_IV;
  s.intruders.dy = 0.39;  // centres at y = 0.005 and 0.395
  EXPECT_EQ(refused_key(s), "intruders.dy");
  s.intruders.arrangement = Arrangement::type_I;
  s.intruders.dy = 0.02;
  s.intruders.dx = 0.19;  // trailers at x = 0.005
  EXPECT_EQ(refused_key(s), "intruders.dx");
}

TEST(ValidatePackingRequest, ListedIntruderOutsideCell) {
  Scene s = scene_from_file();
  s.intruders.arrangement = Arrangement::list;
  s.intruders.positions = {{0.1, 0.2}, {0.395, 0.2}};
  EXPECT_EQ(refused_key(s), "intruders.positions");
}

TEST(ValidatePackingRequest, OverlappingIntruders) {
  Scene s = scene_from_file();
  s.intruders.arrangement = Arrangement::type_IV;
  s.intruders.dy = 0.015;  // below d_int = 16 mm
  EXPECT_EQ(refused_key(s), "intruders.dy");
  s.intruders.arrangement = Arrangement::type_III;
  s.intruders.dx = 0.01;
  s.intruders.dy = 0.01;  // centre distance 14 mm
  EXPECT_EQ(refused_key(s), "intruders.dx");
  s.intruders.arrangement = Arrangement::list;
  s.intruders.positions = {{0.1, 0.2}, {0.11, 0.2}};
  EXPECT_EQ(refused_key(s), "intruders.positions");
}

TEST(ValidatePackingRequest, TouchingIntrudersAreAllowed) {
  Scene s = scene_from_file();
  s.intruders.arrangement = Arrangement::type_IV;
  s.intruders.dy = s.intruders.diameter;  // (dy - d_int) / d_int = 0, as in the paper's sweep
  EXPECT_NO_THROW(validate_packing_request(s));
}

TEST(ValidatePackingRequest, PackingFractionAboveJamming) {
  Scene s = scene_from_file();
  s.grains.packing_fraction = 0.95;
  EXPECT_EQ(refused_key(s), "grains.packing_fraction");
  try {
    validate_packing_request(s);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0.84"), std::string::npos) << e.what();
  }
}

TEST(ValidatePackingRequest, IntrudersAloneExceedPackingFraction) {
  Scene s = test::small_cell_scene();  // one intruder covers 0.020 of the 0.1 m cell
  s.grains.packing_fraction = 0.015;
  EXPECT_EQ(refused_key(s), "grains.packing_fraction");
}

TEST(ValidatePackingRequest, GrainCountTooLarge) {
  Scene s = scene_from_file();
  s.grains.packing_fraction.reset();
  s.grains.count = 12000;  // about phi = 1.15
  EXPECT_EQ(refused_key(s), "grains.count");
  s.grains.count = 5000;
  EXPECT_EQ(refused_key(s), "");
}

TEST(ValidatePackingRequest, GrainsLargerThanCell) {
  Scene s = test::small_cell_scene();
  s.grains.large_diameter = 0.2;
  EXPECT_EQ(refused_key(s), "grains.large_diameter");
}

}  // namespace
}  // namespace granbox
