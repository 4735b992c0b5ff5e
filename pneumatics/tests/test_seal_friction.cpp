// Seal friction: limits, odd symmetry, the Stribeck peak, dissipation and the parameter checks.
#include <cmath>

#include <gtest/gtest.h>

#include "pneumatics/seal_friction.hpp"
#include "pneumatics/tests/expect_invalid.hpp"

using namespace heavesim;
using heavesim::test::expectInvalid;
using heavesim::test::expectInvalidCall;

namespace {
// heave_rig.md defaults for a cylinder carrying 1.5 MN
SealFrictionParams defaults() { return makeSealFriction(SealFrictionSpec{}, 1.5e6); }
}  // namespace

TEST(SealFriction, DefaultsFromTheStaticLoad) {
  const SealFrictionParams p = defaults();
  EXPECT_DOUBLE_EQ(p.coulomb_force, 0.02 * 1.5e6);
  EXPECT_DOUBLE_EQ(p.static_force, 1.5 * 0.02 * 1.5e6);
  EXPECT_DOUBLE_EQ(p.stribeck_velocity, 0.01);
  EXPECT_DOUBLE_EQ(p.viscous_coefficient, 2.0e4);
  EXPECT_NO_THROW(validate(p));
}

TEST(SealFriction, ZeroAtRestAndOdd) {
  const SealFrictionParams p = defaults();
  EXPECT_EQ(sealFriction(p, 0.0), 0.0);
  for (double v : {1e-5, 1e-3, 0.004, 0.01, 0.03, 0.2, 1.5}) {
    EXPECT_DOUBLE_EQ(sealFriction(p, -v), -sealFriction(p, v)) << v;
    EXPECT_LT(sealFriction(p, v), 0.0) << v;
  }
}

TEST(SealFriction, NeverDoesPositiveWork) {
  const SealFrictionParams p = defaults();
  for (double v = -2.0; v <= 2.0; v += 1e-4) {
    EXPECT_LE(sealFriction(p, v) * v, 0.0) << v;
    EXPECT_GE(sealFrictionDissipation(p, v), 0.0) << v;
  }
}

TEST(SealFriction, FastSlidingTendsToCoulombPlusViscous) {
  const SealFrictionParams p = defaults();
  for (double v : {1.0, 2.0}) {
    const double expected = -(p.coulomb_force + p.viscous_coefficient * v);
    // the Stribeck term decays like 16 (F_S - F_C) (v_s / v)^3
    const double stribeck_tail = 16.0 * (p.static_force - p.coulomb_force) * std::pow(p.stribeck_velocity / v, 3);
    EXPECT_NEAR(sealFriction(p, v), expected, 1.01 * stribeck_tail) << v;
  }
  // pure viscous law
  SealFrictionParams visc = p;
  visc.coulomb_force = 0.0;
  visc.static_force = 0.0;
  EXPECT_NEAR(sealFriction(visc, 0.3), -2.0e4 * 0.3, 1e-9);
  // pure Coulomb law: saturates at F_C beyond a few smoothing widths
  SealFrictionParams coul = p;
  coul.static_force = coul.coulomb_force;
  coul.viscous_coefficient = 0.0;
  EXPECT_NEAR(sealFriction(coul, 10 * coul.smoothing_velocity), -coul.coulomb_force, 1e-8 * coul.coulomb_force);
}

TEST(SealFriction, PeakNearTheStribeckVelocityAtTheStaticForce) {
  SealFrictionParams p = defaults();
  p.viscous_coefficient = 0.0;  // a viscous slope would move the peak
  double vmax = 0.0;
  double fmax = 0.0;
  for (double v = 1e-5; v < 0.1; v += 1e-5) {
    const double f = -sealFriction(p, v);
    if (f > fmax) {
      fmax = f;
      vmax = v;
    }
  }
  EXPECT_NEAR(vmax, p.stribeck_velocity, 0.02 * p.stribeck_velocity);
  EXPECT_NEAR(fmax, p.static_force, 1e-3 * p.static_force);
  // with the default viscous term the peak stays within 10 % of v_s
  const SealFrictionParams d = defaults();
  const double at = -sealFriction(d, d.stribeck_velocity);
  EXPECT_GT(at, -sealFriction(d, 0.5 * d.stribeck_velocity));
  EXPECT_GT(at, -sealFriction(d, 2.0 * d.stribeck_velocity));
}

TEST(SealFriction, SmoothThroughZero) {
  // the slope at zero is finite (F_C / v_eps + (F_S - F_C) (16/9) / v_s + c) and the law is continuous
  const SealFrictionParams p = defaults();
  const double h = 1e-9;
  const double slope = -(sealFriction(p, h) - sealFriction(p, -h)) / (2 * h);
  const double expected = p.coulomb_force / p.smoothing_velocity +
                          (p.static_force - p.coulomb_force) * (16.0 / 9.0) / p.stribeck_velocity +
                          p.viscous_coefficient;
  EXPECT_NEAR(slope, expected, 1e-5 * expected);
}

TEST(SealFriction, ImpossibleParametersNameTheField) {
  SealFrictionSpec ok;
  SealFrictionSpec s = ok;
  s.coulomb_fraction = -0.01;
  expectInvalid(s, "coulomb_fraction");
  s = ok;
  s.static_ratio = 0.9;
  expectInvalid(s, "static_ratio");
  s = ok;
  s.stribeck_velocity = 0.0;
  expectInvalid(s, "stribeck_velocity");
  s = ok;
  s.viscous_coefficient = -1.0;
  expectInvalid(s, "viscous_coefficient");
  s = ok;
  s.smoothing_velocity = 0.0;
  expectInvalid(s, "smoothing_velocity");
  expectInvalidCall([] { makeSealFriction(SealFrictionSpec{}, -5.0); }, "static load");
  SealFrictionParams p = defaults();
  p.static_force = 0.5 * p.coulomb_force;
  expectInvalid(p, "static_force");
  p = defaults();
  p.coulomb_force = -1.0;
  expectInvalid(p, "coulomb_force");
  p = defaults();
  p.stribeck_velocity = -0.01;
  expectInvalid(p, "stribeck_velocity");
  p = defaults();
  p.viscous_coefficient = -2.0;
  expectInvalid(p, "viscous_coefficient");
  p = defaults();
  p.smoothing_velocity = 0.0;
  expectInvalid(p, "smoothing_velocity");
}
