#include "pneumatics/inclined_cylinder.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "pneumatics/checks.hpp"

namespace heavesim {

using namespace pneumatics_detail;

namespace {
constexpr const char* kModel = "inclined cylinder";
}

void validate(const InclinedCylinderGeometry& g) {
  requireNonNegative(kModel, "horizontal_offset", g.horizontal_offset, "m");
  requirePositive(kModel, "reference_height", g.reference_height, "m");
}

double inclinedCylinderStiffness(double area, int cylinders, double pressure, double volume, double n, double d,
                                 double y) {
  const double l2 = d * d + y * y;
  const double l = std::sqrt(l2);
  const double a = cylinders * area;
  return a * pressure * (n * a * y * y / (volume * l2) - d * d / (l2 * l));
}

InclinedCylinderState inclinedCylinder(const GasSpringParams& gas, const InclinedCylinderGeometry& g, double u) {
  InclinedCylinderState s;
  const double d = g.horizontal_offset;
  s.height = g.reference_height + u;
  if (!(s.height > 0.0))
    throw std::domain_error("inclined cylinder: crown-block pin at or below the derrick pin (y = " +
                            std::to_string(s.height) + " m)");
  const double l_ref = std::hypot(d, g.reference_height);
  s.length = std::hypot(d, s.height);
  s.extension = s.length - l_ref;
  s.tan2_angle = d * d / (s.height * s.height);
  const GasSpringState gs = gasSpring(gas, gas.cylinders * s.extension);
  s.volume = gs.volume;
  s.pressure = gs.pressure;
  s.axial_force = gs.force;
  s.vertical_force = gas.cylinders * gs.force * s.height / s.length;
  const double n = gas.polytropic_exponent;
  s.vertical_stiffness = inclinedCylinderStiffness(gas.piston_area, gas.cylinders, s.pressure, s.volume, n, d, s.height);
  s.neutral_tan2_angle = n * gas.cylinders * gas.piston_area * s.length / s.volume;
  return s;
}

double inclinedStaticBalancePressure(double load, const GasSpringParams& gas, const InclinedCylinderGeometry& g) {
  validate(g);
  return staticBalancePressure(load, gas, g.reference_height / std::hypot(g.horizontal_offset, g.reference_height));
}

}  // namespace heavesim
