// The rig model: topology, redundant rows, static balance and stiffness against the closed-form
// inclined-cylinder statics (pneumatics/inclined_cylinder), platform motion, parameter errors,
// and no allocation on the right-hand side.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "hydro/radiation.hpp"
#include "models/rig/ode.hpp"
#include "models/rig/rig.hpp"
#include "models/rig/run.hpp"
#include "models/vessel/volturnus.hpp"
#include "pneumatics/inclined_cylinder.hpp"
#include "solver/constraints.hpp"
#include "solver/sparse_jacobian.hpp"

#include "solver/tests/alloc_counter.hpp"
#include "models/rig/tests/rig_errors.hpp"

namespace {
long allocations() { return heavesim::testutil::allocationCount(); }
}  // namespace

using namespace heavesim;

namespace {

/// Everything but the crown block and the hanging load nearly massless: the mechanism reduces to
/// the two inclined cylinders of the closed form.
RigParams lightParts() {
  RigParams p;
  p.masses.ahc_rod = 1e-3;
  p.masses.cylinder_tube = 1e-3;
  p.masses.cylinder_rod = 1e-3;
  p.masses.rocker_link = 1e-3;
  return p;
}

double totalStaticLoad(const RigParams& p) {
  const DrillStringLoad l = drillStringLoad(p.drill_string);
  return l.static_load + (p.masses.crown_block + p.masses.ahc_rod) * p.drill_string.gravity;
}

}  // namespace

TEST(Rig, TopologyOneDegreeOfFreedomAndRedundantPlanarRowsRemoved) {
  Rig rig{RigParams{}};
  const Model& m = rig.system().model();
  EXPECT_EQ(m.nv, 9);  // stroke, 2 x (tube, rod), 2 x (lower, upper)
  EXPECT_EQ(rig.system().nc(), 8);
  EXPECT_EQ(m.nv - rig.system().nc(), 1);
  // 4 revolute closures x 5 rows, of which 3 each are redundant in the plane
  ASSERT_EQ(rig.redundancy().dropped.size(), 12u);
  for (const std::string& msg : rig.redundancy().messages) EXPECT_NE(msg.find("_crown"), std::string::npos) << msg;
}

TEST(Rig, StaticBalancePressureEqualsInclinedCylinderClosedForm) {
  const RigParams p = lightParts();
  Rig rig(p);
  GasSpringParams gas = rig.gas();
  const InclinedCylinderGeometry geo{p.geometry.cylinder_offset, p.geometry.cylinder_height};
  const double expected = inclinedStaticBalancePressure(totalStaticLoad(p), gas, geo);
  EXPECT_NEAR(rig.referencePressure() / expected, 1.0, 1e-7);
  // and the generalised force at mid-stroke vanishes
  EXPECT_NEAR(rig.statics(0.0).force, 0.0, 1e-6);
}

TEST(Rig, StiffnessAlongTheStrokeEqualsInclinedCylinderClosedForm) {
  const RigParams p = lightParts();
  Rig rig(p);
  const InclinedCylinderGeometry geo{p.geometry.cylinder_offset, p.geometry.cylinder_height};
  const double W = totalStaticLoad(p);
  // the gas term alone is n W A_tot cos / V ~ 5 kN/m: compare on that scale
  const double scale = gasSpringStiffness(rig.gas(), 0.0);
  for (double s : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.5}) {
    const InclinedCylinderState cf = inclinedCylinder(rig.gas(), geo, s);
    const Rig::Statics st = rig.statics(s);
    EXPECT_NEAR(st.force, cf.vertical_force - W, 1e-6 * W) << "s = " << s;
    EXPECT_NEAR(rig.stiffness(s), cf.vertical_stiffness, 2e-4 * scale) << "s = " << s;
    EXPECT_NEAR(st.extension, cf.extension, 1e-9) << "s = " << s;
    EXPECT_NEAR(st.gas_pressure / cf.pressure, 1.0, 1e-10) << "s = " << s;
  }
}

