// Polytropic gas spring: closed-form pressure and force, the work integral, stiffness, static
// balance and the parameter checks.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "pneumatics/gas_spring.hpp"
#include "pneumatics/tests/expect_invalid.hpp"

using namespace heavesim;
using heavesim::test::expectInvalid;
using heavesim::test::expectInvalidCall;

namespace {

GasSpringParams twoVesselsTwoCylinders() {
  GasSpringParams p;
  p.piston_area = 0.0806;
  p.cylinders = 2;
  p.cylinder_gas_volume = 0.3;
  p.vessels = 2;
  p.vessel_volume = {};
  p.vessel_volume[0] = 10.0;
  p.vessel_volume[1] = 6.55;
  p.apv_factor = 1.4;
  p.polytropic_exponent = 1.3;
  p.reference_pressure = 2.0e7;
  return p;
}


// Composite Simpson rule, n even.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

}  // namespace

TEST(GasSpring, ReferenceVolumeSumsScaledVesselsAndCylinders) {
  const GasSpringParams p = twoVesselsTwoCylinders();
  EXPECT_NEAR(referenceGasVolume(p), 1.4 * 16.55 + 2 * 0.3, 1e-12);
}

TEST(GasSpring, NotesForceLawSingleCylinder) {
  // F = A_C p_G0 (V_G0 / (V_G0 + A_C (y_C - y_p)))^n with the note's V_G0 = 16.55 m^3.
  GasSpringParams p;
  p.piston_area = 0.16;
  p.reference_pressure = 1.5e7;
  p.polytropic_exponent = 1.4;
  for (double s : {-3.81, -1.0, 0.0, 0.5, 3.81}) {
    const GasSpringState g = gasSpring(p, s);
    const double expected = 0.16 * 1.5e7 * std::pow(16.55 / (16.55 + 0.16 * s), 1.4);
    EXPECT_NEAR(g.force, expected, 1e-9 * expected) << s;
    const double invariant = 1.5e7 * std::pow(16.55, 1.4);
    EXPECT_NEAR(g.pressure * std::pow(g.volume, 1.4), invariant, 1e-12 * invariant);
  }
  // compression raises the force, expansion lowers it
  EXPECT_GT(gasSpring(p, -1.0).force, gasSpring(p, 0.0).force);
  EXPECT_LT(gasSpring(p, 1.0).force, gasSpring(p, 0.0).force);
}

TEST(GasSpring, SharedCircuitPressureFromTotalExtension) {
  const GasSpringParams p = twoVesselsTwoCylinders();
  const double v0 = 1.4 * 16.55 + 0.6;
  // two cylinders extended 1.0 m and 0.4 m
  const GasSpringState g = gasSpring(p, 1.4);
  const double v = v0 + 0.0806 * 1.4;
  EXPECT_NEAR(g.volume, v, 1e-12);
  EXPECT_NEAR(g.pressure, 2.0e7 * std::pow(v0 / v, 1.3), 1e-6);
  EXPECT_NEAR(g.force, 0.0806 * g.pressure, 1e-6);
}

TEST(GasSpring, IsothermalLawIsBoyle) {
  GasSpringParams p = twoVesselsTwoCylinders();
  p.polytropic_exponent = 1.0;
  const double v0 = referenceGasVolume(p);
  const GasSpringState g = gasSpring(p, -2.0);
  EXPECT_NEAR(g.pressure * g.volume, 2.0e7 * v0, 1e-9 * 2.0e7 * v0);
}

