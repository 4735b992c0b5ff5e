// Sparse Jacobians and CVODE BDF + KLU: pattern compression, Curtis-Powell-Reid grouping,
// colored differences against an analytic Jacobian, a stiff problem with a closed-form solution,
// statistics, failure reports and RK4's stable step estimate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>
#include <random>
#include <set>

#include "solver/integrator.hpp"
#include "solver/sparse_jacobian.hpp"

using namespace heavesim;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// 1-D heat equation u_t = D u_xx on (0, 1), u = 0 at both ends, n interior points:
/// u_k(t) = sum of sine modes exp(-D lambda_m t), lambda_m = (2/h sin(m pi h / 2))^2 (exact for
/// the semi-discrete system). Optional cubic reaction -r u^3 makes the Jacobian state-dependent.
struct Heat : OdeSystem {
  int n;
  double D, r;
  bool analytic;
  bool throw_in_jacobian = false;
  Heat(int n_, double D_, double r_ = 0.0, bool analytic_ = true) : n(n_), D(D_), r(r_), analytic(analytic_) {}
  double h() const { return 1.0 / (n + 1); }
  int size() const override { return n; }
  void rhs(double, const double* x, double* f) override {
    const double c = D / (h() * h());
    for (int k = 0; k < n; ++k) {
      const double l = k > 0 ? x[k - 1] : 0.0, rr = k + 1 < n ? x[k + 1] : 0.0;
      f[k] = c * (l - 2.0 * x[k] + rr) - r * x[k] * x[k] * x[k];
    }
  }
  JacobianPattern jacobianPattern() const override {
    JacobianPattern p;
    for (int k = 0; k < n; ++k) {  // deliberately not in CSC order, diagonal given twice
      p.add(k, k);
      if (k > 0) p.add(k, k - 1);
      if (k + 1 < n) p.add(k, k + 1);
    }
    return p;
  }
  bool hasJacobian() const override { return analytic; }
  void jacobian(double, const double* x, const double*, double* v) override {
    if (throw_in_jacobian) throw std::runtime_error("stiffness table exhausted");
    const double c = D / (h() * h());
    for (int k = 0; k < n; ++k) {
      *v++ = -2.0 * c - 3.0 * r * x[k] * x[k];
      if (k > 0) *v++ = c;
      if (k + 1 < n) *v++ = c;
    }
  }
  double lambda(int m) const {
    const double s = 2.0 / h() * std::sin(m * kPi * h() / 2.0);
    return D * s * s;
  }
};

Eigen::VectorXd modes(const Heat& s, double t) {  // modes 1 and 3, amplitudes 1 and 0.5
  Eigen::VectorXd u(s.n);
  for (int k = 0; k < s.n; ++k) {
    const double xk = (k + 1) * s.h();
    u[k] = std::exp(-s.lambda(1) * t) * std::sin(kPi * xk) + 0.5 * std::exp(-s.lambda(3) * t) * std::sin(3 * kPi * xk);
  }
  return u;
}

}  // namespace

