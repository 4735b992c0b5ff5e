// Cummins radiation: retardation kernels K_ij(t) from the damping B_ij(omega), the Ogilvie
// consistency check, and the state-space identification of every significant K_ij.
// See hydro/README.md for the method and its justification.
#pragma once

#include <vector>

#include "hydro/database.hpp"

namespace heavesim {

/// High-frequency tail of B beyond the last tabulated frequency omega_N.
struct KernelOptions {
  double dt = 0.05;          ///< kernel sample spacing, s
  double t_max = 60.0;       ///< kernel length (memory), s; must stay below pi / d_omega
  double tail_power = 3.0;   ///< B(omega) = B(omega_N) (omega_N / omega)^p above omega_N; 0 = truncate
  double tail_extent = 100.0; ///< the tail is integrated up to tail_extent * omega_N
};

/// K(t_k), t_k = k dt, k = 0..n-1, of K(t) = (2/pi) int_0^inf B(w) cos(w t) dw, with B piecewise
/// linear through (0, 0) and the samples (integrated exactly per segment, so the finite grid
/// does not alias below t = pi / d_omega), plus the tail. tail_fraction (optional) receives
/// the share of K(0) contributed by the tail.
std::vector<double> retardationKernel(const std::vector<double>& omega, const std::vector<double>& B, double dt,
                                      int n, const KernelOptions& opt, double* tail_fraction = nullptr);

/// Ogilvie: A(w) = A_inf - (1/w) int_0^T K(t) sin(w t) dt with K piecewise linear on its grid.
std::vector<double> ogilvieAddedMass(const std::vector<double>& K, double dt, double A_inf,
                                     const std::vector<double>& omega);

/// Coefficient of determination 1 - sum (fit - data)^2 / sum (data - mean)^2.
double rSquared(const std::vector<double>& data, const std::vector<double>& fit);

struct PairFitOptions {
  double r2_threshold = 0.995;  ///< both R^2 of B(omega) and of A(omega) must reach this
  int min_order = 2;
  int max_order = 20;
  int iterations = 30;         ///< vector-fitting pole relocations per order
  double weight_floor = 0.0;   ///< > 0: sample weight 1 / max(|K|, floor max|K|) (relative fit)
  /// Least-squares weight band_weight on samples in [band_lo, band_hi] (rad/s): the wave band
  /// (periods 5.2 .. 31 s) where the platform responds and RAO accuracy matters.
  double band_lo = 0.2, band_hi = 1.2;
  double band_weight = 5.0;
  double passivity_grid_max = 3.0;  ///< diagonal passivity enforced on (0, this * omega_max]
};

/// Strictly proper rational fit K(s) = sum_n r_n / (s - p_n) of one kernel, realised as a real
/// block-diagonal state space (1x1 blocks for real poles, 2x2 [[a, b], [-b, a]] for pairs).
struct PairFit {
  int i = 0, j = 0;                ///< 0-based DOF indices (output force i, input velocity j)
  int order = 0;
  std::vector<Complex> poles;      ///< one per state; conjugate pairs both listed
  std::vector<Complex> residues;   ///< matching poles
  double r2_damping = 0.0, r2_added_mass = 0.0, r2_kernel = 0.0;
  bool met_threshold = false;      ///< false: no order up to max_order reached the threshold
  bool passive = false;            ///< Re K_ii(jw) >= 0 (diagonal) or 2x2 block PSD (off-diagonal)
  double min_real_part = 0.0;      ///< min over w of Re K_fit(jw) (diagonal pairs), N s/m etc.
  Complex response(double w) const;  ///< K_fit(j w)
  double impulse(double t) const;    ///< K_fit(t)
};

/// Fits one kernel K(jw) = B(w) + j w (A(w) - A_inf) from its samples (omega > 0, increasing).
/// Order is the smallest even number of poles meeting the threshold. K_t (sampled at dt) is the
/// kernel for the R^2 of K(t).
PairFit fitKernel(int i, int j, const std::vector<double>& omega, const std::vector<double>& A,
                  const std::vector<double>& B, double A_inf, const std::vector<double>& K_t, double dt,
                  const PairFitOptions& opt);

struct RadiationFit {
  std::vector<PairFit> pairs;
  std::vector<std::vector<double>> kernels;  ///< K(t) per pair (same order), sampled at kernel.dt
  std::vector<double> ogilvie_error;         ///< per pair: max |A_ogilvie - A| / (max A - min A)
  std::vector<double> tail_fraction;         ///< per pair: tail share of K(0)
  KernelOptions kernel;
  bool passive = false;       ///< sym(Re K_fit(jw)) (6x6) positive semi-definite on the check grid
  double min_eigenvalue = 0;  ///< its smallest eigenvalue over the grid (relative to max |B|)
};

/// Pairs (i, j) with max_w |B_ij| >= significance * sqrt(max |B_ii| max |B_jj|); diagonal
/// pairs always.
std::vector<std::pair<int, int>> significantPairs(const HydroDatabase& db, double significance);

RadiationFit fitRadiation(const HydroDatabase& db, const KernelOptions& kopt = {}, const PairFitOptions& fopt = {},
                          double significance = 0.01);

}  // namespace heavesim
