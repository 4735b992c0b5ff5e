// Radiation force of the Cummins equation, two implementations:
//  * state space (the product): the fitted kernels as real block-diagonal state-space systems
//    whose states live in the integrator's state vector (no history, no allocation);
//  * direct convolution (the reference): -int_0^T K(tau) v(t - tau) d tau over a recorded
//    velocity history.
// Both return the memory part only, F = -int K v; the -A_inf a part belongs in the body's
// spatial inertia. Vectors are WAMIT-ordered (surge..yaw), world axes, about the reference point.
#pragma once

#include <functional>
#include <vector>

#include "hydro/retardation.hpp"

namespace heavesim {

/// One 1x1 (real pole) or 2x2 (complex pair) block: xdot = A x + b v_in, F_out -= c x.
struct RadiationBlock {
  int out = 0, in = 0;  ///< 0-based DOFs
  int offset = 0;       ///< first state index
  int dim = 1;          ///< 1 or 2
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  Eigen::RowVector2d c = Eigen::RowVector2d::Zero();
};

struct RadiationStateSpace {
  int nstates = 0;
  std::vector<RadiationBlock> blocks;
};

/// Realises every fitted pair (poles with Im < 0 are the conjugates of listed pairs).
RadiationStateSpace makeRadiationStateSpace(const RadiationFit& fit);

/// xdot_rad = A x_rad + B v_platform, F_out = -C x_rad. x_rad and xdot_rad have
/// model.nstates entries. Allocates nothing.
inline void radiationStateDerivative(const RadiationStateSpace& model, const double* x_rad, const Vec6& v_platform,
                                     double* xdot_rad, Vec6& F_out) {
  F_out.setZero();
  for (const RadiationBlock& b : model.blocks) {
    const double* x = x_rad + b.offset;
    double* xd = xdot_rad + b.offset;
    const double u = v_platform(b.in);
    if (b.dim == 1) {
      xd[0] = b.A(0, 0) * x[0] + b.b(0) * u;
      F_out(b.out) -= b.c(0) * x[0];
    } else {
      xd[0] = b.A(0, 0) * x[0] + b.A(0, 1) * x[1] + b.b(0) * u;
      xd[1] = b.A(1, 0) * x[0] + b.A(1, 1) * x[1] + b.b(1) * u;
      F_out(b.out) -= b.c(0) * x[0] + b.c(1) * x[1];
    }
  }
}

/// Periodic steady state of the radiation states for the platform velocity Re(v_hat e^{i w t})
/// at time t: x = Re((i w - A)^-1 b v_hat e^{i w t}) per block (exact for the state space).
void radiationSteadyState(const RadiationStateSpace& model, double w, const Vec6c& v_hat, double t, double* x_rad);

/// Sampled kernels for the convolution reference: K[p][k] = K_p(k dt), pair p maps input
/// velocity in[p] to force out[p].
struct RadiationKernels {
  double dt = 0.05;
  std::vector<int> out, in;
  std::vector<std::vector<double>> K;
};
RadiationKernels kernelsFromFit(const RadiationFit& fit);

/// Direct-convolution radiation force over a memory of (n - 1) dt (n = kernel samples).
///
/// History handling (why CVODE trial steps and retries cannot corrupt it): the history holds
/// velocities at uniformly spaced ACCEPTED times t_last, t_last - dt, ... and is written only
/// by record(), which the driver calls from the integrator's output observer (each output is
/// an accepted, interpolated solution point; outputs must be spaced exactly dt). force() is a
/// pure function of (t, v_now) and the history: the segment from t_last to the trial time t
/// uses the trial velocity v_now (trapezoid), so any number of trial evaluations and retries
/// leave the history untouched. Keep the integrator's maximum step <= dt so that segment stays
/// short.
class ConvolutionRadiation {
 public:
  explicit ConvolutionRadiation(RadiationKernels kernels);
  /// Fills the history at t0, t0 - dt, ... from `past(t)` (e.g. zero, or a periodic steady state).
  void reset(double t0, const std::function<Vec6(double)>& past);
  /// Appends the accepted velocity at t (must be t_last + dt within 1e-9 dt; throws std::logic_error).
  void record(double t, const Vec6& v);
  /// -int_0^T K(tau) v(t - tau) d tau for t >= t_last (throws std::logic_error for t < t_last).
  Vec6 force(double t, const Vec6& v_now) const;
  double lastTime() const { return t_last_; }
  double dt() const { return k_.dt; }
  int memorySamples() const { return n_; }

 private:
  RadiationKernels k_;
  int n_ = 0;                            // history samples
  std::vector<std::vector<double>> h_;   // per DOF, 2n mirrored ring buffer (contiguous windows)
  int head_ = 0;                         // index of the newest sample (window h_[d][head_ .. head_ + n))
  double t_last_ = 0.0;
};

}  // namespace heavesim
