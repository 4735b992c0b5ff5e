// The kernel-built seven-body mechanism (models/seven_body) against the literature's closed form
// (validation/seven_body_closed_form) and the published initial values; the IDA (GGL DAE) and ODE
// (multipliers + Baumgarte) paths against each other over [0, 0.03] s.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "models/seven_body/seven_body.hpp"
#include "validation/check_assertions.hpp"
#include "validation/seven_body_checks.hpp"
#include "validation/seven_body_closed_form.hpp"

using namespace heavesim;
namespace cf = heavesim::validation::andrews;

namespace {

// kernel-order matrix -> literature order
cf::Mat7 toLiterature(const Eigen::MatrixXd& Mk) {
  cf::Mat7 M;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) M(i, j) = Mk(seven_body::kKernelIndex[i], seven_body::kKernelIndex[j]);
  return M;
}

double maxRelDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(SevenBody, AssemblyDropsTheNineOutOfPlaneRows) {
  AssemblyResult as;
  auto sys = seven_body::build(&as);
  EXPECT_EQ(sys->constraints().nrows(), 15);
  EXPECT_EQ(sys->nc(), 6);
  EXPECT_EQ(as.redundancy.rank, 6);
  ASSERT_EQ(as.redundancy.messages.size(), 9u);
  for (const char* c : {"'F body3-body2'", "'F body4-body2'", "'F body6-body2'"}) {
    int n = 0;
    for (const auto& m : as.redundancy.messages) n += m.find(c) != std::string::npos;
    EXPECT_EQ(n, 3) << c;
  }
  for (int k = 0; k < 6; ++k)
    EXPECT_NE(sys->rowName(k).find(k % 2 ? "translation along world y" : "translation along world x"),
              std::string::npos)
        << sys->rowName(k);
  // the published q(0) is consistent: assembly moves nothing beyond rounding
  EXPECT_LT((seven_body::toLiterature(as.q) - cf::q0()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(as.residual, 1e-15);
}

TEST(SevenBody, MassMatrixForcesAndConstraintsEqualClosedForm) {
  auto sys = seven_body::build();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    cf::Vec7 q = cf::q0(), qd = cf::Vec7::Zero();
    if (trial > 0)
      for (int i = 0; i < 7; ++i) {
        q[i] += 0.5 * U(rng);  // generic configurations (the constraints need not hold for M and f)
        qd[i] = 300.0 * U(rng);
      }
    const Eigen::VectorXd qk = seven_body::fromLiterature(q), vk = seven_body::fromLiterature(qd);
    sys->dynamicsTerms(0.0, qk, vk);
    EXPECT_LT(maxRelDiff(toLiterature(sys->massMatrix()), cf::massMatrix(q)), 1e-12) << trial;
    const cf::Vec7 f = seven_body::toLiterature(sys->forces());
    EXPECT_LT(maxRelDiff(f, cf::forces(q, qd)), 1e-10) << trial;
    sys->positionResidual(qk);  // evaluates g and G at q
    sys->evaluate(true, false);
    const cf::Vec6c g = sys->g();
    EXPECT_LT((g - cf::constraints(q)).cwiseAbs().maxCoeff(), 1e-16 + 1e-12 * cf::constraints(q).cwiseAbs().maxCoeff());
    cf::Mat67 G;
    for (int r = 0; r < 6; ++r)
      for (int j = 0; j < 7; ++j) G(r, j) = sys->G()(r, seven_body::kKernelIndex[j]);
    EXPECT_LT(maxRelDiff(G, cf::constraintJacobian(q)), 1e-12) << trial;
  }
}

TEST(SevenBody, InitialAccelerationsAndMultipliersEqualPublishedValues) {
  auto sys = seven_body::build();
  Eigen::VectorXd qdd(7), lambda(6);
  sys->accelerations(0.0, seven_body::fromLiterature(cf::q0()), Eigen::VectorXd::Zero(7), 0.0, 0.0, qdd, lambda);
  const cf::Vec7 a = seven_body::toLiterature(qdd);
  const cf::Vec7 a_ref = cf::qdd0();
  const cf::Vec6c l_ref = cf::lambda0();
  EXPECT_LT(maxRelDiff(a, a_ref), 1e-10);
  EXPECT_LT(maxRelDiff(lambda, l_ref), 1e-10);
  // beta''(0), Theta''(0) each to 1e-10 relative: the `heavesim validate` rows
  heavesim::validation::expectAllPass(heavesim::validation::sevenBodyInitialAccelerations());
  EXPECT_LT(std::abs(lambda[0] / l_ref[0] - 1.0), 1e-10);
  EXPECT_LT(std::abs(lambda[1] / l_ref[1] - 1.0), 1e-10);
  // and the closed form at a moving state (velocity-product terms and Gdot v)
  cf::Vec7 q = cf::q0(), qd;
  qd << 300.0, -250.0, 10.0, 40.0, -30.0, 20.0, -15.0;
  // a consistent velocity: project onto G qd = 0 with the closed form
  const cf::Mat67 G = cf::constraintJacobian(q);
  qd -= G.transpose() * (G * G.transpose()).ldlt().solve(G * qd);
  cf::Vec7 qdd_cf;
  cf::Vec6c lam_cf;
  cf::accelerations(q, qd, qdd_cf, lam_cf);
  sys->accelerations(0.0, seven_body::fromLiterature(q), seven_body::fromLiterature(qd), 0.0, 0.0, qdd, lambda);
  EXPECT_LT(maxRelDiff(seven_body::toLiterature(qdd), qdd_cf), 1e-10);
  EXPECT_LT(maxRelDiff(lambda, lam_cf), 1e-10);
}

TEST(SevenBody, IdaAndOdePathsAgreeOverTheBenchmarkInterval) {
  // the `heavesim validate` rows: IDA's max |g| < 1e-10 m, q(0.03) of IDA and CVODE BDF at 1e-10
  // within 1e-7 rad; their IDA run (rtol = atol = 1e-10) is the one checked further below
  heavesim::validation::SevenBodyRuns runs;
  heavesim::validation::expectAllPass(heavesim::validation::sevenBodyIntegration(&runs));
  const auto& ida = runs.ida;
  ASSERT_TRUE(ida.error.empty()) << ida.error;
  seven_body::RunOptions o;
  o.rtol = o.atol = 1e-12;
  o.integrator = seven_body::Integrator::CvodeBdf;
  const auto bdf = seven_body::run(o);
  ASSERT_TRUE(bdf.error.empty()) << bdf.error;
  ASSERT_EQ(ida.q.size(), 301u);
  ASSERT_EQ(bdf.q.size(), 301u);
  EXPECT_EQ(ida.t.front(), 0.0);
  EXPECT_EQ(ida.t.back(), 0.03);
  // largest angle difference over the whole run, in rad (the tolerances are absolute in rad;
  // relative differences are meaningless for angles passing through 0): IDA's global error at
  // rtol = atol = 1e-10 is ~1e-8 of |q(0.03)| (see validation/README.md); measured 3.7e-8 rad
  double dabs = 0.0;
  for (size_t k = 0; k < ida.q.size(); ++k) dabs = std::max(dabs, (ida.q[k] - bdf.q[k]).cwiseAbs().maxCoeff());
  EXPECT_LT(dabs, 1e-7);
  // at t = 0.03 relative to each angle
  EXPECT_LT(((ida.q.back() - bdf.q.back()).array() / bdf.q.back().array()).abs().maxCoeff(), 1e-7);
  EXPECT_LT(bdf.max_constraint_residual, 1e-10);  // Baumgarte: drift at the tolerance level
  // the Test Set for IVP Solvers reference solution of problem `andrews` at t = 0.03
  cf::Vec7 ref;
  ref << 0.1581077119629904e2, -0.1575637105984298e2, 0.4082224013073101e-1, -0.5347301163226948,
      0.5244099658805304, 0.5347301163226948, 0.1048080741042263e1;
  for (const auto* run : {&ida, &bdf})
    EXPECT_LT(((run->q.back() - ref).array() / ref.array()).abs().maxCoeff(), 1e-8);
}

TEST(SevenBody, KluAndDenseIdaAgree) {
  seven_body::RunOptions o;
  o.rtol = o.atol = 1e-8;
  const auto dense = seven_body::run(o);
  o.linear_solver = LinearSolver::Klu;
  const auto klu = seven_body::run(o);
  ASSERT_TRUE(dense.error.empty() && klu.error.empty()) << dense.error << klu.error;
  const cf::Vec7 scale = dense.q.back().cwiseAbs().cwiseMax(0.01);
  // both at rtol 1e-8 (global error ~ 3e-7 of |q(0.03)|); the Newton matrices differ only in
  // the difference quotients
  EXPECT_LT(((dense.q.back() - klu.q.back()).array() / scale.array()).abs().maxCoeff(), 1e-6);
  EXPECT_GT(klu.stats.jacobian_evaluations, 0);
}
