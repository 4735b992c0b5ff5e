// Thermal gas model: its state equation and first law against the adiabatic and isothermal closed
// forms, the heat-exchange time constant and the parameter checks. (Time-integrated limits are in
// test_dynamics.cpp.)
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "pneumatics/gas_thermal.hpp"
#include "pneumatics/tests/expect_invalid.hpp"

using namespace heavesim;
using heavesim::test::expectInvalid;
using heavesim::test::expectInvalidCall;

namespace {

GasSpringParams gas() {
  GasSpringParams p;
  p.piston_area = 0.16;
  p.cylinders = 1;
  p.vessel_volume[0] = 16.55;
  p.reference_pressure = 1.5e7;
  return p;
}


}  // namespace

TEST(GasThermal, ReferenceStateGivesReferencePressure) {
  const ThermalGasState s = thermalGasSpring(gas(), ThermalGasParams{}, 0.0, 0.0, 293.15);
  EXPECT_NEAR(s.pressure, 1.5e7, 1e-6);
  EXPECT_NEAR(s.force, 0.16 * 1.5e7, 1e-6);
  EXPECT_EQ(s.temperature_rate, 0.0);
  EXPECT_EQ(s.heat_flow, 0.0);
}

TEST(GasThermal, WithoutHeatExchangeTheAdiabatIsInvariant) {
  // Along T = T0 (V0/V)^(gamma-1) the pressure is p0 (V0/V)^gamma and dT/dt is the derivative of
  // that curve: p V^gamma = const with n = gamma.
  const GasSpringParams g = gas();
  for (double gamma : {1.4, 1.3, 5.0 / 3.0}) {
    ThermalGasParams th;
    th.heat_capacity_ratio = gamma;
    th.heat_conductance = 0.0;
    th.ambient_temperature = 250.0;  // irrelevant without heat exchange
    for (double x : {-3.0, 0.0, 2.5}) {
      const double xdot = 0.7;
      const double v = 16.55 + 0.16 * x;
      const double t = 293.15 * std::pow(16.55 / v, gamma - 1.0);
      const ThermalGasState s = thermalGasSpring(g, th, x, xdot, t);
      EXPECT_NEAR(s.pressure, 1.5e7 * std::pow(16.55 / v, gamma), 1e-9 * s.pressure);
      const double dtdv = -(gamma - 1.0) * t / v;
      EXPECT_NEAR(s.temperature_rate, dtdv * 0.16 * xdot, 1e-12 * std::abs(dtdv));
    }
  }
}

TEST(GasThermal, AtAmbientTemperatureTheGasFollowsBoyle) {
  const GasSpringParams g = gas();
  ThermalGasParams th;
  th.heat_conductance = 1e3;
  for (double x : {-3.0, 1.0}) {
    const ThermalGasState s = thermalGasSpring(g, th, x, 0.0, th.ambient_temperature);
    EXPECT_NEAR(s.pressure * s.volume, 1.5e7 * 16.55, 1e-9 * 1.5e7 * 16.55);
    EXPECT_EQ(s.temperature_rate, 0.0);
  }
}

TEST(GasThermal, HeatExchangeRelaxesWithTheTimeConstant) {
  const GasSpringParams g = gas();
  ThermalGasParams th;
  th.heat_conductance = 2.0e4;
  const double tau = thermalTimeConstant(g, th);
  // m c_v = p0 V0 / (T0 (gamma - 1))
  EXPECT_NEAR(tau, 1.5e7 * 16.55 / (293.15 * 0.4) / 2.0e4, 1e-9 * tau);
  const ThermalGasState s = thermalGasSpring(g, th, 0.4, 0.0, 320.0);
  EXPECT_NEAR(s.temperature_rate, (293.15 - 320.0) / tau, 1e-12 * tau);
  EXPECT_NEAR(s.heat_flow, 2.0e4 * (293.15 - 320.0), 1e-9);
  th.heat_conductance = 0.0;
  EXPECT_TRUE(std::isinf(thermalTimeConstant(g, th)));
}

TEST(GasThermal, FirstLawCompressionHeatsTheGas) {
  // energy balance m c_v dT/dt = -p dV/dt + Q
  const GasSpringParams g = gas();
  ThermalGasParams th;
  th.heat_conductance = 5e3;
  const double t = 300.0;
  const ThermalGasState s = thermalGasSpring(g, th, -1.0, -0.5, t);
  const double mcv = 1.5e7 * 16.55 / (293.15 * 0.4);
  EXPECT_NEAR(mcv * s.temperature_rate, -s.pressure * 0.16 * (-0.5) + s.heat_flow, 1e-6 * s.pressure);
  EXPECT_GT(s.temperature_rate, 0.0);
}

TEST(GasThermal, ImpossibleStatesAndParameters) {
  expectInvalidCall<std::domain_error>([] { thermalGasSpring(gas(), ThermalGasParams{}, 0.0, 0.0, 0.0); },
                                       "temperature");
  expectInvalidCall<std::domain_error>(
      [] { thermalGasSpring(gas(), ThermalGasParams{}, -16.55 / 0.16 - 0.01, 0.0, 290.0); }, "gas volume");
  ThermalGasParams ok;
  EXPECT_NO_THROW(validate(ok));
  ThermalGasParams t = ok;
  t.heat_capacity_ratio = 1.0;
  expectInvalid(t, "heat_capacity_ratio");
  t.heat_capacity_ratio = 1.8;
  expectInvalid(t, "heat_capacity_ratio");
  t = ok;
  t.heat_conductance = -1.0;
  expectInvalid(t, "heat_conductance");
  t = ok;
  t.ambient_temperature = 0.0;
  expectInvalid(t, "ambient_temperature");
  t = ok;
  t.reference_temperature = -3.0;
  expectInvalid(t, "reference_temperature");
}
