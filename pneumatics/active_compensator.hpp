// Active heave compensator (AHC): a hydraulic cylinder in parallel with the passive compensator,
// between the derrick and the crown block, driven by a controller on the earth-fixed heave of the
// crown block.
//
// Controller (PID with derivative on the measurement, plus feed-forward from the platform motion
// reference unit):
//   e = y_sp - y_c
//   u = Kp e + Ki z - Kd ydot_c + Kff_p y_p + Kff_v ydot_p + Kff_a yddot_p - k_f F_f,   dz/dt = e
// with optional model-based friction compensation: F_f is the controller's estimate of the seal
// friction force along the crown block's stroke (from its friction model and the measured stroke
// rate; + up), k_f its gain (0: off, 1: the model's friction cancelled).
// Smooth force limit:  u_sat = F_max tanh(u / F_max)
// First-order actuator lag (hydraulic cylinder + servo valve):  tau dF/dt = u_sat - F
// Optional back-calculation anti-windup (T_t > 0, Ki > 0): dz/dt = e + (u_sat - u) / (Ki T_t).
// y_c: crown-block heave in the earth frame (m, + up); y_p: platform heave (m, + up); F: force of
// the AHC on the crown block, + up (the reaction acts on the derrick). |F| < F_max at all times
// if it starts there. Both controller states live in the integrator's state vector:
//   states[0] = z, integral of the heave error, m s;  states[1] = F, actuator force, N.
// Switched off (enabled = false): F = 0 and both state derivatives are 0.
#pragma once

#include <array>

namespace heavesim {

inline constexpr int kAhcStates = 2;  ///< z (m s), F (N)

struct AhcParams {
  bool enabled = true;                        ///< false: no force, states frozen
  double force_limit = 2.0e5;                 ///< F_max, N (> 0)
  double actuator_time_constant = 0.05;       ///< tau, first-order lag of the hydraulic actuator, s (> 0)
  double proportional_gain = 0.0;             ///< Kp, N/m
  double integral_gain = 0.0;                 ///< Ki, N/(m s)
  double derivative_gain = 0.0;               ///< Kd, N s/m
  double feedforward_position_gain = 0.0;     ///< Kff_p on platform heave, N/m
  double feedforward_velocity_gain = 0.0;     ///< Kff_v on platform heave rate, N s/m
  double feedforward_acceleration_gain = 0.0; ///< Kff_a on platform heave acceleration, N s^2/m (= kg)
  double anti_windup_time = 0.0;              ///< T_t, back-calculation time constant, s (0 = off)
  double friction_compensation = 0.0;         ///< k_f, gain on the friction estimate F_f, - (>= 0; 0 = off)
};

/// Throws std::invalid_argument naming the field for physically impossible parameters.
void validate(const AhcParams& p);

/// Kp = m w^2, Kd = 2 zeta m w with w = 2 pi f: PD gains that put a free mass m (kg) at natural
/// frequency f (Hz) with damping ratio zeta (ignoring the actuator lag). Returns `base` with them set.
AhcParams withPdTuning(AhcParams base, double mass, double natural_frequency_hz, double damping_ratio);

struct AhcInput {
  double crown_heave = 0.0;                  ///< y_c, crown-block heave in the earth frame, m
  double crown_heave_rate = 0.0;             ///< ydot_c, m/s
  double platform_heave = 0.0;               ///< y_p, from the motion reference unit, m
  double platform_heave_rate = 0.0;          ///< ydot_p, m/s
  double platform_heave_acceleration = 0.0;  ///< yddot_p, m/s^2
  double setpoint = 0.0;                     ///< y_sp, desired crown-block heave, m
  double friction_estimate = 0.0;            ///< F_f, estimated seal friction on the crown block along its stroke, + up, N
};

struct AhcOutput {
  double force = 0.0;      ///< F, force on the crown block, + up, N (= states[1] when enabled)
  double command = 0.0;    ///< u, unsaturated controller output, N
  double saturated_command = 0.0;  ///< u_sat, N
  double error = 0.0;      ///< e = y_sp - y_c, m
  std::array<double, kAhcStates> state_rate{};  ///< dz/dt (m), dF/dt (N/s)
};

/// Pure function of the parameters, the measurements and the states (kAhcStates values).
AhcOutput activeHeaveCompensator(const AhcParams& p, const AhcInput& in, const double* states);

}  // namespace heavesim
