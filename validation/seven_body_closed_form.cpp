#include "validation/seven_body_closed_form.hpp"

#include <cmath>

#include <Eigen/LU>

namespace heavesim::validation::andrews {
namespace {
constexpr double m1 = 0.04325, m2 = 0.00365, m3 = 0.02373, m4 = 0.00706, m5 = 0.07050, m6 = 0.00706,
                 m7 = 0.05498;
constexpr double I1 = 2.194e-6, I2 = 4.410e-7, I3 = 5.255e-6, I4 = 5.667e-7, I5 = 1.169e-5, I6 = 5.667e-7,
                 I7 = 1.912e-5;
constexpr double xa = -0.06934, ya = -0.00227, xb = -0.03635, yb = 0.03273, xc = 0.014, yc = 0.072;
constexpr double d = 0.028, da = 0.0115, e = 0.02, ea = 0.01421, rr = 0.007, ra = 0.00092, ss = 0.035,
                 sa = 0.01874, sb = 0.01043, sc = 0.018, sd = 0.02, ta = 0.02308, tb = 0.00916, u = 0.04,
                 ua = 0.01228, ub = 0.00449, zf = 0.02, zt = 0.04, fa = 0.01421;
constexpr double c0 = 4530.0, l0 = 0.07785, mom = 0.033;
}  // namespace

Mat7 massMatrix(const Vec7& q) {
  const double cth = std::cos(q[1]), sph = std::sin(q[3]), som = std::sin(q[5]);
  Mat7 M = Mat7::Zero();
  M(0, 0) = m1 * ra * ra + m2 * (rr * rr - 2 * da * rr * cth + da * da) + I1 + I2;
  M(1, 0) = M(0, 1) = m2 * (da * da - da * rr * cth) + I2;
  M(1, 1) = m2 * da * da + I2;
  M(2, 2) = m3 * (sa * sa + sb * sb) + I3;
  M(3, 3) = m4 * (e - ea) * (e - ea) + I4;
  M(4, 3) = M(3, 4) = m4 * ((e - ea) * (e - ea) + zt * (e - ea) * sph) + I4;
  M(4, 4) = m4 * (zt * zt + 2 * zt * (e - ea) * sph + (e - ea) * (e - ea)) + m5 * (ta * ta + tb * tb) + I4 + I5;
  M(5, 5) = m6 * (zf - fa) * (zf - fa) + I6;
  M(6, 5) = M(5, 6) = m6 * ((zf - fa) * (zf - fa) - u * (zf - fa) * som) + I6;
  M(6, 6) = m6 * ((zf - fa) * (zf - fa) - 2 * u * (zf - fa) * som + u * u) + m7 * (ua * ua + ub * ub) + I6 + I7;
  return M;
}

Vec7 forces(const Vec7& q, const Vec7& qd) {
  const double sth = std::sin(q[1]), cga = std::cos(q[2]), sga = std::sin(q[2]), cph = std::cos(q[3]),
               com = std::cos(q[5]);
  const double xd = sd * cga + sc * sga + xb, yd = sd * sga - sc * cga + yb;
  const double L = std::sqrt((xd - xc) * (xd - xc) + (yd - yc) * (yd - yc));
  const double F = -c0 * (L - l0) / L, Fx = F * (xd - xc), Fy = F * (yd - yc);
  Vec7 f;
  f[0] = mom - m2 * da * rr * qd[1] * (qd[1] + 2 * qd[0]) * sth;
  f[1] = m2 * da * rr * qd[0] * qd[0] * sth;
  f[2] = Fx * (sc * cga - sd * sga) + Fy * (sd * cga + sc * sga);
  f[3] = m4 * zt * (e - ea) * qd[4] * qd[4] * cph;
  f[4] = -m4 * zt * (e - ea) * qd[3] * (qd[3] + 2 * qd[4]) * cph;
  f[5] = -m6 * u * (zf - fa) * qd[6] * qd[6] * com;
  f[6] = m6 * u * (zf - fa) * qd[5] * (qd[5] + 2 * qd[6]) * com;
  return f;
}

Vec6c constraints(const Vec7& q) {
  const double be = q[0], th = q[1], ga = q[2], ph = q[3], de = q[4], om = q[5], ep = q[6];
  const double fx = rr * std::cos(be) - d * std::cos(be + th), fy = rr * std::sin(be) - d * std::sin(be + th);
  Vec6c g;
  g[0] = fx - ss * std::sin(ga) - xb;
  g[1] = fy + ss * std::cos(ga) - yb;
  g[2] = fx - e * std::sin(ph + de) - zt * std::cos(de) - xa;
  g[3] = fy + e * std::cos(ph + de) - zt * std::sin(de) - ya;
  g[4] = fx - zf * std::cos(om + ep) - u * std::sin(ep) - xa;
  g[5] = fy - zf * std::sin(om + ep) + u * std::cos(ep) - ya;
  return g;
}

Mat67 constraintJacobian(const Vec7& q) {
  const double be = q[0], th = q[1], ga = q[2], ph = q[3], de = q[4], om = q[5], ep = q[6];
  Mat67 G = Mat67::Zero();
  const double sb_ = std::sin(be), cb_ = std::cos(be), sbt = std::sin(be + th), cbt = std::cos(be + th);
  for (int k = 0; k < 3; ++k) {
    G(2 * k, 0) = -rr * sb_ + d * sbt;
    G(2 * k, 1) = d * sbt;
    G(2 * k + 1, 0) = rr * cb_ - d * cbt;
    G(2 * k + 1, 1) = -d * cbt;
  }
  G(0, 2) = -ss * std::cos(ga);
  G(1, 2) = -ss * std::sin(ga);
  G(2, 3) = -e * std::cos(ph + de);
  G(2, 4) = -e * std::cos(ph + de) + zt * std::sin(de);
  G(3, 3) = -e * std::sin(ph + de);
  G(3, 4) = -e * std::sin(ph + de) - zt * std::cos(de);
  G(4, 5) = zf * std::sin(om + ep);
  G(4, 6) = zf * std::sin(om + ep) - u * std::cos(ep);
  G(5, 5) = -zf * std::cos(om + ep);
  G(5, 6) = -zf * std::cos(om + ep) - u * std::sin(ep);
  return G;
}

Vec7 q0() {
  Vec7 q;
  q << -0.0617138900142764496358948458001, 0.0, 0.455279819163070380255912382449,
      0.222668390165885884674473185609, 0.487364979543842550225598953530, -0.222668390165885884674473185609,
      1.23054744454982119249735015568;
  return q;
}
Vec7 qdd0() {
  Vec7 a;
  a << 14222.4439199541138705911625887, -10666.8329399655854029433719415, 0, 0, 0, 0, 0;
  return a;
}
Vec6c lambda0() {
  Vec6c l;
  l << 98.5668703962410896057654982170, -6.12268834425566265503114393122, 0, 0, 0, 0;
  return l;
}

void accelerations(const Vec7& q, const Vec7& qd, Vec7& qdd, Vec6c& lambda) {
  // Gdot qd = d/dt (G qd) at fixed qd: the second derivative of g along qd, written out.
  const double be = q[0], th = q[1], ga = q[2], ph = q[3], de = q[4], om = q[5], ep = q[6];
  const double wb = qd[0], wbt = qd[0] + qd[1], wg = qd[2], wpd = qd[3] + qd[4], wd = qd[4],
               woe = qd[5] + qd[6], we = qd[6];
  // second time derivative of g with qdd = 0 (pure velocity terms)
  const double fxx = -rr * std::cos(be) * wb * wb + d * std::cos(be + th) * wbt * wbt;
  const double fyy = -rr * std::sin(be) * wb * wb + d * std::sin(be + th) * wbt * wbt;
  Vec6c gdd;
  gdd[0] = fxx + ss * std::sin(ga) * wg * wg;
  gdd[1] = fyy - ss * std::cos(ga) * wg * wg;
  gdd[2] = fxx + e * std::sin(ph + de) * wpd * wpd + zt * std::cos(de) * wd * wd;
  gdd[3] = fyy - e * std::cos(ph + de) * wpd * wpd + zt * std::sin(de) * wd * wd;
  gdd[4] = fxx + zf * std::cos(om + ep) * woe * woe + u * std::sin(ep) * we * we;
  gdd[5] = fyy + zf * std::sin(om + ep) * woe * woe - u * std::cos(ep) * we * we;
  Eigen::Matrix<double, 13, 13> K = Eigen::Matrix<double, 13, 13>::Zero();
  const Mat67 G = constraintJacobian(q);
  K.topLeftCorner<7, 7>() = massMatrix(q);
  K.topRightCorner<7, 6>() = G.transpose();
  K.bottomLeftCorner<6, 7>() = G;
  Eigen::Matrix<double, 13, 1> rhs;
  rhs << forces(q, qd), -gdd;
  const Eigen::Matrix<double, 13, 1> x = K.fullPivLu().solve(rhs);
  qdd = x.head<7>();
  lambda = x.tail<6>();
}

}  // namespace heavesim::validation::andrews
