// Panel solver (hydro/bem): the Green function against direct quadrature, the panel integrals
// against quadrature, and the hemisphere's consistency checks (symmetry, reciprocity, Haskind,
// energy, limits). The fine-mesh comparison with Hulme (1982) is validation/bem_hemisphere.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include "hydro/bem/green.hpp"
#include "hydro/bem/green_finite.hpp"
#include "hydro/bem/rankine.hpp"
#include "hydro/bem/shapes.hpp"
#include "hydro/bem/solver.hpp"

using namespace heavesim;
using namespace heavesim::bem;

namespace {
constexpr double kPi = 3.14159265358979323846;

BemOptions hemiOptions() {  // the source formulation (the potential formulation's tests set it)
  BemOptions o;
  o.formulation = BemOptions::Formulation::Source;
  o.rho = 1000.0;
  o.g = 9.81;
  return o;
}
double massUnit(const BemOptions& o) { return o.rho * 2.0 / 3.0 * kPi; }  // rho 2/3 pi a^3, a = 1
}  // namespace

TEST(BemGreen, ExpE1KnownValuesAndBranch) {
  // E1(1) = 0.219383934395520 (Abramowitz & Stegun table 5.1); e^1 E1(1):
  EXPECT_NEAR(expE1(cdouble(1.0, 0.0)).real(), std::exp(1.0) * 0.219383934395520, 1e-13);
  // on the cut from above: E1(-x + i0) = -Ei(x) - i pi, Ei(1) = 1.89511781635594
  const cdouble v = expE1(cdouble(-1.0, 0.0)) * std::exp(1.0);
  EXPECT_NEAR(v.real(), -1.89511781635594, 1e-12);
  EXPECT_NEAR(v.imag(), -kPi, 1e-12);
  // continuity across the switches between series, continued fraction and asymptotic series
  for (double r : {2.0, 8.0, 40.0})
    for (double arg : {0.6, 1.6, 2.4, 3.0}) {
      const cdouble a = expE1(std::polar(r * (1 - 1e-9), arg)), b = expE1(std::polar(r * (1 + 1e-9), arg));
      EXPECT_NEAR(std::abs(a - b), 0.0, 3e-8 * std::abs(a)) << r << " " << arg;  // |f'| dr ~ 4e-9 |f|
    }
}

TEST(BemGreen, ThetaRepresentationMatchesTIntegral) {
  // F0 = PV int_0^inf e^{tY} J0(tX)/(t - 1) dt by direct quadrature of the t-integral (independent)
  for (double Y : {-0.05, -0.4, -2.0, -6.0})
    for (double X : {0.0, 0.3, 1.9, 6.1, 23.0}) {
      const double f0 = f0ByTQuadrature(X, Y), f0x = f0xByTQuadrature(X, Y);
      const WaveGreen d = waveGreenDirect(X, Y);
      EXPECT_NEAR(0.5 * d.g.real(), f0, 1e-8 * (1 + std::abs(f0))) << X << " " << Y;
      EXPECT_NEAR(0.5 * d.g_x.real(), f0x, 1e-8 * (1 + std::abs(f0x))) << X << " " << Y;
      // imaginary parts: 2 pi e^Y J0(X), and dGw/dY = Gw + 2/rho
      EXPECT_NEAR(d.g.imag(), 2 * kPi * std::exp(Y) * std::cyl_bessel_j(0.0, X), 1e-12);
      const double h = 1e-5;
      const double fy = (f0ByTQuadrature(X, Y + h) - f0ByTQuadrature(X, Y - h)) / (2 * h);
      EXPECT_NEAR(0.5 * d.g_y.real(), fy, 1e-5 * (1 + std::abs(fy))) << X << " " << Y;
    }
}

TEST(BemGreen, TableInterpolationAccuracy) {
  // the tabulated values against the direct theta-integrals, between the nodes, away from the
  // origin (rho > 0.1): worst error relative to max(1, |Gw|)
  double worst = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double X = 0.137 + 0.3131 * i, Y = -0.01 - 0.0973 * (i % 97);
    const WaveGreen a = waveGreen(X, Y), b = waveGreenDirect(X, Y);
    const double scale = std::max(1.0, std::abs(b.g));
    worst = std::max({worst, std::abs(a.g - b.g) / scale, std::abs(a.g_x - b.g_x) / std::max(1.0, std::abs(b.g_x))});
  }
  EXPECT_LT(worst, 3e-4);
}

