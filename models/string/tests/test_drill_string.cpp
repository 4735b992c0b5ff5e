// Rigid drill string load against hand-computed values of the heave_rig.md defaults.
#include <stdexcept>

#include <gtest/gtest.h>

#include "models/string/drill_string.hpp"
#include "pneumatics/tests/expect_invalid.hpp"

using namespace heavesim;

using heavesim::test::expectInvalid;

TEST(DrillString, DefaultLoadByHand) {
  const DrillStringLoad l = drillStringLoad(DrillStringParams{});
  // 1200 m x 35.0 kg/m + 200 m x 73.4 kg/m + 100 m x 223 kg/m = 42,000 + 14,680 + 22,300 kg
  EXPECT_DOUBLE_EQ(l.string_length, 1500.0);
  EXPECT_NEAR(l.string_mass, 78980.0, 1e-9);
  // 1 - 1438 / 7850 = 6412 / 7850
  EXPECT_NEAR(l.buoyancy_factor, 0.8168152866, 1e-10);
  EXPECT_NEAR(l.buoyancy_factor, 0.817, 5e-4);  // the published 12 ppg factor
  EXPECT_NEAR(l.air_weight, 774529.217, 1e-3);  // 78,980 kg x 9.80665 m/s^2
  EXPECT_NEAR(l.buoyed_weight, 632647.304, 1e-3);
  EXPECT_NEAR(l.steel_volume, 10.0611465, 1e-7);
  EXPECT_DOUBLE_EQ(l.block_mass, 70000.0);
  EXPECT_DOUBLE_EQ(l.moving_mass, 148980.0);
  EXPECT_NEAR(l.static_load, 632647.304 + 686465.5, 1e-3);  // + 70 t x g
}

TEST(DrillString, BuoyancyEqualsWeightOfDisplacedMud) {
  // Archimedes: buoyed weight = air weight - rho_mud g V_steel (an independent formulation)
  DrillStringParams p;
  p.mud_density = 1200.0;
  p.drill_pipe.length = 3000.0;
  const DrillStringLoad l = drillStringLoad(p);
  EXPECT_NEAR(l.buoyed_weight, l.air_weight - 1200.0 * 9.80665 * l.string_mass / 7850.0, 1e-6);
  p.mud_density = 0.0;  // in air
  EXPECT_DOUBLE_EQ(drillStringLoad(p).buoyancy_factor, 1.0);
}

TEST(DrillString, LongStringCase) {
  // the 12,000 m case of the note: 420,000 + 14,680 + 22,300 kg; its buoyed weight (3.66 MN)
  // exceeds the pipe's 3.17 MN tensile rating, as heave_rig.md remarks
  DrillStringParams p;
  p.drill_pipe.length = 12000.0;
  const DrillStringLoad l = drillStringLoad(p);
  EXPECT_NEAR(l.string_mass, 456980.0, 1e-8);
  EXPECT_NEAR(l.buoyed_weight, 3660511.08, 1e-2);
  EXPECT_GT(l.buoyed_weight, 3.17e6);
}

TEST(DrillString, ImpossibleParametersNameTheField) {
  const DrillStringParams ok;
  EXPECT_NO_THROW(validate(ok));
  DrillStringParams p = ok;
  p.drill_pipe.length = -1.0;
  expectInvalid(p, "drill_pipe.length");
  p = ok;
  p.heavy_weight_pipe.linear_mass = 0.0;
  expectInvalid(p, "heavy_weight_pipe.linear_mass");
  p = ok;
  p.drill_collars.steel_area = -0.02;
  expectInvalid(p, "drill_collars.steel_area");
  p = ok;
  p.steel_density = 0.0;
  expectInvalid(p, "steel_density");
  p = ok;
  p.mud_density = -1.0;
  expectInvalid(p, "mud_density");
  p.mud_density = 8000.0;
  expectInvalid(p, "mud_density");
  p = ok;
  p.top_drive_mass = -1.0;
  expectInvalid(p, "top_drive_mass");
  p = ok;
  p.travelling_block_mass = -1.0;
  expectInvalid(p, "travelling_block_mass");
  p = ok;
  p.gravity = 0.0;
  expectInvalid(p, "gravity");
  EXPECT_THROW(drillStringLoad(p), std::invalid_argument);
}
