// Active heave compensator: control law, smooth force limit, actuator lag, switch-off,
// anti-windup and parameter checks. (Closed-loop responses are in test_dynamics.cpp.)
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "pneumatics/active_compensator.hpp"
#include "pneumatics/tests/expect_invalid.hpp"

using namespace heavesim;
using heavesim::test::expectInvalid;
using heavesim::test::expectInvalidCall;

namespace {
AhcParams gains() {
  AhcParams p;
  p.proportional_gain = 1e5;
  p.integral_gain = 2e4;
  p.derivative_gain = 3e4;
  p.feedforward_position_gain = -5e4;
  p.feedforward_velocity_gain = 7e3;
  p.feedforward_acceleration_gain = 1e3;
  return p;
}
AhcInput input() {
  AhcInput in;
  in.crown_heave = 0.01;
  in.crown_heave_rate = -0.02;
  in.platform_heave = 0.3;
  in.platform_heave_rate = 0.1;
  in.platform_heave_acceleration = -0.05;
  in.setpoint = 0.0;
  return in;
}
}  // namespace

TEST(ActiveCompensator, PidPlusFeedForwardLawAndLag) {
  const AhcParams p = gains();
  const AhcInput in = input();
  const double x[kAhcStates] = {0.004, 1.2e4};
  const AhcOutput o = activeHeaveCompensator(p, in, x);
  const double u = 1e5 * (-0.01) + 2e4 * 0.004 - 3e4 * (-0.02) - 5e4 * 0.3 + 7e3 * 0.1 + 1e3 * (-0.05);
  EXPECT_NEAR(o.command, u, 1e-9);
  EXPECT_NEAR(o.error, -0.01, 1e-15);
  EXPECT_NEAR(o.saturated_command, 2e5 * std::tanh(u / 2e5), 1e-9);
  EXPECT_EQ(o.force, 1.2e4);
  EXPECT_NEAR(o.state_rate[0], -0.01, 1e-15);
  EXPECT_NEAR(o.state_rate[1], (o.saturated_command - 1.2e4) / 0.05, 1e-7);
}

TEST(ActiveCompensator, FrictionCompensationOpposesTheEstimate) {
  AhcParams p = gains();
  AhcInput in = input();
  const double x[kAhcStates] = {0.004, 1.2e4};
  const double u0 = activeHeaveCompensator(p, in, x).command;
  in.friction_estimate = -3.4e4;  // N: friction on the crown block while it rises
  EXPECT_EQ(activeHeaveCompensator(p, in, x).command, u0) << "off by default";
  p.friction_compensation = 0.8;
  EXPECT_NEAR(activeHeaveCompensator(p, in, x).command, u0 + 0.8 * 3.4e4, 1e-9);
  p.enabled = false;
  EXPECT_EQ(activeHeaveCompensator(p, in, x).force, 0.0);
}

TEST(ActiveCompensator, SmoothSaturationBoundsTheForce) {
  AhcParams p = gains();
  AhcInput in;
  const double x[kAhcStates] = {0.0, 0.0};
  for (double y : {-100.0, -5.0, -1.0, 1.0, 5.0, 100.0}) {
    in.crown_heave = y;
    const AhcOutput o = activeHeaveCompensator(p, in, x);
    EXPECT_LE(std::abs(o.saturated_command), p.force_limit);
    EXPECT_EQ(std::signbit(o.saturated_command), std::signbit(o.command));
  }
  in.crown_heave = -100.0;  // command 1e7 N >> 2e5 N
  EXPECT_NEAR(activeHeaveCompensator(p, in, x).saturated_command, p.force_limit, 1e-9 * p.force_limit);
  in.crown_heave = 100.0;
  EXPECT_NEAR(activeHeaveCompensator(p, in, x).saturated_command, -p.force_limit, 1e-9 * p.force_limit);
  // small commands pass unchanged to first order: tanh(z) = z - z^3 / 3
  in.crown_heave = -1e-3;
  const AhcOutput o = activeHeaveCompensator(p, in, x);
  const double z = o.command / p.force_limit;
  EXPECT_NEAR(o.saturated_command, o.command * (1.0 - z * z / 3.0), 1e-6 * std::abs(o.command) * z * z);
  // the lag state cannot leave [-F_max, F_max]: at the limit dF/dt <= 0 whatever the command,
  // beyond it dF/dt < 0
  in.crown_heave = -100.0;
  const double at_limit[kAhcStates] = {0.0, p.force_limit};
  EXPECT_LE(activeHeaveCompensator(p, in, at_limit).state_rate[1], 0.0);
  const double beyond[kAhcStates] = {0.0, 1.01 * p.force_limit};
  EXPECT_LT(activeHeaveCompensator(p, in, beyond).state_rate[1], 0.0);
}

