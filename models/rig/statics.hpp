// The rig at rest along its stroke (Rig::statics, Rig::stiffness: effective force, stiffness,
// mass and gas state), its linearised passive response and the calibration of the unknown
// geometry against the technical note.
#pragma once

#include "models/rig/params.hpp"

namespace heavesim {

/// Linearised passive response at mid-stroke (no friction, no AHC): effective mass m, forcing
/// mass m_f, stiffness k; crown-block / platform heave amplitude ratio at angular frequency w,
/// |k - (m - m_f) w^2| / |k - m w^2|, and efficiency 1 - ratio. An elastic string is taken in its
/// quasi-static limit (as the rigid string).
struct RigLinearResponse {
  double stiffness = 0.0, effective_mass = 0.0, forcing_mass = 0.0;  ///< N/m, kg, kg
  double natural_period = 0.0;  ///< s (infinite if k <= 0)
  double ratio = 0.0, efficiency = 0.0;
};
RigLinearResponse linearResponse(const RigParams& p, double wave_period);

/// Calibration of the unknown geometry against the note: finds the piston area and the
/// cylinder offset (the other parameters as in `base`) such that the linearised efficiency at
/// APV factor `factor_efficiency` and period `wave_period` is `efficiency`, and the mid-stroke
/// stiffness vanishes at APV factor `factor_neutral`. Newton iteration on the static analysis of
/// the mechanism (finite-difference Jacobian). Throws std::runtime_error if it does not converge.
struct RigCalibration {
  double piston_area = 0.0, cylinder_offset = 0.0;  ///< m^2, m
  int iterations = 0;
  double efficiency = 0.0, stiffness_neutral = 0.0;  ///< achieved (-, N/m)
};
RigCalibration calibrateGeometry(const RigParams& base, double efficiency = 0.967, double wave_period = 10.0,
                                 double factor_efficiency = 1.0, double factor_neutral = 1.8);

}  // namespace heavesim
