#include "solver/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <cvode/cvode_ls.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "solver/sundials_util.hpp"

namespace heavesim {

const char* methodName(Method m) {
  switch (m) {
    case Method::RK4: return "rk4";
    case Method::CvodeAdams: return "cvode-adams";
    case Method::CvodeBdf: return "cvode-bdf";
    case Method::Ida: return "ida";
  }
  return "?";
}

Method parseMethod(const std::string& s) {
  if (s == "rk4") return Method::RK4;
  if (s == "cvode-adams") return Method::CvodeAdams;
  if (s == "cvode-bdf") return Method::CvodeBdf;
  if (s == "ida") return Method::Ida;
  throw std::invalid_argument("unknown integrator '" + s + "' (expected rk4, cvode-adams, cvode-bdf or ida)");
}

const char* linearSolverName(LinearSolver s) {
  switch (s) {
    case LinearSolver::Dense: return "dense";
    case LinearSolver::Klu: return "klu";
    case LinearSolver::Auto: return "auto";
  }
  return "?";
}

const char* jacobianSourceName(JacobianSource s) {
  switch (s) {
    case JacobianSource::Auto: return "auto";
    case JacobianSource::Analytic: return "analytic";
    case JacobianSource::ColoredDifferences: return "colored-differences";
    case JacobianSource::DenseDifferences: return "dense-differences";
    case JacobianSource::Structured: return "structured";
  }
  return "?";
}

IntegrationError::IntegrationError(double t_, std::string component_, std::string reason_)
    : std::runtime_error("integration failed at t = " + std::to_string(t_) + " s" +
                         (component_.empty() ? "" : " (component " + component_ + ")") + ": " + reason_),
      t(t_),
      component(std::move(component_)),
      reason(std::move(reason_)) {}

std::vector<double> outputTimes(double t0, double t1, double dt_out) {
  if (!(dt_out > 0.0) || !(t1 >= t0)) throw std::invalid_argument("outputTimes: need dt_out > 0 and t1 >= t0");
  const long n = std::lround(std::ceil((t1 - t0) / dt_out - 1e-9));
  std::vector<double> t(static_cast<size_t>(n) + 1);
  for (long k = 0; k <= n; ++k) t[static_cast<size_t>(k)] = std::min(t0 + static_cast<double>(k) * dt_out, t1);
  t.back() = t1;
  return t;
}

namespace {

void checkTimes(const std::vector<double>& times, int n, const Eigen::VectorXd& x0) {
  if (times.empty()) throw std::invalid_argument("integrate: no output times");
  for (size_t k = 1; k < times.size(); ++k)
    if (!(times[k] > times[k - 1])) throw std::invalid_argument("integrate: output times must increase strictly");
  if (x0.size() != n) throw std::invalid_argument("integrate: initial state has the wrong size");
}

int firstNonFinite(const double* x, int n) {
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(x[k])) return k;
  return -1;
}

/// One of the two observers is set; with the derivative observer x'(t) is delivered too.
struct Observers {
  const Observer* plain = nullptr;
  const DerivativeObserver* derivative = nullptr;
};

/// f(t, x) for an observer, a failure reported like the integrator's own.
void observerRhs(OdeSystem& sys, double t, const Eigen::VectorXd& x, Eigen::VectorXd& f, const IntegratorStats& st) {
  try {
    sys.rhs(t, x.data(), f.data());
  } catch (const std::exception& e) {
    IntegrationError err(t, "", std::string("right-hand side failed: ") + e.what());
    err.stats = st;
    throw err;
  }
}

IntegratorStats integrateRk4(OdeSystem& sys, const Eigen::VectorXd& x0, const std::vector<double>& times,
                             const IntegratorOptions& opt, const Observers& obs) {
  if (!(opt.dt > 0.0)) throw std::invalid_argument("RK4 step dt must be > 0 s");
  const int n = sys.size();
  if (opt.rk4_stability_iterations < 0) throw std::invalid_argument("rk4_stability_iterations must be >= 0");
  Eigen::VectorXd x = x0, k1(n), k2(n), k3(n), k4(n), tmp(n);
  IntegratorStats st;
  if (opt.rk4_stability_iterations > 0) {
    try {
      st.spectral_radius = estimateSpectralRadius(sys, times[0], x0, opt.rk4_stability_iterations);
    } catch (const std::exception& e) {
      IntegrationError err(times[0], "", std::string("right-hand side failed: ") + e.what());
      throw err;
    }
    st.rhs_evaluations += 2L * opt.rk4_stability_iterations + 1;
    if (st.spectral_radius > 0.0) st.rk4_stable_step = kRk4StabilityRadius / st.spectral_radius;
  }
  bool have_k1 = false;  // k1 = f(t, x) at the current point, computed for the derivative observer
  auto deliver = [&](double t) {
    if (obs.plain) return (*obs.plain)(t, x);
    observerRhs(sys, t, x, k1, st);
    st.rhs_evaluations += 1;
    have_k1 = true;
    (*obs.derivative)(t, x, k1);
  };
  deliver(times[0]);
  for (size_t m = 1; m < times.size(); ++m) {
    const double ta = times[m - 1], tb = times[m];
    const long steps = std::max(1L, std::lround(std::ceil((tb - ta) / opt.dt - 1e-9)));
    const double h = (tb - ta) / static_cast<double>(steps);
    for (long s = 0; s < steps; ++s) {
      const double t = ta + static_cast<double>(s) * h;
      double t_eval = t;  // time of the evaluation under way, for failure reports
      try {
        if (!have_k1) sys.rhs(t, x.data(), k1.data());
        tmp = x + 0.5 * h * k1;
        sys.rhs(t_eval = t + 0.5 * h, tmp.data(), k2.data());
        tmp = x + 0.5 * h * k2;
        sys.rhs(t_eval, tmp.data(), k3.data());
        tmp = x + h * k3;
        sys.rhs(t_eval = t + h, tmp.data(), k4.data());
      } catch (const std::exception& e) {
        IntegrationError err(t_eval, "", std::string("right-hand side failed: ") + e.what());
        err.stats = st;
        throw err;
      }
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      st.steps += 1;
      st.rhs_evaluations += have_k1 ? 3 : 4;
      have_k1 = false;
      st.last_step = h;
      const int bad = firstNonFinite(x.data(), n);
      if (bad >= 0) {
        IntegrationError err(t + h, sys.componentName(bad),
                             "state became non-finite (RK4 step " + std::to_string(h) +
                                 " s beyond its stability limit?)");
        err.stats = st;
        throw err;
      }
    }
    deliver(tb);
  }
  return st;
}

struct CvodeUser {
  OdeSystem* sys = nullptr;
  int n = 0;
  std::exception_ptr error;
  double error_t = 0.0;  ///< time of the evaluation that threw
  const char* error_where = "right-hand side";
  std::string last_message;
  // user-supplied Jacobian (analytic or colored differences), preallocated
  void* mem = nullptr;
  bool analytic = false;
  bool structured = false;  ///< OdeSystem::structuredJacobian
  long structured_rhs = 0;  ///< RHS evaluations of its last call
  bool sparse = false;
  const CscPattern* pattern = nullptr;
  std::unique_ptr<ColoredDifferences> colored;
  Eigen::VectorXd values;       ///< system-order analytic values
  Eigen::VectorXd csc_values;   ///< CSC-order values (dense target)
  Eigen::VectorXd increments;
  Eigen::VectorXd typical;  ///< OdeSystem::typicalMagnitude per component (0: none)
  N_Vector ewt = nullptr;
  long fd_rhs = 0;
};

int cvodeRhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* u = static_cast<CvodeUser*>(user);
  if (u->error) return -1;  // already failed: never call the system again
  try {
    u->sys->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    u->error = std::current_exception();
    u->error_t = t;
    return -1;  // unrecoverable: CVODE stops, we rethrow
  }
  // a non-finite derivative is recoverable: CVODE retries with a smaller step
  return firstNonFinite(N_VGetArrayPointer(ydot), u->n) >= 0 ? 1 : 0;
}

