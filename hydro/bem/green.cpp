// Free-surface Green function of infinite depth: see green.hpp for the method.
#include "hydro/bem/green.hpp"

#include "hydro/bem/quadrature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

namespace heavesim::bem {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEuler = 0.57721566490153286061;

// ---- the theta integrands ----
// The i pi e^w part of the integrand is done apart (it oscillates with X cos(theta)): its integrals
// are the Struve-type S1 = int_0^{pi/2} sin(X cos) and S2 = int_0^{pi/2} cos cos(X cos), functions of X only.
V2 struveParts(double X) {
  auto f = [X](double th) -> V2 {
    const double ct = std::cos(th);
    return {std::sin(X * ct), ct * std::cos(X * ct)};
  };
  V2 s{0.0, 0.0};
  const int pieces = 1 + static_cast<int>(X / 4.0);
  for (int k = 0; k < pieces; ++k) {
    const V2 r = adaptive(f, 0.5 * kPi * k / pieces, 0.5 * kPi * (k + 1) / pieces, 1e-13);
    s[0] += r[0];
    s[1] += r[1];
  }
  return s;
}

// (F0, dF0/dX) from the non-oscillating part e^w E1(w) and the Struve parts.
V2 thetaIntegrals(double X, double Y, const V2& struve) {
  auto f = [X, Y](double th) -> V2 {
    const double ct = std::cos(th);
    const cdouble w(Y, std::max(X * ct, 0.0));
    const cdouble p = expE1(w);
    const cdouble dp = cdouble(0.0, ct) * (p - 1.0 / w);
    return {p.real(), dp.real()};
  };
  const V2 r = adaptive(f, 0.0, 0.5 * kPi, 1e-10);
  const double eY = std::exp(Y);
  return {2.0 / kPi * r[0] - 2.0 * eY * struve[0], 2.0 / kPi * r[1] - 2.0 * eY * struve[1]};
}

// rho = sqrt(X^2 + Y^2) (X, Y of order 1-100: no overflow; glibc's hypot cost 12 % of an assembly)
WaveGreen assemble(double X, double Y, double rho, double F0, double F0x, double J0, double J1) {
  const double eY = std::exp(Y);
  WaveGreen w;
  w.g = cdouble(2.0 * F0, 2.0 * kPi * eY * J0);
  w.g_x = cdouble(2.0 * F0x, -2.0 * kPi * eY * J1);
  w.g_y = w.g + 2.0 / rho;
  return w;
}

// ---- the table ----
struct Axis {  // piecewise uniform: [0, b1] step h1, then (b1, b2] step h2; coordinate s >= 0
  double b1, h1, b2, h2;
  double r1, r2;  // 1 / h1, 1 / h2
  int n1, n;  // nodes of the first segment (incl. 0) - 1 == intervals; total nodes
  Axis(double b1_, double h1_, double b2_, double h2_) : b1(b1_), h1(h1_), b2(b2_), h2(h2_), r1(1.0 / h1_), r2(1.0 / h2_) {
    n1 = static_cast<int>(std::lround(b1 / h1));
    n = n1 + static_cast<int>(std::lround((b2 - b1) / h2)) + 1;
  }
  double node(int i) const { return i <= n1 ? i * h1 : b1 + (i - n1) * h2; }
  // first node of the 4-point stencil around s and the Lagrange weights
  int stencil(double s, double w[4]) const {
    int i = s < b1 ? static_cast<int>(s / h1) : n1 + static_cast<int>((s - b1) / h2);
    i = std::clamp(i - 1, 0, n - 4);
    if (i + 3 <= n1 || i >= n1) {  // the 4 nodes in one uniform segment: the cubic weights in closed form
      const double u = (s - node(i + 1)) * (i >= n1 ? r2 : r1);  // nodes at -1, 0, 1, 2
      w[0] = -u * (u - 1.0) * (u - 2.0) / 6.0;
      w[1] = (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0;
      w[2] = -(u + 1.0) * u * (u - 2.0) / 2.0;
      w[3] = (u + 1.0) * u * (u - 1.0) / 6.0;
      return i;
    }
    double t[4];
    for (int k = 0; k < 4; ++k) t[k] = node(i + k);
    for (int k = 0; k < 4; ++k) {
      double p = 1.0;
      for (int m = 0; m < 4; ++m)
        if (m != k) p *= (s - t[m]) / (t[k] - t[m]);
      w[k] = p;
    }
    return i;
  }
};

// Built lazily by blocks of nodes (a solve touches only the (X, Y) range of its body and
// frequency): block (bx, by) owns the nodes [bx*kBx, (bx+1)*kBx) x [by*kBy, (by+1)*kBy).
constexpr int kBx = 16, kBy = 8;

struct Table {
  Axis ax{4.0, 0.05, kGreenTableXMax, 0.25};
  Axis ay{2.0, 0.05, -kGreenTableYMin, 0.3};  // s = -Y
  int nbx, nby;
  std::vector<V2> f;           // [iy * nx + ix]: the regular parts of F0 and dF0/dX side by side (one cache line per stencil row)
  std::vector<double> j0, j1;  // [ix]
  std::vector<V2> struve;      // [ix]
  std::unique_ptr<std::once_flag[]> built;
  Table() {
    const int nx = ax.n, ny = ay.n;
    nbx = (nx + kBx - 1) / kBx;
    nby = (ny + kBy - 1) / kBy;
    built.reset(new std::once_flag[static_cast<size_t>(nbx) * nby]);
    f.resize(static_cast<size_t>(nx) * ny);
    j0.resize(nx);
    j1.resize(nx);
    struve.resize(nx);
    for (int ix = 0; ix < nx; ++ix) {
      j0[ix] = std::cyl_bessel_j(0.0, ax.node(ix));
      j1[ix] = std::cyl_bessel_j(1.0, ax.node(ix));
      struve[ix] = struveParts(ax.node(ix) == 0.0 ? 1e-7 : ax.node(ix));
    }
  }
  void buildBlock(int bx, int by) {
    const int nx = ax.n, ny = ay.n;
    for (int iy = by * kBy; iy < std::min(ny, (by + 1) * kBy); ++iy) {
      const double Y = -ay.node(iy);
      for (int ix = bx * kBx; ix < std::min(nx, (bx + 1) * kBx); ++ix) {
        double X = ax.node(ix);
        if (X == 0.0 && Y == 0.0) X = 1e-7;  // the regular parts' limits at the origin
        const double rho = std::sqrt(X * X + Y * Y);
        const V2 r = thetaIntegrals(X, Y, struve[ix]);
        f[static_cast<size_t>(iy) * nx + ix] = {r[0] + std::log(rho - Y), r[1] + X / (rho * (rho - Y))};
      }
    }
  }
  void ensure(int ix, int iy) {  // the 4x4 stencil from (ix, iy)
    for (int bx = ix / kBx; bx <= (ix + 3) / kBx; ++bx)
      for (int by = iy / kBy; by <= (iy + 3) / kBy; ++by)
        std::call_once(built[static_cast<size_t>(by) * nbx + bx], [this, bx, by] { buildBlock(bx, by); });
  }
};

Table& table() {
  static Table t;
  return t;
}

}  // namespace

cdouble expE1(cdouble z) {
  // moduli by sqrt(norm) (no overflow for the arguments here; glibc's hypot behind std::abs was a tenth of
  // the table's build time); compared squared where only a comparison is needed
  const double az = std::sqrt(std::norm(z));
  if (az == 0.0) return {HUGE_VAL, 0.0};
  if (az <= 2.0 || (az + z.real() < 8.0 && az < 40.0)) {
    // E1 = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!)
    cdouble term = 1.0, sum = 0.0;
    for (int n = 1; n < 400; ++n) {
      term *= -z / static_cast<double>(n);
      const cdouble add = term / static_cast<double>(n);
      sum += add;
      if (std::norm(add) < 1e-34 * std::norm(sum)) break;
    }
    const cdouble logz = std::log(z.imag() == 0.0 ? cdouble(z.real(), +0.0) : z);
    return std::exp(z) * (-kEuler - logz - sum);
  }
  if (az < 40.0) {
    // continued fraction e^z E1(z) = 1/(z+1- 1/(z+3- 4/(z+5- ...))) (modified Lentz)
    const double tiny = 1e-300;
    cdouble b = z + 1.0, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 20000; ++i) {
      const double an = -static_cast<double>(i) * i;
      b += 2.0;
      d = 1.0 / (an * d + b);
      c = b + an / c;
      const cdouble del = c * d;
      h *= del;
      if (std::norm(del - 1.0) < 1e-30) break;
    }
    return h;
  }
  // asymptotic series sum (-1)^k k! / z^{k+1}, to its smallest term
  cdouble term = 1.0 / z, sum = term;
  for (int k = 1; k < 60; ++k) {
    const cdouble next = term * (-static_cast<double>(k)) / z;
    if (std::norm(next) > std::norm(term)) break;
    term = next;
    sum += term;
    if (std::norm(term) < 1e-34 * std::norm(sum)) break;
  }
  return sum;
}

