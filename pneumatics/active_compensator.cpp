#include "pneumatics/active_compensator.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "pneumatics/checks.hpp"

namespace heavesim {

using namespace pneumatics_detail;

namespace {
constexpr const char* kModel = "active heave compensator";
void requireFinite(const char* field, double v) {
  if (!std::isfinite(v)) fail(kModel, std::string(field) + " must be finite");
}
}  // namespace

void validate(const AhcParams& p) {
  requirePositive(kModel, "force_limit", p.force_limit, "N");
  requirePositive(kModel, "actuator_time_constant", p.actuator_time_constant, "s");
  requireNonNegative(kModel, "proportional_gain", p.proportional_gain, "N/m");
  requireNonNegative(kModel, "integral_gain", p.integral_gain, "N/(m s)");
  requireNonNegative(kModel, "derivative_gain", p.derivative_gain, "N s/m");
  requireFinite("feedforward_position_gain", p.feedforward_position_gain);
  requireFinite("feedforward_velocity_gain", p.feedforward_velocity_gain);
  requireFinite("feedforward_acceleration_gain", p.feedforward_acceleration_gain);
  requireNonNegative(kModel, "anti_windup_time", p.anti_windup_time, "s");
  requireNonNegative(kModel, "friction_compensation", p.friction_compensation, "");
}

AhcParams withPdTuning(AhcParams base, double mass, double natural_frequency_hz, double damping_ratio) {
  requirePositive(kModel, "tuning mass", mass, "kg");
  requirePositive(kModel, "tuning natural frequency", natural_frequency_hz, "Hz");
  requireNonNegative(kModel, "tuning damping ratio", damping_ratio, "");
  const double w = 2.0 * std::numbers::pi * natural_frequency_hz;
  base.proportional_gain = mass * w * w;
  base.derivative_gain = 2.0 * damping_ratio * mass * w;
  return base;
}

AhcOutput activeHeaveCompensator(const AhcParams& p, const AhcInput& in, const double* states) {
  AhcOutput out;
  out.error = in.setpoint - in.crown_heave;
  if (!p.enabled) return out;
  const double z = states[0];
  const double force = states[1];
  out.command = p.proportional_gain * out.error + p.integral_gain * z - p.derivative_gain * in.crown_heave_rate +
                p.feedforward_position_gain * in.platform_heave + p.feedforward_velocity_gain * in.platform_heave_rate +
                p.feedforward_acceleration_gain * in.platform_heave_acceleration -
                p.friction_compensation * in.friction_estimate;
  out.saturated_command = p.force_limit * std::tanh(out.command / p.force_limit);
  out.force = force;
  double zdot = out.error;
  if (p.anti_windup_time > 0.0 && p.integral_gain > 0.0)
    zdot += (out.saturated_command - out.command) / (p.integral_gain * p.anti_windup_time);
  out.state_rate[0] = zdot;
  out.state_rate[1] = (out.saturated_command - force) / p.actuator_time_constant;
  return out;
}

}  // namespace heavesim