TEST(SparsePattern, CompressionSortsMergesAndAddsTheDiagonal) {
  JacobianPattern p;
  p.add(2, 0);
  p.add(0, 1);
  p.add(2, 0);  // duplicate
  p.add(1, 2);
  const CscPattern c = compressPattern(3, p);
  // column 0: rows 0 (diag), 2; column 1: rows 0, 1 (diag); column 2: rows 1, 2 (diag)
  EXPECT_EQ(c.colptr, (std::vector<int>{0, 2, 4, 6}));
  EXPECT_EQ(c.rowind, (std::vector<int>{0, 2, 0, 1, 1, 2}));
  EXPECT_EQ(c.position, (std::vector<int>{1, 2, 1, 4}));
  JacobianPattern bad;
  bad.add(0, 3);
  try {
    compressPattern(3, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(0, 3) lies outside the 3x3 matrix"), std::string::npos) << e.what();
  }
}

TEST(SparsePattern, CurtisPowellReidGroupsShareNoRow) {
  Heat tri(50, 1.0);
  int groups = 0;
  const CscPattern c = compressPattern(50, tri.jacobianPattern());
  groupColumns(c, groups);
  EXPECT_EQ(groups, 3);  // tridiagonal
  // random pattern: every pair of columns in a group is row-disjoint
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> idx(0, 199);
  JacobianPattern p;
  for (int k = 0; k < 800; ++k) p.add(idx(rng), idx(rng));
  const CscPattern r = compressPattern(200, p);
  const std::vector<int> g = groupColumns(r, groups);
  EXPECT_LT(groups, 200);
  std::vector<std::set<int>> rows_of_group(static_cast<size_t>(groups));
  for (int j = 0; j < 200; ++j)
    for (int k = r.colptr[j]; k < r.colptr[j + 1]; ++k)
      EXPECT_TRUE(rows_of_group[g[j]].insert(r.rowind[k]).second) << "column " << j << " row " << r.rowind[k];
}

TEST(SparsePattern, ColoredDifferencesMatchTheAnalyticJacobian) {
  Heat s(40, 0.7, 5.0);
  const CscPattern c = compressPattern(s.n, s.jacobianPattern());
  ColoredDifferences cd(c);
  Eigen::VectorXd x = modes(s, 0.0) * 2.0, f(s.n), inc(s.n), fd(c.nnz()), an(c.nnz()), vals(c.position.size());
  s.rhs(0.0, x.data(), f.data());
  inc.setConstant(1e-7);
  EXPECT_EQ(cd.evaluate(s, 0.0, x.data(), f.data(), inc.data(), fd.data()), 3);
  s.jacobian(0.0, x.data(), f.data(), vals.data());
  an.setZero();
  for (size_t k = 0; k < c.position.size(); ++k) an[c.position[k]] += vals[static_cast<Eigen::Index>(k)];
  const double scale = an.cwiseAbs().maxCoeff();
  EXPECT_LT((fd - an).cwiseAbs().maxCoeff(), 1e-6 * scale);
}

TEST(SparsePattern, MaskedColoredDifferencesDifferenceOnlyTheActiveColumns) {
  Heat s(40, 0.7, 5.0);
  const CscPattern c = compressPattern(s.n, s.jacobianPattern());
  std::vector<char> active(static_cast<size_t>(s.n), 0);
  for (int j = 0; j < s.n; j += 3) active[static_cast<size_t>(j)] = 1;  // every third column: no shared row
  int groups = 0;
  const std::vector<int> g = groupColumns(c, groups, active);
  EXPECT_EQ(groups, 1);
  for (int j = 0; j < s.n; ++j) EXPECT_EQ(g[static_cast<size_t>(j)], active[static_cast<size_t>(j)] ? 0 : -1) << j;
  ColoredDifferences cd(c, active);
  Eigen::VectorXd x = modes(s, 0.0) * 2.0, f(s.n), inc(s.n), fd(c.nnz()), an(c.nnz()), vals(c.position.size());
  s.rhs(0.0, x.data(), f.data());
  inc.setConstant(1e-7);
  const double sentinel = 1234.5;
  fd.setConstant(sentinel);
  EXPECT_EQ(cd.evaluate(s, 0.0, x.data(), f.data(), inc.data(), fd.data()), 1);
  s.jacobian(0.0, x.data(), f.data(), vals.data());
  an.setZero();
  for (size_t k = 0; k < c.position.size(); ++k) an[c.position[k]] += vals[static_cast<Eigen::Index>(k)];
  const double scale = an.cwiseAbs().maxCoeff();
  for (int j = 0; j < s.n; ++j)
    for (int k = c.colptr[static_cast<size_t>(j)]; k < c.colptr[static_cast<size_t>(j) + 1]; ++k) {
      if (active[static_cast<size_t>(j)])
        EXPECT_LT(std::abs(fd[k] - an[k]), 1e-6 * scale) << j;
      else
        EXPECT_EQ(fd[k], sentinel) << j;  // left to the caller
    }
  EXPECT_THROW(groupColumns(c, groups, std::vector<char>(3, 1)), std::invalid_argument);
}

TEST(SparseCvode, StructuredJacobianIsChosenByAutoWritesCscOrderAndIsCounted) {
  // the heat problem's Jacobian through the structured hook: analytic values scattered into the
  // CSC order of compressPattern (one RHS evaluation spent per call, to check the counters)
  struct HeatStructured : Heat {
    long calls = 0;
    Eigen::VectorXd vals, scratch;
    CscPattern csc;
    explicit HeatStructured(int n_) : Heat(n_, 1.0, 0.0, false), vals(3 * n_), scratch(n_), csc(compressPattern(n_, jacobianPattern())) {}
    bool hasStructuredJacobian() const override { return true; }
    int structuredJacobian(double t, const double* x, const double* f, const double*, double* out) override {
      ++calls;
      rhs(t, x, scratch.data());
      Heat::jacobian(t, x, f, vals.data());
      std::fill(out, out + csc.nnz(), 0.0);
      for (size_t k = 0; k < csc.position.size(); ++k) out[csc.position[k]] += vals[static_cast<Eigen::Index>(k)];
      return 1;
    }
  };
  const double T = 0.05;
  for (LinearSolver ls : {LinearSolver::Klu, LinearSolver::Dense}) {
    HeatStructured s(100);
    const Eigen::VectorXd exact = modes(s, T);
    IntegratorOptions o;
    o.rtol = 1e-8;
    o.atol = 1e-10;
    o.linear_solver = ls;
    Eigen::VectorXd xT;
    const IntegratorStats st = integrate(s, modes(s, 0.0), {0.0, T}, o, [&](double, const Eigen::VectorXd& x) { xT = x; });
    EXPECT_GT(s.calls, 0);
    EXPECT_EQ(st.jacobian_evaluations, s.calls);
    EXPECT_EQ(st.jacobian_rhs_evaluations, s.calls);
    EXPECT_EQ(st.jacobian_groups, 1);
    EXPECT_LT((xT - exact).cwiseAbs().maxCoeff(), 1e-6 * exact.cwiseAbs().maxCoeff()) << linearSolverName(ls);
  }
  Heat plain(5, 1.0);
  IntegratorOptions o;
  o.jacobian = JacobianSource::Structured;
  try {
    integrate(plain, Eigen::VectorXd::Ones(5), {0.0, 1.0}, o, [](double, const Eigen::VectorXd&) {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("structured Jacobian requested"), std::string::npos) << e.what();
  }
}

TEST(SparseCvode, StructuredJacobianAndSetupFrequenciesAreObeyed) {
  // IntegratorOptions::structured_jacobian_frequency / structured_setup_frequency against CVODE's
  // own counters: with a setup at every step (frequency 1) there are at least as many setups as
  // steps, and the Jacobian is re-evaluated every k steps (at least steps / k, at most that plus
  // one per convergence failure and the first); 0 gives CVODE's defaults (every 51 / 20 steps)
  struct HeatStructured : Heat {
    Eigen::VectorXd vals;
    CscPattern csc;
    explicit HeatStructured(int n_) : Heat(n_, 1.0, 1.0, false), vals(3 * n_), csc(compressPattern(n_, jacobianPattern())) {}
    bool hasStructuredJacobian() const override { return true; }
    int structuredJacobian(double t, const double* x, const double* f, const double*, double* out) override {
      Heat::jacobian(t, x, f, vals.data());
      std::fill(out, out + csc.nnz(), 0.0);
      for (size_t k = 0; k < csc.position.size(); ++k) out[csc.position[k]] += vals[static_cast<Eigen::Index>(k)];
      return 0;
    }
  };
  auto run = [](long jac_every, long setup_every) {
    HeatStructured s(40);
    IntegratorOptions o;
    o.rtol = 1e-8;
    o.atol = 1e-10;
    o.linear_solver = LinearSolver::Klu;
    o.structured_jacobian_frequency = jac_every;
    o.structured_setup_frequency = setup_every;
    return integrate(s, modes(s, 0.0), outputTimes(0.0, 0.2, 0.01), o, [](double, const Eigen::VectorXd&) {});
  };
  for (long k : {3L, 7L}) {
    const IntegratorStats st = run(k, 1);
    ASSERT_GT(st.steps, 10 * k);
    EXPECT_GE(st.linear_solver_setups, st.steps) << k;
    EXPECT_GE(st.jacobian_evaluations, st.steps / k) << k;
    EXPECT_LE(st.jacobian_evaluations, st.steps / k + 1 + st.nonlinear_failures) << k;
  }
  const IntegratorStats rare = run(1000, 200), cvode_defaults = run(0, 0);
  EXPECT_LT(rare.steps, 200);
  EXPECT_LE(rare.jacobian_evaluations, 1 + rare.nonlinear_failures);
  EXPECT_GE(cvode_defaults.jacobian_evaluations, cvode_defaults.steps / 51);
  EXPECT_GT(cvode_defaults.linear_solver_setups, rare.linear_solver_setups);
  IntegratorOptions bad;
  bad.structured_setup_frequency = -1;
  Heat plain(5, 1.0);
  EXPECT_THROW(integrate(plain, Eigen::VectorXd::Ones(5), {0.0, 1.0}, bad, [](double, const Eigen::VectorXd&) {}), std::invalid_argument);
}

TEST(SparseCvode, KluMatchesTheClosedFormHeatSolutionWithEveryJacobianSource) {
  Heat s(200, 1.0);  // stiff: lambda_max / lambda_1 ~ 1.6e4
  const double T = 0.05;
  const Eigen::VectorXd exact = modes(s, T);
  struct Case {
    LinearSolver ls;
    JacobianSource js;
  };
  for (const Case c : {Case{LinearSolver::Klu, JacobianSource::Analytic}, Case{LinearSolver::Klu, JacobianSource::ColoredDifferences},
                       Case{LinearSolver::Dense, JacobianSource::Analytic}, Case{LinearSolver::Dense, JacobianSource::ColoredDifferences},
                       Case{LinearSolver::Dense, JacobianSource::DenseDifferences}}) {
    IntegratorOptions o;
    o.method = Method::CvodeBdf;
    o.rtol = 1e-9;
    o.atol = 1e-12;
    o.linear_solver = c.ls;
    o.jacobian = c.js;
    Eigen::VectorXd xe;
    const IntegratorStats st = integrate(s, modes(s, 0.0), {0.0, T}, o, [&](double, const Eigen::VectorXd& x) { xe = x; });
    const std::string what = std::string(c.ls == LinearSolver::Klu ? "klu " : "dense ") + jacobianSourceName(c.js);
    EXPECT_LT((xe - exact).cwiseAbs().maxCoeff(), 2e-7 * exact.cwiseAbs().maxCoeff()) << what;
    EXPECT_GT(st.jacobian_evaluations, 0) << what;
    EXPECT_GT(st.linear_solver_setups, 0) << what;
    EXPECT_GE(st.linear_solves, st.steps) << what;  // at least one Newton iteration per step
    if (c.js == JacobianSource::Analytic) {
      EXPECT_EQ(st.jacobian_rhs_evaluations, 0) << what;
    }
    if (c.js == JacobianSource::ColoredDifferences) {
      EXPECT_EQ(st.jacobian_groups, 3) << what;
      EXPECT_EQ(st.jacobian_rhs_evaluations, 3 * st.jacobian_evaluations) << what;
    }
    if (c.js == JacobianSource::DenseDifferences) {  // one RHS per column
      EXPECT_EQ(st.jacobian_rhs_evaluations, s.n * st.jacobian_evaluations) << what;
    }
  }
}

TEST(SparseCvode, NonlinearReactionAgreesBetweenKluAndDense) {
  Heat s(60, 0.5, 20.0);
  auto run = [&](LinearSolver ls, JacobianSource js) {
    IntegratorOptions o;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    o.linear_solver = ls;
    o.jacobian = js;
    Eigen::VectorXd xe;
    integrate(s, 3.0 * modes(s, 0.0), {0.0, 0.2}, o, [&](double, const Eigen::VectorXd& x) { xe = x; });
    return xe;
  };
  const Eigen::VectorXd ref = run(LinearSolver::Dense, JacobianSource::DenseDifferences);
  EXPECT_GT(ref.cwiseAbs().maxCoeff(), 1e-3);  // not decayed to nothing
  for (JacobianSource js : {JacobianSource::Analytic, JacobianSource::ColoredDifferences})
    EXPECT_LT((run(LinearSolver::Klu, js) - ref).cwiseAbs().maxCoeff(), 1e-8 * ref.cwiseAbs().maxCoeff())
        << jacobianSourceName(js);
}

TEST(SparseCvode, BadCombinationsAreRejected) {
  struct NoPattern : OdeSystem {
    int size() const override { return 2; }
    void rhs(double, const double* x, double* f) override { f[0] = -x[0], f[1] = -x[1]; }
  } np;
  Eigen::VectorXd x0 = Eigen::VectorXd::Ones(2);
  IntegratorOptions o;
  o.linear_solver = LinearSolver::Klu;
  auto none = [](double, const Eigen::VectorXd&) {};
  try {
    integrate(np, x0, {0.0, 1.0}, o, none);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("jacobianPattern()"), std::string::npos) << e.what();
  }
  o.jacobian = JacobianSource::Analytic;
  try {
    integrate(np, x0, {0.0, 1.0}, o, none);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("analytic Jacobian requested"), std::string::npos) << e.what();
  }
  Heat s(5, 1.0);
  o.jacobian = JacobianSource::DenseDifferences;
  try {
    integrate(s, Eigen::VectorXd::Ones(5), {0.0, 1.0}, o, none);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("KLU needs"), std::string::npos) << e.what();
  }
}