WaveGreen waveGreenDirect(double X, double Y) {
  const V2 r = thetaIntegrals(X, Y, struveParts(X));
  return assemble(X, Y, std::sqrt(X * X + Y * Y), r[0], r[1], std::cyl_bessel_j(0.0, X), std::cyl_bessel_j(1.0, X));
}

WaveGreen waveGreen(double X, double Y) {
  if (X > kGreenTableXMax || Y < kGreenTableYMin) return waveGreenDirect(X, Y);
  Table& t = table();
  double wx[4], wy[4];
  const int ix = t.ax.stencil(X, wx), iy = t.ay.stencil(-Y, wy);
  t.ensure(ix, iy);
  const int nx = t.ax.n;
  double f1 = 0.0, f2 = 0.0, j0 = 0.0, j1 = 0.0;
  for (int b = 0; b < 4; ++b) {
    const V2* r = &t.f[static_cast<size_t>(iy + b) * nx + ix];
    double s1 = 0.0, s2 = 0.0;
    for (int a = 0; a < 4; ++a) {
      s1 += wx[a] * r[a][0];
      s2 += wx[a] * r[a][1];
    }
    f1 += wy[b] * s1;
    f2 += wy[b] * s2;
  }
  for (int a = 0; a < 4; ++a) {
    j0 += wx[a] * t.j0[ix + a];
    j1 += wx[a] * t.j1[ix + a];
  }
  const double rho = std::sqrt(X * X + Y * Y);
  const double F0 = f1 - std::log(rho - Y);
  const double F0x = f2 - X / (rho * (rho - Y));
  return assemble(X, Y, rho, F0, F0x, j0, j1);
}

