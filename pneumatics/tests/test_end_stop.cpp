// Stroke end stops: no force inside the stroke, spring law in contact, continuity at first
// contact, no pulling, penetration and gap reporting, parameter checks. (Bounces are in
// test_dynamics.cpp.)
#include <cmath>

#include <gtest/gtest.h>

#include "pneumatics/end_stop.hpp"
#include "pneumatics/tests/expect_invalid.hpp"

using namespace heavesim;
using heavesim::test::expectInvalid;

TEST(EndStop, NoForceInsideTheStroke) {
  const EndStopParams p;
  for (double s : {-3.81, -1.0, 0.0, 2.0, 3.81})
    for (double v : {-2.0, 0.0, 2.0}) {
      const EndStopState e = endStop(p, s, v);
      EXPECT_EQ(e.force, 0.0);
      EXPECT_EQ(e.penetration, 0.0);
      EXPECT_EQ(endStopPenetration(p, s), 0.0);
    }
}

TEST(EndStop, SpringLawAtRestAndSignedPenetration) {
  const EndStopParams p;
  const EndStopState up = endStop(p, 3.81 + 0.002, 0.0);
  EXPECT_NEAR(up.penetration, 0.002, 1e-12);
  EXPECT_NEAR(up.force, -1e9 * 0.002, 1e-3);
  const EndStopState lo = endStop(p, -3.81 - 0.003, 0.0);
  EXPECT_NEAR(lo.penetration, -0.003, 1e-12);
  EXPECT_NEAR(lo.force, 1e9 * 0.003, 1e-3);
}

TEST(EndStop, FullDampingBeyondTheDampingDepth) {
  const EndStopParams p;
  // penetrating deeper into the upper stop at 0.5 m/s
  const EndStopState e = endStop(p, 3.81 + 0.004, 0.5);
  EXPECT_NEAR(e.force, -(1e9 * 0.004 + 1e7 * 0.5), 1e-3);
  // leaving the lower stop at 0.1 m/s: damping reduces the push
  const EndStopState l = endStop(p, -3.81 - 0.004, 0.1);
  EXPECT_NEAR(l.force, 1e9 * 0.004 - 1e7 * 0.1, 1e-3);
}

TEST(EndStop, ContinuousAtFirstContactAndNeverPulls) {
  const EndStopParams p;
  // hitting the stop at 3 m/s: the force starts from zero and grows with the penetration, the
  // damping part at most 3 c v (delta / depth)^2 (smoothstep <= 3 z^2)
  double previous = 0.0;
  for (double d = 1e-9; d < 2e-3; d *= 1.5) {
    const EndStopState e = endStop(p, 3.81 + d, 3.0);
    const double pen = e.penetration;
    EXPECT_GE(-e.force, previous);
    EXPECT_LE(-e.force, 1e9 * pen + 3.0 * 1e7 * 3.0 * (pen / 1e-3) * (pen / 1e-3) * (1 + 1e-12));
    previous = -e.force;
  }
  // a full-strength damper would give c v = 3e7 N at first contact
  EXPECT_LT(-endStop(p, 3.81 + 1e-9, 3.0).force, 2.0);
  // rebounding fast out of a shallow contact: the damper would pull, the stop gives zero
  for (double d : {1e-6, 1e-4, 5e-4, 3e-3}) {
    EXPECT_LE(endStop(p, 3.81 + d, -50.0).force, 0.0);
    EXPECT_GE(endStop(p, -3.81 - d, 50.0).force, 0.0);
  }
  EXPECT_EQ(endStop(p, 3.81 + 3e-3, -50.0).force, 0.0);
}

TEST(EndStop, GapCrossesZeroAtContact) {
  EndStopParams p;
  p.lower_limit = -1.0;
  p.upper_limit = 2.0;
  EXPECT_DOUBLE_EQ(endStopGap(p, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(endStopGap(p, 1.5), 0.5);
  EXPECT_DOUBLE_EQ(endStopGap(p, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(endStopGap(p, 2.25), -0.25);
  EXPECT_DOUBLE_EQ(endStopGap(p, -1.5), -0.5);
  EXPECT_DOUBLE_EQ(endStopPenetration(p, 2.25), 0.25);
  EXPECT_DOUBLE_EQ(endStopPenetration(p, -1.5), -0.5);
}

TEST(EndStop, ImpossibleParametersNameTheField) {
  const EndStopParams ok;
  EXPECT_NO_THROW(validate(ok));
  EndStopParams p = ok;
  p.upper_limit = p.lower_limit;
  expectInvalid(p, "upper_limit");
  p = ok;
  p.stiffness = 0.0;
  expectInvalid(p, "stiffness");
  p = ok;
  p.damping = -1.0;
  expectInvalid(p, "damping");
  p = ok;
  p.damping_depth = -1e-3;
  expectInvalid(p, "damping_depth");
}