TEST(BemRankine, ExactPanelIntegralMatchesQuadrature) {
  Panel p;
  p.v = {Vec3(0, 0, 0), Vec3(1, 0, 0.2), Vec3(1.2, 0.9, 0.38), Vec3(-0.1, 1, 0.18)};
  // make it planar: project the 4th vertex onto the plane of the first three
  const Vec3 n = (p.v[1] - p.v[0]).cross(p.v[2] - p.v[0]).normalized();
  p.v[3] -= n * n.dot(p.v[3] - p.v[0]);
  finishPanel(p);
  for (const Vec3& x : {Vec3(0.5, 0.4, 0.6), Vec3(0.5, 0.4, -0.2), Vec3(2, 1, 0.5), Vec3(0.3, 1.3, 0.1)}) {
    const RankineIntegral r = rankineExact(p, x);
    const int N = 600;
    double phi = 0.0;
    Vec3 g = Vec3::Zero();
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < N; ++b) {
        const double u = (a + 0.5) / N, v = (b + 0.5) / N;
        const Vec3 q = (1 - u) * (1 - v) * p.v[0] + u * (1 - v) * p.v[1] + u * v * p.v[2] + (1 - u) * v * p.v[3];
        const Vec3 xu = (1 - v) * (p.v[1] - p.v[0]) + v * (p.v[2] - p.v[3]);
        const Vec3 xv = (1 - u) * (p.v[3] - p.v[0]) + u * (p.v[2] - p.v[1]);
        const double J = xu.cross(xv).norm() / (N * N);
        const Vec3 d = x - q;
        const double rr = d.norm();
        phi += J / rr;
        g -= J * d / (rr * rr * rr);
      }
    EXPECT_NEAR(r.phi, phi, 1e-5 * phi);
    EXPECT_NEAR((r.grad - g).norm(), 0.0, 1e-4 * g.norm());
  }
}

namespace {
/// The hemisphere at frequency w, headings 0 and 0.7 rad, on the whole 8 x 32 mesh, after checking that
/// the quarter with ISX = ISY = 1 is the same discrete problem (A, B, heave excitation to 1e-8) and
/// that the surge-pitch coupling (the only off-diagonal pairs of a hemisphere) is reciprocal.
BemFrequencyResult quarterEqualsWholeAndReciprocal(const BemOptions& o, double w) {
  const BemFrequencyResult q = solveFrequency(hemisphereMesh(1.0, 8, 8, true, false), w, {0.0, 0.7}, o);
  const BemFrequencyResult f = solveFrequency(hemisphereMesh(1.0, 8, 32, false, false), w, {0.0, 0.7}, o);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(q.A(i, j), f.A(i, j), 1e-8 * f.A(0, 0));
      EXPECT_NEAR(q.B(i, j), f.B(i, j), 1e-8 * f.B(0, 0));
    }
  for (int h = 0; h < 2; ++h) EXPECT_NEAR(std::abs(q.X[h](2) - f.X[h](2)), 0.0, 1e-8 * std::abs(f.X[h](2)));
  EXPECT_NEAR(f.A(0, 4), f.A(4, 0), 2e-3 * f.A(0, 0));
  EXPECT_NEAR(f.B(0, 4), f.B(4, 0), 2e-3 * f.B(0, 0));
  return f;
}
}  // namespace

TEST(BemHemisphere, SymmetryReciprocityHaskindEnergy) {
  const BemOptions o = hemiOptions();
  const double Ka = 1.0, w = std::sqrt(Ka * o.g), k = Ka;
  const BemFrequencyResult f = quarterEqualsWholeAndReciprocal(o, w);
  // Haskind: the excitation from the radiation potentials equals the diffraction one
  for (int h = 0; h < 2; ++h)
    for (int m : {0, 1, 2}) {
      const double s = std::max(std::abs(f.X[h](0)), std::abs(f.X[h](2)));
      EXPECT_NEAR(std::abs(f.X[h](m) - f.X_haskind[h](m)), 0.0, 1e-2 * s) << h << " " << m;
    }
  // axisymmetry: heave excitation independent of heading, surge ~ cos(beta)
  EXPECT_NEAR(std::abs(f.X[1](2)), std::abs(f.X[0](2)), 1e-3 * std::abs(f.X[0](2)));
  EXPECT_NEAR(std::abs(f.X[1](0)), std::abs(f.X[0](0)) * std::cos(0.7), 5e-3 * std::abs(f.X[0](0)));
  // energy (far field): deep water, axisymmetric body (Newman 1962; Marine Hydrodynamics 6.18):
  //   B_33 = w k |X_3|^2 / (2 rho g^2),   B_11 = w k |X_1(0)|^2 / (4 rho g^2)
  // (B_jj = k / (8 pi rho g c_g) int |X_j(beta)|^2 dbeta with c_g = g / (2 w)). The discrete
  // solution satisfies it to the discretisation error, which must decrease with the panel size.
  auto energy = [&](const BemFrequencyResult& r, double& e3, double& e1) {
    e3 = w * k * std::norm(r.X[0](2)) / (2 * o.rho * o.g * o.g) / r.B(2, 2) - 1.0;
    e1 = w * k * std::norm(r.X[0](0)) / (4 * o.rho * o.g * o.g) / r.B(0, 0) - 1.0;
  };
  double e3c, e1c, e3f, e1f;
  energy(f, e3c, e1c);
  const BemFrequencyResult fine = solveFrequency(hemisphereMesh(1.0, 16, 16, true, false), w, {0.0}, o);
  energy(fine, e3f, e1f);
  std::printf("energy relation: heave %.4f surge %.4f (8 x 8 per quarter), %.4f %.4f (16 x 16)\n", e3c, e1c, e3f, e1f);
  EXPECT_LT(std::abs(e3f), 0.7 * std::abs(e3c));
  EXPECT_LT(std::abs(e1f), 0.7 * std::abs(e1c));
  EXPECT_LT(std::abs(e3f), 0.02);
  EXPECT_LT(std::abs(e1f), 0.025);
  // damping is positive
  EXPECT_GT(fine.B(0, 0), 0.0);
  EXPECT_GT(fine.B(2, 2), 0.0);
}