TEST(Rig, PlatformHeaveRampIsSmoothAndConsistent) {
  PlatformMotion m;
  m.phase = 0.7;
  EXPECT_EQ(platformHeave(m, 0.0).z, 0.0);
  EXPECT_EQ(platformHeave(m, 0.0).zd, 0.0);
  EXPECT_EQ(platformHeave(m, 0.0).zdd, 0.0);
  const double h = 1e-5;
  for (double t : {3.0, 30.0, 59.9, 60.1, 200.0}) {
    const PlatformState a = platformHeave(m, t - h), b = platformHeave(m, t + h), c = platformHeave(m, t);
    EXPECT_NEAR((b.z - a.z) / (2 * h), c.zd, 1e-7) << t;
    EXPECT_NEAR((b.zd - a.zd) / (2 * h), c.zdd, 1e-7) << t;
  }
  const PlatformState s = platformHeave(m, 100.0);
  EXPECT_NEAR(s.z, 0.1491 * 4.0 * std::sin(2 * M_PI * 10.0 + 0.7), 1e-12);
  m.waves = false;
  EXPECT_EQ(platformHeave(m, 100.0).z, 0.0);
}

TEST(Rig, RightHandSideDoesNotAllocate) {
  for (const DrillStringModel model : {DrillStringModel::Rigid, DrillStringModel::Elastic}) {
    RigParams p;
    p.friction_enabled = true;
    p.ahc.params.enabled = true;
    p.ahc.params.friction_compensation = 1.0;
    p.string_model = model;  // elastic: 200 segments, 402 string states after the rig's
    Rig rig(p);
    RigOde ode(rig);
    Eigen::VectorXd x = rig.initialState(), xd(x.size());
    const int ahc_force = ode.stringOffset() - 1;
    x[ahc_force] = 1e4;
    if (model == DrillStringModel::Elastic) x[ode.stringOffset()] = 1e-3, x[ode.stringOffset() + 1] = 1e-2;
    ode.rhs(0.0, x.data(), xd.data());  // warm-up
    const long before = allocations();
    for (int k = 0; k < 100; ++k) ode.rhs(70.0 + 0.01 * k, x.data(), xd.data());
    EXPECT_EQ(allocations() - before, 0);
    EXPECT_TRUE(xd.allFinite());
  }
}

TEST(Rig, ParameterErrorsNameTheField) {
  const auto expectError = testutil::expectRigError;
  RigParams p;
  p.masses.crown_block = -1.0;
  expectError(p, "masses.crown_block", "expected a mass > 0 kg, got -1");
  p = RigParams{};
  p.gas.piston_area = 0.0;
  expectError(p, "dsc.piston_area", "expected an area > 0 m^2, got 0");
  p = RigParams{};
  p.gas.vessel_volumes = {16.0, -1.0};
  expectError(p, "dsc.vessel_volumes", "expected volumes > 0 m^3, got -1");
  p = RigParams{};
  p.initial_stroke = 4.0;
  expectError(p, "dsc.initial_stroke", "expected a stroke inside the end stops [-3.81, 3.81] m, got 4");
  p = RigParams{};
  p.geometry.rocker_lower_length = 1.0;
  expectError(p, "geometry.rocker_lower_length", "expected rocker links that reach the crown-block pin");
  p = RigParams{};
  p.geometry.cylinder_height = 3.0;
  expectError(p, "geometry.cylinder_height", "expected the derrick pin below the crown-block pin");
  p = RigParams{};
  p.gas.polytropic_exponent = 1.6;
  expectError(p, "dsc.polytropic_exponent", "expected an exponent in [1, 1.4], got 1.6");
  p = RigParams{};
  p.drill_string.mud_density = 8000.0;
  expectError(p, "drill_string.mud_density", "expected a density below the steel density 7850 kg/m^3, got 8000");
}

// --- hydrodynamic platform (models/rig_platform.hpp) ----------------------------------------

namespace {
RigParams hydroParams(RadiationModel radiation) {
  RigParams p;
  p.hydrodynamic.enabled = true;
  p.hydrodynamic.radiation = radiation;
  return p;
}
}  // namespace

