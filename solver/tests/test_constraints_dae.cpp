// IDA driver (solver/dae) on DAEs with closed-form solutions.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "solver/dae.hpp"

using namespace heavesim;

namespace {

// Semi-explicit index 1: y0' = y1, 0 = y1 + k y0  ->  y0 = exp(-k t), y1 = -k exp(-k t).
class Index1 : public DaeSystem {
 public:
  double k = 2.0;
  int size() const override { return 2; }
  void residual(double, const double* y, const double* yp, double* r) override {
    r[0] = yp[0] - y[1];
    r[1] = y[1] + k * y[0];
  }
  void differentialIds(double* id) const override {
    id[0] = 1.0;
    id[1] = 0.0;
  }
  std::vector<std::pair<int, int>> jacobianPattern() const override { return {{0, 0}, {0, 1}, {1, 0}, {1, 1}}; }
};

// Planar pendulum (point mass m on a massless rod of length L) in Cartesian coordinates, stabilised
// index-2 (Gear-Gupta-Leimkuhler) form: y = (x, y, u, v, lambda, mu),
//   x' = u + x mu, y' = v + y mu, m u' = -x lambda, m v' = -m grav - y lambda,
//   0 = x u + y v, 0 = (x^2 + y^2 - L^2) / 2.
// Without gravity and with speed V it turns uniformly: angle V t / L, lambda = m V^2 / L^2.
class Pendulum : public DaeSystem {
 public:
  double m = 0.7, L = 1.3, grav = 0.0;
  int size() const override { return 6; }
  void residual(double, const double* y, const double* yp, double* r) override {
    r[0] = yp[0] - y[2] - y[0] * y[5];
    r[1] = yp[1] - y[3] - y[1] * y[5];
    r[2] = m * yp[2] + y[0] * y[4];
    r[3] = m * yp[3] + m * grav + y[1] * y[4];
    r[4] = y[0] * y[2] + y[1] * y[3];
    r[5] = 0.5 * (y[0] * y[0] + y[1] * y[1] - L * L);
  }
  void differentialIds(double* id) const override {
    for (int k = 0; k < 6; ++k) id[k] = k < 4 ? 1.0 : 0.0;
  }
  std::vector<std::pair<int, int>> jacobianPattern() const override {
    return {{0, 0}, {0, 2}, {0, 5}, {1, 1}, {1, 3}, {1, 5}, {2, 0}, {2, 2}, {2, 4}, {3, 1},
            {3, 3}, {3, 4}, {4, 0}, {4, 1}, {4, 2}, {4, 3}, {5, 0}, {5, 1}};
  }
  std::string componentName(int k) const override {
    static const char* names[] = {"x", "y", "u", "v", "lambda", "mu"};
    return names[k];
  }
};

}  // namespace

TEST(Dae, Index1ClosedFormDenseAndKlu) {
  for (LinearSolver ls : {LinearSolver::Dense, LinearSolver::Klu}) {
    Index1 sys;
    Eigen::VectorXd y0(2), yp0(2);
    y0 << 1.0, -sys.k;
    yp0 << -sys.k, 0.0;
    DaeOptions opt;
    opt.rtol = 1e-10;
    opt.atol = 1e-12;
    opt.linear_solver = ls;
    double max_err = 0.0;
    int calls = 0;
    const auto st = integrateDae(sys, y0, yp0, outputTimes(0.0, 2.0, 0.1), opt,
                                 [&](double t, const Eigen::VectorXd& y, const Eigen::VectorXd&) {
                                   ++calls;
                                   max_err = std::max(max_err, std::abs(y[0] - std::exp(-sys.k * t)));
                                   max_err = std::max(max_err, std::abs(y[1] + sys.k * std::exp(-sys.k * t)));
                                 });
    EXPECT_EQ(calls, 21);
    EXPECT_LT(max_err, 1e-8);
    EXPECT_GT(st.steps, 10);
    EXPECT_GT(st.rhs_evaluations, st.steps);
    EXPECT_GT(st.jacobian_evaluations, 0);
  }
}