TEST(BemHemisphere, ZeroAndInfiniteFrequencyLimits) {
  // closed forms: with phi = 0 on z = 0 (infinite frequency) heave is a whole sphere translating,
  // with dphi/dz = 0 (zero frequency) surge likewise: A = rho 2/3 pi a^3 * 0.5 (half of rho 4/3 pi a^3 / 2)
  const BemOptions o = hemiOptions();
  double err_prev[2] = {1, 1};
  for (int n : {8, 16}) {
    const PanelMesh m = hemisphereMesh(1.0, n, n, true, false);
    const double a3 = limitAddedMass(m, true, o)(2, 2) / massUnit(o);
    const double a1 = limitAddedMass(m, false, o)(0, 0) / massUnit(o);
    const double e[2] = {std::abs(a3 - 0.5), std::abs(a1 - 0.5)};
    for (int d = 0; d < 2; ++d) {
      EXPECT_LT(e[d], 0.7 * err_prev[d]) << n;  // convergence in the panel size (measured ratio 0.6)
      err_prev[d] = e[d];
    }
  }
  EXPECT_LT(err_prev[0], 0.5 * 0.025);  // 16 x 16 per quarter: 2.1 % and 2.7 % (measured)
  EXPECT_LT(err_prev[1], 0.5 * 0.03);
  // the finite-frequency solution tends to them: K a = 40 close to infinite frequency
  const PanelMesh m = hemisphereMesh(1.0, 8, 8, true, false);
  const double ainf = limitAddedMass(m, true, o)(2, 2);
  const BemFrequencyResult r = solveFrequency(m, std::sqrt(40.0 * o.g), {}, o);
  EXPECT_NEAR(r.A(2, 2), ainf, 0.05 * ainf);
}

TEST(BemHemisphere, LidRemovesIrregularFrequency) {
  // near K a = 2.5 the plain source method is polluted (heave damping 0.031 against Hulme's
  // 0.0674); with the interior lid it is 0.070 on the same coarse mesh
  const BemOptions o = hemiOptions();
  const double w = std::sqrt(2.5 * o.g);
  const double nolid = solveFrequency(hemisphereMesh(1.0, 12, 12, true, false), w, {}, o).B(2, 2) / massUnit(o) / w;
  const double lid = solveFrequency(hemisphereMesh(1.0, 12, 12, true, true), w, {}, o).B(2, 2) / massUnit(o) / w;
  const double hulme = 0.0674;
  EXPECT_GT(std::abs(nolid - hulme), 0.3 * hulme);
  EXPECT_LT(std::abs(lid - hulme), 0.07 * hulme);
}