TEST(RigHydro, RightHandSideDoesNotAllocate) {
  RigParams p = hydroParams(RadiationModel::StateSpace);
  p.friction_enabled = true;
  p.ahc.params.enabled = true;
  p.ahc.params.feedforward_acceleration_gain = 1e4;
  p.ahc.params.friction_compensation = 1.0;
  Rig rig(p);
  RigOde ode(rig);
  ASSERT_GT(rig.platform()->radiationStates(), 0);
  Eigen::VectorXd x = rig.initialState(), xd(x.size());
  ASSERT_EQ(x.size(), ode.size());
  for (int k = ode.size() - rig.platform()->radiationStates(); k < ode.size(); ++k) x[k] = 1e-3 * (k % 7);
  x[2] = 0.3;                                  // platform heave
  x[rig.system().model().nq + 4] = 0.01;       // pitch rate
  ode.rhs(0.0, x.data(), xd.data());  // warm-up
  const long before = allocations();
  for (int k = 0; k < 100; ++k) ode.rhs(70.0 + 0.01 * k, x.data(), xd.data());
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(xd.allFinite());
  // the radiation states move (the force element wrote their rates into xdot)
  EXPECT_GT(xd.tail(rig.platform()->radiationStates()).norm(), 0.0);
  // nor does the structured Jacobian (its differences, scaled columns and constants)
  ASSERT_TRUE(ode.hasStructuredJacobian());
  const CscPattern p_csc = compressPattern(ode.size(), ode.jacobianPattern());
  Eigen::VectorXd inc = Eigen::VectorXd::Constant(ode.size(), 1.5e-8), J(p_csc.nnz());
  ode.structuredJacobian(70.0, x.data(), xd.data(), inc.data(), J.data());  // warm-up
  const long before_jac = allocations();
  for (int k = 0; k < 3; ++k) ode.structuredJacobian(70.0 + 0.01 * k, x.data(), xd.data(), inc.data(), J.data());
  EXPECT_EQ(allocations() - before_jac, 0);
  EXPECT_TRUE(J.allFinite());
}

namespace {
/// A state of the rig on the floating platform away from rest: platform heaved, heeled and moving,
/// every velocity, the AHC states and the radiation states (their periodic steady state for a
/// platform velocity of ~0.3 m/s and ~0.02 rad/s at 10 s) pseudo-random.
Eigen::VectorXd movingHydroState(Rig& rig, unsigned seed) {
  const Model& m = rig.system().model();
  const RigExtraLayout& X = rig.extraLayout();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = rig.initialState();
  x[2] = 0.3 * u(rng);  // platform heave, m
  const Quat quat = Quat(axisAngle(Vec3(u(rng), u(rng), u(rng)).normalized(), 0.03 * u(rng)));
  x[3] = quat.w(), x[4] = quat.x(), x[5] = quat.y(), x[6] = quat.z();
  for (int k = 0; k < m.nv; ++k) x[m.nq + k] = 0.05 * u(rng);
  x[m.nq + m.nv + X.ahc] = 0.01 * u(rng);        // m s
  x[m.nq + m.nv + X.ahc + 1] = 2e4 * u(rng);     // N
  Vec6c u_hat;
  for (int d = 0; d < 6; ++d) u_hat(d) = std::complex<double>(u(rng), u(rng)) * (d < 3 ? 0.3 : 0.02);
  radiationSteadyState(rig.platform()->hydrodynamics().stateSpace(), 2.0 * 3.14159265358979 / 10.0, u_hat, 1.3,
                       x.data() + m.nq + m.nv + X.radiation);
  return x;
}
}  // namespace

