// The closed-form oracle against the literature's published consistent initial values and
// against its own finite-difference derivatives.
#include <cmath>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "validation/seven_body_closed_form.hpp"

using namespace heavesim::validation::andrews;

namespace {
double relErr(double a, double b, double scale) { return std::abs(a - b) / scale; }
}  // namespace

TEST(SevenBodyOracle, InitialPositionsSatisfyConstraints) {
  const Vec6c g = constraints(q0());
  // the published q(0) has 30 digits: consistent to double rounding of lengths ~0.1 m
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-15);
}

TEST(SevenBodyOracle, PublishedInitialAccelerationsAndMultipliers) {
  Vec7 qdd;
  Vec6c lambda;
  accelerations(q0(), Vec7::Zero(), qdd, lambda);
  const Vec7 qdd_ref = qdd0();
  const Vec6c lam_ref = lambda0();
  for (int i = 0; i < 7; ++i)
    EXPECT_LT(relErr(qdd[i], qdd_ref[i], qdd_ref.cwiseAbs().maxCoeff()), 1e-10) << "qdd " << i;
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(relErr(lambda[i], lam_ref[i], lam_ref.cwiseAbs().maxCoeff()), 1e-10) << "lambda " << i;
  // the relative error of each nonzero published entry on its own
  EXPECT_LT(relErr(qdd[0], qdd_ref[0], std::abs(qdd_ref[0])), 1e-10);
  EXPECT_LT(relErr(qdd[1], qdd_ref[1], std::abs(qdd_ref[1])), 1e-10);
  EXPECT_LT(relErr(lambda[0], lam_ref[0], std::abs(lam_ref[0])), 1e-10);
  EXPECT_LT(relErr(lambda[1], lam_ref[1], std::abs(lam_ref[1])), 1e-10);
}

TEST(SevenBodyOracle, JacobianIsDerivativeOfConstraints) {
  Vec7 q = q0();
  q += Vec7::LinSpaced(0.1, 0.7);  // a generic (inconsistent) configuration
  const Mat67 G = constraintJacobian(q);
  const double h = 1e-6;
  for (int j = 0; j < 7; ++j) {
    Vec7 qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    const Vec6c dg = (constraints(qp) - constraints(qm)) / (2 * h);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(G(i, j), dg[i], 1e-9) << i << "," << j;
  }
}

TEST(SevenBodyOracle, MassMatrixIsSymmetricPositiveDefinite) {
  const Mat7 M = massMatrix(q0());
  EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);
  Eigen::SelfAdjointEigenSolver<Mat7> es(M);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}