namespace {
template <class F>
double pvAtOne(const F& f, double Y) {  // PV int_0^inf f(t)/(t-1) dt, f decaying like e^{tY}
  const double f1 = f(1.0);
  auto g = [&](double t) -> V2 { return {(f(t) - f1) / (t - 1.0), 0.0}; };
  // PV int_0^2 1/(t-1) = 0; g's rounding noise (eps f(1) / |t - 1|, from the subtraction) is not seen by
  // the quadrature's rounding floor, and deeper bisection adds noise (green_finite.cpp): limited to 2^-20
  double s = adaptive(g, 0.0, 1.0, 1e-13, 20)[0] + adaptive(g, 1.0, 2.0, 1e-13, 20)[0];
  const double tmax = 2.0 + 45.0 / -Y;
  auto h = [&](double t) -> V2 { return {f(t) / (t - 1.0), 0.0}; };
  for (double a = 2.0; a < tmax; a += 0.5) s += adaptive(h, a, a + 0.5, 1e-14)[0];
  return s;
}
}  // namespace

double f0ByTQuadrature(double X, double Y) {
  return pvAtOne([X, Y](double t) { return std::exp(t * Y) * std::cyl_bessel_j(0.0, t * X); }, Y);
}
double f0xByTQuadrature(double X, double Y) {
  return pvAtOne([X, Y](double t) { return -t * std::exp(t * Y) * std::cyl_bessel_j(1.0, t * X); }, Y);
}

}  // namespace heavesim::bem