TEST(SparseCvode, ExceptionInTheJacobianIsRethrownAfterTheCall) {
  Heat s(20, 1.0);
  s.throw_in_jacobian = true;
  IntegratorOptions o;
  o.linear_solver = LinearSolver::Klu;
  try {
    integrate(s, modes(s, 0.0), {0.0, 0.1}, o, [](double, const Eigen::VectorXd&) {});
    FAIL() << "expected an IntegrationError";
  } catch (const IntegrationError& e) {
    EXPECT_NE(std::string(e.what()).find("Jacobian failed: stiffness table exhausted"), std::string::npos) << e.what();
  }
}

TEST(Rk4, StableStepEstimateFromThePowerIteration) {
  Heat s(30, 1.0);
  const double rho = s.lambda(s.n);  // exact spectral radius
  IntegratorOptions o;
  o.method = Method::RK4;
  o.rk4_stability_iterations = 200;
  o.dt = 1e-5;
  const IntegratorStats st = integrate(s, modes(s, 0.0), {0.0, 1e-4}, o, [](double, const Eigen::VectorXd&) {});
  EXPECT_NEAR(st.spectral_radius, rho, 0.01 * rho);
  EXPECT_NEAR(st.rk4_stable_step, kRk4StabilityRadius / rho, 0.01 * kRk4StabilityRadius / rho);
  EXPECT_EQ(st.rhs_evaluations, 4 * st.steps + 2 * 200 + 1);
  // the estimate is a real limit: 10 % above it the highest mode grows, 10 % below it decays
  auto final_max = [&](double dt) {
    IntegratorOptions r;
    r.method = Method::RK4;
    r.dt = dt;
    Eigen::VectorXd x0 = modes(s, 0.0), xe;
    for (int k = 0; k < s.n; ++k) x0[k] += 1e-6 * ((k % 2) ? 1.0 : -1.0);  // seed the top mode
    integrate(s, x0, {0.0, 400 * dt}, r, [&](double, const Eigen::VectorXd& x) { xe = x; });
    return xe.cwiseAbs().maxCoeff();
  };
  EXPECT_LT(final_max(0.9 * st.rk4_stable_step), 1.0);
  EXPECT_GT(final_max(1.1 * st.rk4_stable_step), 1e3);
}

