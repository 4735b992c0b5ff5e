// Time integration of x' = f(t, x) over one interface: fixed-step RK4 (the reference) and
// SUNDIALS CVODE (Adams for non-stiff, BDF for stiff problems).
//
// The state vector x holds everything dynamic: (q, v) of the multibody system and all extra
// states of force elements (radiation, gas, controller). Right-hand sides must be pure
// functions of (t, x): CVODE evaluates trial points and retries steps.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/ode_system.hpp"
#include "solver/sparse_jacobian.hpp"

namespace heavesim {

/// Ida: SUNDIALS IDA on a DAE form of the system (integrateDae, solver/dae.hpp; daeOptions()
/// maps these options); integrate() rejects it.
enum class Method { RK4, CvodeAdams, CvodeBdf, Ida };

const char* methodName(Method m);
/// Parses "rk4", "cvode-adams", "cvode-bdf", "ida"; throws std::invalid_argument otherwise.
Method parseMethod(const std::string& s);

/// Newton-matrix linear solver of CVODE BDF (and Adams with adams_newton) and IDA: dense LU, or
/// KLU on the system's sparse pattern (needs jacobianPattern()). Auto: KLU for CVODE BDF when the
/// system provides jacobianPattern() and prefersSparseLinearSolver() and the Jacobian is not
/// CVODE's dense difference quotient; dense otherwise (IDA: dense).
enum class LinearSolver { Dense, Klu, Auto };
const char* linearSolverName(LinearSolver s);  ///< "dense", "klu", "auto"

/// Where df/dx comes from. Auto: the analytic Jacobian if the system has one, otherwise our forward
/// differences (colored on jacobianPattern(), every column on a dense pattern if there is none) with
/// an increment floor of 4.7e-11 state units (CVODE's own increment vanishes for states at 0 with
/// a small atol). DenseDifferences: CVODE's internal dense difference quotient (Dense only).
/// Structured: the system's structuredJacobian() (known blocks analytically, the rest by its own
/// differences with the same increments as ColoredDifferences); Auto picks it when the system has
/// one and no analytic Jacobian.
enum class JacobianSource { Auto, Analytic, ColoredDifferences, DenseDifferences, Structured };
const char* jacobianSourceName(JacobianSource s);

struct IntegratorOptions {
  Method method = Method::CvodeBdf;
  double rtol = 1e-8;           ///< relative tolerance (CVODE, IDA)
  double atol = 1e-10;          ///< absolute tolerance (CVODE, IDA), same unit as each component
  /// IDA on a constrained DAE form: absolute tolerance on the multipliers lambda (N, N m) and
  /// mu (m, rad); see DaeOptions::atol_per_component.
  double multiplier_atol = 1.0;
  /// IDA: nonlinear convergence coefficient (DaeOptions::nonlinear_convergence; 0 = IDA's 0.33).
  double ida_nonlinear_convergence = 0.0;
  double dt = 1e-3;             ///< RK4 step, s
  double max_step = 0.0;        ///< CVODE maximum step, s (0 = unlimited)
  long max_steps = 1000000;     ///< CVODE maximum internal steps per output interval
  bool adams_newton = false;    ///< Adams with Newton + dense solver instead of fixed-point
  LinearSolver linear_solver = LinearSolver::Dense;
  JacobianSource jacobian = JacobianSource::Auto;
  int max_order = 0;              ///< CVODE maximum order (0 = CVODE's default: 5 BDF, 12 Adams)
  /// CVODE BDF stability limit detection: lowers the order when BDF 3-5 go unstable on weakly
  /// damped oscillatory modes (eigenvalues near the imaginary axis).
  bool stability_limit_detection = false;
  /// CVODE with a structured Jacobian (OdeSystem::structuredJacobian, JacobianSource::Structured):
  /// at most this many steps between Jacobian evaluations (CVodeSetJacEvalFrequency) and between
  /// Newton-matrix setups (CVodeSetLSetupFrequency); CVODE's own triggers (step-size and order
  /// changes beyond dgmax, convergence failures) still force them earlier. 0 = CVODE's defaults
  /// (51 and 20). The defaults suit a Jacobian whose large blocks are exact and constant (the rig on
  /// the floating platform: 10 Jacobians and 57 setups in the default 600 s run instead of 154 and
  /// 472; bench/README.md). Other Jacobian sources keep CVODE's defaults.
  long structured_jacobian_frequency = 1000;
  long structured_setup_frequency = 200;
  /// RK4: estimate the spectral radius at the initial state by this many power iterations
  /// (2 RHS evaluations each, counted in rhs_evaluations) and report the stable step; 0 = off.
  int rk4_stability_iterations = 0;
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;      ///< including those spent on finite-difference Jacobians
  long jacobian_evaluations = 0;
  long jacobian_rhs_evaluations = 0;  ///< RHS evaluations spent on difference-quotient Jacobians
  long linear_solver_setups = 0;      ///< Newton matrix (re)factorisations
  long linear_solves = 0;             ///< = Newton iterations (direct solvers: one solve each)
  long jacobian_groups = 0;           ///< colored differences: column groups (RHS per Jacobian); structured: RHS per Jacobian
  double spectral_radius = 0.0;       ///< RK4: estimate of max |lambda(df/dx)| at x0, 1/s (0 = not estimated)
  double rk4_stable_step = 0.0;       ///< RK4: kRk4StabilityRadius / spectral_radius, s (0 = not estimated)
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  double last_step = 0.0;        ///< s
};

/// Raised when integration cannot continue: carries the time reached, the state component
/// the solver blames (if any) and the solver's reason. Outputs before `t` were delivered.
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(double t, std::string component, std::string reason);
  double t;
  std::string component;
  std::string reason;
  IntegratorStats stats;  ///< counters up to the failure
};

/// Called at each requested output time with the state there.
using Observer = std::function<void(double t, const Eigen::VectorXd& x)>;

/// Integrates from x0 at times[0] and calls `observe` at every entry of `times` (strictly
/// increasing, times[0] included). Throws IntegrationError on failure (after delivering the
/// outputs reached) and std::invalid_argument on bad options.
IntegratorStats integrate(OdeSystem& system, const Eigen::VectorXd& x0, const std::vector<double>& times,
                          const IntegratorOptions& options, const Observer& observe);

/// Called at each requested time with the state and its time derivative there: CVODE's
/// interpolant and its derivative (CVodeGetDky, k = 1; between internal steps, accurate to the
/// integrator's tolerance), RK4 f(t, x) (reused as the next step's first stage). Lets an observer
/// evaluate accelerations without another right-hand-side evaluation.
using DerivativeObserver = std::function<void(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot)>;

/// As integrate() above; `observe` also receives x'(t). The integrator's steps are the same.
IntegratorStats integrate(OdeSystem& system, const Eigen::VectorXd& x0, const std::vector<double>& times,
                          const IntegratorOptions& options, const DerivativeObserver& observe);

/// Equally spaced output times t0, t0 + dt_out, ..., t1 (t1 included).
std::vector<double> outputTimes(double t0, double t1, double dt_out);

}  // namespace heavesim