TEST(BemSolver, GmresEqualsDenseLu) {
  // both formulations (the potential one, the default, with its lid rows scaled), with the lid
  for (const auto formulation : {BemOptions::Formulation::Source, BemOptions::Formulation::Potential}) {
    SCOPED_TRACE(formulationName(formulation));
    BemOptions o = hemiOptions();
    o.formulation = formulation;
    const PanelMesh m = hemisphereMesh(1.0, 10, 10, true, true);
    const double w = std::sqrt(1.5 * o.g);
    o.linear_solver = BemOptions::LinearSolver::LU;
    const BemFrequencyResult lu = solveFrequency(m, w, {0.3}, o);
    auto expectSame = [&](const BemFrequencyResult& r) {
      EXPECT_LT((lu.A - r.A).cwiseAbs().maxCoeff(), 1e-8 * lu.A.cwiseAbs().maxCoeff());
      EXPECT_LT((lu.B - r.B).cwiseAbs().maxCoeff(), 1e-8 * lu.B.cwiseAbs().maxCoeff());
      EXPECT_LT((lu.X[0] - r.X[0]).cwiseAbs().maxCoeff(), 1e-8 * lu.X[0].cwiseAbs().maxCoeff());
    };
    o.linear_solver = BemOptions::LinearSolver::GMRES;
    const BemFrequencyResult it = solveFrequency(m, w, {0.3}, o);
    expectSame(it);
    EXPECT_EQ(it.lu_columns, 0);
    EXPECT_GT(it.gmres_products, 0);
    EXPECT_GT(lu.lu_columns, 0);
    EXPECT_EQ(lu.gmres_products, 0);
    // GMRES cut short (2 products per cycle, 1 cycle): every right-hand side it leaves goes to the LU, same result
    o.gmres_restart = 2;
    o.gmres_cycles = 1;
    const BemFrequencyResult cut = solveFrequency(m, w, {0.3}, o);
    EXPECT_GT(cut.lu_columns, 0);
    expectSame(cut);
  }
}

TEST(BemFiniteDepth, LimitsAgainstSphereBetweenWalls) {
  // The limits with the sea bed (a = 1 m): A33(inf) and A11(0) of the hemisphere are those of a
  // whole sphere translating vertically / horizontally midway between two walls 2h apart, which to
  // leading order in (a/h)^3 (point-dipole images at 2mh; Milne-Thomson's wall correction summed)
  // are 0.5 [1 + (9/16) zeta(3) (a/h)^3] and 0.5 [1 + (3/8) zeta(3) (a/h)^3] (units rho 2/3 pi a^3).
  // On one mesh the ratio to the deep-water limit cancels the discretisation error: at h = 4 a it
  // must equal the closed form's within 5 % of the bed's effect (measured 1 %), at h = 8 a the
  // effect falls like h^-3.
  const double z3 = 1.2020569031595943;
  const PanelMesh m = hemisphereMesh(1.0, 8, 8, true, false);
  BemOptions o = hemiOptions();
  const Mat6 dinf = limitAddedMass(m, true, o), d0 = limitAddedMass(m, false, o);
  const double deep3 = dinf(2, 2), deep1 = d0(0, 0);
  const double asym_inf = (dinf - dinf.transpose()).cwiseAbs().maxCoeff(), asym_0 = (d0 - d0.transpose()).cwiseAbs().maxCoeff();
  double effect_prev[2] = {0, 0};
  for (double h : {4.0, 8.0}) {
    o.depth = h;
    const Mat6 ainf = limitAddedMass(m, true, o), a0 = limitAddedMass(m, false, o);
    const double r3 = ainf(2, 2) / deep3 - 1.0, r1 = a0(0, 0) / deep1 - 1.0;
    const double c3 = 9.0 / 16.0 * z3 / (h * h * h), c1 = 3.0 / 8.0 * z3 / (h * h * h);
    std::printf("h = %g a: A33(inf) / deep - 1 = %.6f (closed form %.6f), A11(0) / deep - 1 = %.6f (%.6f)\n", h, r3, c3,
                r1, c1);
    if (h == 4.0) {
      EXPECT_NEAR(r3, c3, 0.05 * c3);
      EXPECT_NEAR(r1, c1, 0.05 * c1);
    } else {
      EXPECT_NEAR(r3 / effect_prev[0], 0.125, 0.01);
      EXPECT_NEAR(r1 / effect_prev[1], 0.125, 0.01);
    }
    effect_prev[0] = r3;
    effect_prev[1] = r1;
    // the bed keeps the limits as symmetric as in deep water (the constant panels' own asymmetry)
    EXPECT_LT((ainf - ainf.transpose()).cwiseAbs().maxCoeff(), 1.1 * asym_inf);
    EXPECT_LT((a0 - a0.transpose()).cwiseAbs().maxCoeff(), 1.1 * asym_0);
  }
}