TEST(GasSpring, EnergyEqualsWorkIntegralAndItsGradientIsTheForce) {
  for (double n : {1.0, 1.0 + 1e-9, 1.2, 1.4}) {
    GasSpringParams p = twoVesselsTwoCylinders();
    p.polytropic_exponent = n;
    for (double x : {-3.0, -0.2, 0.7, 3.0}) {
      // work done on the gas = -integral of the cylinder force over the stroke (one cylinder moving)
      const double work = -simpson([&](double s) { return gasSpring(p, s).force; }, 0.0, x, 2000);
      const double u = gasSpringEnergy(p, x);
      EXPECT_NEAR(u, work, 1e-9 * std::abs(work) + 1e-6) << "n " << n << " x " << x;
      const double h = 1e-4;
      const double grad = -(gasSpringEnergy(p, x + h) - gasSpringEnergy(p, x - h)) / (2 * h);
      EXPECT_NEAR(grad, gasSpring(p, x).force, 1e-6 * gasSpring(p, x).force);
    }
    EXPECT_EQ(gasSpringEnergy(p, 0.0), 0.0);
  }
}

TEST(GasSpring, StiffnessMatchesFiniteDifferenceOfCircuitForce) {
  const GasSpringParams p = twoVesselsTwoCylinders();
  for (double x : {-2.0, 0.0, 1.5}) {
    const double h = 1e-4;
    // both cylinders move by x: total extension 2 x, total force 2 A_C p
    const double f = 2.0 * gasSpring(p, 2.0 * (x + h)).force;
    const double b = 2.0 * gasSpring(p, 2.0 * (x - h)).force;
    const double k_fd = -(f - b) / (2 * h);
    EXPECT_NEAR(gasSpringStiffness(p, 2.0 * x), k_fd, 1e-6 * k_fd);
  }
}

TEST(GasSpring, StaticBalancePressureCarriesTheLoad) {
  GasSpringParams p = twoVesselsTwoCylinders();
  const double load = 3.336e6;
  p.reference_pressure = staticBalancePressure(load, p);
  EXPECT_NEAR(p.cylinders * gasSpring(p, 0.0).force, load, 1e-6);
  const double c = std::cos(0.3);
  p.reference_pressure = staticBalancePressure(load, p, c);
  EXPECT_NEAR(p.cylinders * gasSpring(p, 0.0).force * c, load, 1e-6);
  expectInvalidCall([&] { staticBalancePressure(-1.0, p); }, "static load");
  expectInvalidCall([&] { staticBalancePressure(load, p, 0.0); }, "cos_angle");
  expectInvalidCall([&] { staticBalancePressure(load, p, 1.2); }, "cos_angle");
}

TEST(GasSpring, NonPositiveVolumeAtRunTimeIsADomainError) {
  GasSpringParams p;
  p.piston_area = 1.0;
  p.vessel_volume[0] = 1.0;
  expectInvalidCall<std::domain_error>([&] { gasSpring(p, -1.0); }, "gas volume");
  expectInvalidCall<std::domain_error>([&] { gasSpringEnergy(p, -1.5); }, "gas volume");
  EXPECT_NO_THROW(gasSpring(p, -0.999));
}

TEST(GasSpring, ImpossibleParametersNameTheField) {
  GasSpringParams ok = twoVesselsTwoCylinders();
  EXPECT_NO_THROW(validate(ok));
  GasSpringParams p = ok;
  p.piston_area = 0.0;
  expectInvalid(p, "piston_area");
  p = ok;
  p.cylinders = 0;
  expectInvalid(p, "cylinders");
  p = ok;
  p.cylinder_gas_volume = -0.1;
  expectInvalid(p, "cylinder_gas_volume");
  p = ok;
  p.vessel_volume[1] = -2.0;
  expectInvalid(p, "vessel_volume[1]");
  p = ok;
  p.vessels = kMaxGasVessels + 1;
  expectInvalid(p, "vessels");
  p = ok;
  p.apv_factor = 0.0;
  expectInvalid(p, "apv_factor");
  p = ok;
  p.polytropic_exponent = 0.9;
  expectInvalid(p, "polytropic_exponent");
  p.polytropic_exponent = 1.45;
  expectInvalid(p, "polytropic_exponent");
  p = ok;
  p.reference_pressure = -1e5;
  expectInvalid(p, "reference_pressure");
  p = ok;
  p.vessels = 0;
  p.cylinder_gas_volume = 0.0;
  expectInvalid(p, "reference gas volume");
}
