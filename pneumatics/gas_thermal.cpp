#include "pneumatics/gas_thermal.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "pneumatics/checks.hpp"

namespace heavesim {

using namespace pneumatics_detail;

namespace {
constexpr const char* kModel = "thermal gas spring";
}

void validate(const ThermalGasParams& t) {
  if (!(t.heat_capacity_ratio > 1.0 && t.heat_capacity_ratio <= 5.0 / 3.0))
    fail(kModel, "heat_capacity_ratio must be in (1, 5/3] (got " + std::to_string(t.heat_capacity_ratio) + ")");
  requireNonNegative(kModel, "heat_conductance", t.heat_conductance, "W/K");
  requirePositive(kModel, "ambient_temperature", t.ambient_temperature, "K");
  requirePositive(kModel, "reference_temperature", t.reference_temperature, "K");
}

ThermalGasState thermalGasSpring(const GasSpringParams& gas, const ThermalGasParams& th, double total_extension,
                                 double total_extension_rate, double temperature) {
  if (!(temperature > 0.0))
    throw std::domain_error("thermal gas spring: gas temperature " + std::to_string(temperature) +
                            " K is not positive");
  const double v0 = referenceGasVolume(gas);
  ThermalGasState s;
  s.volume = v0 + gas.piston_area * total_extension;
  if (!(s.volume > 0.0))
    throw std::domain_error("thermal gas spring: gas volume " + std::to_string(s.volume) +
                            " m^3 is not positive at total extension " + std::to_string(total_extension) + " m");
  const double t0 = th.reference_temperature;
  const double p0v0 = gas.reference_pressure * v0;
  s.pressure = p0v0 / s.volume * (temperature / t0);
  s.force = gas.piston_area * s.pressure;
  const double vdot = gas.piston_area * total_extension_rate;
  s.heat_flow = th.heat_conductance * (th.ambient_temperature - temperature);
  // m c_v = m R / (gamma - 1) = p0 v0 / (t0 (gamma - 1))
  const double mcv = p0v0 / (t0 * (th.heat_capacity_ratio - 1.0));
  s.temperature_rate = (-s.pressure * vdot + s.heat_flow) / mcv;
  return s;
}

double thermalTimeConstant(const GasSpringParams& gas, const ThermalGasParams& th) {
  if (th.heat_conductance == 0.0) return std::numeric_limits<double>::infinity();
  return gas.reference_pressure * referenceGasVolume(gas) /
         ((th.heat_capacity_ratio - 1.0) * th.reference_temperature * th.heat_conductance);
}

}  // namespace heavesim
