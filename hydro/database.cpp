#include "hydro/database.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace heavesim {

namespace {

// Index k and weight s such that value = (1 - s) y[k] + s y[k + 1]; clamps outside.
void bracket(const std::vector<double>& x, double xq, int& k, double& s) {
  const int n = static_cast<int>(x.size());
  if (n == 1 || xq <= x.front()) {
    k = 0;
    s = 0.0;
    return;
  }
  if (xq >= x.back()) {
    k = n - 2;
    s = 1.0;
    return;
  }
  k = static_cast<int>(std::upper_bound(x.begin(), x.end(), xq) - x.begin()) - 1;
  s = (xq - x[k]) / (x[k + 1] - x[k]);
}

}  // namespace

void HydroDatabase::check() const {
  if (omega.empty()) throw std::logic_error("HydroDatabase: no frequencies");
  if (A.size() != omega.size() || B.size() != omega.size())
    throw std::logic_error("HydroDatabase: A, B and omega sizes differ");
  for (std::size_t k = 1; k < omega.size(); ++k)
    if (!(omega[k] > omega[k - 1])) throw std::logic_error("HydroDatabase: omega not increasing");
  for (std::size_t k = 1; k < heading.size(); ++k)
    if (!(heading[k] > heading[k - 1])) throw std::logic_error("HydroDatabase: heading not increasing");
  if (X.size() != omega.size() * heading.size())
    throw std::logic_error("HydroDatabase: excitation table size differs from omega x heading");
}

Mat6 HydroDatabase::addedMass(double w) const {
  if (w < omega.front()) {
    if (!has_A0) return A.front();
    const double s = std::max(w, 0.0) / omega.front();
    return (1.0 - s) * A0 + s * A.front();
  }
  int k;
  double s;
  bracket(omega, w, k, s);
  if (omega.size() == 1) return A[0];
  return (1.0 - s) * A[k] + s * A[k + 1];
}

Mat6 HydroDatabase::damping(double w) const {
  if (w < omega.front()) return (std::max(w, 0.0) / omega.front()) * B.front();
  int k;
  double s;
  bracket(omega, w, k, s);
  if (omega.size() == 1) return B[0];
  return (1.0 - s) * B[k] + s * B[k + 1];
}

Vec6c HydroDatabase::excitation(double w, double beta) const {
  const int nb = static_cast<int>(heading.size());
  if (nb == 0) throw std::logic_error("HydroDatabase: no excitation data");
  const double two_pi = 2.0 * std::numbers::pi;
  if (heading.back() - heading.front() >= two_pi - 1e-9) {
    while (beta < heading.front()) beta += two_pi;
    while (beta > heading.back()) beta -= two_pi;
  }
  int kw = 0, kb = 0;
  double sw = 0.0, sb = 0.0;
  bracket(omega, w, kw, sw);
  if (nb > 1) bracket(heading, beta, kb, sb);
  const int kw1 = omega.size() > 1 ? kw + 1 : kw;
  const int kb1 = nb > 1 ? kb + 1 : kb;
  auto at = [&](int i, int b) -> const Vec6c& { return X[static_cast<std::size_t>(i) * nb + b]; };
  return (1.0 - sw) * ((1.0 - sb) * at(kw, kb) + sb * at(kw, kb1)) +
         sw * ((1.0 - sb) * at(kw1, kb) + sb * at(kw1, kb1));
}

Mat6 gravityRestoring(double mass, const Vec3& r_G, double g) {
  Mat6 C = Mat6::Zero();
  C(3, 3) = -mass * g * r_G.z();
  C(4, 4) = -mass * g * r_G.z();
  C(3, 5) = mass * g * r_G.x();
  C(4, 5) = mass * g * r_G.y();
  return C;
}

Mat6 wamitToSpatial(const Mat6& m) {
  Mat6 r;
  r.topLeftCorner<3, 3>() = m.bottomRightCorner<3, 3>();
  r.topRightCorner<3, 3>() = m.bottomLeftCorner<3, 3>();
  r.bottomLeftCorner<3, 3>() = m.topRightCorner<3, 3>();
  r.bottomRightCorner<3, 3>() = m.topLeftCorner<3, 3>();
  return r;
}

}  // namespace heavesim
