#include "pneumatics/gas_spring.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "pneumatics/checks.hpp"

namespace heavesim {

using namespace pneumatics_detail;

namespace {
constexpr const char* kModel = "gas spring";
}

void validate(const GasSpringParams& p) {
  requirePositive(kModel, "piston_area", p.piston_area, "m^2");
  if (p.cylinders < 1) fail(kModel, "cylinders must be >= 1 (got " + std::to_string(p.cylinders) + ")");
  requireNonNegative(kModel, "cylinder_gas_volume", p.cylinder_gas_volume, "m^3");
  if (p.vessels < 0 || p.vessels > kMaxGasVessels)
    fail(kModel, "vessels must be in [0, " + std::to_string(kMaxGasVessels) + "] (got " + std::to_string(p.vessels) +
                     ")");
  for (int i = 0; i < p.vessels; ++i) {
    const std::string field = "vessel_volume[" + std::to_string(i) + "]";
    requirePositive(kModel, field.c_str(), p.vessel_volume[i], "m^3");
  }
  requirePositive(kModel, "apv_factor", p.apv_factor, "");
  requireInRange(kModel, "polytropic_exponent", p.polytropic_exponent, 1.0, 1.4, "");
  requirePositive(kModel, "reference_pressure", p.reference_pressure, "Pa");
  if (!(referenceGasVolume(p) > 0.0))
    fail(kModel, "reference gas volume (apv_factor * vessels + cylinders * cylinder_gas_volume) must be > 0 m^3");
}

double referenceGasVolume(const GasSpringParams& p) {
  double v = 0.0;
  for (int i = 0; i < p.vessels; ++i) v += p.vessel_volume[i];
  return p.apv_factor * v + p.cylinders * p.cylinder_gas_volume;
}

namespace {
double volumeAt(const GasSpringParams& p, double total_extension, double v0) {
  const double v = v0 + p.piston_area * total_extension;
  if (!(v > 0.0))
    throw std::domain_error("gas spring: gas volume " + std::to_string(v) + " m^3 is not positive at total extension " +
                            std::to_string(total_extension) + " m (the stroke exceeds the gas; check the end stops)");
  return v;
}
}  // namespace

GasSpringState gasSpring(const GasSpringParams& p, double total_extension) {
  const double v0 = referenceGasVolume(p);
  GasSpringState s;
  s.volume = volumeAt(p, total_extension, v0);
  s.pressure = p.reference_pressure * std::pow(v0 / s.volume, p.polytropic_exponent);
  s.force = p.piston_area * s.pressure;
  return s;
}

double gasSpringEnergy(const GasSpringParams& p, double total_extension) {
  const double v0 = referenceGasVolume(p);
  const double v = volumeAt(p, total_extension, v0);
  const double n = p.polytropic_exponent;
  const double p0v0 = p.reference_pressure * v0;
  const double r = std::log(v0 / v);
  // -integral_{v0}^{v} p0 (v0/V)^n dV = p0 v0 ((v0/v)^(n-1) - 1) / (n - 1), -> p0 v0 ln(v0/v) as n -> 1;
  // written with expm1 so that it stays accurate for n close to 1.
  if (n - 1.0 < 1e-15) return p0v0 * r;
  return p0v0 * std::expm1((n - 1.0) * r) / (n - 1.0);
}

double gasSpringStiffness(const GasSpringParams& p, double total_extension) {
  const GasSpringState s = gasSpring(p, total_extension);
  const double a = p.cylinders * p.piston_area;
  return p.polytropic_exponent * s.pressure * a * a / s.volume;
}

double staticBalancePressure(double load, const GasSpringParams& p, double cos_angle) {
  requirePositive(kModel, "static load", load, "N");
  requirePositive(kModel, "piston_area", p.piston_area, "m^2");
  if (p.cylinders < 1) fail(kModel, "cylinders must be >= 1 (got " + std::to_string(p.cylinders) + ")");
  if (!(cos_angle > 0.0 && cos_angle <= 1.0))
    fail(kModel, "cos_angle of the cylinders to the load must be in (0, 1] (got " + std::to_string(cos_angle) + ")");
  return load / (p.cylinders * p.piston_area * cos_angle);
}

}  // namespace heavesim
