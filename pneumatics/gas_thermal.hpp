// Optional thermal model of the gas spring: the gas temperature T is a state of the integrator
// and exchanges heat with the ambient through a heat-transfer conductance hA.
//
// Ideal gas of fixed amount, set by the reference state (p_G0, V_G0, T_0): m R = p_G0 V_G0 / T_0.
//   p = p_G0 (V_G0 / V) (T / T_0)
//   first law  m c_v dT/dt = -p dV/dt + hA (T_amb - T),  c_v = R / (gamma - 1)
//   =>  dT/dt = -(gamma - 1) T Vdot / V + (T_amb - T) / tau,  tau = p_G0 V_G0 / ((gamma - 1) T_0 hA)
// Limits: hA = 0 gives T V^(gamma-1) = const, i.e. p V^gamma = const (adiabatic, n = gamma);
// hA -> infinity (tau -> 0) keeps T = T_amb, i.e. p V = const (isothermal, n = 1) when T_0 = T_amb.
// For small harmonic volume changes at angular frequency w the effective (complex) polytropic
// exponent is n_eff = (1 + i w tau gamma) / (1 + i w tau).
// The geometry (piston area, cylinders, vessels, APV factor, p_G0) comes from GasSpringParams; its
// polytropic_exponent is not used by this model.
#pragma once

#include "pneumatics/gas_spring.hpp"

namespace heavesim {

struct ThermalGasParams {
  double heat_capacity_ratio = 1.4;       ///< gamma = c_p / c_v of the gas (nitrogen 1.4), - ; in (1, 5/3]
  double heat_conductance = 0.0;          ///< hA, heat-transfer coefficient times wetted area, W/K (>= 0)
  double ambient_temperature = 293.15;    ///< T_amb, K
  double reference_temperature = 293.15;  ///< T_0, gas temperature at (p_G0, V_G0), K
};

/// Throws std::invalid_argument naming the field for physically impossible parameters.
void validate(const ThermalGasParams& t);

struct ThermalGasState {
  double volume = 0.0;            ///< total gas volume V, m^3
  double pressure = 0.0;          ///< absolute gas pressure p, Pa
  double force = 0.0;             ///< force of EACH cylinder along +extension, A_C p, N
  double temperature_rate = 0.0;  ///< dT/dt, K/s
  double heat_flow = 0.0;         ///< heat flow into the gas hA (T_amb - T), W
};

/// State and temperature derivative at total extension X (m), its rate Xdot (m/s) and gas
/// temperature T (K, > 0). Throws std::domain_error for non-positive volume or temperature.
ThermalGasState thermalGasSpring(const GasSpringParams& gas, const ThermalGasParams& thermal, double total_extension,
                                 double total_extension_rate, double temperature);

/// tau = m c_v / hA = p_G0 V_G0 / ((gamma - 1) T_0 hA), s (infinite for hA = 0).
double thermalTimeConstant(const GasSpringParams& gas, const ThermalGasParams& thermal);

}  // namespace heavesim
