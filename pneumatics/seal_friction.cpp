#include "pneumatics/seal_friction.hpp"

#include <cmath>

#include "pneumatics/checks.hpp"

namespace heavesim {

using namespace pneumatics_detail;

namespace {
constexpr const char* kModel = "seal friction";
}

void validate(const SealFrictionSpec& s) {
  requireNonNegative(kModel, "coulomb_fraction", s.coulomb_fraction, "");
  if (!(s.static_ratio >= 1.0) || !std::isfinite(s.static_ratio))
    fail(kModel, "static_ratio (static / Coulomb force) must be >= 1");
  requirePositive(kModel, "stribeck_velocity", s.stribeck_velocity, "m/s");
  requireNonNegative(kModel, "viscous_coefficient", s.viscous_coefficient, "N s/m");
  requirePositive(kModel, "smoothing_velocity", s.smoothing_velocity, "m/s");
}

void validate(const SealFrictionParams& p) {
  requireNonNegative(kModel, "coulomb_force", p.coulomb_force, "N");
  if (!(p.static_force >= p.coulomb_force) || !std::isfinite(p.static_force))
    fail(kModel, "static_force must be >= coulomb_force");
  requirePositive(kModel, "stribeck_velocity", p.stribeck_velocity, "m/s");
  requireNonNegative(kModel, "viscous_coefficient", p.viscous_coefficient, "N s/m");
  requirePositive(kModel, "smoothing_velocity", p.smoothing_velocity, "m/s");
}

SealFrictionParams makeSealFriction(const SealFrictionSpec& spec, double static_load) {
  validate(spec);
  requireNonNegative(kModel, "static load", static_load, "N");
  SealFrictionParams p;
  p.coulomb_force = spec.coulomb_fraction * static_load;
  p.static_force = spec.static_ratio * p.coulomb_force;
  p.stribeck_velocity = spec.stribeck_velocity;
  p.viscous_coefficient = spec.viscous_coefficient;
  p.smoothing_velocity = spec.smoothing_velocity;
  return p;
}

double sealFriction(const SealFrictionParams& p, double v) {
  const double x = v / p.stribeck_velocity;
  const double d = 0.25 * x * x + 0.75;
  const double stribeck = x / (d * d);
  return -(p.coulomb_force * std::tanh(v / p.smoothing_velocity) + (p.static_force - p.coulomb_force) * stribeck +
           p.viscous_coefficient * v);
}

double sealFrictionDissipation(const SealFrictionParams& p, double v) { return -sealFriction(p, v) * v; }

}  // namespace heavesim
