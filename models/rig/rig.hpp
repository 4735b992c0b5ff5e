// The heave compensation rig of the technical note (heave_rig.md), built with the generic
// multibody kernel and loop closures: the assembled system (Rig). Its parts:
//   models/rig/params.hpp          parameters and their checks, the prescribed platform heave
//   models/rig/topology.hpp        the tree, the closures, the elastic string component
//   models/rig/forces.hpp          the force element (gas, friction, end stops, AHC force, buoyancy)
//   models/rig/core.hpp            the assembled data the parts share (RigCore, RigExtraLayout)
//   models/rig/extras.hpp          the extra states: AHC, radiation, elastic string (RigExtras)
//   models/rig/ode.hpp             x = (q, v, e) for RK4 / CVODE, closures by Baumgarte (RigOde)
//   models/rig/dae.hpp             y = (q, v, e, lambda, mu) for IDA (RigDae)
//   models/rig/statics.hpp         statics along the stroke, linear response, calibration
//   models/rig/vessel_coupling.hpp the rig on the floating platform (RigPlatform, mass budget)
//   models/rig/attached_rao.hpp    frequency-domain reference of the rig on the platform
//   models/rig/run.hpp             a run: integration, outputs, steady-state analysis
//
// Two formulations share ONE evaluation of everything that is not multibody dynamics (RigExtras):
//   RigOde  x = (q, v, e) for RK4 / CVODE, closures by Baumgarte stabilisation;
//   RigDae  y = (q, v, e, lambda, mu) for IDA: ConstrainedDae (stabilised index 2, g = 0 and
//           G v = 0 exactly) with the rig's RigExtras.
#pragma once

#include <Eigen/Core>

#include "models/rig/core.hpp"
#include "models/rig/params.hpp"
#include "models/rig/topology.hpp"
#include "models/rig/vessel_coupling.hpp"
#include "solver/constrained_system.hpp"

namespace heavesim {

/// Hydrodynamic mode: loads the bundled database and checks the mass budget (no radiation fit,
/// cheap); throws RigParameterError at "platform.mode".
void validateHydrodynamicPlatform(const RigParams& p);

/// The assembled rig: multibody system with closures, force element, derived constants.
class Rig : private RigCore {
 public:
  /// Validates, builds, assembles at the initial stroke, computes p_G0 (if not given) and the
  /// friction and AHC parameters. Throws RigParameterError for bad values.
  explicit Rig(const RigParams& params);
  ~Rig();

  const RigParams& params() const { return params_; }
  const RigLayout& layout() const { return layout_; }
  ConstrainedMultibody& system() { return *sys_; }
  const GasSpringParams& gas() const { return gas_; }
  const SealFrictionParams& friction() const { return friction_; }
  const AhcParams& ahc() const { return ahc_; }
  const DrillStringLoad& drillString() const { return load_; }
  double referencePressure() const { return gas_.reference_pressure; }
  /// Effective mass at mid-stroke, kg (elastic string: plus the string and blocks, for the AHC tuning).
  double movingMass() const { return moving_mass_; }
  double buoyancy() const { return buoyancy_; }         ///< N (upward on the drill string)
  const RedundancyReport& redundancy() const { return redundancy_; }
  /// The AHC's estimate of the seal friction along the stroke at stroke rate sdot (m/s), N (+ up):
  /// sum of t_i F(t_i sdot) over both cylinders, F the seal friction law, t_i = dl_i/ds at mid-stroke.
  using RigCore::frictionEstimate;
  bool hydrodynamic() const { return platform_ != nullptr; }
  const RigPlatform* platform() const { return platform_.get(); }  ///< null in prescribed mode
  /// The elastic string (nullptr with the rigid string).
  const ElasticString* elasticString() const { return string_.get(); }

  /// Assembled configuration at stroke s (m), the tangent dq/ds, all at rest (models/rig/statics.cpp).
  struct Statics {
    Eigen::VectorXd q, tangent;
    double force = 0.0;           ///< generalised force along s (N): gas + gravity + buoyancy (+ end stops)
    double effective_mass = 0.0;  ///< tangent^T M tangent, kg
    double gas_pressure = 0.0, gas_volume = 0.0;  ///< Pa, m^3
    double extension = 0.0;       ///< of each cylinder, m
    /// Mass the platform's heave acceleration drives along s: -dF/d(base acceleration), kg
    /// (sum of m_i dz_i/ds; equals effective_mass when everything moves with the crown block).
    double forcing_mass = 0.0;
  };
  Statics statics(double s);
  /// Effective vertical stiffness -dF/ds at stroke s, N/m (central difference, h in m).
  double stiffness(double s, double h = 1e-3);

  /// Initial state x0 = (q, v, e) at rest at the initial stroke (assembled, e = 0: the elastic
  /// string at its static equilibrium, zero displacements).
  Eigen::VectorXd initialState();
  /// The shared non-mechanical part (extra states e, inputs); see RigExtras (models/rig/extras.hpp).
  RigExtras& extras() { return *extras_; }
  const RigExtraLayout& extraLayout() const { return extra_layout_; }

 private:
  friend class RigOde;
  double computeForceAtRest(const Eigen::VectorXd& q, const Eigen::VectorXd& tangent);
  std::unique_ptr<RigPlatform> makePlatform() const;
};

}  // namespace heavesim