TEST(Dae, GglPendulumUniformRotationClosedForm) {
  for (LinearSolver ls : {LinearSolver::Dense, LinearSolver::Klu}) {
    Pendulum p;
    const double V = 2.0, w = V / p.L;
    Eigen::VectorXd y0(6), yp0(6);
    y0 << p.L, 0.0, 0.0, V, p.m * V * V / (p.L * p.L), 0.0;
    yp0 << 0.0, V, -V * V / p.L, 0.0, 0.0, 0.0;
    DaeOptions opt;
    opt.rtol = 1e-10;
    opt.atol = 1e-10;
    opt.atol_per_component = {1e-10, 1e-10, 1e-10, 1e-10, 1e-2, 1e-2};
    opt.linear_solver = ls;
    double err_pos = 0.0, err_lam = 0.0, max_g = 0.0;
    integrateDae(p, y0, yp0, outputTimes(0.0, 3.0, 0.05), opt,
                 [&](double t, const Eigen::VectorXd& y, const Eigen::VectorXd&) {
                   err_pos = std::max({err_pos, std::abs(y[0] - p.L * std::cos(w * t)),
                                       std::abs(y[1] - p.L * std::sin(w * t))});
                   err_lam = std::max(err_lam, std::abs(y[4] - p.m * V * V / (p.L * p.L)));
                   max_g = std::max(max_g, std::abs(std::hypot(y[0], y[1]) - p.L));
                 });
    EXPECT_LT(err_pos, 1e-7);
    EXPECT_LT(err_lam, 1e-6 * p.m * V * V / (p.L * p.L));
    // the position constraint is an equation of the DAE: it holds to the Newton tolerance
    EXPECT_LT(max_g, 1e-10);
  }
}

TEST(Dae, GglPendulumConservesEnergy) {
  Pendulum p;
  p.grav = 9.81;
  // released from rest, horizontal: lambda(0) = 0, u'(0) = 0, v'(0) = -g
  Eigen::VectorXd y0(6), yp0(6);
  y0 << p.L, 0.0, 0.0, 0.0, 0.0, 0.0;
  yp0 << 0.0, 0.0, 0.0, -p.grav, 0.0, 0.0;
  DaeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-10;
  opt.atol_per_component = {1e-10, 1e-10, 1e-10, 1e-10, 1e-2, 1e-2};
  double max_de = 0.0, min_y = 0.0;
  integrateDae(p, y0, yp0, outputTimes(0.0, 5.0, 0.01), opt,
               [&](double, const Eigen::VectorXd& y, const Eigen::VectorXd&) {
                 const double E = 0.5 * p.m * (y[2] * y[2] + y[3] * y[3]) + p.m * p.grav * y[1];
                 max_de = std::max(max_de, std::abs(E));
                 min_y = std::min(min_y, y[1]);
               });
  EXPECT_LT(max_de, 1e-6 * p.m * p.grav * p.L);
  EXPECT_LT(min_y, -0.999 * p.L);  // swings through the bottom (outputs every 0.01 s)
}

TEST(Dae, ResidualExceptionStopsWithTimeAndKeepsOutputs) {
  struct Throwing : Index1 {
    void residual(double t, const double* y, const double* yp, double* r) override {
      if (t > 0.55) throw std::runtime_error("valve table exhausted");
      Index1::residual(t, y, yp, r);
    }
  } sys;
  Eigen::VectorXd y0(2), yp0(2);
  y0 << 1.0, -sys.k;
  yp0 << -sys.k, 0.0;
  double last_t = -1.0;
  try {
    integrateDae(sys, y0, yp0, outputTimes(0.0, 1.0, 0.1), DaeOptions{},
                 [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&) { last_t = t; });
    FAIL() << "no exception";
  } catch (const IntegrationError& e) {
    EXPECT_GT(e.t, 0.55);
    EXPECT_NE(e.reason.find("valve table exhausted"), std::string::npos) << e.reason;
    EXPECT_GT(e.stats.steps, 0);
  }
  EXPECT_NEAR(last_t, 0.5, 1e-12);
}