TEST(SparseCvode, OrderLimitAndStabilityLimitDetection) {
  Heat s(100, 1.0);
  const double T = 0.05;
  const Eigen::VectorXd exact = modes(s, T);
  for (int variant = 0; variant < 2; ++variant) {
    IntegratorOptions o;
    o.linear_solver = LinearSolver::Klu;
    o.rtol = 1e-9;
    o.atol = 1e-12;
    if (variant == 0) o.max_order = 2;
    else o.stability_limit_detection = true;
    Eigen::VectorXd xe;
    const IntegratorStats st = integrate(s, modes(s, 0.0), {0.0, T}, o, [&](double, const Eigen::VectorXd& x) { xe = x; });
    EXPECT_LT((xe - exact).cwiseAbs().maxCoeff(), 2e-7 * exact.cwiseAbs().maxCoeff()) << variant;
    EXPECT_GT(st.steps, 0);
  }
  IntegratorOptions o;
  o.max_order = -1;
  EXPECT_THROW(integrate(s, modes(s, 0.0), {0.0, T}, o, [](double, const Eigen::VectorXd&) {}), std::invalid_argument);
  o = IntegratorOptions{};
  o.method = Method::CvodeAdams;
  o.stability_limit_detection = true;
  try {
    integrate(s, modes(s, 0.0), {0.0, T}, o, [](double, const Eigen::VectorXd&) {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stability_limit_detection applies to CVODE BDF only"), std::string::npos);
  }
}

// At a state at rest with a small atol (the rig's start: v, controller and string states 0, atol
// 1e-12, first step 1e-6 s), the difference increments must still resolve df/dx: CVODE's own rule
// gives ~1e-20 there, below what changes f = A x + c (|c| ~ 1) by more than its rounding, and the
// colored differences returned 0 or rounding noise over 1e-20 for those columns.
TEST(SparsePattern, DifferenceIncrementsResolveTheJacobianAtRest) {
  struct Affine : OdeSystem {
    Eigen::Matrix3d A;
    int size() const override { return 3; }
    void rhs(double, const double* x, double* f) override {
      Eigen::Map<Eigen::Vector3d> out(f);
      out = A * Eigen::Map<const Eigen::Vector3d>(x) + Eigen::Vector3d(1.0, -2.0, 0.5);
    }
    JacobianPattern jacobianPattern() const override {
      JacobianPattern p;
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) p.add(r, c);
      return p;
    }
  } s;
  s.A << -2.0, 0.3, 0.0, 1.0, -0.4, 4.0, 0.0, -4.0, -0.1;
  const double x[3] = {0.0, 0.0, 0.0}, rtol = 1e-10, atol = 1e-12, h = 1e-6;
  double f[3], w[3], inc[3];
  s.rhs(0.0, x, f);
  for (int k = 0; k < 3; ++k) w[k] = 1.0 / (rtol * std::abs(x[k]) + atol);
  differenceIncrements(3, x, f, w, h, inc);
  for (double d : inc) EXPECT_GE(d, kMinDifferenceIncrement);
  ColoredDifferences cd(compressPattern(3, s.jacobianPattern()));
  std::vector<double> values(static_cast<size_t>(cd.pattern().nnz()));
  cd.evaluate(s, 0.0, x, f, inc, values.data());
  const CscPattern& p = cd.pattern();
  for (int c = 0; c < 3; ++c)
    for (int k = p.colptr[static_cast<size_t>(c)]; k < p.colptr[static_cast<size_t>(c) + 1]; ++k)
      EXPECT_NEAR(values[static_cast<size_t>(k)], s.A(p.rowind[static_cast<size_t>(k)], c), 1e-5) << "column " << c;
  // larger states keep CVODE's relative increment
  const double y[3] = {2.0, -1e3, 0.0};
  differenceIncrements(3, y, f, w, h, inc);
  EXPECT_DOUBLE_EQ(inc[1], std::sqrt(std::numeric_limits<double>::epsilon()) * 1e3);
}
