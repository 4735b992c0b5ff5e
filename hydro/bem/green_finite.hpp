// Free-surface Green function in water of finite depth h (hydro/bem), time dependence exp(-i w t).
//
// John (1950), Wehausen & Laitone (1960, eq. 13.18): with nu = w^2 / g, field point (R, z), source
// depth zeta, both in [-h, 0],
//   G = 1/r + 1/r2 + 2 PV int_0^inf (k + nu) e^{-kh} cosh k(z+h) cosh k(zeta+h) / (k sinh kh - nu cosh kh)
//                                   J0(kR) dk  + i pi Res,
// r2 the distance to the image of the source below the bottom (z = -2h - zeta); the only real pole
// is k0 with k0 tanh(k0 h) = nu, passed so that the waves are outgoing. Expanding the cosh products,
//   G = 1/r + 1/r2 + sum_{i=1..4} PV int_0^inf D(k) e^{k Y_i} J0(kR) dk,
//   D(k) = (k + nu) / ((k - nu) - (k + nu) e^{-2kh}),
//   Y_1 = z + zeta, Y_2 = -(z + zeta) - 4h, Y_3 = z - zeta - 2h, Y_4 = zeta - z - 2h (all <= 0).
//
// Method (the infinite-depth function plus a regular correction): for the Y_1 term, D = 1 +
// 2 nu / (k - nu) + E(k) with E(k) = (k + nu)^2 e^{-2kh} / ((k - nu)((k - nu) - (k + nu) e^{-2kh}))
// exponentially decaying; the first two parts give exactly the infinite-depth Green function of
// green.hpp (1/r + 1/r' + nu Gw), so
//   G = G_inf + C,  C = 1/r2 + sum_{i=2..4} [1/rho_i + W_D(R, Y_i)] + W_E(R, Y_1),
//   W_E(R, Y) = PV int E(k) e^{kY} J0(kR) dk,  W_D(R, Y) = PV int (D(k) - 1) e^{kY} J0(kR) dk,
// plus the imaginary parts from the residues (closed form): Im G = pi c0 sum_i e^{k0 Y_i} J0(k0 R),
// c0 = Res_{k0} D = (k0 + nu) / (1 - e^{-2 k0 h} + 2h (k0 + nu) e^{-2 k0 h}); Im G_inf = 2 pi nu e^{nu Y_1} J0(nu R).
// C is regular in the fluid (its integrands decay at least like e^{-k h}). The PV integrals are
// composite Gauss-Legendre rules (16 points) whose panels lie symmetric about each pole (nu and
// k0: the odd pole part then sums to zero, the PV is exact) and are graded geometrically away
// from them, up to k = 37 / (decay length); the same nodes serve every (R, Y) of one frequency, so
// C and its R- and z-derivatives are tabulated per frequency, as A(R, z + zeta) (the Y_1 and Y_2 terms and
// 1/r2) plus B(R, |z - zeta|) (the Y_3 and Y_4 terms), over the body's range (step
// 0.1 / max(k0, 18 / h)) and interpolated with 4 x 4-point Lagrange stencils. Accuracy against
// adaptive quadrature of the defining (John) integral itself: tests/test_green_finite.cpp.
#pragma once

#include <complex>
#include <vector>

namespace heavesim::bem {

using cdouble = std::complex<double>;

/// Wavenumber k (1/m) of the dispersion relation k tanh(k h) = nu (nu = w^2 / g, 1/m) in depth h
/// (m; infinity: k = nu). Newton from the shallow/deep guess, relative accuracy 1e-14.
double waveNumber(double nu, double h);

/// The correction C = G - G_inf and its gradient in the field point.
struct FiniteDepthCorrection {
  cdouble c;     ///< C, 1/m
  cdouble c_R;   ///< dC/dR (R the horizontal distance), 1/m^2
  cdouble c_z;   ///< dC/dz (z the field point's vertical coordinate), 1/m^2
  cdouble c_zeta;  ///< dC/dzeta (the source point's; C is symmetric in z, zeta), 1/m^2
};

/// The finite-depth correction for one frequency and depth, tabulated over the range of a body:
/// horizontal distances up to r_max (m) and depths z, zeta in [z_min, 0] (m, z_min > -h).
class FiniteDepthGreen {
 public:
  FiniteDepthGreen(double nu, double h, double r_max, double z_min);
  /// C at the horizontal distance R >= 0 (m), field depth z and source depth zeta (m, <= 0).
  FiniteDepthCorrection eval(double R, double z, double zeta) const;
  /// The same by the quadrature without the tables (the tables' source; slow).
  FiniteDepthCorrection evalDirect(double R, double z, double zeta) const;
  double k0() const { return k0_; }
  double c0() const { return c0_; }
  int quadratureNodes() const { return static_cast<int>(kq_.size()); }

  struct Table {  // nodes R = i dr, y = y0 + j dy; per node the complex value, d/dR, d/dy
    double dr = 0, y0 = 0, dy = 0;
    int nr = 0, ny = 0;
    std::vector<cdouble> v;  // [(j * nr + i) * 3 + d]
  };
  /// A term of a table at its coordinate y: Y = a + b y; kind 0: W_E(R, Y), 1: 1/rho + W_D(R, Y),
  /// 2: 1/rho only (rho = sqrt(R^2 + Y^2)).
  struct Term {
    int kind;
    double a, b;
  };

 private:
  void direct(bool e, double R, double Y, cdouble out[3]) const;  // W_E (e) or W_D and derivatives
  void terms(const std::vector<Term>& ts, double R, double y, cdouble out[3]) const;  // by the quadrature
  void lookup(const Table& t, const std::vector<Term>& ts, double R, double y, cdouble out[3]) const;
  void build(Table& t, const std::vector<Term>& ts, double r_max, double y_lo, double y_hi, double step);
  double nu_, h_, k0_, c0_;
  std::vector<double> kq_, wE_, wD_;  // nodes, weights times E(k) and D(k) - 1
  // C = A(R, z + zeta) + B(R, |z - zeta|): A the E-term, the bed image and the Y_2 term; B the
  // Y_3 and Y_4 terms (even in z - zeta)
  std::vector<Term> termsA_, termsB_;
  Table tA_, tB_;
};

/// Real part of G - 1/r by adaptive quadrature of John's integral above (the PV by subtracting
/// the pole over [0, 2 k0]), for tests: independent of the decomposition. Needs z + zeta < 0.
double finiteDepthGreenByQuadrature(double nu, double h, double R, double z, double zeta);

}  // namespace heavesim::bem