TEST(BemFiniteDepth, ZeroFrequencyHeaveFinitePart) {
  // In finite depth the heave added mass has no zero-frequency limit: the net flux q_3 = int n_z dS
  // (minus the waterplane area) leaves as a 2-D source in the layer, A33(w) = A0_33 + rho q_3^2 /
  // (2 pi h) ln(1 / (2 k0 h)) + o(1), k0 the wavenumber. limitAddedMass returns the finite part A0
  // (images at 2mh carrying -1/(h |m|)). The finite-frequency solver (the finite-depth Green
  // function, an independent route) at k0 h = 0.01 and 0.005 in h = 4 a: the slope of A33 in
  // ln(1/(2 k0 h)) must be rho q_3^2 / (2 pi h) within the discretisation error (measured +4.2 % at
  // 6 x 6 per quarter; +2.6 % at 10 x 10 in h = 2 a), the intercept A0_33 within 0.3 % (measured
  // 6e-6), and the surge added mass (no flux) must tend to A0_11 itself.
  BemOptions o = hemiOptions();
  o.depth = 4.0;
  const PanelMesh m = hemisphereMesh(1.0, 6, 6, true, false);
  const Mat6 a0 = limitAddedMass(m, false, o);
  double q3 = 0.0;  // int n_z dS over the whole wetted surface (4 quarters)
  for (const Panel& p : m.panels) q3 += 4.0 * p.normal.z() * p.area;
  EXPECT_NEAR(q3, -kPi, 0.03 * kPi);  // minus the waterplane area (inscribed polygon)
  double a33[2], a11[2], ln[2];
  const double k0h[2] = {0.01, 0.005};
  for (int k = 0; k < 2; ++k) {
    const double k0 = k0h[k] / o.depth, w = std::sqrt(o.g * k0 * std::tanh(k0 * o.depth));
    const BemFrequencyResult r = solveFrequency(m, w, {}, o);
    a33[k] = r.A(2, 2);
    a11[k] = r.A(0, 0);
    ln[k] = std::log(1.0 / (2.0 * k0h[k]));
  }
  const double slope = (a33[1] - a33[0]) / (ln[1] - ln[0]), c = o.rho * q3 * q3 / (2.0 * kPi * o.depth);
  const double intercept = a33[1] - slope * ln[1];
  std::printf("A33 slope in ln(1/(2 k0 h)) %.2f kg (rho q3^2 / (2 pi h) = %.2f), intercept %.2f kg (A0_33 %.2f); "
              "A11 %.3f, %.3f kg (A0_11 %.3f)\n", slope, c, intercept, a0(2, 2), a11[0], a11[1], a0(0, 0));
  EXPECT_NEAR(slope, c, 0.06 * c);
  EXPECT_NEAR(intercept, a0(2, 2), 0.003 * a0(2, 2));
  EXPECT_LT(std::abs(a11[1] / a0(0, 0) - 1.0), 0.5 * std::abs(a11[0] / a0(0, 0) - 1.0));
  EXPECT_NEAR(a11[1], a0(0, 0), 1e-4 * a0(0, 0));
}

TEST(BemFiniteDepth, DeepWaterLimit) {
  // a hemisphere (a = 1 m) at K a = 1 in water 8 and 16 radii deep: the finite-depth solution
  // tends to the infinite-depth one (e^{-2 k h} < 1e-7 already: what is left is the sea bed's
  // O((a / h)^3) effect on the near field)
  const BemOptions o = hemiOptions();
  const PanelMesh m = hemisphereMesh(1.0, 6, 6, true, false);
  const double w = std::sqrt(1.0 * o.g);
  const BemFrequencyResult inf = solveFrequency(m, w, {0.0}, o);
  double prev = 1.0;
  for (double h : {8.0, 16.0}) {
    BemOptions of = o;
    of.depth = h;
    const BemFrequencyResult r = solveFrequency(m, w, {0.0}, of);
    const double e = std::max({std::abs(r.A(2, 2) / inf.A(2, 2) - 1), std::abs(r.B(2, 2) / inf.B(2, 2) - 1),
                               std::abs(r.A(0, 0) / inf.A(0, 0) - 1), std::abs(r.B(0, 0) / inf.B(0, 0) - 1),
                               std::abs(r.X[0](2) / inf.X[0](2) - 1.0), std::abs(r.X[0](0) / inf.X[0](0) - 1.0)});
    std::printf("h = %g a: largest relative difference from infinite depth %.2e\n", h, e);
    EXPECT_LT(e, 0.5 * prev);
    prev = e;
  }
  EXPECT_LT(prev, 2e-3);
}