// The structured Jacobian (RigOde::structuredJacobian: A_r analytically, the radiation columns as
// scaled copies of one column per force DOF, the rest by forward differences) against the full
// forward-difference Jacobian (every column perturbed on its own, the same increments) at a moving
// state. The differenced columns are the same evaluations, so equal to the last bit; a scaled or
// analytic radiation column differs from its own difference quotient by that quotient's rounding,
// ~ eps |f_i| / inc_j, bounded here column by column (plus 1e-7 of the column's largest entry).
TEST(RigHydro, StructuredJacobianEqualsTheFullDifferenceQuotient) {
  Rig rig(hydroParams(RadiationModel::StateSpace));
  RigOde ode(rig);
  ASSERT_TRUE(ode.hasStructuredJacobian());
  const int n = ode.size(), nr = rig.platform()->radiationStates();
  const Eigen::VectorXd x = movingHydroState(rig, 7);
  Eigen::VectorXd f(n), inc(n);
  ode.rhs(4.0, x.data(), f.data());
  for (int k = 0; k < n; ++k) inc[k] = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x[k]));
  ColoredDifferences full(compressPattern(n, ode.jacobianPattern()));
  const CscPattern& p = full.pattern();
  EXPECT_EQ(full.groups(), n);  // the v rows are dense: no two columns share a group
  Eigen::VectorXd Jf(p.nnz()), Js(p.nnz());
  full.evaluate(ode, 4.0, x.data(), f.data(), inc.data(), Jf.data());
  const int spent = ode.structuredJacobian(4.0, x.data(), f.data(), inc.data(), Js.data());
  EXPECT_EQ(spent, n - nr + 6);  // q, v, AHC and one radiation state per force DOF
  const double fmax = f.cwiseAbs().maxCoeff();
  double worst = 0.0, worst_relative = 0.0;
  for (int j = 0; j < n; ++j) {
    double scale = 0.0, err = 0.0;
    for (int k = p.colptr[j]; k < p.colptr[j + 1]; ++k)
      scale = std::max(scale, std::abs(Jf[k])), err = std::max(err, std::abs(Js[k] - Jf[k]));
    if (j < n - nr) {
      EXPECT_EQ(err, 0.0) << ode.componentName(j);
    } else {
      const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * fmax / inc[j];
      EXPECT_LE(err, rounding + 1e-7 * scale) << ode.componentName(j) << " scale " << scale;
      worst = std::max(worst, err / (rounding + 1e-7 * scale));
      if (scale > 0.0) worst_relative = std::max(worst_relative, err / scale);
    }
  }
  std::printf("structured vs full difference quotient: worst error / bound %.3g, worst error / column max %.3g\n",
              worst, worst_relative);
}

// CVODE BDF on the hydrodynamic platform with the calibrated (three-value) geometry. CVODE's own
// difference-quotient Jacobian perturbed components at rest by ~1e-12 and less, differencing the
// rounding of the KKT solve (condition ~1e14): BDF's Newton iteration drifted off the loop closures
// (0.13 m at 1.28 s) and failed at t = 1.28 s. With the rig's typical magnitudes the increments
// are sqrt(eps) x 1: the closures must hold to the tolerance scale (rtol x 1 m) and the stroke
// must match CVODE Adams (fixed-point iteration, no Jacobian) to the tolerance.
TEST(RigHydro, HydrodynamicBdfKeepsTheClosures) {
  RigParams p = hydroParams(RadiationModel::StateSpace);
  p.platform.ramp_duration = 5.0;  // waves in within the run
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-9;
  o.linear_solver = LinearSolver::Auto;  // the run's default: the structured Jacobian with KLU
  std::vector<double> bdf, bdf_full, adams;
  Rig rig(p);
  const RigRunSummary rb = runRig(rig, o, 10.0, 0.05, 0.0, [&](double, const RigOutputs& out) { bdf.push_back(out.stroke); });
  // the same with the full forward-difference Jacobian (every column on its own) and dense LU:
  // the structured Jacobian changes the results by far less than the integration error
  IntegratorOptions full = o;
  full.linear_solver = LinearSolver::Dense;
  full.jacobian = JacobianSource::ColoredDifferences;
  Rig rig_full(p);
  const RigRunSummary rf =
      runRig(rig_full, full, 10.0, 0.05, 0.0, [&](double, const RigOutputs& out) { bdf_full.push_back(out.stroke); });
  ASSERT_TRUE(rf.error.empty()) << rf.error;
  const int n = RigOde(rig).size(), nr = rig.platform()->radiationStates();
  EXPECT_EQ(rb.stats.jacobian_groups, n - nr + 6);
  EXPECT_EQ(rf.stats.jacobian_groups, n);
  o.method = Method::CvodeAdams;
  Rig rig2(p);
  const RigRunSummary ra = runRig(rig2, o, 10.0, 0.05, 0.0, [&](double, const RigOutputs& out) { adams.push_back(out.stroke); });
  ASSERT_TRUE(rb.error.empty()) << rb.error;
  ASSERT_TRUE(ra.error.empty()) << ra.error;
  EXPECT_LT(rb.max_constraint_residual, 1e-8);  // m
  ASSERT_EQ(bdf.size(), adams.size());
  double diff = 0.0, amplitude = 0.0;
  for (size_t k = 0; k < bdf.size(); ++k) diff = std::max(diff, std::abs(bdf[k] - adams[k])), amplitude = std::max(amplitude, std::abs(adams[k]));
  EXPECT_GT(amplitude, 1e-3);            // m: the waves moved the stroke
  EXPECT_LT(diff, 1e-4 * amplitude);     // integration error only
  ASSERT_EQ(bdf_full.size(), bdf.size());
  double diff_full = 0.0;
  for (size_t k = 0; k < bdf.size(); ++k) diff_full = std::max(diff_full, std::abs(bdf[k] - bdf_full[k]));
  EXPECT_LT(diff_full, 100.0 * o.rtol * amplitude);  // 1e-6 of the amplitude: 100 x below the Adams bound
  std::printf("stroke: structured + KLU vs full differences + dense %.3g m, vs Adams %.3g m (amplitude %.3g m)\n",
              diff_full, diff, amplitude);
}

