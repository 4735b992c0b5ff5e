// The hydrodynamic platform of the rig (scenario `platform.mode: hydrodynamic`): the
// semi-submersible as a real body of the rig's multibody tree, two-way coupled.
//
// Tree: body 1 "platform" has a free joint from the earth frame; its body origin is the WAMIT
// reference point (still-water plane, on the hull axis; platform at rest: origin of the earth
// frame, axes parallel). The derrick (the root of the prescribed-mode tree) is fixed to it at
// (0, 0, crown_height): the crown-block reference point at mid-stroke, crown_height above the
// still-water plane. The hull carries a PlatformHydrodynamics element (hydro/platform.hpp):
// linear (default) or nonlinear hydrostatics, first-order excitation of the scenario's regular
// wave, state-space radiation (its states appended to the rig's state vector), the drilling
// variant's viscous damping and station keeping. A_inf is added inertia of the platform body.
// The rig's reaction on the platform comes from the tree dynamics (joint forces of the derrick,
// cylinders, AHC and the hanging load), the earth-fixed mud's buoyancy on the drill string is an
// external force.
//
// Mass budget (no static drift): the drilling variant of VolturnUS-S (volturnusDrillingPlatform:
// hull and ballast 1.7838e7 kg at z = -14.4 m plus 2.797e6 kg of drilling equipment at z = +25 m,
// total rho V) keeps its total; the rig's bodies and the drill string are part of that
// equipment, so the platform body is the drilling variant minus a point mass of
//   m_rig - B_string / g   at z = +25 m,
// m_rig the mass of all rig bodies (derrick, AHC, cylinders, rocker arms, crown block, travelling
// block, top drive, drill string) and B_string the mud's buoyancy on the string. Then
// (m_platform + m_rig) g - B_string = rho g V exactly: the platform floats at its reference draft.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hydro/platform.hpp"
#include "solver/constrained_system.hpp"

namespace heavesim {

/// Options of the hydrodynamic platform (scenario keys, docs/scenario.md).
struct HydroPlatformSpec {
  bool enabled = false;        ///< platform.mode: hydrodynamic
  double crown_height = 70.0;  ///< crown-block reference point above the still-water plane, m (> 0)
  double wave_heading = 0.0;   ///< direction of wave propagation from the x axis (mechanism plane), rad
  RadiationModel radiation = RadiationModel::StateSpace;  ///< StateSpace or None
  HydrostaticsModel hydrostatics = HydrostaticsModel::Linear;
};

/// The bundled VolturnUS-S database (.1): $HEAVESIM_SOURCE_DIR/hydro/data/volturnus_s/... if the
/// variable is set, else the source tree the program was built from.
std::string bundledHydroDatabase();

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

/// Radiation-state pointers of the current evaluation (set by the owner, like RigForceInputs);
/// default: zero states, derivatives into a scratch buffer.
struct PlatformHydroInputs {
  const double* x_rad = nullptr;
  double* xdot_rad = nullptr;
};

/// Earth-frame motion of the platform reference point and of the crown block.
struct PlatformKinematics {
  Vec6 eta = Vec6::Zero();       ///< WAMIT displacement [x y z roll pitch yaw], m and rad
  Vec6 u = Vec6::Zero();         ///< WAMIT velocity, world axes, m/s and rad/s
  double crown_z = 0.0, crown_zd = 0.0;  ///< crown-block heave from its rest height, m, m/s
};

class RigPlatform {
 public:
  /// Loads the bundled database, fits the radiation (state space), builds the excitation of the
  /// regular wave a cos(2 pi t / T + phase) (ramp (1 - cos) over ramp_time; no wave if
  /// amplitude is 0). `rig_mass`, `string_buoyancy` and `gravity` set the mass budget.
  RigPlatform(const HydroPlatformSpec& spec, double amplitude, double period, double phase, double ramp_time,
              double rig_mass, double string_buoyancy, double gravity);

  const HydroPlatformSpec& spec() const { return spec_; }
  const PlatformMassBudget& budget() const { return budget_; }
  const HydroDatabase& database() const { return db_; }
  const PlatformParams& params() const { return params_; }   ///< the drilling variant (damping, station keeping)
  const PlatformHydrodynamics& hydrodynamics() const { return *hydro_; }
  int radiationStates() const { return hydro_->radiationStates(); }

  /// Adds the platform body (free joint from the earth, budget inertia plus A_inf) to an empty
  /// model; returns its index (1) and the placement of the derrick in it.
  int addBody(Model& m) const;
  SE3 derrickPlacement() const { return SE3(Mat3::Identity(), Vec3(0.0, 0.0, spec_.crown_height)); }
  /// The force element on body `body`, reading the radiation states through inputs().
  std::shared_ptr<const AppliedForces> forceElement(int body) const;

  PlatformHydroInputs& inputs() { return *inputs_; }
  /// Points the force element at the states of the current evaluation / back at zeros.
  void bind(const double* x_rad, double* xdot_rad);
  void unbind();

  /// Platform reference point and crown block (at stroke s, rate sd, in the derrick frame) from
  /// the free-joint coordinates q_free (7) and v_free (6). No allocation.
  PlatformKinematics kinematics(const double* q_free, const double* v_free, double s, double sd) const;
  /// Earth-frame vertical acceleration of the reference point from q_free, v_free and vd_free.
  static double heaveAcceleration(const double* q_free, const double* v_free, const double* vd_free);

  /// The mass budget (file comment) on the drilling variant `drilling` displacing `displaced_volume`
  /// (m^3); throws std::invalid_argument if the rig outweighs the variant's drilling equipment.
  static PlatformMassBudget massBudget(const HydroDatabase& db, const PlatformParams& drilling, double displaced_volume,
                                       double rig_mass, double string_buoyancy, double gravity);

  /// Rigid-body 6x6 mass matrix (WAMIT order, about the reference point) of the platform with
  /// the rig's bodies rigidly attached, from the model's bodies at the poses in `data`.
  static Mat6 attachedMassMatrix(const Model& m, const Data& data);

 private:
  HydroPlatformSpec spec_;
  HydroDatabase db_;
  PlatformParams params_;
  PlatformMassBudget budget_;
  std::unique_ptr<PlatformHydrodynamics> hydro_;
  std::shared_ptr<PlatformHydroInputs> inputs_;
  std::vector<double> zeros_, scratch_;
};

class Rig;

/// Frequency-domain reference for the coupled rig (per unit wave amplitude, WAMIT order, m/m and
/// rad/m, solveRao): the hydrodynamic platform with all of the rig's bodies rigidly attached at
/// the initial state (rigid-body mass matrix of all bodies about the reference point), restoring
/// C_buoyancy + the gravity terms of the total mass + the string's earth-fixed mud buoyancy at
/// the hook + station keeping, the drilling variant's damping. `rig` must be hydrodynamic.
Vec6c attachedRigRao(Rig& rig, double omega, double heading);

}  // namespace heavesim
