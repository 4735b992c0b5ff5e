// Gas spring of the drill string compensator (DSC): hydro-pneumatic cylinders sharing the gas of
// one or several air pressure vessels (APV).
//
// Polytropic law p V^n = p_G0 V_G0^n, with the total gas volume
//   V = V_G0 + A_C * X,   V_G0 = apv_factor * sum(vessel volumes) + cylinders * cylinder_gas_volume,
// where X is the sum of the extensions of all cylinders on the circuit measured from the reference
// stroke (mid-stroke, where p = p_G0). Each cylinder pushes its rod out with F = A_C p, so for one
// cylinder F = A_C p_G0 (V_G0 / (V_G0 + A_C (y_C - y_p)))^n: the technical note's law.
// Sign convention: extension > 0 expands the gas (crown block rising relative to the derrick);
// the force is along +extension (pushing the rod out). Pressures are absolute; the rod side is
// not pressurised (the note's F = A_C p_G).
//
// Pure functions of the parameters and the positions; no history. See pneumatics/README.md.
#pragma once

#include <array>

namespace heavesim {

inline constexpr int kMaxGasVessels = 8;

struct GasSpringParams {
  double piston_area = 0.0806;       ///< A_C, effective piston area of each cylinder, m^2
  int cylinders = 1;                 ///< number of cylinders sharing this gas circuit, -
  double cylinder_gas_volume = 0.0;  ///< gas volume inside each cylinder at the reference stroke, m^3 (>= 0)
  std::array<double, kMaxGasVessels> vessel_volume{16.55};  ///< volume of each APV at factor 1, m^3
  int vessels = 1;                   ///< number of used entries of vessel_volume, -
  double apv_factor = 1.0;           ///< multiplies every vessel volume (the note's APV factor), -
  double polytropic_exponent = 1.4;  ///< n, 1.0 (isothermal) .. 1.4 (adiabatic), -
  double reference_pressure = 1e7;   ///< p_G0, absolute gas pressure at the reference stroke, Pa
};

/// Throws std::invalid_argument naming the field for physically impossible parameters.
void validate(const GasSpringParams& p);

/// V_G0 = apv_factor * sum(vessel_volume) + cylinders * cylinder_gas_volume, m^3.
double referenceGasVolume(const GasSpringParams& p);

struct GasSpringState {
  double volume = 0.0;    ///< total gas volume V, m^3
  double pressure = 0.0;  ///< absolute gas pressure p, Pa
  double force = 0.0;     ///< force of EACH cylinder on its rod along +extension, A_C p, N
};

/// Polytropic state at total extension X (sum over the circuit's cylinders, m). Throws
/// std::domain_error if the gas volume is not positive (pistons compressed the gas away).
GasSpringState gasSpring(const GasSpringParams& p, double total_extension);

/// Energy stored in the gas relative to the reference stroke, U = -integral_{V_G0}^{V} p dV, J;
/// so the force of each cylinder is -dU/dx_i = A_C p.
double gasSpringEnergy(const GasSpringParams& p, double total_extension);

/// Stiffness of the circuit when all cylinders move together by x (total extension X = cylinders x):
/// k = -d(cylinders A_C p)/dx = n p (cylinders A_C)^2 / V, N/m.
double gasSpringStiffness(const GasSpringParams& p, double total_extension);

/// p_G0 that balances a static load at the reference stroke (mid-stroke): the load is carried by
/// `cylinders` cylinders whose axes make the angle with cos_angle to the load direction,
/// p_G0 = load / (cylinders A_C cos_angle), Pa. load in N (> 0), cos_angle in (0, 1].
double staticBalancePressure(double load, const GasSpringParams& p, double cos_angle = 1.0);

}  // namespace heavesim
