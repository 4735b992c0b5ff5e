// The floating platform's definition as a system of its own (the vessel): which hydrodynamic
// database and hull it uses, its mass properties, damping and station keeping, the models of
// radiation and hydrostatics, and the sea it floats in. Nothing here knows about the rig; the rig
// on the vessel (models/rig/vessel_coupling.hpp) places its derrick on it and passes the hull's
// mass properties that remain once its own bodies are attached.
//
// Later parameters belong here: scenario keys for the mass, inertia, damping matrices, mooring
// stiffness, DOF switches (in PlatformParams or beside it), RAO files, irregular seas (beside
// `wave`).
#pragma once

#include <optional>
#include <string>

#include "hydro/platform.hpp"

namespace heavesim {

/// The regular wave a cos(2 pi t / T + phase) the vessel is excited by, propagating along
/// VesselParams::wave_heading, ramped in by (1 - cos) over ramp_time (hydro/waves.hpp).
struct VesselWave {
  double amplitude = 0.0;  ///< m; 0: calm water (no excitation)
  double period = 10.0;    ///< s (> 0)
  double phase = 0.0;      ///< rad
  double ramp_time = 0.0;  ///< s (>= 0)
};

/// Rigid-body mass properties (body frame).
struct MassProperties {
  double mass = 0.0;                ///< kg
  Vec3 com = Vec3::Zero();          ///< centre of mass, m
  Mat3 inertia_com = Mat3::Zero();  ///< rotational inertia about the centre of mass, kg m^2
};

struct VesselParams {
  /// WAMIT .1 database (added mass, damping, excitation, hydrostatic stiffness); empty: the
  /// bundled VolturnUS-S (models/vessel/volturnus.hpp).
  std::string database;
  /// Hull mesh (.gdf) for nonlinear hydrostatics; empty: the bundled VolturnUS-S hull.
  std::string hull_mesh;
  double hull_freeboard = 15.0;  ///< m: the .gdf hull is closed this far above the waterline
  /// Mass properties, displaced volume, additional damping and station keeping; empty: the
  /// bundled drilling variant of the VolturnUS-S (volturnusDrillingPlatform).
  std::optional<PlatformParams> body;
  RadiationModel radiation = RadiationModel::StateSpace;
  HydrostaticsModel hydrostatics = HydrostaticsModel::Linear;
  double wave_heading = 0.0;  ///< direction of wave propagation from the x axis, rad
  VesselWave wave;
};

}  // namespace heavesim