TEST(Dae, SolverFailureNamesTimeAndComponent) {
  // y' = y^2, y(0) = 1 blows up at t = 1.
  struct Blowup : DaeSystem {
    int size() const override { return 1; }
    void residual(double, const double* y, const double* yp, double* r) override { r[0] = yp[0] - y[0] * y[0]; }
    std::string componentName(int) const override { return "blow-up state"; }
  } sys;
  Eigen::VectorXd y0(1), yp0(1);
  y0 << 1.0;
  yp0 << 1.0;
  DaeOptions opt;
  opt.max_steps = 2000;
  double last_t = -1.0;
  try {
    integrateDae(sys, y0, yp0, outputTimes(0.0, 2.0, 0.25), opt,
                 [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&) { last_t = t; });
    FAIL() << "no exception";
  } catch (const IntegrationError& e) {
    EXPECT_GT(e.t, 0.99);
    EXPECT_LT(e.t, 1.0);
    EXPECT_EQ(e.component, "blow-up state");
    EXPECT_FALSE(e.reason.empty());
  }
  EXPECT_NEAR(last_t, 0.75, 1e-12);
}

TEST(Dae, TightAlgebraicTolerancesOnIndex2MultipliersFailAtStartWithReport) {
  // documents why multipliers get their own (looser) absolute tolerance: with atol = 1e-10 on
  // lambda and mu the Newton iteration cannot converge at any step size
  Pendulum p;
  Eigen::VectorXd y0(6), yp0(6);
  y0 << p.L, 0.0, 0.0, 2.0, p.m * 4.0 / (p.L * p.L), 0.0;
  yp0 << 0.0, 2.0, -4.0 / p.L, 0.0, 0.0, 0.0;
  DaeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-10;
  try {
    integrateDae(p, y0, yp0, {0.0, 1.0}, opt, [](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {});
    FAIL() << "expected a convergence failure";
  } catch (const IntegrationError& e) {
    // it never gets going: either the corrector fails at once (Release, FMA) or IDA shrinks the
    // step to ~1e-16 s and runs out of steps within nanoseconds (other compilers' rounding)
    EXPECT_LT(e.t, 1e-6);
    EXPECT_TRUE(e.component == "lambda" || e.component == "mu") << e.component;
    EXPECT_TRUE(e.reason.find("IDA_CONV_FAIL") != std::string::npos ||
                e.reason.find("IDA_TOO_MUCH_WORK") != std::string::npos)
        << e.reason;
  }
}

TEST(Dae, BadInputIsRejectedWithClearMessages) {
  Index1 sys;
  Eigen::VectorXd y0 = Eigen::VectorXd::Ones(2), yp0 = Eigen::VectorXd::Ones(3);
  auto noop = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {};
  try {
    integrateDae(sys, y0, yp0, {0.0, 1.0}, DaeOptions{}, noop);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the system has 2"), std::string::npos) << e.what();
  }
  yp0 = Eigen::VectorXd::Ones(2);
  try {
    integrateDae(sys, y0, yp0, {0.0, 1.0, 1.0}, DaeOptions{}, noop);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("increase strictly"), std::string::npos) << e.what();
  }
  DaeOptions bad;
  bad.rtol = 0.0;
  try {
    integrateDae(sys, y0, yp0, {0.0, 1.0}, bad, noop);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rtol and atol must be > 0"), std::string::npos) << e.what();
  }
  DaeOptions bad_atol;
  bad_atol.atol_per_component = {1e-8};
  try {
    integrateDae(sys, y0, yp0, {0.0, 1.0}, bad_atol, noop);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("atol_per_component has 1 entries, the system has 2"), std::string::npos)
        << e.what();
  }
  struct BadPattern : Index1 {
    std::vector<std::pair<int, int>> jacobianPattern() const override { return {{0, 5}}; }
  } bp;
  DaeOptions klu;
  klu.linear_solver = LinearSolver::Klu;
  try {
    integrateDae(bp, y0, yp0, {0.0, 1.0}, klu, noop);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the 2x2 matrix"), std::string::npos) << e.what();
  }
}