TEST(BemFiniteDepth, EnergyHaskindReciprocityInShallowWater) {
  // hemisphere a = 1 m in h = 2 m at k0 a = 1 (k h = 2): the far-field energy relation with the
  // finite-depth group velocity, B_jj = k / (8 pi rho g c_g) int |X_j(beta)|^2 dbeta,
  // c_g = w / (2 k) (1 + 2 k h / sinh 2 k h) (Newman, Marine Hydrodynamics 6.18; axisymmetric body:
  // heave |X3|^2 2 pi, surge |X1(0)|^2 pi), Haskind against diffraction, A and B symmetric.
  BemOptions o = hemiOptions();
  o.depth = 2.0;
  const double k = 1.0, h = o.depth, w = std::sqrt(o.g * k * std::tanh(k * h));
  ASSERT_NEAR(waveNumber(w * w / o.g, h), k, 1e-12);
  const double cg = w / (2 * k) * (1 + 2 * k * h / std::sinh(2 * k * h));
  double prev[2] = {1, 1};
  for (int n : {6, 12}) {
    const BemFrequencyResult r = solveFrequency(hemisphereMesh(1.0, n, n, true, false), w, {0.0}, o);
    const double e3 = k * std::norm(r.X[0](2)) * 2 * kPi / (8 * kPi * o.rho * o.g * cg) / r.B(2, 2) - 1.0;
    const double e1 = k * std::norm(r.X[0](0)) * kPi / (8 * kPi * o.rho * o.g * cg) / r.B(0, 0) - 1.0;
    std::printf("finite depth, energy relation (%d x %d per quarter): heave %.4f surge %.4f\n", n, n, e3, e1);
    EXPECT_LT(std::abs(e3), 0.7 * prev[0]);
    EXPECT_LT(std::abs(e1), 0.7 * prev[1]);
    prev[0] = std::abs(e3);
    prev[1] = std::abs(e1);
    for (int m : {0, 2}) EXPECT_NEAR(std::abs(r.X[0](m) - r.X_haskind[0](m)), 0.0, 2e-2 * std::abs(r.X[0](m))) << n << " " << m;
    EXPECT_NEAR(r.A(0, 4), r.A(4, 0), 3e-3 * r.A(0, 0));
    EXPECT_NEAR(r.B(0, 4), r.B(4, 0), 3e-3 * r.B(0, 0));
  }
  EXPECT_LT(prev[0], 0.03);
  EXPECT_LT(prev[1], 0.03);
}

// The potential formulation (BemOptions::Formulation::Potential: Green's theorem for phi on the
// same panels and Green function evaluations): an independent discretisation of the same problems.

TEST(BemPotential, HemisphereLimitsConvergeAtSecondOrder) {
  // the closed forms of the limits (whole sphere translating, 0.5 in units of rho 2/3 pi a^3); measured
  // errors 4 x 4 / 8 x 8 / 16 x 16 per quarter: A33(inf) -4.10 / -0.96 / -0.18 %, A11(0) -2.00 / -0.40 /
  // -0.026 % (order 2.1-2.6; the source formulation: +3.4 / +3.4 / +2.1 % and +7.2 / +4.9 / +2.7 %)
  BemOptions o = hemiOptions();
  o.formulation = BemOptions::Formulation::Potential;
  double prev[2] = {1, 1};
  for (int n : {4, 8, 16}) {
    const PanelMesh m = hemisphereMesh(1.0, n, n, true, false);
    const double e[2] = {std::abs(limitAddedMass(m, true, o)(2, 2) / massUnit(o) - 0.5),
                         std::abs(limitAddedMass(m, false, o)(0, 0) / massUnit(o) - 0.5)};
    for (int d = 0; d < 2; ++d) {
      if (n > 4) {
        EXPECT_LT(e[d], 0.3 * prev[d]) << n << " " << d;  // second order: 0.25
      }
      prev[d] = e[d];
    }
  }
  EXPECT_LT(prev[0], 0.5 * 0.003);
  EXPECT_LT(prev[1], 0.5 * 0.001);
}

TEST(BemPotential, HemisphereInWavesAgainstHulmeAndConsistency) {
  // K a = 1 against Hulme (1982): measured 8 x 8 / 16 x 16 per quarter A33 -0.54 / -0.07 %, B33 +0.35 /
  // +0.12 %, A11 -0.44 / -0.06 %, B11 -1.88 / -0.36 %; quarter (ISX = ISY = 1) equal to the whole mesh,
  // reciprocity, Haskind against the total-potential diffraction
  BemOptions o = hemiOptions();
  o.formulation = BemOptions::Formulation::Potential;
  const double w = std::sqrt(1.0 * o.g), hulme[4] = {0.4284, 0.2484, 0.5740, 0.3535};
  double prev[4] = {1, 1, 1, 1};
  for (int n : {8, 16}) {
    const BemFrequencyResult r = solveFrequency(hemisphereMesh(1.0, n, n, true, false), w, {0.0}, o);
    const double v[4] = {r.A(2, 2) / massUnit(o), r.B(2, 2) / massUnit(o) / w, r.A(0, 0) / massUnit(o),
                         r.B(0, 0) / massUnit(o) / w};
    for (int d = 0; d < 4; ++d) {
      const double e = std::abs(v[d] / hulme[d] - 1.0);
      EXPECT_LT(e, n == 8 ? 0.02 : 0.005) << n << " " << d;
      if (n == 16) {
        EXPECT_LT(e, 0.4 * prev[d]) << d;
      }
      prev[d] = e;
    }
  }
  const BemFrequencyResult f = quarterEqualsWholeAndReciprocal(o, w);
  for (int h = 0; h < 2; ++h)
    for (int m : {0, 2}) EXPECT_NEAR(std::abs(f.X[h](m) - f.X_haskind[h](m)), 0.0, 1e-2 * std::abs(f.X[h](m))) << h << " " << m;
}

