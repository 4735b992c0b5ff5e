// Free-surface Green function of infinite depth (hydro/bem), time dependence exp(-i w t).
//
//   G(x, xi) = 1/r + 1/r' + K Gw(X, Y),   X = K R,  Y = K (z + zeta) <= 0,  K = w^2 / g,
//   Gw(X, Y) = 2 F0(X, Y) + 2 pi i e^Y J0(X),   F0 = PV int_0^inf e^{tY} J0(tX) / (t - 1) dt,
// r the distance to the source, r' to its mirror image in z = 0, R the horizontal distance
// (Wehausen & Laitone 1960; Newman 1985, J. Eng. Math. 19). The wave term radiates outgoing waves
// (~ H0^(1)(K R) e^{-i w t}).
//
// Method (a Delhommeau-type tabulation, our own derivation): writing J0 as an integral over theta,
//   F0(X, Y) = (2/pi) int_0^{pi/2} Re[ e^w (E1(w) + i pi) ] dtheta,   w = Y + i X cos(theta),
// with the complex exponential integral E1 on its principal branch (power series, continued
// fraction, asymptotic series by region), and
//   dF0/dX = (2/pi) int_0^{pi/2} Re[ i cos(theta) (e^w (E1(w) + i pi) - 1/w) ] dtheta,
//   dF0/dY = F0 + 1/rho,  rho = sqrt(X^2 + Y^2).
// These theta-integrals (adaptive Gauss-Kronrod) are evaluated once per process on a (X, Y) grid
// of the regular parts F0 + ln(rho - Y) and dF0/dX + X / (rho (rho - Y)) (the logarithmic
// singularity at the origin removed analytically) and interpolated by 4x4-point Lagrange
// (bicubic) stencils; outside the grid the theta-integrals are evaluated directly. Accuracy
// against direct quadrature of the t-integral: tests/test_green.cpp.
#pragma once

#include <complex>

namespace heavesim::bem {

using cdouble = std::complex<double>;

/// e^z E1(z) on the principal branch (cut along the negative real axis; on the cut the value from
/// above, Im z = +0). Relative accuracy ~1e-12 for Re z <= 0 (the only use here).
cdouble expE1(cdouble z);

/// Nondimensional wave part and its derivatives at (X, Y), X >= 0, Y <= 0, rho > 0.
struct WaveGreen {
  cdouble g;     ///< Gw
  cdouble g_x;   ///< dGw/dX
  cdouble g_y;   ///< dGw/dY
};

/// From the table (built on first use, thread-safe; ~1 s), or directly outside it.
WaveGreen waveGreen(double X, double Y);

/// Direct evaluation by the theta-integrals (slow; the table's source, and for points outside it).
WaveGreen waveGreenDirect(double X, double Y);

/// F0 by direct adaptive quadrature of its t-integral (principal value handled by subtracting the
/// pole), for tests: independent of the theta representation. Needs Y <= -0.05.
double f0ByTQuadrature(double X, double Y);
/// dF0/dX by the same route: -PV int_0^inf t e^{tY} J1(tX) / (t - 1) dt.
double f0xByTQuadrature(double X, double Y);

/// Table extent (outside it waveGreen evaluates directly).
constexpr double kGreenTableXMax = 100.0;
constexpr double kGreenTableYMin = -30.0;

}  // namespace heavesim::bem
