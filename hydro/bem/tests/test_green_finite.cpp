// Finite-depth Green function (hydro/bem/green_finite.hpp): the dispersion relation, the
// decomposition G = G_inf + C against adaptive quadrature of John's integral itself, the tables
// against the quadrature they interpolate, and the boundary conditions on the free surface and
// the sea bed (which neither the decomposition nor the tables impose explicitly).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "hydro/bem/green.hpp"
#include "hydro/bem/green_finite.hpp"

using namespace heavesim::bem;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Full finite-depth G (table-free): 1/r + 1/r' + nu Gw(nu R, nu (z + zeta)) + C.
cdouble fullG(const FiniteDepthGreen& fd, double nu, double R, double z, double zeta, cdouble* gz = nullptr) {
  const double y = z + zeta, r = std::hypot(R, z - zeta), rp = std::hypot(R, y);
  const WaveGreen w = waveGreenDirect(nu * R, nu * y);
  const FiniteDepthCorrection c = fd.evalDirect(R, z, zeta);
  if (gz) *gz = -(z - zeta) / (r * r * r) - y / (rp * rp * rp) + nu * nu * w.g_y + c.c_z;
  return 1.0 / r + 1.0 / rp + nu * w.g + c.c;
}
}  // namespace

TEST(BemGreenFinite, DispersionRelation) {
  for (double h : {1.0, 10.0, 200.0})
    for (double nu : {1e-4, 0.01, 0.3, 5.0}) {
      const double k = waveNumber(nu, h);
      EXPECT_NEAR(k * std::tanh(k * h), nu, 1e-13 * nu) << h << " " << nu;
    }
  EXPECT_EQ(waveNumber(0.5, INFINITY), 0.5);
  // shallow water: k -> w / sqrt(g h)
  const double h = 5.0, g = 9.81, w = 0.01, k = waveNumber(w * w / g, h);
  EXPECT_NEAR(k, w / std::sqrt(g * h), 1e-5 * k);
}

TEST(BemGreenFinite, DecompositionMatchesJohnIntegral) {
  // Re(G - 1/r) by adaptive quadrature of John's integral (PV by subtraction of the pole) against
  // 1/r' + nu Re Gw (theta representation) + Re C (the pole-symmetric Gauss rules), h = 10 m,
  // nu h from the shallow to the deep regime
  const double h = 10.0;
  int n = 0;
  double worst = 0.0;
  for (double nu : {0.02, 0.1, 0.3, 1.2}) {
    const FiniteDepthGreen fd(nu, h, 1.0, -8.5);  // tables unused here: kept small
    for (double R : {0.0, 0.7, 4.0, 13.0})
      for (const auto& zz : {std::array<double, 2>{-0.6, -1.1}, std::array<double, 2>{-3.0, -0.5},
                             std::array<double, 2>{-7.5, -8.0}}) {
        const double z = zz[0], zeta = zz[1];
        const double ref = finiteDepthGreenByQuadrature(nu, h, R, z, zeta);
        const double ours = fullG(fd, nu, R, z, zeta).real() - 1.0 / std::hypot(R, z - zeta);
        EXPECT_NEAR(ours, ref, 1e-7 * (1.0 + std::abs(ref))) << nu << " " << R << " " << z << " " << zeta;
        worst = std::max(worst, std::abs(ours - ref) / (1.0 + std::abs(ref)));
        ++n;
      }
  }
  std::printf("finite-depth G against John's integral: worst |difference| / (1 + |G|) = %.2e (%d points)\n", worst, n);
  EXPECT_EQ(n, 48);
}

TEST(BemGreenFinite, ImaginaryPartIsJohnsResidue) {
  // Im G = 2 pi (k0^2 - nu^2) / (h (k0^2 - nu^2) + nu) cosh k0(z+h) cosh k0(zeta+h) J0(k0 R)
  const double h = 10.0, nu = 0.15, R = 3.0, z = -2.0, zeta = -4.0;
  const FiniteDepthGreen fd(nu, h, 1.0, -8.5);
  const double k0 = fd.k0();
  const double ref = 2 * kPi * (k0 * k0 - nu * nu) / (h * (k0 * k0 - nu * nu) + nu) * std::cosh(k0 * (z + h)) *
                     std::cosh(k0 * (zeta + h)) * std::cyl_bessel_j(0.0, k0 * R);
  EXPECT_NEAR(fullG(fd, nu, R, z, zeta).imag(), ref, 1e-12 * std::abs(ref));
}

TEST(BemGreenFinite, BoundaryConditions) {
  // free surface dG/dz = nu G at z = 0 and no flow through the bed dG/dz = 0 at z = -h (the
  // derivative is the correction's own, the infinite-depth part's from its theta-integrals)
  const double h = 10.0;
  for (double nu : {0.05, 0.4}) {
    const FiniteDepthGreen fd(nu, h, 1.0, -8.5);
    for (double R : {0.5, 6.0}) {
      cdouble gz;
      const cdouble g0 = fullG(fd, nu, R, 0.0, -2.0, &gz);
      EXPECT_LT(std::abs(gz - nu * g0), 1e-8 * std::abs(g0)) << nu << " " << R;
      fullG(fd, nu, R, -h, -2.0, &gz);
      EXPECT_LT(std::abs(gz), 1e-8 * std::abs(g0)) << nu << " " << R;
    }
  }
}

TEST(BemGreenFinite, TablesMatchTheirQuadrature) {
  // every (R, z, zeta) in the tabulated range, at off-node points, two frequencies at h = 200 m
  // and the shallow case
  for (const auto& c : {std::array<double, 2>{0.04, 200.0}, std::array<double, 2>{0.2, 200.0}, std::array<double, 2>{0.3, 1.5}}) {
    const bool shallow = c[1] < 10.0;
    const double nu = c[0], h = c[1], zmin = shallow ? -0.6 * h : -20.0, rmax = shallow ? 5.0 : 130.0;
    const FiniteDepthGreen fd(nu, h, rmax, zmin);
    double worst = 0.0, scale = 0.0;
    for (int i = 0; i < 40; ++i) {
      const double R = rmax * std::fmod(0.137 * i * i + 0.31 * i, 1.0);
      const double z = zmin * std::fmod(0.713 * i + 0.05, 1.0), zeta = zmin * std::fmod(0.291 * i * i + 0.5, 1.0);
      const FiniteDepthCorrection a = fd.eval(R, z, zeta), b = fd.evalDirect(R, z, zeta);
      scale = std::max(scale, std::abs(b.c));
      worst = std::max({worst, std::abs(a.c - b.c), std::abs(a.c_R - b.c_R) * h, std::abs(a.c_z - b.c_z) * h,
                        std::abs(a.c_zeta - b.c_zeta) * h});
      // C is symmetric in (z, zeta): its zeta-derivative is the z-derivative with the two swapped
      EXPECT_NEAR(std::abs(b.c_zeta - fd.evalDirect(R, zeta, z).c_z), 0.0, 1e-12 * scale / h) << i;
    }
    std::printf("tables: nu %.3g h %.4g: worst %.2e of max |C| %.3e, %d k-nodes\n", nu, h, worst / scale, scale, fd.quadratureNodes());
    EXPECT_LT(worst, 1e-5 * scale) << nu << " " << h;
  }
}