TEST(RigHydro, MassBudgetFloatsTheRigAtItsDraft) {
  RigParams p = hydroParams(RadiationModel::None);
  p.platform.waves = false;
  Rig rig(p);
  const PlatformMassBudget& b = rig.platform()->budget();
  const double g = p.drill_string.gravity, rho = rig.platform()->database().rho;
  // rig bodies (derrick 1 t, AHC tube 1 t, AHC rod, crown block, 2 cylinders, 4 links, travelling
  // block, top drive) and the string
  const double rig_mass = 2000.0 + p.masses.ahc_rod + p.masses.crown_block + 2 * (p.masses.cylinder_tube + p.masses.cylinder_rod) +
                          4 * p.masses.rocker_link + p.drill_string.travelling_block_mass +
                          p.drill_string.top_drive_mass + rig.drillString().string_mass;
  EXPECT_NEAR(b.rig_mass, rig_mass, 1e-6);
  EXPECT_NEAR((b.platform_mass + b.rig_mass) * g - rig.buoyancy(), rho * g * b.displaced_volume, 1e-6 * rho * g * b.displaced_volume);
  // at rest every acceleration vanishes: platform, mechanism, radiation
  RigOde ode(rig);
  const Eigen::VectorXd x = rig.initialState();
  Eigen::VectorXd xd(x.size());
  ode.rhs(0.0, x.data(), xd.data());
  EXPECT_LT(xd.cwiseAbs().maxCoeff(), 1e-9) << xd.transpose();
  // and the static force along the stroke is that of the prescribed-mode rig (same p_G0)
  RigParams pp = p;
  pp.hydrodynamic.enabled = false;
  Rig prescribed(pp);
  EXPECT_NEAR(rig.referencePressure(), prescribed.referencePressure(), 1e-9 * prescribed.referencePressure());
}

TEST(RigHydro, PlatformAndCrownKinematicsAgreeWithTheKernel) {
  RigParams p = hydroParams(RadiationModel::None);
  Rig rig(p);
  RigOde ode(rig);
  const Model& m = rig.system().model();
  const RigLayout& L = rig.layout();
  Eigen::VectorXd x = rig.initialState();
  // platform displaced, pitched and rolled, moving; stroke and stroke rate non-zero
  x.segment<3>(0) = Vec3(0.4, -0.2, 0.7);
  const Quat qr(axisAngle(Vec3(0.3, 1.0, 0.1).normalized(), 0.05));
  x[3] = qr.w(), x[4] = qr.x(), x[5] = qr.y(), x[6] = qr.z();
  x.segment<6>(m.nq) << 0.01, -0.02, 0.005, 0.3, -0.1, 0.4;
  const RigOutputs o = ode.outputs(10.0, x);
  Eigen::VectorXd xd(x.size());
  ode.rhs(10.0, x.data(), xd.data());
  Data& d = rig.system().data();
  forwardKinematics(m, d, x.head(m.nq), x.segment(m.nq, m.nv), xd.segment(m.nq, m.nv));
  const double H = p.hydrodynamic.crown_height;
  EXPECT_NEAR(o.crown_heave, pointPosition(d, L.crown, Vec3::Zero()).z() - H, 1e-12);
  EXPECT_NEAR(o.crown_heave_rate, pointVelocity(d, L.crown, Vec3::Zero()).z(), 1e-12);
  EXPECT_NEAR(o.platform.z, 0.7, 1e-15);
  EXPECT_NEAR(o.platform.zd, pointVelocity(d, L.platform, Vec3::Zero()).z(), 1e-12);
  EXPECT_NEAR(o.platform.zdd, pointAcceleration(d, L.platform, Vec3::Zero()).z(), 1e-9);
  EXPECT_NEAR(o.platform_displacement(4), std::asin(-qr.toRotationMatrix()(2, 0)), 1e-12);
}

