// The panel solver against Hulme (1982) for a floating hemisphere, heave and surge, within 2 %
// (issue 13). 32 x 32 panels per quarter (ISX = ISY = 1, 1024 stored panels, 4096 on the body);
// on coarser meshes the discretisation error exceeds 2 % (hydro/bem/tests: 16 x 16 gives +2.6 % on
// the surge added mass). The full table over K a = 0.05 .. 5 is bem_hemisphere's (README.md).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "hydro/bem/shapes.hpp"
#include "hydro/bem/solver.hpp"
#include "validation/bem_checks.hpp"
#include "validation/check_assertions.hpp"
#include "validation/hulme1982.hpp"

using namespace heavesim;
using namespace heavesim::bem;
using namespace heavesim::validation;

TEST(BemHulme, HemisphereHeaveAndSurgeWithin2Percent) {
  const PanelMesh m = hemisphereMesh(1.0, 32, 32, true, false);
  BemOptions o;
  o.formulation = BemOptions::Formulation::Source;
  o.rho = 1000.0;
  o.g = 9.81;
  o.jobs = 2;
  const double unit = o.rho * 2.0 / 3.0 * 3.14159265358979323846;
  const HulmeRow heave[] = {kHulmeHeave[5], kHulmeHeave[10]};  // K a = 0.5, 1.0
  const HulmeRow surge[] = {kHulmeSurge[4], kHulmeSurge[9]};
  const auto res = solveFrequencies(m, {std::sqrt(0.5 * o.g), std::sqrt(1.0 * o.g)}, {}, o);
  for (int k = 0; k < 2; ++k) {
    const double w = res[k].omega;
    EXPECT_NEAR(res[k].A(2, 2) / unit, heave[k].A, 0.02 * heave[k].A) << heave[k].Ka;
    EXPECT_NEAR(res[k].B(2, 2) / unit / w, heave[k].B, 0.02 * heave[k].B) << heave[k].Ka;
    EXPECT_NEAR(res[k].A(0, 0) / unit, surge[k].A, 0.02 * surge[k].A) << surge[k].Ka;
    EXPECT_NEAR(res[k].B(0, 0) / unit / w, surge[k].B, 0.02 * surge[k].B) << surge[k].Ka;
  }
}

namespace {
/// The stepped cylinder's water (rho 1023 kg/m^3, g 9.81 m/s^2, depth 1.001 m) and its MEEM heave
/// added mass (kg) and damping (N s/m) at m0 h = 1 (validation/README.md).
BemOptions steppedCylinderOptions(BemOptions::Formulation formulation) {
  BemOptions o;
  o.formulation = formulation;
  o.rho = 1023.0;
  o.g = 9.81;
  o.depth = 1.001;
  o.jobs = 2;
  return o;
}
constexpr double kSteppedA33 = 1600.79, kSteppedB33 = 3222.35;

/// The stepped cylinder's heave {A33 (kg), B33 (N s/m)} at m0 h = 1 on panels of 0.1 m (8 per
/// quarter ring) and 0.05 m (16), by `formulation`, with or without the lid; printed per mesh.
std::array<std::array<double, 2>, 2> steppedCylinderHeave(BemOptions::Formulation formulation, bool lid) {
  const BemOptions o = steppedCylinderOptions(formulation);
  const double w = std::sqrt(o.g * 1.0 * std::tanh(1.0 * o.depth));
  std::array<std::array<double, 2>, 2> f{};
  for (int m = 0; m < 2; ++m) {
    const PanelMesh mesh = steppedCylinderMesh(0.5, 0.5, 1.0, 0.25, m == 0 ? 8 : 16, m == 0 ? 0.1 : 0.05, lid);
    const BemFrequencyResult r = solveFrequency(mesh, w, {0.0}, o);
    f[m] = {r.A(2, 2), r.B(2, 2)};
    std::printf("%s, stepped cylinder, %d body panels per quarter: A33 %.2f kg (%+.2f %% of MEEM), B33 %.2f N s/m (%+.2f %%)\n",
                formulationName(formulation), mesh.bodyCount(), f[m][0], 100 * (f[m][0] / kSteppedA33 - 1), f[m][1],
                100 * (f[m][1] / kSteppedB33 - 1));
  }
  return f;
}
}  // namespace

TEST(BemFiniteDepth, SteppedCylinderHeaveAgainstEigenfunctionExpansion) {
  // Finite depth: a stepped vertical cylinder (inner radius 0.5 m, draft 0.5 m; outer radius 1 m,
  // draft 0.25 m) heaving in h = 1.001 m at the wavenumber m0 = 1 1/m (m0 h = 1.001, half the depth
  // under the body). Reference: the matched eigenfunction expansion (MEEM, 100 terms per region)
  // of OpenFLASH (symbiotic-engineering/OpenFLASH, dev/python/test/data/config-key.md, config0;
  // rho 1023, g 9.81): A33 = 1600.79 kg, B33 = 3222.35 N s/m; Capytaine with 6750 panels gives
  // 1585.87 and 3187.09 there (-0.9 %, -1.1 %). Constant panels converge at first order in the
  // panel size (sharp edges): on panels of 0.1 m and 0.05 m the error must fall by half, and the
  // first-order (Richardson) extrapolation 2 f(0.05) - f(0.1) lie within 1 % of MEEM (the two
  // independent methods of the source agree to ~1 %). Lid on (irregular-frequency removal).
  const double ref[2] = {kSteppedA33, kSteppedB33};
  const auto f = steppedCylinderHeave(BemOptions::Formulation::Source, true);
  for (int q = 0; q < 2; ++q) {
    EXPECT_LT(std::abs(f[1][q] - ref[q]), 0.6 * std::abs(f[0][q] - ref[q])) << q;
    const double extrapolated = 2.0 * f[1][q] - f[0][q];
    std::printf("  extrapolated %s %.2f (%+.2f %%)\n", q == 0 ? "A33" : "B33", extrapolated, 100 * (extrapolated / ref[q] - 1));
    EXPECT_NEAR(extrapolated, ref[q], 0.01 * ref[q]) << q;
  }
}

TEST(BemFiniteDepth, SteppedCylinderPotentialFormulation) {
  // The same stepped cylinder and MEEM reference as above, by the potential formulation (Green's
  // theorem, no lid: m0 h = 1 lies far below the first irregular frequency). Sharp edges in finite
  // depth: the error must fall with the panel size and stay within 1.5 % on the 0.05 m panels.
  const double ref[2] = {kSteppedA33, kSteppedB33};
  const auto f = steppedCylinderHeave(BemOptions::Formulation::Potential, false);
  double e[2][2];
  for (int m = 0; m < 2; ++m)
    for (int q = 0; q < 2; ++q) e[m][q] = f[m][q] / ref[q] - 1.0;
  for (int q = 0; q < 2; ++q) {
    EXPECT_LT(std::abs(e[1][q]), std::abs(e[0][q])) << q;
    EXPECT_LT(std::abs(e[1][q]), 0.015) << q;
  }
}

// The `heavesim validate` rows of case "bem" (validation/bem_checks.hpp): the potential formulation with
// its lid on 16 x 16 per quarter, K a = 0.5 and 1.
TEST(BemChecks, HemisphereHulmeRows) { expectAllPass(bemHemisphereHulme()); }

// The VolturnUS-S limits' rows (label slow: the shipped mesh, 2538 panels, two limit problems).
TEST(BemChecks, VolturnusLimitsRows) { expectAllPass(bemVolturnusLimits()); }