// df/dx into CVODE's matrix (sparse CSC with the structural pattern, or dense) from the
// analytic Jacobian or colored forward differences. CVODE forms I - gamma J itself.
int cvodeJac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
  auto* u = static_cast<CvodeUser*>(user);
  if (u->error) return -1;
  try {
    const CscPattern& p = *u->pattern;
    const double* x = N_VGetArrayPointer(y);
    const double* f = N_VGetArrayPointer(fy);
    double* out = u->sparse ? SUNSparseMatrix_Data(J) : u->csc_values.data();
    if (u->analytic) {
      u->sys->jacobian(t, x, f, u->values.data());
      std::fill(out, out + p.nnz(), 0.0);
      for (size_t k = 0; k < p.position.size(); ++k) out[p.position[k]] += u->values[static_cast<Eigen::Index>(k)];
    } else {
      // increments as CVODE's own difference quotient, with a floor (differenceIncrements)
      sunrealtype h = 0.0;
      if (CVodeGetCurrentStep(u->mem, &h) != CV_SUCCESS) return -1;
      if (CVodeGetErrWeights(u->mem, u->ewt) != CV_SUCCESS) return -1;
      differenceIncrements(u->n, x, f, N_VGetArrayPointer(u->ewt), h, u->increments.data());
      // and at sqrt(eps) times the component's typical magnitude, where the system gives one
      // (the rig on the floating hull: accelerations from a KKT system of condition ~1e14)
      const double srur = std::sqrt(std::numeric_limits<double>::epsilon());
      for (int k = 0; k < u->n; ++k) u->increments[k] = std::max(u->increments[k], srur * u->typical[k]);
      if (u->structured) {
        u->structured_rhs = u->sys->structuredJacobian(t, x, f, u->increments.data(), out);
        u->fd_rhs += u->structured_rhs;
      } else {
        u->fd_rhs += u->colored->evaluate(*u->sys, t, x, f, u->increments.data(), out);
      }
    }
    if (u->sparse) {
      sunindextype* colptr = SUNSparseMatrix_IndexPointers(J);
      sunindextype* rowind = SUNSparseMatrix_IndexValues(J);
      for (int j = 0; j <= u->n; ++j) colptr[j] = p.colptr[static_cast<size_t>(j)];
      for (int k = 0; k < p.nnz(); ++k) rowind[k] = p.rowind[static_cast<size_t>(k)];
    } else {
      if (SUNMatZero(J) != 0) return -1;
      for (int j = 0; j < u->n; ++j) {
        double* col = SUNDenseMatrix_Column(J, j);
        for (int k = p.colptr[static_cast<size_t>(j)]; k < p.colptr[static_cast<size_t>(j) + 1]; ++k)
          col[p.rowind[static_cast<size_t>(k)]] = out[k];
      }
    }
    for (int k = 0; k < p.nnz(); ++k)
      if (!std::isfinite(out[k])) return 1;  // recoverable: CVODE retries with a smaller step
  } catch (...) {
    u->error = std::current_exception();
    u->error_t = t;
    u->error_where = "Jacobian";
    return -1;
  }
  return 0;
}

