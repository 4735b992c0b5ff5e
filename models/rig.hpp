// The heave compensation rig of the technical note (heave_rig.md), built with the generic
// multibody kernel and loop closures.
//
// Frame: the root ("world") frame of the tree is the PLATFORM frame (derrick fixed to it), x
// horizontal in the plane of the mechanism, y out of plane (all revolute axes), z up. Its origin
// is the crown-block reference point at mid-stroke. The platform translates in heave with the
// prescribed z_p(t); the kernel sees it as pseudo-gravity (Data::base_acceleration = z_p'' e_z).
//
// Tree (bodies, joints) and closures:
//   derrick                fixed to the platform
//   ahc_tube               fixed to the derrick (vertical hydraulic cylinder)
//   ahc_rod                prismatic along z in the tube: q = s, the crown block's heave relative
//                          to the derrick from mid-stroke = the compensator STROKE (m)
//   crown_block            fixed to the AHC rod (the AHC guides the crown block vertically)
//   travelling_block, top_drive, drill_string   fixed below the crown block (rigid string, the
//                          rocker arms keep the drill-line length constant); absent with the
//                          elastic string (drill_string.model: elastic, see DrillStringModel)
//   cylinder_tube_{l,r}    revolute (y) to the derrick at (+-(c + d), -y_ref)
//   cylinder_rod_{l,r}     prismatic along the tube axis: q = extension x from mid-stroke (m)
//   rocker_lower_{l,r}     revolute (y) to the derrick at (+-a_x, a_z)
//   rocker_upper_{l,r}     revolute (y) to the lower link at the elbow
//   closures (revolute, y): rod end <-> crown-block pin (+-c, 0); upper link end <-> crown-block
//                          pin (+-b_x, b_z). In 3D each gives 5 rows of which 3 are redundant for
//                          the planar mechanism; the constraint machinery removes them.
// The mechanism has one degree of freedom (the stroke s).
//
// Forces (one AppliedForces element, RigForces): gas spring on the two rod coordinates (one
// shared circuit, V = V_G0 + A_C (x_l + x_r)), Stribeck seal friction on each rod coordinate,
// end stops on the stroke s, AHC force on s (its controller state z and actuator force F are
// integrator states), buoyancy of the drill string in the (earth-fixed) mud; with the elastic
// string (drill_string.model: elastic) instead the drill-line tension on the stroke coordinate.
//
// Two formulations share ONE evaluation of everything that is not multibody dynamics (RigExtras:
// platform input, AHC controller, force inputs, rates of the extra states e, layout RigExtraLayout):
//   RigOde  x = (q, v, e) for RK4 / CVODE, closures by Baumgarte stabilisation;
//   RigDae  y = (q, v, e, lambda, mu) for IDA: ConstrainedDae (stabilised index 2, g = 0 and
//           G v = 0 exactly) with the rig's RigExtras.
// e = (z_ahc, F_ahc[, radiation states of the hydrodynamic platform][, elastic string states
// u_0, v_0, ..., u_N, v_N]); RigExtraLayout gives the offsets.
//
// Hydrodynamic platform (RigParams::hydrodynamic.enabled, scenario platform.mode: hydrodynamic;
// models/rig_platform.hpp): the platform is body 1 with a free joint from the EARTH frame, the
// derrick is fixed to it at the crown-block reference height, there is no pseudo-gravity, and
// the radiation states follow the AHC states in e. The drill string's mass then sits at
// the hook (kStringTopDrop below the crown block) instead of at its own centre 800 m lower: the
// string hangs in the well, guided by the riser, and must not swing as a rigid 800 m pendulum
// when the platform pitches (in pure heave both give the same dynamics).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/drill_string.hpp"
#include "models/rig_platform.hpp"
#include "models/elastic_string.hpp"
#include "pneumatics/active_compensator.hpp"
#include "pneumatics/end_stop.hpp"
#include "pneumatics/gas_spring.hpp"
#include "pneumatics/seal_friction.hpp"
#include "solver/constrained_system.hpp"
#include "solver/integrator.hpp"

