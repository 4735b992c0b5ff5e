// Implicit DAE systems F(t, y, y') = 0 integrated with SUNDIALS IDA (variable-order BDF).
//
// Algebraic components (id = 0) can be excluded from the local error test (suppressed
// algebraic error, the usual treatment of index-2 multipliers). The Newton matrix
// dF/dy + c_j dF/dy' is formed by finite differences: IDA's own difference quotients with the
// dense solver, Curtis-Powell-Reid colored differences (one residual per group of structurally orthogonal
// columns) into the system's structural pattern with KLU.
// Consistent initial values come from the caller (or IDACalcIC for the algebraic part).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "solver/integrator.hpp"

namespace heavesim {

class DaeSystem {
 public:
  virtual ~DaeSystem() = default;
  virtual int size() const = 0;
  /// res = F(t, y, yp). Must not allocate. May throw: the driver catches inside the SUNDIALS
  /// callback, stops and rethrows as IntegrationError.
  virtual void residual(double t, const double* y, const double* yp, double* res) = 0;
  /// id[k] = 1 for a differential component, 0 for an algebraic one. Default: all differential.
  virtual void differentialIds(double* id) const;
  /// Structural nonzeros (row, col) of dF/dy + c dF/dy' for the sparse (KLU) solver.
  /// Default: dense.
  virtual std::vector<std::pair<int, int>> jacobianPattern() const;
  /// Name of component k for failure reports.
  virtual std::string componentName(int k) const { return "y[" + std::to_string(k) + "]"; }
};

struct DaeOptions {
  double rtol = 1e-8;
  double atol = 1e-10;
  /// Per-component absolute tolerances (same units as y); empty = `atol` for all. Index-2
  /// algebraic variables (multipliers) usually need looser ones: they are excluded from the
  /// error test, but IDA's Newton convergence test still weighs them, and their Newton
  /// increments carry round-off amplified by 1/h^2.
  std::vector<double> atol_per_component;
  double max_step = 0.0;        ///< s, 0 = unlimited
  double initial_step = 0.0;    ///< s, 0 = IDA's estimate (tiny at tight tolerances; index-2
                                ///< Newton matrices are ill-conditioned ~ 1/h^2 there)
  long max_steps = 500000;      ///< per output interval
  LinearSolver linear_solver = LinearSolver::Dense;
  double nonlinear_convergence = 0.0;  ///< IDASetNonlinConvCoef (0 = IDA's 0.33): smaller values
                                       ///< solve each step's corrector more tightly
  bool suppress_algebraic_error = true;  ///< IDASetSuppressAlg (needs differentialIds)
  bool compute_initial_algebraic = false;  ///< IDACalcIC(IDA_YA_YDP_INIT) before the first step
};

/// DaeOptions from an ODE run's options (method Ida): rtol, atol, max_step, max_steps,
/// linear_solver, nonlinear_convergence; atol_per_component stays empty (the DAE form knows its multipliers).
DaeOptions daeOptions(const IntegratorOptions& options);

/// Called at every output time with (t, y, y').
using DaeObserver = std::function<void(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp)>;

/// Integrates from (y0, yp0) at times[0] through every entry of `times` (strictly increasing)
/// and calls `observe` there (times[0] included). Statistics: steps, residual evaluations
/// (all of them, including those spent on difference-quotient Jacobians), Jacobian
/// evaluations, linear-solver setups, error-test and nonlinear-solver failures.
/// Throws IntegrationError (time, component, reason; outputs so far already delivered, stats
/// attached) and std::invalid_argument for bad input.
IntegratorStats integrateDae(DaeSystem& system, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0,
                             const std::vector<double>& times, const DaeOptions& options,
                             const DaeObserver& observe);

}  // namespace heavesim
