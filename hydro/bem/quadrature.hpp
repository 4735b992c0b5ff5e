// Quadrature rules shared by the Green functions of the panel solver (hydro/bem): adaptive
// Gauss-Kronrod (7/15) for a 2-component integrand, and Gauss-Legendre nodes. Internal header.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace heavesim::bem {

constexpr std::array<double, 8> kXgk = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                        0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                        0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                        0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kWgk = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                        0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                        0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                        0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                       0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

using V2 = std::array<double, 2>;

template <class F>
void gk15(const F& f, double a, double b, V2& kronrod, V2& err, V2& absolute) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  V2 k{0, 0}, g{0, 0}, ka{0, 0};
  const V2 fc = f(c);
  for (int d = 0; d < 2; ++d) {
    k[d] = kWgk[7] * fc[d];
    g[d] = kWg[3] * fc[d];
    ka[d] = kWgk[7] * std::abs(fc[d]);
  }
  for (int j = 0; j < 7; ++j) {
    const V2 f1 = f(c - h * kXgk[j]), f2 = f(c + h * kXgk[j]);
    for (int d = 0; d < 2; ++d) {
      k[d] += kWgk[j] * (f1[d] + f2[d]);
      ka[d] += kWgk[j] * (std::abs(f1[d]) + std::abs(f2[d]));
      if (j % 2 == 1) g[d] += kWg[j / 2] * (f1[d] + f2[d]);
    }
  }
  for (int d = 0; d < 2; ++d) {
    kronrod[d] = k[d] * h;
    err[d] = std::abs((k[d] - g[d]) * h);
    absolute[d] = ka[d] * std::abs(h);
  }
}

/// Recursive bisection until the Kronrod-Gauss difference of each half is within its share of the
/// absolute tolerance `tol`, or within the rounding floor 50 eps int |f| of that half (as QUADPACK's
/// roundoff test): below the floor the difference is rounding noise, and halving the tolerance per level
/// against it would split every interval down to the depth limit. The floor does not see noise that
/// comes from cancellation inside f (a subtracted pole: terms far larger than f): such callers pass a
/// smaller `max_depth`, since past it every interval near the pole would split (2^max_depth evaluations).
/// The default, 41 levels of bisection (depths 0..40), is the limit the function always had.
template <class F>
V2 adaptive(const F& f, double a, double b, double tol, int max_depth = 41, int depth = 0) {
  V2 k, e, m;
  gk15(f, a, b, k, e, m);
  constexpr double kFloor = 50.0 * 2.220446049250313e-16;
  const bool done = e[0] <= std::max(tol, kFloor * m[0]) && e[1] <= std::max(tol, kFloor * m[1]);
  if (done || depth >= max_depth) return k;
  const double c = 0.5 * (a + b);
  const V2 l = adaptive(f, a, c, 0.5 * tol, max_depth, depth + 1), r = adaptive(f, c, b, 0.5 * tol, max_depth, depth + 1);
  return {l[0] + r[0], l[1] + r[1]};
}


/// Gauss-Legendre nodes and weights on [-1, 1] (n points, Newton on the Legendre recurrence).
inline void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(3.14159265358979323846 * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = -z;
    x[n - 1 - i] = z;
    w[i] = w[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

}  // namespace heavesim::bem