TEST(BemPotential, LidRemovesIrregularFrequencyWithoutLowFrequencyBias) {
  // The extended equation on the lid (-4 pi phi' - sum D phi = the interior representation; Lee, Newman &
  // Zhu 1996, WAMIT IRR = 1): at the hemisphere's first heave irregular frequency (K a = 2.5, near
  // j_0,1 = 2.405) 8 x 8 per quarter, A33 against Hulme: measured -5.29 % without lid, -1.03 % with;
  // at K a = 0.5 the lid changes A33, B33, A11, B11 by 0.03, 0.02, 0.04, 0.13 % (the mesh's own error in
  // B11 there: 2.2 %); the heave Haskind relation against the total-potential diffraction (the lid rows'
  // right-hand side)
  BemOptions o = hemiOptions();
  o.formulation = BemOptions::Formulation::Potential;
  const PanelMesh lid = hemisphereMesh(1.0, 8, 8, true, true), bare = hemisphereMesh(1.0, 8, 8, true, false);
  const double w25 = std::sqrt(2.5 * o.g), hulme25 = 0.3988;
  const BemFrequencyResult a = solveFrequency(lid, w25, {0.0}, o), bx = solveFrequency(bare, w25, {0.0}, o);
  const double ea = std::abs(a.A(2, 2) / massUnit(o) / hulme25 - 1.0), eb = std::abs(bx.A(2, 2) / massUnit(o) / hulme25 - 1.0);
  std::printf("K a = 2.5, A33 against Hulme: lid %.4f, no lid %.4f\n", ea, eb);
  EXPECT_LT(ea, 0.02);
  EXPECT_GT(eb, 0.03);  // the pollution the lid removes is there
  // heave Haskind against diffraction: measured 1.4 % with the lid, 21 % without (surge, not polluted here:
  // 3.4 % with, 2.2 % without on 8 x 8; 1.2 % / 0.6 % on 16 x 16, the lid's discretisation error at K a = 2.5)
  EXPECT_NEAR(std::abs(a.X[0](2) - a.X_haskind[0](2)), 0.0, 2e-2 * std::abs(a.X[0](2)));
  EXPECT_GT(std::abs(bx.X[0](2) - bx.X_haskind[0](2)), 0.1 * std::abs(bx.X[0](2)));
  const double w05 = std::sqrt(0.5 * o.g);
  const BemFrequencyResult c = solveFrequency(lid, w05, {}, o), d = solveFrequency(bare, w05, {}, o);
  for (auto [i, j] : {std::pair{2, 2}, std::pair{0, 0}}) {
    EXPECT_NEAR(c.A(i, j), d.A(i, j), 2e-3 * d.A(i, j)) << i;
    EXPECT_NEAR(c.B(i, j), d.B(i, j), 2e-3 * d.B(i, j)) << i;
  }
}