// The rigid drill string on the hydrodynamic platform hangs in the well and moves along the earth
// vertical with the hook (topology.hpp: its own body on an earth-z prismatic joint, tied to the hook
// by one in-plane row). Independent formulation: the string eliminated by hand, as a point mass at
// the hook that acts along the earth vertical only (Lagrange: M' = M + m J_z^T J_z,
// f' = f - m J_z^T (a_bias,z + g) + J_z^T B, J_z the hook's vertical velocity row), the mechanism's
// closures kept; on a pitching, surging platform with the stroke moving, both give the same
// accelerations, the string's vertical acceleration is the hook's and its pull m (g + z_hook'') - B
// is the hook load. The rigid point mass at the hook (all three directions, as before) differs.
TEST(RigHydro, HangingStringMovesAlongTheEarthVerticalWithTheHook) {
  RigParams p = hydroParams(RadiationModel::None);
  p.platform.waves = false;
  Rig rig(p);
  RigOde ode(rig);
  ConstrainedMultibody& sys = rig.system();
  const Model& m = sys.model();
  const RigLayout& L = rig.layout();
  ASSERT_GE(L.string, 0);
  ASSERT_EQ(m.parent[L.string], 0);
  ASSERT_EQ(m.joint[L.string].type, JointType::Prismatic);
  const int is = m.idx_v[L.string], vp = m.idx_v[L.platform];
  Eigen::VectorXd x = rig.initialState();
  const Quat qr(axisAngle(Vec3::UnitY(), 0.05));  // pitched 0.05 rad, surged, off mid-stroke
  x[0] = 0.8;
  x[3] = qr.w(), x[4] = qr.x(), x[5] = qr.y(), x[6] = qr.z();
  x[L.q_stroke] = 0.5;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv);
  v[vp + 4] = 0.3;   // pitch rate, rad/s (body frame)
  v[vp + 0] = 0.2;   // surge velocity, m/s
  v[L.v_stroke] = 0.4;
  AssemblyOptions opt;
  opt.held = {L.v_stroke};
  for (int k = 0; k < 6; ++k) opt.held.push_back(vp + k);
  const AssemblyResult a = sys.assemble(x.head(m.nq), v, opt);
  x.head(m.nq) = a.q;
  x.segment(m.nq, m.nv) = a.v;
  Eigen::VectorXd xd(x.size());
  ode.rhs(1.0, x.data(), xd.data());  // the force inputs (no AHC, no friction)
  const Eigen::VectorXd q = a.q, vv = a.v;
  Eigen::VectorXd qdd(m.nv), lambda(sys.nc());
  sys.accelerations(1.0, q, vv, 0.0, 0.0, qdd, lambda);
  const Eigen::MatrixXd M = sys.massMatrix(), G = sys.G();
  const Eigen::VectorXd f = sys.forces(), bias = sys.gdotv();
  // the hook: kinematics at the solved accelerations, and its vertical Jacobian row and bias
  Data& d = sys.data();
  const Vec3 hook_local(0.0, 0.0, -kStringTopDrop);
  forwardKinematics(m, d, q, vv, qdd);
  const double zdd_hook = pointAcceleration(d, L.crown, hook_local).z();
  EXPECT_NEAR(qdd[is], zdd_hook, 1e-9 * (1.0 + std::abs(zdd_hook)));
  EXPECT_GT(std::abs(zdd_hook), 0.1);  // the pitch's centripetal and angular accelerations, m/s^2
  const double g = p.drill_string.gravity, ms = rig.drillString().string_mass, B = rig.buoyancy();
  const RigOutputs o = ode.outputs(1.0, x);
  EXPECT_NEAR(o.hook_load, ms * (g + zdd_hook) - B, 1e-9 * o.hook_load);
  forwardKinematics(m, d, q, vv, Eigen::VectorXd::Zero(m.nv));
  const Vec3 hook_world = pointPosition(d, L.crown, hook_local);
  const Vec3 a_bias = pointAcceleration(d, L.crown, hook_local);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, m.nv);
  pointJacobian(m, d, L.crown, hook_world, J);
  // reduced system: every coordinate but the string's, every active row but the string's
  std::vector<int> cols, rows;
  for (int k = 0; k < m.nv; ++k)
    if (k != is) cols.push_back(k);
  for (int r = 0; r < sys.nc(); ++r)
    if (sys.rowName(r).find("drill_string_hook") == std::string::npos) rows.push_back(r);
  ASSERT_EQ(static_cast<int>(rows.size()), sys.nc() - 1);
  const int n = static_cast<int>(cols.size()), nc = static_cast<int>(rows.size());
  auto reduced = [&](const Eigen::MatrixXd& Mh, const Eigen::VectorXd& fh) {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + nc, n + nc);
    Eigen::VectorXd rhs(n + nc);
    K.topLeftCorner(n, n) = Mh;
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < n; ++j) K(n + i, j) = K(j, n + i) = G(rows[i], cols[j]);
    rhs.head(n) = fh;
    for (int i = 0; i < nc; ++i) rhs[n + i] = -bias[rows[i]];
    return Eigen::VectorXd(K.partialPivLu().solve(rhs).head(n));
  };
  Eigen::MatrixXd Mr(n, n);
  Eigen::VectorXd fr(n);
  Eigen::MatrixXd Jr(3, n);
  for (int i = 0; i < n; ++i) {
    fr[i] = f[cols[i]];
    for (int j = 0; j < n; ++j) Mr(i, j) = M(cols[i], cols[j]);
    Jr.col(i) = J.block<3, 1>(3, cols[i]);
  }
  EXPECT_LT(M.row(is).cwiseAbs().sum() - M(is, is), 1e-9 * M(is, is));  // the string: its own subtree
  const Eigen::RowVectorXd Jz = Jr.row(2);
  const Eigen::VectorXd vertical =
      reduced(Mr + ms * Jz.transpose() * Jz, fr - Jz.transpose() * (ms * (a_bias.z() + g) - B));
  for (int i = 0; i < n; ++i) EXPECT_NEAR(qdd[cols[i]], vertical[i], 1e-7 * (1.0 + std::abs(vertical[i]))) << i;
  // the string's mass rigidly at the hook (all three directions) moves the platform and stroke differently
  const Eigen::VectorXd rigid = reduced(Mr + ms * Jr.transpose() * Jr,
                                        fr - Jr.transpose() * (ms * (a_bias + Vec3(0.0, 0.0, g)) - Vec3(0.0, 0.0, B)));
  const int istroke = static_cast<int>(std::find(cols.begin(), cols.end(), L.v_stroke) - cols.begin());
  std::printf("[ stroke acceleration: vertical string %.6g m/s^2 (reduced %.6g), string rigidly at the hook %.6g ]\n",
              qdd[L.v_stroke], vertical[istroke], rigid[istroke]);
  EXPECT_GT(std::abs(rigid[istroke] - vertical[istroke]), 1e-4 * (1.0 + std::abs(vertical[istroke])));  // 1e3 x the agreement
}

