// Free-surface Green function of finite depth: see green_finite.hpp for the method.
#include "hydro/bem/green_finite.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hydro/bem/quadrature.hpp"

namespace heavesim::bem {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kGauss = 16;

struct Segment {
  double c, hw;  // centre, half-width
};

/// Segments covering [a, b]: widths growing geometrically (x 2) from wa at a and from wb at b
/// (the neighbouring pole intervals' widths), capped at wmax.
void fill(double a, double b, double wa, double wb, double wmax, std::vector<Segment>& out) {
  std::vector<Segment> right;
  double x = a, y = b;
  wa = std::min(wa, wmax);
  wb = std::min(wb, wmax);
  while (y - x > 0.0) {
    if (wa + wb >= y - x) {
      const int n = std::max(1, static_cast<int>(std::ceil((y - x) / wmax)));
      for (int k = 0; k < n; ++k) {
        const double s = x + (y - x) * k / n, e = x + (y - x) * (k + 1) / n;
        out.push_back({0.5 * (s + e), 0.5 * (e - s)});
      }
      break;
    }
    out.push_back({x + 0.5 * wa, 0.5 * wa});
    x += wa;
    right.push_back({y - 0.5 * wb, 0.5 * wb});
    y -= wb;
    wa = std::min(2.0 * wa, wmax);
    wb = std::min(2.0 * wb, wmax);
  }
  out.insert(out.end(), right.rbegin(), right.rend());
}

}  // namespace

double waveNumber(double nu, double h) {
  if (!(nu > 0.0)) throw std::invalid_argument("waveNumber: nu must be > 0");
  if (!std::isfinite(h)) return nu;
  if (!(h > 0.0)) throw std::invalid_argument("waveNumber: depth must be > 0");
  const double x0 = nu * h;  // solve y tanh y = x0 for y = k h
  if (x0 > 20.0) return nu;  // tanh(y) = 1 to 1e-17
  double y = x0 < 1.0 ? std::sqrt(x0) * (1.0 + x0 / 6.0) : x0 / std::tanh(x0);
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(y), f = y * t - x0, df = t + y * (1.0 - t * t);
    const double dy = f / df;
    y -= dy;
    if (std::abs(dy) < 1e-15 * y) break;
  }
  return y / h;
}