namespace heavesim {

/// Geometry of the compensator, platform frame, origin at the crown-block reference point at
/// mid-stroke. Defaults: the calibrated set (validation/README.md, "Calibration"); tagged (A)
/// in heave_rig.md terms: engineering assumptions.
struct RigGeometry {
  double cylinder_crown_pin_x = 1.0;   ///< c, |x| of the cylinder rod-end pins on the crown block, m (>= 0)
  double cylinder_offset = 1.3554861;    ///< d, horizontal offset of the derrick pin outward of the crown pin, m (>= 0) (calibrated)
  double cylinder_height = 12.0;       ///< y_ref, derrick pin below the crown pin at mid-stroke, m (> 0)
  double rocker_derrick_pin_x = 6.0;   ///< a_x, |x| of the rocker lower-link pivot on the derrick, m
  double rocker_derrick_pin_z = 0.0;   ///< a_z, z of that pivot, m
  double rocker_crown_pin_x = 1.5;     ///< b_x, |x| of the upper-link pin on the crown block, m
  double rocker_crown_pin_z = 0.0;     ///< b_z, z of that pin relative to the crown-block reference, m
  double rocker_lower_length = 4.0;    ///< l_1, m (> 0)
  double rocker_upper_length = 4.0;    ///< l_2, m (> 0)
};

/// Masses (kg). "Crown block and moving compensator parts 40 t" (heave_rig.md (A)) is split as
/// below (34 + 2 + 2 x 1.5 + 4 x 0.25 = 40 t); cylinder tubes (rotating with the cylinders) extra.
struct RigMasses {
  double crown_block = 34000.0;
  double ahc_rod = 2000.0;
  double cylinder_tube = 2000.0;   ///< each, slender, centre of mass at 1/4 of the mid-stroke pin distance
  double cylinder_rod = 1500.0;    ///< each, slender, centre of mass at 3/4 of the mid-stroke pin distance
  double rocker_link = 250.0;      ///< each of the four links, slender, centre of mass at mid-length
};

struct RigGas {
  double piston_area = 0.018638806;       ///< A_C of each of the two cylinders, m^2 (calibrated)
  double cylinder_gas_volume = 0.0;    ///< gas inside each cylinder at mid-stroke, m^3 (the note's V_G0 has none)
  std::vector<double> vessel_volumes{16.55};  ///< APV volumes at factor 1, m^3 (the note: 16.550 m^3 in total)
  double apv_factor = 1.0;             ///< the note's APV factor, -
  double polytropic_exponent = 1.4;    ///< n, -
  /// p_G0, Pa; <= 0: computed for static balance at mid-stroke (the default).
  double reference_pressure = 0.0;
};

/// Prescribed platform heave z_p(t) = rao A r(t) sin(2 pi t / T + phase), r a C2 quintic ramp
/// from 0 at t = 0 to 1 at t = ramp_duration.
struct PlatformMotion {
  bool waves = true;            ///< false: z_p = 0 (static balance)
  double amplitude = 4.0;       ///< wave amplitude, m
  double period = 10.0;         ///< s
  double heave_rao = 0.1491;    ///< platform heave / wave amplitude at the period, m/m
  double rao_period = 10.0;     ///< wave period the heave_rao was given for, s (the run warns at any other period)
  double phase = 0.0;           ///< rad
  double ramp_duration = 60.0;  ///< s (>= 0)
};

/// Smallest non-zero wave amplitude a run accepts, m.
constexpr double kMinWaveAmplitude = 1e-6;

struct PlatformState {
  double z = 0.0, zd = 0.0, zdd = 0.0;  ///< m, m/s, m/s^2
};
PlatformState platformHeave(const PlatformMotion& m, double t);

struct RigAhc {
  AhcParams params{false};             ///< enabled defaults to false (passive compensator)
  double bandwidth_hz = 0.5;           ///< PD tuning (withPdTuning on the moving mass), Hz; 0 = use the gains in params
  double damping_ratio = 0.7;          ///< for the tuning, -
};

/// Drill-string model of the rig (scenario drill_string.model).
///   Rigid: the string, travelling block and top drive are bodies fixed below the crown block
///     (the rig issue's model; buoyancy as a force on the string body).
///   Elastic: the string is the axial lumped-mass ElasticString (models/elastic_string.hpp) in
///     mud, hanging with the travelling block and top drive (its node 0) from the crown block
///     through the drill line. Its 2(N + 1) states (earth-frame displacements from static
///     equilibrium) follow the rig states in RigOde's state vector; the drill line's upper end
///     follows the crown block's EARTH-frame heave z_p + s - s(0); the line tension acts on the
///     crown block (down, along the stroke) instead of the rigid bodies.
enum class DrillStringModel { Rigid, Elastic };

struct RigParams {
  RigGeometry geometry;
  RigMasses masses;
  RigGas gas;
  bool friction_enabled = false;
  SealFrictionSpec friction;
  EndStopParams end_stops;             ///< on the stroke s (default +-3.81 m: 7.62 m stroke)
  RigAhc ahc;
  DrillStringParams drill_string;
  DrillStringModel string_model = DrillStringModel::Rigid;
  /// Elastic string (string_model Elastic): segments, E, drill line, drag, damping, bottom. Its
  /// `string` (sections, densities, block masses, gravity) and `top` (the drill line) are set from
  /// drill_string by the rig; the values here are ignored.
  ElasticStringParams elastic_string;
  PlatformMotion platform;
  HydroPlatformSpec hydrodynamic;      ///< enabled: the hydrodynamic platform replaces the prescribed heave
  double initial_stroke = 0.0;         ///< s(0), m (inside the end stops)
  double baumgarte_alpha = 2.0;        ///< 1/s
  double baumgarte_beta = 2.0;         ///< 1/s
};

/// Largest number of elastic string segments (drill_string.elastic.segments).
inline constexpr int kMaxStringSegments = 100000;

/// Problem in the rig parameters: `field` is the scenario key path relative to the rig
/// (e.g. "geometry.cylinder_height"), `message` is "expected ..., got ...".
class RigParameterError : public std::invalid_argument {
 public:
  RigParameterError(std::string field, std::string message)
      : std::invalid_argument(field + ": " + message), field(std::move(field)), message(std::move(message)) {}
  std::string field, message;
};

/// Checks values and the mechanism's assemblability over the whole stroke; throws RigParameterError.
void validate(const RigParams& p);

/// Hydrodynamic mode: loads the bundled database and checks the mass budget (no radiation fit,
/// cheap); throws RigParameterError at "platform.mode".
void validateHydrodynamicPlatform(const RigParams& p);

/// Indices of the rig's bodies and coordinates.
struct RigLayout {
  int platform = 0;                  ///< hydrodynamic mode: the platform body (free joint, v indices 0..5), else 0
  int crown = 0, string = 0, ahc_rod = 0;
  int tube[2]{}, rod[2]{}, lower[2]{}, upper[2]{};
  int v_stroke = 0, v_rod[2]{};      ///< velocity indices
  int q_stroke = 0, q_rod[2]{};      ///< configuration indices (= the velocity indices without the platform)
};

/// Layout of the rig's extra (non-mechanical) states e: offsets into e, which follows (q, v) in
/// RigOde's x and precedes the multipliers in the DAE's y (Rig::extraLayout(), set by the Rig
/// constructor). To add states (e.g. radiation states, elastic string states): give them an offset
/// here after the existing ones and grow `size` (in the Rig constructor if the count depends on
/// the parameters), then extend the three RigExtras functions (evaluate: their rates and the force
/// inputs they drive, via RigForceInputs; jacobianPattern: their couplings; componentName) and
/// Rig::initialState (their initial values; default 0).
struct RigExtraLayout {
  int ahc = 0;             ///< [ahc, ahc + kAhcStates): AHC integral state z (m s), actuator force F (N)
  int radiation = kAhcStates;  ///< [radiation, radiation + radiation_states): platform radiation states
  int radiation_states = 0;    ///< hydrodynamic mode: PlatformHydrodynamics::radiationStates(), else 0
  int string = kAhcStates;     ///< [string, string + string_states): elastic drill string (u_0, v_0, ..., u_N, v_N)
  int string_states = 0;       ///< elastic string: ElasticString::stateSize(), else 0
  int size = kAhcStates;   ///< number of extra states
};

class Rig;

/// The non-mechanical part of the rig's equations, shared by RigOde and the DAE form: platform
/// heave input (Data::base_acceleration), AHC controller, force inputs (RigForceInputs), rates of
/// the extra states. No allocation.
class RigExtras : public ExtraStates {
 public:
  explicit RigExtras(Rig& rig) : rig_(rig) {}
  int size() const override;
  void evaluate(double t, const ConstVecRef& q, const ConstVecRef& v, const double* e, double* e_rate) override;
  /// Hydrodynamic mode: releases the radiation-state binding of the platform's force element and
  /// evaluates the AHC rates with the platform's solved heave acceleration (the feed-forward).
  void finish(double t, const ConstVecRef& q, const ConstVecRef& v, const ConstVecRef& vdot, const double* e,
              double* e_rate) override;
  void jacobianPattern(int nq, int nv, int oq, int ov, int oe, std::vector<std::pair<int, int>>& p) const override;
  std::string componentName(int k) const override;