TEST(BemPotential, FiniteDepthBedImagesAndCorrection) {
  // the sea bed's terms of the dipoles (the images at 2mh in the limits, the finite-depth correction C
  // by reciprocity at finite frequency): the limits' ratio to deep water against the sphere between
  // walls (as BemFiniteDepth.LimitsAgainstSphereBetweenWalls, 5 % of the bed's effect), and the
  // finite-depth solution in h = 8 a within 1e-3 of the infinite-depth one at K a = 1 (the bed's
  // (a/h)^3), Haskind within 1 % in h = 2 a at k a = 1
  const double z3 = 1.2020569031595943, h = 4.0;
  const PanelMesh m = hemisphereMesh(1.0, 6, 6, true, false);
  BemOptions o = hemiOptions();
  o.formulation = BemOptions::Formulation::Potential;
  const double deep3 = limitAddedMass(m, true, o)(2, 2), deep1 = limitAddedMass(m, false, o)(0, 0);
  const double w = std::sqrt(1.0 * o.g);
  const BemFrequencyResult inf = solveFrequency(m, w, {0.0}, o);
  o.depth = h;
  const double r3 = limitAddedMass(m, true, o)(2, 2) / deep3 - 1.0, r1 = limitAddedMass(m, false, o)(0, 0) / deep1 - 1.0;
  const double c3 = 9.0 / 16.0 * z3 / (h * h * h), c1 = 3.0 / 8.0 * z3 / (h * h * h);
  std::printf("potential, h = 4 a: A33(inf) / deep - 1 = %.6f (closed form %.6f), A11(0) / deep - 1 = %.6f (%.6f)\n", r3,
              c3, r1, c1);
  EXPECT_NEAR(r3, c3, 0.05 * c3);
  EXPECT_NEAR(r1, c1, 0.05 * c1);
  o.depth = 8.0;
  const BemFrequencyResult r = solveFrequency(m, w, {0.0}, o);
  const double e = std::max({std::abs(r.A(2, 2) / inf.A(2, 2) - 1), std::abs(r.B(2, 2) / inf.B(2, 2) - 1),
                             std::abs(r.A(0, 0) / inf.A(0, 0) - 1), std::abs(r.B(0, 0) / inf.B(0, 0) - 1),
                             std::abs(r.X[0](2) / inf.X[0](2) - 1.0), std::abs(r.X[0](0) / inf.X[0](0) - 1.0)});
  std::printf("potential, h = 8 a: largest relative difference from infinite depth %.2e\n", e);
  EXPECT_LT(e, 1e-3);
  o.depth = 2.0;
  const double k = 1.0, ws = std::sqrt(o.g * k * std::tanh(k * o.depth));
  const BemFrequencyResult s = solveFrequency(m, ws, {0.0}, o);
  for (int d : {0, 2}) EXPECT_NEAR(std::abs(s.X[0](d) - s.X_haskind[0](d)), 0.0, 1e-2 * std::abs(s.X[0](d))) << d;
  EXPECT_NEAR(s.A(0, 4), s.A(4, 0), 3e-3 * s.A(0, 0));
}

TEST(BemPotential, LidUnderSymmetryAndInFiniteDepth) {
  // The lid rows under ISX = ISY = 1: the quarter 6 x 6 with its lid (18 lid panels, 4 images) is the same
  // discrete problem as the whole 6 x 24 hemisphere with the whole lid (72 lid panels, no symmetry): A, B,
  // both headings' excitation to 1e-8, at the heave irregular frequency (K a = 2.5, where the lid acts) in
  // deep water and in h = 3 a (the finite-depth correction and incident wave on the lid rows).
  BemOptions o = hemiOptions();
  o.formulation = BemOptions::Formulation::Potential;
  const PanelMesh quarter = hemisphereMesh(1.0, 6, 6, true, true), whole = hemisphereMesh(1.0, 6, 24, false, true);
  const PanelMesh bare = hemisphereMesh(1.0, 6, 6, true, false);
  const double w = std::sqrt(2.5 * o.g);
  for (double h : {std::numeric_limits<double>::infinity(), 3.0}) {
    o.depth = h;
    const BemFrequencyResult q = solveFrequency(quarter, w, {0.0, 0.7}, o), f = solveFrequency(whole, w, {0.0, 0.7}, o);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        EXPECT_NEAR(q.A(i, j), f.A(i, j), 1e-8 * f.A(0, 0)) << h << " " << i << " " << j;
        EXPECT_NEAR(q.B(i, j), f.B(i, j), 1e-8 * f.B(0, 0)) << h << " " << i << " " << j;
      }
    for (int b = 0; b < 2; ++b)
      for (int m = 0; m < 6; ++m)
        EXPECT_NEAR(std::abs(q.X[b](m) - f.X[b](m)), 0.0, 1e-8 * std::abs(f.X[b](2))) << h << " " << b << " " << m;
    if (std::isinf(h)) continue;
    // in h = 3 a the lid still removes the irregular frequency: the heave Haskind relation against the
    // diffraction (the lid rows' right-hand side with the depth) with and without the lid; in deep water on
    // 8 x 8 (LidRemovesIrregularFrequencyWithoutLowFrequencyBias) 1.4 % with, 21 % without: the lid's error
    // is the discretisation's, an order of magnitude below the irregular frequency's
    const BemFrequencyResult nb = solveFrequency(bare, w, {0.0}, o);
    const double el = std::abs(q.X[0](2) - q.X_haskind[0](2)) / std::abs(q.X[0](2)),
                 en = std::abs(nb.X[0](2) - nb.X_haskind[0](2)) / std::abs(nb.X[0](2));
    std::printf("h = 3 a, K a = 2.5, 6 x 6: heave Haskind against diffraction %.4f with the lid, %.4f without\n", el, en);
    EXPECT_LT(el, 0.25 * en);
    EXPECT_GT(en, 0.1);
  }
}
