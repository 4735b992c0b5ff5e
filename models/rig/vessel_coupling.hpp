// The rig on the vessel (scenario `platform.mode: hydrodynamic`): the semi-submersible
// (models/vessel/vessel.hpp) as a real body of the rig's multibody tree, two-way coupled.
//
// Tree: body 1 "platform" is the vessel's free-joint body (its origin the WAMIT reference point;
// platform at rest: origin of the earth frame, axes parallel). The derrick (the root of the
// prescribed-mode tree) is fixed to it at (0, 0, crown_height): the crown-block reference point
// at mid-stroke, crown_height above the still-water plane. The hull carries the vessel's
// PlatformHydrodynamics element (linear (default) or nonlinear hydrostatics, first-order
// excitation of the scenario's regular wave, state-space radiation with its states appended to
// the rig's state vector, the drilling variant's viscous damping and station keeping). The rig's
// reaction on the platform comes from the tree dynamics (joint forces of the derrick, cylinders,
// AHC and the hanging load), the earth-fixed mud's buoyancy on the drill string is an external
// force.
//
// Mass budget (no static drift): the drilling variant of VolturnUS-S (volturnusDrillingPlatform:
// hull and ballast 1.7838e7 kg at z = -14.4 m plus 2.797e6 kg of drilling equipment at z = +25 m,
// total rho V) keeps its total; the rig's bodies and the drill string are part of that
// equipment, so the platform body is the drilling variant minus a point mass of
//   m_rig - B_string / g   at z = +25 m,
// m_rig the mass of all rig bodies (derrick, AHC, cylinders, rocker arms, crown block, travelling
// block, top drive, drill string) and B_string the mud's buoyancy on the string. Then
// (m_platform + m_rig) g - B_string = rho g V exactly: the platform floats at its reference draft.
//
// A user's `platform.mass` M (with its centre_of_mass and inertia, the whole vessel's including the
// rig) replaces the drilling variant's total: the platform body is M minus the same point mass,
//   m_platform = M + B_string / g - m_rig,
// and its weight must balance the buoyancy with `platform.pretension` (a constant vertical force
// F, or auto: F = (M - rho V) g, as in heavesim platform): |rho g V + F - M g| <= 1e-6 M g, else an
// input error at platform.mass. Without platform.mass the pretension is 0 (or auto, then 0).
#pragma once

#include <memory>
#include <optional>

#include "models/rig/params.hpp"
#include "models/vessel/vessel.hpp"
#include "solver/constrained_system.hpp"

namespace heavesim {

/// Mass properties of the platform body (see the file comment).
struct PlatformMassBudget {
  double displaced_volume = 0.0;   ///< V at the reference draft, m^3
  double buoyancy_mass = 0.0;      ///< rho V, kg
  double rig_mass = 0.0;           ///< all rig bodies, kg
  double string_buoyancy = 0.0;    ///< N
  double platform_mass = 0.0;      ///< the platform body, kg
  Vec3 platform_com = Vec3::Zero();            ///< body frame, m
  Mat3 platform_inertia = Mat3::Zero();        ///< about its centre of mass, kg m^2
};

/// Earth-frame motion of the platform reference point and of the crown block.
struct PlatformKinematics {
  Vec6 eta = Vec6::Zero();       ///< WAMIT displacement [x y z roll pitch yaw], m and rad
  Vec6 u = Vec6::Zero();         ///< WAMIT velocity, world axes, m/s and rad/s
  double crown_z = 0.0, crown_zd = 0.0;  ///< crown-block heave from its rest height, m, m/s
};

class RigPlatform {
 public:
  /// Builds the vessel of `spec` (bundled database, radiation fit, excitation of the regular
  /// wave a cos(2 pi t / T + phase), ramp (1 - cos) over ramp_time; no wave if amplitude is 0).
  /// `rig_mass`, `string_buoyancy` and `gravity` set the mass budget.
  RigPlatform(const HydroPlatformSpec& spec, double amplitude, double period, double phase, double ramp_time,
              double rig_mass, double string_buoyancy, double gravity);

  const HydroPlatformSpec& spec() const { return spec_; }
  const PlatformMassBudget& budget() const { return budget_; }
  const Vessel& vessel() const { return vessel_; }
  const HydroDatabase& database() const { return vessel_.database(); }
  const PlatformParams& params() const { return vessel_.body(); }   ///< the drilling variant (damping, station keeping)
  const PlatformHydrodynamics& hydrodynamics() const { return vessel_.hydrodynamics(); }
  int radiationStates() const { return vessel_.radiationStates(); }

  /// Adds the platform body (free joint from the earth, budget inertia plus A_inf) to an empty
  /// model; returns its index (1) and the placement of the derrick in it.
  int addBody(Model& m) const;
  SE3 derrickPlacement() const { return SE3(Mat3::Identity(), Vec3(0.0, 0.0, spec_.crown_height)); }
  /// The force element on body `body`, reading the radiation states through bind().
  std::shared_ptr<const AppliedForces> forceElement(int body) const { return vessel_.forceElement(body); }

  /// Points the force element at the states of the current evaluation / back at zeros.
  void bind(const double* x_rad, double* xdot_rad) { vessel_.bind(x_rad, xdot_rad); }
  void unbind() { vessel_.unbind(); }

  /// Platform reference point and crown block (at stroke s, rate sd, in the derrick frame) from
  /// the free-joint coordinates q_free (7) and v_free (6). No allocation.
  PlatformKinematics kinematics(const double* q_free, const double* v_free, double s, double sd) const;
  /// Earth-frame vertical acceleration of the reference point from q_free, v_free and vd_free.
  static double heaveAcceleration(const double* q_free, const double* v_free, const double* vd_free) {
    return Vessel::heaveAcceleration(q_free, v_free, vd_free);
  }

  /// The mass budget (file comment) on the vessel body `vessel` (the drilling variant, or the
  /// user's mass properties if `user_mass`) displacing `displaced_volume` (m^3), with the constant
  /// vertical force `vertical_force` (N, the pretension). Throws std::invalid_argument if the rig
  /// outweighs the variant's drilling equipment (or the user's mass), RigParameterError at
  /// platform.mass if a user's mass does not balance the buoyancy with the pretension.
  static PlatformMassBudget massBudget(const HydroDatabase& db, const PlatformParams& vessel, double displaced_volume,
                                       double rig_mass, double string_buoyancy, double gravity, bool user_mass = false,
                                       double vertical_force = 0.0);

  /// Rigid-body 6x6 mass matrix (WAMIT order, about the reference point) of the platform with
  /// the rig's bodies rigidly attached, from the model's bodies at the poses in `data`; a body on
  /// a prismatic joint from the earth (the hanging drill string) counts along its axis only, as
  /// if tied to the platform point at its centre of mass along that axis.
  static Mat6 attachedMassMatrix(const Model& m, const Data& data);

 private:
  HydroPlatformSpec spec_;
  Vessel vessel_;
  PlatformMassBudget budget_;
};

}  // namespace heavesim