TEST(ActiveCompensator, SwitchedOffGivesNoForceAndFrozenStates) {
  AhcParams p = gains();
  p.enabled = false;
  const double x[kAhcStates] = {0.3, 5e4};
  const AhcOutput o = activeHeaveCompensator(p, input(), x);
  EXPECT_EQ(o.force, 0.0);
  EXPECT_EQ(o.state_rate[0], 0.0);
  EXPECT_EQ(o.state_rate[1], 0.0);
}

TEST(ActiveCompensator, BackCalculationAntiWindupBleedsTheIntegrator) {
  AhcParams p = gains();
  p.anti_windup_time = 0.5;
  AhcInput in;
  in.crown_heave = -50.0;  // deep saturation, positive error
  const double x[kAhcStates] = {0.0, 0.0};
  const AhcOutput o = activeHeaveCompensator(p, in, x);
  EXPECT_NEAR(o.state_rate[0], 50.0 + (o.saturated_command - o.command) / (2e4 * 0.5), 1e-9);
  EXPECT_LT(o.state_rate[0], 0.0);  // winds down instead of up
  // unsaturated: no effect beyond tanh's cubic term
  in.crown_heave = -1e-6;
  EXPECT_NEAR(activeHeaveCompensator(p, in, x).state_rate[0], 1e-6, 1e-12);
}

TEST(ActiveCompensator, PdTuningForBandwidth) {
  const AhcParams p = withPdTuning(AhcParams{}, 2e5, 0.5, 0.7);
  const double w = std::numbers::pi;
  EXPECT_NEAR(p.proportional_gain, 2e5 * w * w, 1e-6);
  EXPECT_NEAR(p.derivative_gain, 2 * 0.7 * 2e5 * w, 1e-6);
  expectInvalidCall([] { withPdTuning(AhcParams{}, -1.0, 0.5, 0.7); }, "mass");
  expectInvalidCall([] { withPdTuning(AhcParams{}, 1e5, 0.0, 0.7); }, "natural frequency");
  expectInvalidCall([] { withPdTuning(AhcParams{}, 1e5, 0.5, -0.1); }, "damping ratio");
}

TEST(ActiveCompensator, ImpossibleParametersNameTheField) {
  const AhcParams ok = gains();
  EXPECT_NO_THROW(validate(ok));
  AhcParams p = ok;
  p.force_limit = 0.0;
  expectInvalid(p, "force_limit");
  p = ok;
  p.actuator_time_constant = 0.0;
  expectInvalid(p, "actuator_time_constant");
  p = ok;
  p.proportional_gain = -1.0;
  expectInvalid(p, "proportional_gain");
  p = ok;
  p.integral_gain = -1.0;
  expectInvalid(p, "integral_gain");
  p = ok;
  p.derivative_gain = -1.0;
  expectInvalid(p, "derivative_gain");
  p = ok;
  p.feedforward_position_gain = INFINITY;
  expectInvalid(p, "feedforward_position_gain");
  p = ok;
  p.feedforward_velocity_gain = NAN;
  expectInvalid(p, "feedforward_velocity_gain");
  p = ok;
  p.feedforward_acceleration_gain = NAN;
  expectInvalid(p, "feedforward_acceleration_gain");
  p = ok;
  p.anti_windup_time = -1.0;
  expectInvalid(p, "anti_windup_time");
  p = ok;
  p.friction_compensation = -0.5;
  expectInvalid(p, "friction_compensation");
}
