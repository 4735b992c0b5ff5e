// The seven-body mechanism (Andrews' squeezing mechanism; Schiehlen 1990, Hairer & Wanner II
// sec. VII.7, test set problem `andrews`) assembled from the generic kernel: 7 bodies on revolute
// tree joints, three loop-closure revolute joints at the point F, a point-to-point spring from
// body 3 to the fixed point C and the drive torque on body 1. Planar, no gravity. SI units.
//
// Literature coordinates q = (beta, Theta, gamma, Phi, delta, Omega, epsilon) (rad) ARE the tree
// joint angles, in the kernel order (beta, Theta, gamma, delta, Phi, epsilon, Omega) (a child
// must follow its parent): use toLiterature()/fromLiterature() to convert.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/constrained_system.hpp"

namespace heavesim::seven_body {

using Angles = Eigen::Matrix<double, 7, 1>;

/// The literature's angle names in the literature's order (CSV header order).
extern const std::array<const char*, 7> kAngleNames;
/// kernel coordinate index of literature angle i
extern const std::array<int, 7> kKernelIndex;

Angles toLiterature(const Eigen::VectorXd& q_kernel);
Eigen::VectorXd fromLiterature(const Angles& q);

/// Published consistent initial positions (literature order); velocities are zero.
Angles initialAngles();

/// The mechanism, assembled at the published q(0) (holding beta; the redundant out-of-plane rows
/// of the three closures dropped). `assembly` receives the assembly result if non-null.
std::unique_ptr<ConstrainedMultibody> build(AssemblyResult* assembly = nullptr);

enum class Integrator { Ida, CvodeBdf, CvodeAdams, Rk4 };
const char* integratorName(Integrator m);
/// "ida", "cvode-bdf", "cvode-adams", "rk4"; throws std::invalid_argument naming the choices.
Integrator parseIntegrator(const std::string& s);

struct RunOptions {
  Integrator integrator = Integrator::Ida;
  double rtol = 1e-10;             ///< IDA / CVODE relative tolerance
  double atol = 1e-10;             ///< IDA / CVODE absolute tolerance on angles (rad) and rates (rad/s)
  double multiplier_atol = 1.0;    ///< IDA absolute tolerance on the multipliers (see dae.hpp)
  double ida_initial_step = 1e-9;  ///< s; IDA's own estimate is ~1e-20 s at rtol <= 1e-10, where
                                   ///< the index-2 Newton matrix is too ill-conditioned to converge
  double ida_nonlinear_convergence = 0.1;  ///< IDA corrector coefficient (IDA default 0.33): at
                                           ///< 0.1, ~1.3 more correct digits at rtol 1e-12, fewer steps
  double dt = 1e-5;                ///< RK4 step, s
  double t_end = 0.03;             ///< s
  int intervals = 300;             ///< output intervals (intervals + 1 rows)
  LinearSolver linear_solver = LinearSolver::Dense;  ///< IDA only
  double baumgarte = 1000.0;       ///< ODE path: alpha = beta (1/s)
  bool project = false;            ///< ODE path: coordinate projection at every output time
};

struct RunResult {
  std::vector<double> t;           ///< s
  std::vector<Angles> q;           ///< literature angles at each output time (rad)
  IntegratorStats stats;
  double wall_time_s = 0.0;
  double max_constraint_residual = 0.0;  ///< max |g| over the outputs (m; with projection: before it)
  std::string error;               ///< non-empty when the solver stopped early (results so far kept)
};

/// Integrates from the published consistent initial values over [0, t_end].
RunResult run(const RunOptions& options);

}  // namespace heavesim::seven_body
