// Linear (Airy) waves: regular and irregular (JONSWAP / Pierson-Moskowitz) seas, smooth ramp,
// and the first-order wave excitation force from the database's X(omega, beta).
//
// Convention: a component is eta(x, y, t) = a cos(omega t - k (x cos beta + y sin beta) + phase)
// (beta = direction of propagation from the x axis, rad), i.e. at the origin
// eta = Re(a e^{i(omega t + phase)}), the phase reference of WAMIT's X.
#pragma once

#include <cstdint>
#include <vector>

#include "hydro/database.hpp"
#include "hydro/harmonic_series.hpp"

namespace heavesim {

/// Wave number k (rad/m) solving omega^2 = g k tanh(k h) (Newton, to machine precision);
/// depth <= 0 means infinite depth (k = omega^2 / g). Throws std::invalid_argument for omega <= 0.
double waveNumber(double omega, double depth, double g);

struct WaveComponent {
  double amplitude = 0.0;  ///< m
  double omega = 0.0;      ///< rad/s
  double k = 0.0;          ///< rad/m
  double heading = 0.0;    ///< rad
  double phase = 0.0;      ///< rad
};

struct WaveField {
  std::vector<WaveComponent> components;
  double ramp_time = 0.0;  ///< s; 0 = no ramp
  double depth = 0.0;      ///< m, 0 = infinite
  double g = 9.80665;
  /// > 0: the excitation (and motions) of more than one component are tabulated on [0, table_end]
  /// (hydro/harmonic_series.hpp) instead of summed at every evaluation; 0: summed directly.
  double table_end = 0.0;

  /// Smooth ramp factor: 0 at t <= 0, 1 at t >= ramp_time, (1 - cos(pi t / T)) / 2 between.
  double ramp(double t) const;
  /// Surface elevation (m) at world (x, y), ramp included.
  double elevation(double t, double x, double y) const;
  /// elevation(t[m], x, y) at increasing times t[m] (an output grid): in each block of 64 evenly
  /// spaced samples every component's phasor is rotated from sample to sample by one complex
  /// multiplication instead of a cosine, restarted exactly (std::polar) at each block; a block
  /// that is not evenly spaced (e.g. a last sample clamped to the end) takes the cosines.
  /// Differences from elevation() are rounding-level (no drift across blocks).
  std::vector<double> elevations(const std::vector<double>& t, double x, double y) const;
};

/// One regular wave. amplitude m, period s, heading rad, phase rad. Throws HydroInputError
/// (source "waves") for a non-positive period or a negative amplitude.
WaveField regularWave(double amplitude, double period, double heading, double phase = 0.0, double depth = 0.0,
                      double ramp_time = 0.0, double g = 9.80665);

/// Pierson-Moskowitz (gamma = 1) or JONSWAP spectral density S(omega), m^2 s/rad:
///   S_PM = (5/16) Hs^2 wp^4 omega^-5 exp(-5/4 (wp/omega)^4),  wp = 2 pi / Tp,
///   S_J  = alpha(gamma) S_PM gamma^r, r = exp(-(omega - wp)^2 / (2 sigma^2 wp^2)),
///   sigma = 0.07 (omega <= wp) or 0.09, alpha normalising m0 = Hs^2 / 16 exactly (computed by
///   quadrature when gamma != 1; PM integrates to Hs^2/16 in closed form).
struct Spectrum {
  double Hs = 0.0;     ///< significant wave height, m
  double Tp = 0.0;     ///< peak period, s
  double gamma = 1.0;  ///< peak enhancement (1 = Pierson-Moskowitz, 3.3 = mean JONSWAP)
  double alpha = 1.0;  ///< normalisation (set by makeSpectrum)
  double density(double omega) const;
};
/// Validates (Hs > 0, Tp > 0, 1 <= gamma <= 20; HydroInputError source "waves") and normalises.
Spectrum makeSpectrum(double Hs, double Tp, double gamma);

/// Irregular long-crested sea: n components at omega_min + (k + 1/2) d_omega (plus a seeded
/// random shift of +-d_omega/2 to avoid a repetition period 2 pi / d_omega unless jitter is
/// false), deterministic amplitude sqrt(2 m_k), m_k = the integral of S over the component's bin
/// (Simpson; = S(omega_k) d_omega to first order), so sum a_k^2 / 2 is the spectral integral over
/// [omega_min, omega_max]; phases uniform in [0, 2 pi). Random numbers: std::mt19937_64(seed),
/// u = (draw >> 11) 2^-53, per component first the shift (u - 1/2) d_omega, then the phase
/// 2 pi u (bit-for-bit reproducible on every platform).
WaveField irregularWave(const Spectrum& s, int n, double omega_min, double omega_max, std::uint64_t seed,
                        double heading = 0.0, double depth = 0.0, double ramp_time = 0.0, double g = 9.80665,
                        bool jitter = true);

/// First-order wave excitation for a fixed wave field: X interpolated once per component at
/// construction (bilinear in frequency and heading), so force() does no look-ups and allocates
/// nothing; with WaveField::table_end > 0 and several components, the sum is tabulated
/// (`series`) and force() evaluates no sin/cos at all.
struct WaveExcitation {
  std::vector<Vec6c> aX;       ///< a_k X(omega_k, beta_k) e^{i phase_k}, N (WAMIT order)
  std::vector<double> omega;   ///< rad/s
  double ramp_time = 0.0;
  HarmonicSeries series;       ///< the tabulated sum (empty: summed directly)

  /// Excitation force/moment (WAMIT order, world axes, about the reference point) at t.
  Vec6 force(double t) const;
};
WaveExcitation makeExcitation(const HydroDatabase& db, const WaveField& waves);

}  // namespace heavesim