  /// Elastic string (no-op with the rigid string): the drill line's top point (the crown block,
  /// earth frame, from its initial position), the string's rates into e_rate and the drill-line
  /// tension as the crown-block load (RigForceInputs::string_load).
  TopPoint stringTop(const ConstVecRef& q, const ConstVecRef& v, double t) const;
  /// Couplings of the elastic string (offsets oq, ov, oe of q, v, e): its band, the top node on
  /// the stroke (hydrodynamic platform: also on the platform's q and v), the rig accelerations on
  /// the top node (line tension).
  void stringJacobianPattern(int nq, int nv, int oq, int ov, int oe, std::vector<std::pair<int, int>>& p) const;

 private:
  void stringPart(double t, const ConstVecRef& q, const ConstVecRef& v, const double* e, double* e_rate);
  /// Hydrodynamic mode: AHC measurements (earth-frame crown and platform heave) from the free joint.
  AhcInput hydroAhcInput(const ConstVecRef& q, const ConstVecRef& v) const;
  /// The AHC's friction estimate at the state's stroke rate (0 with the compensation off).
  double ahcFrictionEstimate(const ConstVecRef& v) const;
  Rig& rig_;
};

/// Output quantities at one state.
struct RigOutputs {
  PlatformState platform;               ///< heave of the platform (hydrodynamic: of its reference point), earth frame
  Vec6 platform_displacement = Vec6::Zero();  ///< hydrodynamic mode: WAMIT [x y z roll pitch yaw] of the reference point, m and rad
  double stroke = 0.0, stroke_rate = 0.0, stroke_acceleration = 0.0;  ///< m, m/s, m/s^2 (relative to the derrick)
  double crown_heave = 0.0, crown_heave_rate = 0.0;   ///< earth frame, m, m/s
  double extension[2]{};                ///< cylinder extensions, m
  double gas_volume = 0.0, gas_pressure = 0.0;        ///< m^3, Pa
  double cylinder_force = 0.0;          ///< axial gas force of each cylinder A_C p, N
  double friction_force = 0.0;          ///< sum of both cylinders' seal friction along their axes, N
  double end_stop_force = 0.0;          ///< along +s, N
  double ahc_force = 0.0;               ///< on the crown block, + up, N
  /// Rigid string: force in the hook carrying the drill string (weight in mud + inertia), N.
  /// Elastic string: the drill-line tension (string, travelling block and top drive), N.
  double hook_load = 0.0;
  double weight_on_bit = 0.0;           ///< elastic string on bottom: the bit-rock contact force, N (else 0)
  double constraint_residual = 0.0;     ///< max |g|, m or rad
  /// J (platform frame; potential incl. buoyancy). Hydrodynamic mode: earth frame, all bodies
  /// including the platform and its added inertia, no hydrostatic energy.
  double kinetic_energy = 0.0, potential_energy = 0.0, gas_energy = 0.0;
  /// Elastic string: kinetic and dynamic strain energy (segments, drill line, contact) relative to
  /// its static equilibrium, J; 0 with the rigid string. With the static hook load W acting on the
  /// crown block, E = kinetic + potential + gas + W (z_crown - z_crown(0)) + string energies is
  /// conserved when nothing dissipates.
  double string_kinetic_energy = 0.0, string_elastic_energy = 0.0;
};

class RigForces;
struct RigForceInputs;
/// The rig's elastic string (sections etc. from p.drill_string, drill-line top); p validated.
std::unique_ptr<ElasticString> makeElasticString(const RigParams& p);

/// The assembled rig: multibody system with closures, force element, derived constants.
class Rig {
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
  double frictionEstimate(double stroke_rate) const;
  bool hydrodynamic() const { return platform_ != nullptr; }
  const RigPlatform* platform() const { return platform_.get(); }  ///< null in prescribed mode
  /// The elastic string (nullptr with the rigid string).
  const ElasticString* elasticString() const { return string_.get(); }

