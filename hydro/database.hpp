// Frequency-domain hydrodynamic database of one floating body (dimensional, SI).
//
// DOF ordering follows WAMIT (and the whole of hydro/): 0..5 = surge, sway, heave, roll, pitch,
// yaw, LINEAR FIRST, about the body reference point (the WAMIT origin: on the still-water
// plane, z up), world axes. The multibody kernel orders spatial vectors angular first; use
// wamitToSpatial()/spatialToWamit() at that boundary.
#pragma once

#include <complex>
#include <vector>

#include "solver/spatial.hpp"

namespace heavesim {

using Complex = std::complex<double>;
using Vec6c = Eigen::Matrix<Complex, 6, 1>;
using Mat6c = Eigen::Matrix<Complex, 6, 6>;

struct HydroDatabase {
  double rho = 1025.0;   ///< water density, kg/m^3
  double g = 9.80665;    ///< gravity, m/s^2
  double depth = 0.0;    ///< water depth, m (0 = infinite)

  std::vector<double> omega;  ///< rad/s, strictly increasing, > 0
  std::vector<Mat6> A;        ///< added mass at omega[k]: kg, kg m, kg m^2
  std::vector<Mat6> B;        ///< radiation damping at omega[k]: N s/m, N s, N m s
  Mat6 A0 = Mat6::Zero();     ///< zero-frequency added mass (WAMIT PER = -1)
  Mat6 A_inf = Mat6::Zero();  ///< infinite-frequency added mass (WAMIT PER = 0)
  bool has_A0 = false;
  bool has_A_inf = false;

  /// Hydrostatic restoring from buoyancy and waterplane only (.hst with the CG at the origin):
  /// N/m, N, N m. Gravity terms are added by gravityRestoring() from the mass properties.
  Mat6 C_buoyancy = Mat6::Zero();

  std::vector<double> heading;  ///< wave headings, rad, strictly increasing
  /// Excitation per unit wave amplitude (N/m, N m/m): X[k * heading.size() + b] for omega[k],
  /// heading[b]; force = Re(a X e^{i(omega t + phase)}) for the wave eta(0,0,t) = a cos(omega t + phase).
  std::vector<Vec6c> X;

  int nfreq() const { return static_cast<int>(omega.size()); }

  /// Linear interpolation in omega. Below omega[0]: towards A0 (if present) at omega = 0,
  /// B towards 0. Above the last frequency: held at the last sample.
  Mat6 addedMass(double w) const;
  Mat6 damping(double w) const;
  /// Bilinear interpolation (real and imaginary parts) in omega and heading (heading wrapped
  /// into the tabulated range when it covers 360 deg); omega clamped to the table.
  Vec6c excitation(double w, double beta) const;

  /// Throws std::logic_error unless sizes are consistent and omega, heading increasing.
  void check() const;
};

/// Gravity terms of the hydrostatic-plus-gravitational restoring matrix (WAMIT's convention)
/// for a body of mass m (kg) with centre of mass r_G (m, body reference frame):
/// C44 = C55 = -m g z_G, C46 = m g x_G, C56 = m g y_G. Add to HydroDatabase::C_buoyancy.
Mat6 gravityRestoring(double mass, const Vec3& r_G, double g);

/// Permutation between WAMIT ordering [linear; angular] and spatial ordering [angular; linear].
inline Vec6 wamitToSpatial(const Vec6& w) {
  Vec6 s;
  s << w.tail<3>(), w.head<3>();
  return s;
}
inline Vec6 spatialToWamit(const Vec6& s) {
  Vec6 w;
  w << s.tail<3>(), s.head<3>();
  return w;
}
/// A 6x6 matrix in WAMIT ordering re-ordered to spatial ordering (P M P^T).
Mat6 wamitToSpatial(const Mat6& m);

}  // namespace heavesim