void cvodeErrHandler(int, const char* module, const char* function, char* msg, void* user) {
  auto* u = static_cast<CvodeUser*>(user);
  u->last_message = std::string(module ? module : "") + "/" + (function ? function : "") + ": " + (msg ? msg : "");
}

IntegratorStats integrateCvode(OdeSystem& sys, const Eigen::VectorXd& x0, const std::vector<double>& times,
                               const IntegratorOptions& opt, const Observers& obs) {
  if (!(opt.rtol > 0.0) || !(opt.atol > 0.0)) throw std::invalid_argument("CVODE needs rtol > 0 and atol > 0");
  const int n = sys.size();
  const bool bdf = opt.method == Method::CvodeBdf;
  const bool newton = bdf || opt.adams_newton;
  // Jacobian source and pattern
  JacobianSource jsrc = opt.jacobian;
  // Auto without an analytic Jacobian: our difference quotient (colored on the system's pattern,
  // every column on a dense one) rather than CVODE's, for its increment floor (see cvodeJac)
  // (or the system's structured Jacobian, where it has one)
  if (jsrc == JacobianSource::Auto)
    jsrc = sys.hasJacobian()             ? JacobianSource::Analytic
           : sys.hasStructuredJacobian() ? JacobianSource::Structured
                                         : JacobianSource::ColoredDifferences;
  // Auto: KLU where the system asks for it (and it factors the same matrix: not CVODE's dense quotient)
  const bool klu = opt.linear_solver == LinearSolver::Klu ||
                   (opt.linear_solver == LinearSolver::Auto && bdf && jsrc != JacobianSource::DenseDifferences &&
                    sys.prefersSparseLinearSolver() && !sys.jacobianPattern().empty());
  if (jsrc == JacobianSource::Analytic && !sys.hasJacobian())
    throw std::invalid_argument("analytic Jacobian requested but the system has none");
  if (jsrc == JacobianSource::Structured && !sys.hasStructuredJacobian())
    throw std::invalid_argument("structured Jacobian requested but the system has none");
  if (klu && jsrc == JacobianSource::DenseDifferences)
    throw std::invalid_argument("KLU needs an analytic Jacobian or colored differences, not dense differences");
  CscPattern pattern;
  if (newton && jsrc != JacobianSource::DenseDifferences) {
    JacobianPattern jp = sys.jacobianPattern();
    if (jp.empty()) {
      if (klu || opt.jacobian != JacobianSource::Auto || jsrc == JacobianSource::Structured)
        throw std::invalid_argument(std::string(klu ? "CVODE with KLU" : "a sparse Jacobian") +
                                    " needs a system that provides jacobianPattern()");
      for (int c = 0; c < n; ++c)  // dense: every column its own group
        for (int r = 0; r < n; ++r) jp.add(r, c);
    }
    pattern = compressPattern(n, jp);
  }
  sundials::Context ctx;
  sundials::Vector y(n, ctx.get()), ewt(n, ctx.get());
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y.get()), n) = x0;
  // CVODE's own vector work (Nordsieck prediction and update, norms, interpolated outputs) with
  // the machine's vector instructions; its work vectors are cloned from y and inherit the ops
  sundials::useFastSerialOps(y.get());
  sundials::useFastSerialOps(ewt.get());
  sundials::CvodeMem mem(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx.get()));
  if (!mem.get()) throw std::runtime_error("CVodeCreate failed");
  CvodeUser user;
  user.sys = &sys;
  user.n = n;
  user.mem = mem.get();
  user.ewt = ewt.get();
  auto check = [&](int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string(what) + " failed: " + sundials::cvodeFlagName(flag));
  };
  check(CVodeSetErrHandlerFn(mem.get(), cvodeErrHandler, &user), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem.get(), cvodeRhs, times[0], y.get()), "CVodeInit");
  check(CVodeSetUserData(mem.get(), &user), "CVodeSetUserData");
  check(CVodeSStolerances(mem.get(), opt.rtol, opt.atol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(mem.get(), opt.max_steps), "CVodeSetMaxNumSteps");
  if (opt.max_step > 0.0) check(CVodeSetMaxStep(mem.get(), opt.max_step), "CVodeSetMaxStep");
  if (opt.max_order < 0) throw std::invalid_argument("max_order must be >= 0");
  if (opt.structured_jacobian_frequency < 0 || opt.structured_setup_frequency < 0)
    throw std::invalid_argument("structured_jacobian_frequency and structured_setup_frequency must be >= 0 (0: CVODE's defaults)");
  if (opt.max_order > 0) check(CVodeSetMaxOrd(mem.get(), opt.max_order), "CVodeSetMaxOrd");
  if (opt.stability_limit_detection) {
    if (!bdf) throw std::invalid_argument("stability_limit_detection applies to CVODE BDF only");
    check(CVodeSetStabLimDet(mem.get(), SUNTRUE), "CVodeSetStabLimDet");
  }
  sundials::Matrix A;
  sundials::LinearSolver LS;
  sundials::NonlinearSolver NLS;
  if (newton) {
    if (klu) {
      A.reset(SUNSparseMatrix(n, n, pattern.nnz(), CSC_MAT, ctx.get()));
      if (!A.get()) throw std::runtime_error("SUNSparseMatrix allocation failed");
      LS.reset(SUNLinSol_KLU(y.get(), A.get(), ctx.get()));
      if (!LS.get()) throw std::runtime_error("SUNLinSol_KLU allocation failed");
    } else {
      A.reset(SUNDenseMatrix(n, n, ctx.get()));
      LS.reset(SUNLinSol_Dense(y.get(), A.get(), ctx.get()));
      if (!A.get() || !LS.get()) throw std::runtime_error("dense linear solver allocation failed");
    }
    check(CVodeSetLinearSolver(mem.get(), LS.get(), A.get()), "CVodeSetLinearSolver");
    if (jsrc != JacobianSource::DenseDifferences) {
      user.pattern = &pattern;
      user.sparse = klu;
      user.analytic = jsrc == JacobianSource::Analytic;
      user.structured = jsrc == JacobianSource::Structured;
      if (user.analytic) {
        user.values.resize(static_cast<Eigen::Index>(pattern.position.size()));
      } else {  // differences, coloured here or structured by the system: the same increments
        if (!user.structured) {
          user.colored = std::make_unique<ColoredDifferences>(pattern);
          user.pattern = &user.colored->pattern();
        }
        user.increments.resize(n);
        user.typical.resize(n);
        for (int k = 0; k < n; ++k) user.typical[k] = sys.hasTypicalMagnitudes() ? std::abs(sys.typicalMagnitude(k)) : 0.0;
      }
      if (!klu) user.csc_values.resize(pattern.nnz());
      check(CVodeSetJacFn(mem.get(), cvodeJac), "CVodeSetJacFn");
      if (user.structured) {
        // A structured Jacobian (the rig on the floating platform) holds its linear blocks exactly
        // and varies slowly in the rest: re-evaluating it every 51 steps and refactoring every 20
        // (CVODE's defaults) cost 154 Jacobians and 472 setups in the default 600 s run, with 1.05
        // Newton iterations per step. With at most 1000 / 200 steps between them (the options'
        // defaults), setups follow CVODE's own triggers (step-size and order changes through dgmax,
        // convergence failures): 10 Jacobians, 57 setups, 9,307 Newton iterations for 9,247 steps,
        // the time series within 2e-8 m (bench/README.md, issue 15 item 2).
        if (opt.structured_jacobian_frequency > 0)
          check(CVodeSetJacEvalFrequency(mem.get(), opt.structured_jacobian_frequency), "CVodeSetJacEvalFrequency");
        if (opt.structured_setup_frequency > 0)
          check(CVodeSetLSetupFrequency(mem.get(), opt.structured_setup_frequency), "CVodeSetLSetupFrequency");
      }
    }
  } else {
    NLS.reset(SUNNonlinSol_FixedPoint(y.get(), 0, ctx.get()));
    if (!NLS.get()) throw std::runtime_error("fixed-point solver allocation failed");
    check(CVodeSetNonlinearSolver(mem.get(), NLS.get()), "CVodeSetNonlinearSolver");
  }

  Eigen::VectorXd x = x0, xdot(obs.derivative ? n : 0);
  sundials::Vector dky(obs.derivative ? n : 1, ctx.get());
  sundials::useFastSerialOps(dky.get());
  if (obs.plain) {
    (*obs.plain)(times[0], x);
  } else {
    observerRhs(sys, times[0], x, xdot, IntegratorStats{});
    (*obs.derivative)(times[0], x, xdot);
  }
  auto stats = [&]() {
    IntegratorStats st;
    long v = 0;
    CVodeGetNumSteps(mem.get(), &st.steps);
    CVodeGetNumRhsEvals(mem.get(), &st.rhs_evaluations);
    if (LS.get()) {
      CVodeGetNumJacEvals(mem.get(), &st.jacobian_evaluations);
      CVodeGetNumLinRhsEvals(mem.get(), &v);  // CVODE's own dense difference quotient
      st.jacobian_rhs_evaluations = v + user.fd_rhs;
      st.rhs_evaluations += st.jacobian_rhs_evaluations;
      CVodeGetNumLinSolvSetups(mem.get(), &st.linear_solver_setups);
      CVodeGetNumNonlinSolvIters(mem.get(), &st.linear_solves);
      if (user.colored) st.jacobian_groups = user.colored->groups();
      if (user.structured) st.jacobian_groups = user.structured_rhs;
    }
    CVodeGetNumErrTestFails(mem.get(), &st.error_test_failures);
    CVodeGetNumNonlinSolvConvFails(mem.get(), &st.nonlinear_failures);
    CVodeGetLastStep(mem.get(), &st.last_step);
    return st;
  };
  for (size_t m = 1; m < times.size(); ++m) {
    sunrealtype t = times[m - 1];
    const int flag = CVode(mem.get(), times[m], y.get(), &t, CV_NORMAL);
    if (flag < 0) {
      sunrealtype tcur = t;
      CVodeGetCurrentTime(mem.get(), &tcur);
      if (user.error) {
        try {
          std::rethrow_exception(user.error);
        } catch (const std::exception& e) {
          IntegrationError err(user.error_t, "", std::string(user.error_where) + " failed: " + e.what());
          err.stats = stats();
          throw err;
        }
      }
      // blame the component with the largest weighted local error estimate
      std::string component;
      sundials::Vector ele(n, ctx.get()), ewt(n, ctx.get());
      if (CVodeGetEstLocalErrors(mem.get(), ele.get()) == CV_SUCCESS &&
          CVodeGetErrWeights(mem.get(), ewt.get()) == CV_SUCCESS) {
        const double* e = N_VGetArrayPointer(ele.get());
        const double* w = N_VGetArrayPointer(ewt.get());
        int worst = -1;
        double big = 0.0;
        for (int k = 0; k < n; ++k)
          if (std::abs(e[k] * w[k]) > big) big = std::abs(e[k] * w[k]), worst = k;
        if (worst >= 0) component = sys.componentName(worst);
      }
      IntegrationError err(tcur, component,
                           sundials::cvodeFlagName(flag) +
                               (user.last_message.empty() ? "" : " (" + user.last_message + ")"));
      err.stats = stats();
      throw err;
    }
    x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y.get()), n);
    if (obs.plain) {
      (*obs.plain)(times[m], x);
    } else {
      check(CVodeGetDky(mem.get(), times[m], 1, dky.get()), "CVodeGetDky");
      xdot = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(dky.get()), n);
      (*obs.derivative)(times[m], x, xdot);
    }
  }
  return stats();
}

}  // namespace

IntegratorStats integrate(OdeSystem& system, const Eigen::VectorXd& x0, const std::vector<double>& times,
                          const IntegratorOptions& options, const Observer& observe) {
  checkTimes(times, system.size(), x0);
  if (options.method == Method::Ida)
    throw std::invalid_argument("integrate: ida integrates DAE systems (integrateDae), not an OdeSystem");
  const Observers obs{&observe, nullptr};
  if (options.method == Method::RK4) return integrateRk4(system, x0, times, options, obs);
  return integrateCvode(system, x0, times, options, obs);
}

IntegratorStats integrate(OdeSystem& system, const Eigen::VectorXd& x0, const std::vector<double>& times,
                          const IntegratorOptions& options, const DerivativeObserver& observe) {
  checkTimes(times, system.size(), x0);
  if (options.method == Method::Ida)
    throw std::invalid_argument("integrate: ida integrates DAE systems (integrateDae), not an OdeSystem");
  const Observers obs{nullptr, &observe};
  if (options.method == Method::RK4) return integrateRk4(system, x0, times, options, obs);
  return integrateCvode(system, x0, times, options, obs);
}

}  // namespace heavesim
