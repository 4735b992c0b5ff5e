// Inclined-cylinder statics: the stiffness formula against a finite difference of the vertical
// force computed from the gas law, the neutral condition tan^2 phi = n A_C L / V, the straight
// cylinder limit and the static balance pressure.
#include <cmath>

#include <gtest/gtest.h>

#include "pneumatics/inclined_cylinder.hpp"
#include "pneumatics/tests/expect_invalid.hpp"

using namespace heavesim;
using heavesim::test::expectInvalid;
using heavesim::test::expectInvalidCall;

namespace {

GasSpringParams gas(int cylinders, double n) {
  GasSpringParams p;
  p.piston_area = 0.0806;
  p.cylinders = cylinders;
  p.cylinder_gas_volume = 0.2;
  p.vessel_volume[0] = 16.55;
  p.polytropic_exponent = n;
  p.reference_pressure = 2.07e7;
  return p;
}

// vertical force of the same geometry straight from the gas law, independent of inclinedCylinder()
double verticalForce(const GasSpringParams& g, double d, double y_ref, double u) {
  const double y = y_ref + u;
  const double l = std::sqrt(d * d + y * y);
  const double x = l - std::sqrt(d * d + y_ref * y_ref);
  const double v0 = referenceGasVolume(g);
  const double p = g.reference_pressure * std::pow(v0 / (v0 + g.cylinders * g.piston_area * x), g.polytropic_exponent);
  return g.cylinders * g.piston_area * p * y / l;
}

}  // namespace

TEST(InclinedCylinder, StiffnessIsMinusTheDerivativeOfTheVerticalForce) {
  for (int cyl : {1, 2})
    for (double n : {1.0, 1.4})
      for (double d : {0.0, 0.8, 2.5})
        for (double u : {-3.0, 0.0, 2.0}) {
          const GasSpringParams g = gas(cyl, n);
          const InclinedCylinderGeometry geo{d, 6.0};
          const InclinedCylinderState s = inclinedCylinder(g, geo, u);
          EXPECT_NEAR(s.vertical_force, verticalForce(g, d, 6.0, u), 1e-9 * s.vertical_force);
          const double h = 1e-4;
          const double k_fd = -(verticalForce(g, d, 6.0, u + h) - verticalForce(g, d, 6.0, u - h)) / (2 * h);
          // scale of the two terms, for a tolerance that also holds near neutral
          const double scale = cyl * g.piston_area * s.pressure / s.length;
          EXPECT_NEAR(s.vertical_stiffness, k_fd, 1e-6 * scale) << cyl << " " << n << " " << d << " " << u;
        }
}

TEST(InclinedCylinder, StraightCylinderIsTheGasSpring) {
  const GasSpringParams g = gas(2, 1.3);
  const InclinedCylinderState s = inclinedCylinder(g, InclinedCylinderGeometry{0.0, 6.0}, 0.7);
  EXPECT_NEAR(s.vertical_stiffness, gasSpringStiffness(g, 2 * 0.7), 1e-9 * s.vertical_stiffness);
  EXPECT_NEAR(s.extension, 0.7, 1e-12);
}

TEST(InclinedCylinder, NeutralWhereTanSquaredEqualsNACLOverV) {
  // Choose d so that tan^2 phi = n A_C L / V at the reference position (u = 0): solve the fixed
  // point d^2 = y^2 n A_C sqrt(d^2 + y^2) / V_G0 by iteration.
  for (int cyl : {1, 2}) {
    const GasSpringParams g = gas(cyl, 1.4);
    const double y = 6.0;
    const double v0 = referenceGasVolume(g);
    double d = 1.0;
    for (int i = 0; i < 100; ++i) d = std::sqrt(y * y * 1.4 * cyl * 0.0806 * std::hypot(d, y) / v0);
    const InclinedCylinderState s = inclinedCylinder(g, InclinedCylinderGeometry{d, y}, 0.0);
    EXPECT_NEAR(s.tan2_angle, s.neutral_tan2_angle, 1e-12);
    const double scale = cyl * g.piston_area * s.pressure / s.length;
    EXPECT_NEAR(s.vertical_stiffness, 0.0, 1e-12 * scale);
    // the gas-law force is stationary there
    const double h = 1e-4;
    const double k_fd = -(verticalForce(g, d, y, h) - verticalForce(g, d, y, -h)) / (2 * h);
    EXPECT_NEAR(k_fd, 0.0, 1e-6 * scale);
    // a smaller offset is stable (k > 0), a larger one unstable (k < 0)
    EXPECT_GT(inclinedCylinder(g, InclinedCylinderGeometry{0.9 * d, y}, 0.0).vertical_stiffness, 0.0);
    EXPECT_LT(inclinedCylinder(g, InclinedCylinderGeometry{1.1 * d, y}, 0.0).vertical_stiffness, 0.0);
  }
}

TEST(InclinedCylinder, NoteFormulaForOneCylinder) {
  // k = A_C p [ n A_C y^2 / (V L^2) - d^2 / L^3 ]
  const double a = 0.16, p = 1.2e7, v = 20.0, n = 1.4, d = 1.5, y = 5.0;
  const double l = std::sqrt(d * d + y * y);
  EXPECT_NEAR(inclinedCylinderStiffness(a, 1, p, v, n, d, y),
              a * p * (n * a * y * y / (v * l * l) - d * d / (l * l * l)), 1e-6);
}

TEST(InclinedCylinder, StaticBalanceCarriesTheVerticalLoad) {
  GasSpringParams g = gas(2, 1.4);
  const InclinedCylinderGeometry geo{1.2, 6.0};
  g.reference_pressure = inclinedStaticBalancePressure(2.0e6, g, geo);
  EXPECT_NEAR(inclinedCylinder(g, geo, 0.0).vertical_force, 2.0e6, 1e-6);
}

TEST(InclinedCylinder, ImpossibleGeometryNamesTheField) {
  expectInvalid(InclinedCylinderGeometry{-1.0, 5.0}, "horizontal_offset");
  expectInvalid(InclinedCylinderGeometry{1.0, 0.0}, "reference_height");
  expectInvalidCall<std::domain_error>([] { inclinedCylinder(gas(1, 1.4), InclinedCylinderGeometry{1.0, 5.0}, -5.0); },
                                       "crown-block pin");
}
