// Static analysis of the inclined-cylinder geometry of the drill string compensator.
//
// Each of the `cylinders` identical cylinders of one gas circuit (GasSpringParams) is pinned to the
// derrick and to the crown block; the crown-block pin sits at horizontal offset d and height y
// above the derrick pin (mirror-symmetric pairs move together; the rocker arms keep the crown block
// moving vertically). Pin-to-pin length L = sqrt(d^2 + y^2), angle from vertical phi with
// tan phi = d / y. At the reference crown-block position (vertical displacement u = 0) y = y_ref,
// L = L_ref and the gas is at (p_G0, V_G0); at displacement u: y = y_ref + u, extension of each
// cylinder x = L - L_ref, gas volume V = V_G0 + cylinders A_C x, p = p_G0 (V_G0 / V)^n.
//   total vertical force   F_y = cylinders A_C p y / L          (+ up, on the crown block)
//   vertical stiffness     k   = -dF_y/du = cylinders A_C p [ n cylinders A_C y^2 / (V L^2) - d^2 / L^3 ]
// For one cylinder this is the note's k = A_C p [ n A_C y^2 / (V L^2) - d^2 / L^3 ]; it vanishes
// (neutral mechanism) when tan^2 phi = n cylinders A_C L / V.
#pragma once

#include "pneumatics/gas_spring.hpp"

namespace heavesim {

struct InclinedCylinderGeometry {
  double horizontal_offset = 0.0;  ///< d, horizontal distance derrick pin -> crown-block pin, m (>= 0)
  double reference_height = 5.0;   ///< y_ref, vertical distance derrick pin -> crown-block pin at u = 0, m (> 0)
};

/// Throws std::invalid_argument naming the field for physically impossible parameters.
void validate(const InclinedCylinderGeometry& g);

struct InclinedCylinderState {
  double height = 0.0;              ///< y, m
  double length = 0.0;              ///< L, pin-to-pin length, m
  double extension = 0.0;           ///< x = L - L_ref of each cylinder, m
  double tan2_angle = 0.0;          ///< tan^2 phi = d^2 / y^2, -
  double volume = 0.0;              ///< gas volume V, m^3
  double pressure = 0.0;            ///< gas pressure p, Pa
  double axial_force = 0.0;         ///< A_C p of each cylinder along its axis, N
  double vertical_force = 0.0;      ///< F_y of all cylinders on the crown block, + up, N
  double vertical_stiffness = 0.0;  ///< k = -dF_y/du, N/m
  double neutral_tan2_angle = 0.0;  ///< n cylinders A_C L / V: tan^2 phi at which k = 0, -
};

/// Static state at crown-block vertical displacement u (m) from the reference position.
InclinedCylinderState inclinedCylinder(const GasSpringParams& gas, const InclinedCylinderGeometry& g, double u);

/// The stiffness formula itself: cylinders A_C p [ n cylinders A_C y^2 / (V L^2) - d^2 / L^3 ], N/m,
/// L = sqrt(d^2 + y^2). area in m^2, pressure in Pa, volume in m^3, d and y in m.
double inclinedCylinderStiffness(double area, int cylinders, double pressure, double volume, double n, double d,
                                 double y);

/// p_G0 that balances a static vertical load (N) at the reference position: load / (cylinders A_C cos phi_ref).
double inclinedStaticBalancePressure(double load, const GasSpringParams& gas, const InclinedCylinderGeometry& g);

}  // namespace heavesim