FiniteDepthGreen::FiniteDepthGreen(double nu, double h, double r_max, double z_min) : nu_(nu), h_(h) {
  if (!(nu > 0.0) || !(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("FiniteDepthGreen: nu, h must be > 0, finite");
  if (!(z_min > -h)) throw std::invalid_argument("FiniteDepthGreen: the body must lie above the bottom");
  z_min = std::min(z_min, 0.0);
  r_max = std::max(r_max, 1e-6 * h);
  k0_ = waveNumber(nu, h);
  const double e0 = std::exp(-2.0 * k0_ * h);
  c0_ = (k0_ + nu) / (1.0 - e0 + 2.0 * h * (k0_ + nu) * e0);

  // ---- the k-nodes: symmetric panels about the poles nu and k0, graded away from them ----
  const double L = 2.0 * h + z_min;  // shortest decay length of the integrands (>= h)
  const double wmax = std::min(1.0 / h, 4.0 / r_max);
  const double kend = std::max(37.0 / L, k0_ + 4.0 * wmax);  // beyond it e^{-k L} < 1e-16
  std::vector<Segment> seg;
  const double sep = k0_ - nu;
  if (sep < 1e-8 * nu) {  // the poles coincide to 1e-8: their pair contributes O(sep / nu), one centre
    const double m = 0.5 * (nu + k0_), d = std::min(0.5 * m, 0.5 * wmax);
    fill(0.0, m - d, 2.0 * d, 2.0 * d, wmax, seg);
    seg.push_back({m, d});
    fill(m + d, kend, 2.0 * d, wmax, wmax, seg);
  } else {
    const double d1 = std::min({nu, 0.5 * sep, 0.5 * wmax}), d2 = std::min(0.5 * sep, 0.5 * wmax);
    fill(0.0, nu - d1, 2.0 * d1, 2.0 * d1, wmax, seg);
    seg.push_back({nu, d1});
    fill(nu + d1, k0_ - d2, 2.0 * d1, 2.0 * d2, wmax, seg);
    seg.push_back({k0_, d2});
    fill(k0_ + d2, kend, 2.0 * d2, wmax, wmax, seg);
  }
  std::vector<double> gx, gw;
  gaussLegendre(kGauss, gx, gw);
  for (const Segment& s : seg)
    for (int q = 0; q < kGauss; ++q) {
      const double k = s.c + s.hw * gx[q], w = s.hw * gw[q];
      const double a = (s.c - nu) + s.hw * gx[q];  // k - nu from the centre's offset (accurate next to nu)
      const double e = std::exp(-2.0 * k * h);
      const double den = a - (k + nu) * e;  // (k - nu) - (k + nu) e^{-2kh}, zero at k0
      kq_.push_back(k);
      wE_.push_back(w * (k + nu) * (k + nu) * e / (a * den));
      wD_.push_back(w * (2.0 * nu + (k + nu) * e) / den);
    }

  // ---- the tables ----
  const bool poles = k0_ * L < 40.0;  // else e^{-k0 L} < 5e-18: the pole parts vanish
  const double step = 0.1 / std::max(poles ? k0_ : 0.0, 18.0 / h);
  termsA_ = {{0, 0.0, 1.0}, {2, -2.0 * h, -1.0}, {1, -4.0 * h, -1.0}};  // y = z + zeta
  termsB_ = {{1, -2.0 * h, 1.0}, {1, -2.0 * h, -1.0}};                 // y = |z - zeta|
  build(tA_, termsA_, r_max, 2.0 * z_min, 0.0, step);
  build(tB_, termsB_, r_max, 0.0, -z_min, step);
}

void FiniteDepthGreen::direct(bool e, double R, double Y, cdouble out[3]) const {
  const std::vector<double>& w = e ? wE_ : wD_;
  double s = 0.0, sr = 0.0, sy = 0.0;
  for (size_t q = 0; q < kq_.size(); ++q) {
    const double k = kq_[q], f = w[q] * std::exp(k * Y);
    const double j0 = std::cyl_bessel_j(0.0, k * R), j1 = std::cyl_bessel_j(1.0, k * R);
    s += f * j0;
    sr -= f * k * j1;
    sy += f * k * j0;
  }
  // imaginary parts: the residues at k0 (and, for E, minus the infinite-depth one at nu)
  const double p = kPi * c0_ * std::exp(k0_ * Y);
  const double j0 = std::cyl_bessel_j(0.0, k0_ * R), j1 = std::cyl_bessel_j(1.0, k0_ * R);
  double im = p * j0, imr = -p * k0_ * j1, imy = p * k0_ * j0;
  if (e) {
    const double pn = 2.0 * kPi * nu_ * std::exp(nu_ * Y);
    const double n0 = std::cyl_bessel_j(0.0, nu_ * R), n1 = std::cyl_bessel_j(1.0, nu_ * R);
    im -= pn * n0;
    imr += pn * nu_ * n1;
    imy -= pn * nu_ * n0;
  }
  out[0] = {s, im};
  out[1] = {sr, imr};
  out[2] = {sy, imy};
}

void FiniteDepthGreen::terms(const std::vector<Term>& ts, double R, double y, cdouble out[3]) const {
  out[0] = out[1] = out[2] = 0.0;
  for (const Term& t : ts) {
    const double Y = t.a + t.b * y;
    cdouble o[3] = {0.0, 0.0, 0.0};
    if (t.kind != 2) direct(t.kind == 0, R, Y, o);
    if (t.kind != 0) {
      const double rho = std::sqrt(R * R + Y * Y), r3 = rho * rho * rho;
      o[0] += 1.0 / rho;
      o[1] -= R / r3;
      o[2] -= Y / r3;
    }
    out[0] += o[0];
    out[1] += o[1];
    out[2] += t.b * o[2];
  }
}

void FiniteDepthGreen::build(Table& t, const std::vector<Term>& ts, double r_max, double y_lo, double y_hi, double step) {
  const double yr = std::max(y_hi - y_lo, 3.0 * step);
  t.nr = std::max(4, static_cast<int>(std::ceil(r_max / step)) + 1);
  t.ny = std::max(4, static_cast<int>(std::ceil(yr / step)) + 1);
  t.dr = r_max / (t.nr - 1);
  t.dy = yr / (t.ny - 1);
  t.y0 = y_lo;
  t.v.assign(static_cast<size_t>(t.nr) * t.ny * 3, cdouble(0.0));
  const size_t nq = kq_.size(), nt = ts.size();
  // per node row j and term: the weights times e^{k Y}
  std::vector<double> ex(static_cast<size_t>(t.ny) * nt * nq, 0.0), j0(nq), j1(nq);
  for (int j = 0; j < t.ny; ++j)
    for (size_t m = 0; m < nt; ++m) {
      if (ts[m].kind == 2) continue;
      const std::vector<double>& w = ts[m].kind == 0 ? wE_ : wD_;
      const double Y = ts[m].a + ts[m].b * (t.y0 + j * t.dy);
      for (size_t q = 0; q < nq; ++q) ex[(j * nt + m) * nq + q] = w[q] * std::exp(kq_[q] * Y);
    }
  for (int i = 0; i < t.nr; ++i) {
    const double R = i * t.dr;
    for (size_t q = 0; q < nq; ++q) {
      j0[q] = std::cyl_bessel_j(0.0, kq_[q] * R);
      j1[q] = std::cyl_bessel_j(1.0, kq_[q] * R);
    }
    const double a0 = std::cyl_bessel_j(0.0, k0_ * R), a1 = std::cyl_bessel_j(1.0, k0_ * R);
    const double n0 = std::cyl_bessel_j(0.0, nu_ * R), n1 = std::cyl_bessel_j(1.0, nu_ * R);
    for (int j = 0; j < t.ny; ++j) {
      const double y = t.y0 + j * t.dy;
      cdouble* o = &t.v[(static_cast<size_t>(j) * t.nr + i) * 3];
      for (size_t m = 0; m < nt; ++m) {
        const Term& tm = ts[m];
        const double Y = tm.a + tm.b * y;
        double s = 0.0, sr = 0.0, sy = 0.0, im = 0.0, imr = 0.0, imy = 0.0;
        if (tm.kind != 2) {
          const double* f = &ex[(j * nt + m) * nq];
          for (size_t q = 0; q < nq; ++q) {
            s += f[q] * j0[q];
            sr -= f[q] * kq_[q] * j1[q];
            sy += f[q] * kq_[q] * j0[q];
          }
          // imaginary parts: the residues at k0 (and, for E, minus the infinite-depth one at nu)
          const double p = kPi * c0_ * std::exp(k0_ * Y);
          im = p * a0;
          imr = -p * k0_ * a1;
          imy = p * k0_ * a0;
          if (tm.kind == 0) {
            const double pn = 2.0 * kPi * nu_ * std::exp(nu_ * Y);
            im -= pn * n0;
            imr += pn * nu_ * n1;
            imy -= pn * nu_ * n0;
          }
        }
        if (tm.kind != 0) {
          const double rho = std::sqrt(R * R + Y * Y), r3 = rho * rho * rho;
          s += 1.0 / rho;
          sr -= R / r3;
          sy -= Y / r3;
        }
        o[0] += cdouble(s, im);
        o[1] += cdouble(sr, imr);
        o[2] += tm.b * cdouble(sy, imy);
      }
    }
  }
}

namespace {
int stencil(double s, double h, int n, double w[4]) {
  const double t = s / h;  // one division (s >= -1e-9 h here: floor and truncation give the same clamped i)
  int i = static_cast<int>(t) - 1;
  i = std::clamp(i, 0, n - 4);
  const double u = t - (i + 1);  // nodes at -1, 0, 1, 2
  w[0] = -u * (u - 1.0) * (u - 2.0) / 6.0;
  w[1] = (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0;
  w[2] = -(u + 1.0) * u * (u - 2.0) / 2.0;
  w[3] = (u + 1.0) * u * (u - 1.0) / 6.0;
  return i;
}
}  // namespace

void FiniteDepthGreen::lookup(const Table& t, const std::vector<Term>& ts, double R, double y, cdouble out[3]) const {
  const double eps = 1e-9 * (t.dr + t.dy);
  if (R > (t.nr - 1) * t.dr + eps || y < t.y0 - eps || y > t.y0 + (t.ny - 1) * t.dy + eps) {
    terms(ts, R, y, out);
    return;
  }
  double wr[4], wy[4];
  const int i = stencil(R, t.dr, t.nr, wr), j = stencil(y - t.y0, t.dy, t.ny, wy);
  out[0] = out[1] = out[2] = 0.0;
  for (int b = 0; b < 4; ++b) {
    const cdouble* row = &t.v[(static_cast<size_t>(j + b) * t.nr + i) * 3];
    cdouble s[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) s[d] += wr[a] * row[3 * a + d];
    for (int d = 0; d < 3; ++d) out[d] += wy[b] * s[d];
  }
}

namespace {
template <class W>
FiniteDepthCorrection combine(double h, double R, double z, double zeta, const W& w) {
  FiniteDepthCorrection c{0.0, 0.0, 0.0, 0.0};
  const double y2 = z + zeta + 2.0 * h, r2 = std::sqrt(R * R + y2 * y2);  // bottom image
  c.c += 1.0 / r2;
  c.c_R -= R / (r2 * r2 * r2);
  c.c_z -= y2 / (r2 * r2 * r2);
  c.c_zeta -= y2 / (r2 * r2 * r2);
  const double Y[4] = {z + zeta, -(z + zeta) - 4.0 * h, z - zeta - 2.0 * h, zeta - z - 2.0 * h};
  const double sz[4] = {1.0, -1.0, 1.0, -1.0}, szeta[4] = {1.0, -1.0, -1.0, 1.0};  // dY_i/dz, dY_i/dzeta
  for (int i = 0; i < 4; ++i) {
    cdouble o[3];
    w(i, R, Y[i], o);
    if (i > 0) {  // the Rankine part of the D-terms
      const double rho = std::sqrt(R * R + Y[i] * Y[i]), r3 = rho * rho * rho;
      o[0] += 1.0 / rho;
      o[1] -= R / r3;
      o[2] -= Y[i] / r3;
    }
    c.c += o[0];
    c.c_R += o[1];
    c.c_z += sz[i] * o[2];
    c.c_zeta += szeta[i] * o[2];
  }
  return c;
}
}  // namespace

FiniteDepthCorrection FiniteDepthGreen::eval(double R, double z, double zeta) const {
  cdouble a[3], b[3];
  const double d = z - zeta;
  lookup(tA_, termsA_, R, z + zeta, a);
  lookup(tB_, termsB_, R, std::abs(d), b);
  return {a[0] + b[0], a[1] + b[1], a[2] + (d < 0.0 ? -b[2] : b[2]), a[2] + (d > 0.0 ? -b[2] : b[2])};
}

FiniteDepthCorrection FiniteDepthGreen::evalDirect(double R, double z, double zeta) const {
  return combine(h_, R, z, zeta, [this](int i, double r, double y, cdouble o[3]) { direct(i == 0, r, y, o); });
}

double finiteDepthGreenByQuadrature(double nu, double h, double R, double z, double zeta) {
  if (!(z + zeta < 0.0)) throw std::invalid_argument("finiteDepthGreenByQuadrature: needs z + zeta < 0");
  const double k0 = waveNumber(nu, h);
  auto num = [&](double k) {
    return 2.0 * (k + nu) * std::exp(-k * h) * std::cosh(k * (z + h)) * std::cosh(k * (zeta + h)) * std::cyl_bessel_j(0.0, k * R);
  };
  auto den = [&](double k) { return k * std::sinh(k * h) - nu * std::cosh(k * h); };
  const double dden = std::sinh(k0 * h) + k0 * h * std::cosh(k0 * h) - nu * h * std::sinh(k0 * h);
  const double res = num(k0) / dden;
  auto f = [&](double k) -> V2 { return {num(k) / den(k), 0.0}; };
  auto g = [&](double k) -> V2 { return {num(k) / den(k) - res / (k - k0), 0.0}; };
  // PV int_0^{2k0} 1/(k-k0) = 0. g's rounding noise (eps res / |k - k0|, from the subtraction) lies above
  // the 1e-13 tolerance's share near k0, and each further bisection there adds noise instead of accuracy
  // (worst test difference 1.46e-8 with 18-21 levels in the Release and the sanitizer builds; 24 levels:
  // 5.2e-8 at -O1, 30 levels: 2.4e-6 and 40 s): bisection near k0 stops at 2^-20 of k0
  double s = adaptive(g, 0.0, k0, 1e-13, 20)[0] + adaptive(g, k0, 2.0 * k0, 1e-13, 20)[0];
  const double kmax = std::min(2.0 * k0 + 40.0 / -(z + zeta), 340.0 / h);
  const double dk = 0.5 / std::max(h, R);
  for (double a = 2.0 * k0; a < kmax; a += dk) s += adaptive(f, a, std::min(a + dk, kmax), 1e-14)[0];
  const double y2 = z + zeta + 2.0 * h;
  return 1.0 / std::sqrt(R * R + y2 * y2) + s;
}

}  // namespace heavesim::bem
