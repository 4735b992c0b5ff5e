// Seal friction of a hydro-pneumatic cylinder: Coulomb + static (Stribeck) + viscous, smoothed so
// that the right-hand side is smooth (C-infinity) in the sliding velocity.
//
//   F(v) = -[ F_C tanh(v / v_eps) + (F_S - F_C) g(v / v_s) + c v ],
//   g(x) = x / (x^2 / 4 + 3/4)^2     (Brown & McPhee 2016; odd, peak g(1) = 1 at x = 1, g -> 0 far away)
// v is the sliding velocity of the rod relative to the tube (+ = extending), F the friction
// force on the rod along +extension. Sign convention: F v <= 0 for every v (friction only
// dissipates), F(-v) = -F(v), F(0) = 0. The peak |F| ~ F_S is reached at |v| ~ v_s; for
// |v| >> v_s, F -> -(F_C sign(v) + c v).
// Pure function of the velocity; no sticking state (the smoothing width v_eps replaces stiction).
#pragma once

namespace heavesim {

/// Scenario-level description; the default values are the public (A) values of heave_rig.md.
struct SealFrictionSpec {
  double coulomb_fraction = 0.02;     ///< Coulomb force / static load carried by this cylinder, -
  double static_ratio = 1.5;          ///< static (breakaway) force / Coulomb force F_S / F_C, - (>= 1)
  double stribeck_velocity = 0.01;    ///< v_s, velocity of the friction peak, m/s
  double viscous_coefficient = 2.0e4; ///< c, viscous friction coefficient, N s/m
  double smoothing_velocity = 0.0025; ///< v_eps, width of the Coulomb tanh, m/s (default v_s / 4)
};

/// Constant parameters of the friction law.
struct SealFrictionParams {
  double coulomb_force = 0.0;         ///< F_C, N (>= 0)
  double static_force = 0.0;          ///< F_S, N (>= F_C)
  double stribeck_velocity = 0.01;    ///< v_s, m/s (> 0)
  double viscous_coefficient = 2.0e4; ///< c, N s/m (>= 0)
  double smoothing_velocity = 0.0025; ///< v_eps, m/s (> 0)
};

/// Throws std::invalid_argument naming the field for physically impossible parameters.
void validate(const SealFrictionSpec& s);
void validate(const SealFrictionParams& p);

/// Friction parameters of a cylinder carrying static_load (N, >= 0): F_C = coulomb_fraction *
/// static_load, F_S = static_ratio * F_C. Validates.
SealFrictionParams makeSealFriction(const SealFrictionSpec& spec, double static_load);

/// Friction force on the rod along +extension at sliding velocity v (m/s), N. F v <= 0.
double sealFriction(const SealFrictionParams& p, double v);

/// Power dissipated, -F(v) v >= 0, W.
double sealFrictionDissipation(const SealFrictionParams& p, double v);

}  // namespace heavesim
