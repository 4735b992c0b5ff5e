// Rigid drill string load hanging from the crown block through the travelling block and the top
// drive: drill pipe, heavy-weight drill pipe (HWDP) and drill collars in mud.
//
//   string mass        m_s = sum(linear_mass_i * length_i)                               kg
//   buoyancy factor    BF  = 1 - rho_mud / rho_steel                                     -
//   buoyed weight      W_b = BF m_s g   (hook load of the string: mud inside and outside, only the
//                                         steel, of volume m_s / rho_steel, displaces mud)  N
//   block mass         m_b = top drive + travelling block and hook                        kg
//   static load        W   = W_b + m_b g  (carried by the crown block / compensator)        N
//   moving mass        m   = m_s + m_b    (rigid string: the whole string moves with the hook;
//                                          hydrodynamic added mass of the slender string neglected) kg
// Defaults: heave_rig.md (5" 19.50 lb/ft S-135 drill pipe 1,200 m; 200 m HWDP; 100 m 8" collars;
// 12 ppg mud -> BF 0.817; top drive 40 t, travelling block and hook 30 t).
#pragma once

namespace heavesim {

struct DrillStringSection {
  double length = 0.0;       ///< m (>= 0)
  double linear_mass = 0.0;  ///< adjusted (tool joints included) mass per length in air, kg/m (> 0)
  double steel_area = 0.0;   ///< steel cross-section of the tube body, m^2 (> 0; for axial stiffness E A)
};

struct DrillStringParams {
  DrillStringSection drill_pipe{1200.0, 35.0, 3.403e-3};        ///< 5" 19.50 lb/ft S-135
  DrillStringSection heavy_weight_pipe{200.0, 73.4, 8.107e-3};  ///< 5" HWDP 49.3 lb/ft
  DrillStringSection drill_collars{100.0, 223.0, 0.02842};      ///< 8" x 2-13/16"
  double steel_density = 7850.0;           ///< kg/m^3
  double mud_density = 1438.0;             ///< kg/m^3 (0 = in air), < steel_density
  double top_drive_mass = 40000.0;         ///< kg
  double travelling_block_mass = 30000.0;  ///< travelling block and hook, kg
  double gravity = 9.80665;                ///< m/s^2
};

/// Throws std::invalid_argument naming the field for physically impossible parameters.
void validate(const DrillStringParams& p);

struct DrillStringLoad {
  double string_length = 0.0;    ///< total length, m
  double string_mass = 0.0;      ///< m_s, kg
  double steel_volume = 0.0;     ///< m_s / rho_steel, m^3
  double buoyancy_factor = 0.0;  ///< BF, -
  double air_weight = 0.0;       ///< m_s g, N
  double buoyed_weight = 0.0;    ///< W_b = BF m_s g, the string's hook load, N
  double block_mass = 0.0;       ///< m_b, kg
  double moving_mass = 0.0;      ///< m_s + m_b, kg
  double static_load = 0.0;      ///< W_b + m_b g, N
};

/// Validates and evaluates the load.
DrillStringLoad drillStringLoad(const DrillStringParams& p);

}  // namespace heavesim
