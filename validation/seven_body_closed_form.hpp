// The literature's closed-form equations of the seven-body mechanism (Andrews' squeezing
// mechanism; Schiehlen 1990, Hairer & Wanner II sec. VII.7, test set problem `andrews`), typed
// in from reference/seven_body.md. An oracle independent of the multibody kernel: the kernel
// model in models/seven_body must reproduce M, f, g, G at any state.
//
// Coordinates q = (beta, Theta, gamma, Phi, delta, Omega, epsilon), rad. SI units.
//   M(q) q'' = f(q, q') - G(q)^T lambda,  g(q) = 0,  G = dg/dq (6 x 7).
#pragma once

#include <Eigen/Core>

namespace heavesim::validation::andrews {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Vec6c = Eigen::Matrix<double, 6, 1>;
using Mat67 = Eigen::Matrix<double, 6, 7>;

Mat7 massMatrix(const Vec7& q);
Vec7 forces(const Vec7& q, const Vec7& qd);
Vec6c constraints(const Vec7& q);
Mat67 constraintJacobian(const Vec7& q);

/// Published consistent initial values.
Vec7 q0();
Vec7 qdd0();
Vec6c lambda0();

/// Solves [M G^T; G 0] [qdd; lambda] = [f; -Gdot qd] with the closed form (Gdot qd by
/// differentiating G along qd analytically). Returns qdd (7) and lambda (6).
void accelerations(const Vec7& q, const Vec7& qd, Vec7& qdd, Vec6c& lambda);

}  // namespace heavesim::validation::andrews