TEST(RigHydro, ErrorsNameTheField) {
  // a rig heavier than the drilling variant's 2.797e6 kg of equipment cannot float at the draft
  RigParams p = hydroParams(RadiationModel::None);
  p.drill_string.top_drive_mass = 3e6;
  try {
    validateHydrodynamicPlatform(p);
    ADD_FAILURE() << "no error";
  } catch (const RigParameterError& e) {
    EXPECT_EQ(e.field, "platform.mode");
    EXPECT_NE(e.message.find("expected rig bodies lighter than the platform's drilling equipment"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Rig{p}, RigParameterError);
  // the bundled database missing
  const char* old = std::getenv("HEAVESIM_SOURCE_DIR");
  const std::string keep = old ? old : "";
  setenv("HEAVESIM_SOURCE_DIR", "/nonexistent", 1);
  try {
    validateHydrodynamicPlatform(hydroParams(RadiationModel::None));
    ADD_FAILURE() << "no error";
  } catch (const RigParameterError& e) {
    EXPECT_EQ(e.field, "platform.mode");
    EXPECT_NE(e.message.find("expected a usable hydrodynamic platform, got: "), std::string::npos) << e.what();
    EXPECT_NE(e.message.find("/nonexistent/hydro/data/volturnus_s/"), std::string::npos) << e.what();
  }
  if (old) setenv("HEAVESIM_SOURCE_DIR", keep.c_str(), 1); else unsetenv("HEAVESIM_SOURCE_DIR");
  // crown height too low for the top drive to clear the water
  p = hydroParams(RadiationModel::None);
  p.hydrodynamic.crown_height = 20.0;
  EXPECT_THROW(validate(p), RigParameterError);
}

// Two-way coupling: the AHC force is internal (crown block up, derrick and platform down), so at
// rest in calm water the vertical momentum of all bodies, added mass included, does not change:
// sum m_i a_z(com_i) + (A_inf a_ref)_heave = 0, while the crown block alone accelerates.
TEST(RigHydro, InternalAhcForceConservesVerticalMomentum) {
  RigParams p = hydroParams(RadiationModel::None);
  p.platform.waves = false;
  p.ahc.params.enabled = true;
  Rig rig(p);
  RigOde ode(rig);
  const Model& m = rig.system().model();
  Eigen::VectorXd x = rig.initialState(), xd(x.size());
  x[m.nq + m.nv + 1] = 1e5;  // actuator force state, N
  ode.rhs(0.0, x.data(), xd.data());
  Data& d = rig.system().data();
  forwardKinematics(m, d, x.head(m.nq), x.segment(m.nq, m.nv), xd.segment(m.nq, m.nv));
  double rate = 0.0;
  for (int i = 1; i < m.nbodies(); ++i) rate += m.mass[i] * pointAcceleration(d, i, m.com[i]).z();
  Vec6 a_ref;  // WAMIT order: linear then angular (platform at rest, axes = world axes)
  a_ref << xd.segment<3>(m.nq + 3), xd.segment<3>(m.nq);
  const Mat6 A = 0.5 * (rig.platform()->database().A_inf + rig.platform()->database().A_inf.transpose());
  rate += (A * a_ref)(2);
  EXPECT_NEAR(rate, 0.0, 1e-6 * 1e5);
  // the crown block goes up, the platform down
  EXPECT_GT(xd[m.nq + rig.layout().v_stroke], 0.0);
  EXPECT_LT(xd[m.nq + 5], 0.0);
}

// A user's platform.mass (issue 12): the platform body is that mass less the rig and the string
// buoyancy; with pretension auto it floats at rest; without a pretension that balances it, an error
// at platform.mass.
TEST(RigHydro, UsersPlatformMassAppliesWithItsPretension) {
  RigParams p = hydroParams(RadiationModel::None);
  p.platform.waves = false;
  p.hydrodynamic.mass = 2.2e7;
  p.hydrodynamic.centre_of_mass = Vec3(0.0, 0.0, -5.0);
  p.hydrodynamic.pretension_auto = true;
  Rig rig(p);
  const PlatformMassBudget& b = rig.platform()->budget();
  const double g = p.drill_string.gravity;
  EXPECT_NEAR(b.platform_mass + b.rig_mass - rig.buoyancy() / g, 2.2e7, 1e-9 * 2.2e7);
  const double removed = 2.2e7 - b.platform_mass;
  EXPECT_NEAR(b.platform_com.z(), (2.2e7 * -5.0 - removed * kVolturnusEquipmentHeight) / b.platform_mass, 1e-9);
  RigOde ode(rig);
  const Eigen::VectorXd x = rig.initialState();
  Eigen::VectorXd xd(x.size());
  ode.rhs(0.0, x.data(), xd.data());
  EXPECT_LT(xd.cwiseAbs().maxCoeff(), 1e-9) << xd.transpose();
  p.hydrodynamic.pretension_auto = false;
  try {
    validateHydrodynamicPlatform(p);
    ADD_FAILURE() << "no error";
  } catch (const RigParameterError& e) {
    EXPECT_EQ(e.field, "platform.mass");
    EXPECT_NE(e.message.find("expected weight and buoyancy in balance at rest with the rig"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Rig{p}, RigParameterError);
}