  /// Assembled configuration at stroke s (m), the tangent dq/ds, all at rest.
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
  /// The shared non-mechanical part (extra states e, inputs); see RigExtras.
  RigExtras& extras() { return *extras_; }
  const RigExtraLayout& extraLayout() const { return extra_layout_; }

 private:
  friend class RigOde;
  friend class RigExtras;
  RigParams params_;
  RigLayout layout_;
  GasSpringParams gas_;
  SealFrictionParams friction_;
  AhcParams ahc_;
  DrillStringLoad load_;
  double moving_mass_ = 0.0, buoyancy_ = 0.0;
  double friction_tangent_[2]{};  ///< dl_i/ds of each cylinder at mid-stroke: the AHC's friction model
  std::shared_ptr<RigForceInputs> inputs_;
  std::shared_ptr<RigForces> forces_;
  std::unique_ptr<RigPlatform> platform_;
  std::unique_ptr<ConstrainedMultibody> sys_;
  RigExtraLayout extra_layout_;
  std::unique_ptr<RigExtras> extras_;
  RedundancyReport redundancy_;
  Vec3 string_com_ = Vec3::Zero();
  std::vector<int> held_;  ///< coordinates held in the assembly: the stroke (and the platform's six)
  Eigen::VectorXd q_ref_;
  std::unique_ptr<ElasticString> string_;  // elastic string part (nullptr: rigid)
  double computeForceAtRest(const Eigen::VectorXd& q, const Eigen::VectorXd& tangent);
  std::unique_ptr<RigPlatform> makePlatform() const;
};

/// Linearised passive response at mid-stroke (no friction, no AHC): effective mass m, forcing
/// mass m_f, stiffness k; crown-block / platform heave amplitude ratio at angular frequency w,
/// |k - (m - m_f) w^2| / |k - m w^2|, and efficiency 1 - ratio. An elastic string is taken in its
/// quasi-static limit (as the rigid string).
struct RigLinearResponse {
  double stiffness = 0.0, effective_mass = 0.0, forcing_mass = 0.0;  ///< N/m, kg, kg
  double natural_period = 0.0;  ///< s (infinite if k <= 0)
  double ratio = 0.0, efficiency = 0.0;
};
RigLinearResponse linearResponse(const RigParams& p, double wave_period);

/// Calibration of the unknown geometry against the note: finds the piston area and the
/// cylinder offset (the other parameters as in `base`) such that the linearised efficiency at
/// APV factor `factor_efficiency` and period `wave_period` is `efficiency`, and the mid-stroke
/// stiffness vanishes at APV factor `factor_neutral`. Newton iteration on the static analysis of
/// the mechanism (finite-difference Jacobian). Throws std::runtime_error if it does not converge.
struct RigCalibration {
  double piston_area = 0.0, cylinder_offset = 0.0;  ///< m^2, m
  int iterations = 0;
  double efficiency = 0.0, stiffness_neutral = 0.0;  ///< achieved (-, N/m)
};
RigCalibration calibrateGeometry(const RigParams& base, double efficiency = 0.967, double wave_period = 10.0,
                                 double factor_efficiency = 1.0, double factor_neutral = 1.8);

/// x = (q, v, e): the rig as an OdeSystem (CVODE / RK4), constraints by Baumgarte stabilisation.
class RigOde : public OdeSystem {
 public:
  explicit RigOde(Rig& rig);
  int size() const override { return nq_ + nv_ + ne_; }
  void rhs(double t, const double* x, double* xdot) override;
  std::string componentName(int k) const override;
  /// Structural pattern of df/dx: the rig block (q, v, AHC states) dense; with the elastic string
  /// also its band, the dependence of the rig accelerations on the top node (u_0, v_0) through the
  /// line tension and of the top node's acceleration on the stroke (q_s, v_s) through the drill
  /// line. Gives CVODE BDF + KLU with colored differences (no analytic Jacobian).
  JacobianPattern jacobianPattern() const override;
  /// Output quantities at (t, x) (evaluates the right-hand side once; not for the hot path).
  /// Also for the DAE form: x = the first nq + nv + ne entries of its y.
  RigOutputs outputs(double t, const Eigen::VectorXd& x);
  /// The same with x'(t) given (the integrator's interpolant derivative; the DAE's first nq + nv +
  /// ne entries of y'): no right-hand-side evaluation. `energies` false skips the energies.
  RigOutputs outputs(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, bool energies = true);
  int stringOffset() const { return nq_ + nv_ + rig_.extraLayout().string; }  ///< index of u_0 of the elastic string

 private:
  // hydrodynamic platform: the platform's heave acceleration from the solved accelerations
  double hydroHeaveAcceleration(const double* x, const double* xdot) const;

  Rig& rig_;
  int nq_, nv_, ne_;
  Eigen::VectorXd qdd_, lambda_, qdot_, xdot_;
};

/// The rig in the DAE form (IDA): y = (q, v, e, lambda, mu); see ConstrainedDae.
class RigDae : public ConstrainedDae {
 public:
  explicit RigDae(Rig& rig);
  using ConstrainedDae::initialValues;  // at any consistent (t, q, v, e)
  /// Consistent (y0, y0') at the rig's initial state (at rest, assembled): lambda from the
  /// constrained accelerations, mu = 0.
  void initialValues(Eigen::VectorXd& y, Eigen::VectorXd& yp);
  /// The ODE state x = (q, v, e) of y.
  Eigen::VectorXd odeState(const Eigen::VectorXd& y) const { return y.head(multiplierOffset()); }

 private:
  Rig& rig_;
};

}  // namespace heavesim
