// Physics validation of the heave compensation rig (models/rig.hpp) against closed forms and the
// technical note (heave_rig.md "Checks a simulator of this rig should pass", 1-4). Table in
// validation/README.md ("Heave compensation rig").
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "models/rig/run.hpp"
#include "models/rig/statics.hpp"
#include "solver/algorithms.hpp"
#include "validation/check_assertions.hpp"
#include "validation/rig_checks.hpp"

using namespace heavesim;
using namespace heavesim::validation;

namespace {

IntegratorOptions tight() {
  IntegratorOptions o;
  o.method = Method::CvodeBdf;
  o.rtol = 1e-10;
  o.atol = 1e-11;
  return o;
}

/// Only the crown block and the hanging load have mass: the mechanism is the closed form's.
RigParams lightParts(RigParams p = RigParams{}) {
  p.masses.ahc_rod = 1e-3;
  p.masses.cylinder_tube = 1e-3;
  p.masses.cylinder_rod = 1e-3;
  p.masses.rocker_link = 1e-3;
  return p;
}

/// Mean period from the upward zero crossings of y(t) - y_ref (linear interpolation).
double meanPeriod(const std::vector<double>& t, const std::vector<double>& y, double y_ref) {
  std::vector<double> up;
  for (size_t k = 1; k < t.size(); ++k)
    if (y[k - 1] < y_ref && y[k] >= y_ref)
      up.push_back(t[k - 1] + (y_ref - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]));
  if (up.size() < 2) return NAN;
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

}  // namespace

// 1. Waves off: the crown block holds mid-stroke (drift < 1 mm over 600 s): the `heavesim validate` row.
TEST(RigValidation, StaticBalanceHoldsMidStrokeFor600s) {
  RigStaticBalanceRun d;
  expectAllPass(rigStaticBalance(&d));
  const RigRunSummary& s = d.run;
  ASSERT_TRUE(s.error.empty()) << s.error;
  EXPECT_EQ(s.t_end, 600.0);
  EXPECT_LT(s.max_constraint_residual, 1e-6);  // the loop closures stay closed (Baumgarte) to 1 um
  std::printf("[ figure ] static balance: max |stroke| %.3g m over 600 s, max |g| %.3g m, %ld steps\n",
              std::max(std::abs(s.stroke_min), std::abs(s.stroke_max)), s.max_constraint_residual, s.stats.steps);
  // and the balance is not trivially zero force: the gas carries the whole hanging load
  EXPECT_GT(d.reference_pressure, 4e7);
}

// 2. A straight vertical cylinder: omega_n^2 = n g A_C / V_G0 (A_C the total piston area), whatever the load.
TEST(RigValidation, StraightVerticalCylinderNaturalFrequency) {
  for (double pipe : {1200.0, 0.0}) {
    RigParams p = lightParts();
    p.geometry.cylinder_offset = 0.0;  // vertical cylinders
    p.drill_string.mud_density = 0.0;  // load = m g
    p.drill_string.drill_pipe.length = pipe;
    p.platform.waves = false;
    p.initial_stroke = 0.01;
    Rig rig(p);
    const double n = 1.4, A = 2.0 * p.gas.piston_area, V = 16.55, g = 9.80665;
    const double T_expected = 2.0 * M_PI / std::sqrt(n * g * A / V);
    std::vector<double> t, s;
    const RigRunSummary r = runRig(rig, tight(), 3.2 * T_expected, 0.02, 0.0, [&](double tt, const RigOutputs& o) {
      t.push_back(tt), s.push_back(o.stroke);
    });
    ASSERT_TRUE(r.error.empty()) << r.error;
    const double T = meanPeriod(t, s, 0.0);
    EXPECT_NEAR(T / T_expected, 1.0, 0.01) << "drill pipe " << pipe << " m: T = " << T << " s, closed form "
                                           << T_expected << " s";
    // much tighter than the 1 % asked for: the small-amplitude oscillation of the same law
    EXPECT_NEAR(T / T_expected, 1.0, 2e-4) << pipe;
    std::printf("[ figure ] vertical cylinder, drill pipe %g m: T = %.6f s, closed form %.6f s (ratio - 1 = %.2e)\n",
                pipe, T, T_expected, T / T_expected - 1.0);
  }
}

// 3. Single inclined cylinder geometry: neutral (zero vertical stiffness) at tan^2 phi = n A_C L / V,
// stiff below, unstable above, from the static analysis of the whole mechanism.
TEST(RigValidation, InclinedCylinderNeutralAtClosedFormAngle) {
  RigParams p = lightParts();
  const double n = 1.4, A = 2.0 * p.gas.piston_area, V = 16.55, y = p.geometry.cylinder_height;
  double d = 1.0;
  for (int it = 0; it < 100; ++it) d = y * std::sqrt(n * A * std::hypot(d, y) / V);
  p.geometry.cylinder_offset = d;
  Rig rig(p);
  const double gas_scale = n * rig.referencePressure() * A * A / V;  // the gas term alone, N/m
  EXPECT_LT(std::abs(rig.stiffness(0.0)), 1e-5 * gas_scale) << "d = " << d << " m";
  std::printf("[ figure ] neutral inclined cylinder: d = %.6f m (tan^2 phi = %.6f), k = %.3g N/m of gas term %.4g N/m\n", d,
              d * d / (y * y), rig.stiffness(0.0), gas_scale);
  p.geometry.cylinder_offset = 0.9 * d;
  EXPECT_GT(Rig(p).stiffness(0.0), 0.1 * gas_scale);
  p.geometry.cylinder_offset = 1.1 * d;
  EXPECT_LT(Rig(p).stiffness(0.0), -0.1 * gas_scale);
}

// 4. Energy balance of the passive system (friction and AHC off): kinetic + gravity/buoyancy
// potential + gas energy changes by the work of the base motion's pseudo-force -m_i a_p on every body.
TEST(RigValidation, PassiveEnergyBalanceWithBaseMotionWork) {
  RigParams p;
  p.platform.ramp_duration = 10.0;
  p.initial_stroke = 0.3;  // plus a free oscillation
  Rig rig(p);
  RigOde ode(rig);
  const Model& m = rig.system().model();
  Data data(m);
  std::vector<double> t, E, P;
  double ke_max = 0.0;
  IntegratorOptions o = tight();
  integrate(ode, rig.initialState(), outputTimes(0.0, 60.0, 0.005), o, [&](double tt, const Eigen::VectorXd& x) {
    const RigOutputs out = ode.outputs(tt, x);
    forwardKinematics(m, data, x.head(m.nq), x.segment(m.nq, m.nv));
    double momentum_z = 0.0;  // sum m_i (dz_i/dt) in the platform frame
    for (int i = 1; i < m.nbodies(); ++i) momentum_z += m.mass[i] * pointVelocity(data, i, m.com[i]).z();
    t.push_back(tt);
    E.push_back(out.kinetic_energy + out.potential_energy + out.gas_energy);
    P.push_back(-out.platform.zdd * momentum_z);
    ke_max = std::max(ke_max, out.kinetic_energy);
  });
  double work = 0.0, worst = 0.0;
  for (size_t k = 1; k < t.size(); ++k) {
    work += 0.5 * (P[k] + P[k - 1]) * (t[k] - t[k - 1]);
    worst = std::max(worst, std::abs(E[k] - E[0] - work));
  }
  EXPECT_GT(ke_max, 1e3);  // the base motion does move energy in and out
  EXPECT_LT(worst, 1e-4 * ke_max) << "max |dE - W| = " << worst << " J, max kinetic energy " << ke_max << " J";
  std::printf("[ figure ] energy balance: max |dE - W| = %.3g J, max kinetic energy %.4g J, base work range %.4g J\n",
              worst, ke_max, work);
}

// 5. The calibrated default geometry (validation/README.md): efficiency 96.7 % at APV factor 1.0
// (linearised and in the nonlinear simulation at 1 m amplitude) and a neutral mechanism at 1.8.
TEST(RigValidation, CalibratedGeometryReproducesTheNote) {
  const RigParams p;
  const RigCalibration c = calibrateGeometry(p);
  EXPECT_NEAR(c.piston_area / p.gas.piston_area, 1.0, 1e-5);
  EXPECT_NEAR(c.cylinder_offset / p.geometry.cylinder_offset, 1.0, 1e-5);
  EXPECT_NEAR(linearResponse(p, 10.0).efficiency, kNoteEfficiency, 1e-6);
  RigParams q = p;
  q.gas.apv_factor = 1.8;
  EXPECT_NEAR(linearResponse(q, 10.0).stiffness, 0.0, 0.5);  // N/m, of 2,377 N/m at factor 1.0
  q = p;
  q.platform.amplitude = 1.0;
  Rig rig(q);
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-9;
  const RigRunSummary s = runRig(rig, o, 400.0, 0.05, 120.0);
  ASSERT_TRUE(s.error.empty()) << s.error;
  EXPECT_NEAR(s.platform.amplitude, kNotePlatformHeave1m, 1e-6);
  EXPECT_NEAR(s.efficiency, kNoteEfficiency, 1e-3) << "crown block " << s.crown.amplitude << " m";
  std::printf("[ figure ] calibrated, 1 m: platform %.5f m, crown %.6f m, efficiency %.4f %%\n", s.platform.amplitude,
              s.crown.amplitude, 100.0 * s.efficiency);
}

// Study 6 with model-based friction compensation (ahc.friction_compensation = 1): the AHC's
// friction estimate (the seal friction law at the cylinders' mid-stroke ratio dl/ds, from the
// measured stroke rate) cancels the seal friction up to the actuator lag tau, through which the
// compensation passes: the crown block moves as with frictionless seals under the same AHC, the
// difference falling like tau (first order); without the compensation it does not. The force limit
// is raised so that the smooth tanh limit stays linear. The frictionless amplitude does not depend on
// the lag (1.903627e-4 m at 1e-3 s, 1.903623e-4 m at 1e-5 s), so it is run at 1e-3 s (cheaper:
// without friction's damping a 1e-5 s lag takes CVODE BDF 500,000 steps).
TEST(RigValidation, AhcFrictionCompensationCancelsTheSealFriction) {
  RigParams p;
  p.platform.amplitude = 1.0;
  p.ahc.params.enabled = true;
  p.ahc.params.force_limit = 2e7;  // N: tanh(u / F_max) linear to 1e-6 at the 40 kN of friction
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-9;
  const auto crown = [&](bool friction, double compensation, double tau) {
    RigParams q = p;
    q.friction_enabled = friction;
    q.ahc.params.friction_compensation = compensation;
    q.ahc.params.actuator_time_constant = tau;
    Rig rig(q);
    const RigRunSummary s = runRig(rig, o, 300.0, 0.05, 120.0);
    EXPECT_TRUE(s.error.empty()) << s.error;
    return s.crown.amplitude;
  };
  const double frictionless = crown(false, 0.0, 1e-3), uncompensated = crown(true, 0.0, 1e-3);
  const double comp_4 = crown(true, 1.0, 1e-4), comp_5 = crown(true, 1.0, 1e-5);
  std::printf("[ figure ] AHC PD 0.5 Hz, 1 m waves: crown %.6e m frictionless; friction compensated %.6e m "
              "(lag 1e-4 s), %.6e m (1e-5 s); uncompensated %.4e m\n",
              frictionless, comp_4, comp_5, uncompensated);
  EXPECT_GT(uncompensated, 10.0 * frictionless);
  const double e4 = std::abs(comp_4 / frictionless - 1.0), e5 = std::abs(comp_5 / frictionless - 1.0);
  EXPECT_LT(e5, 2e-3);
  EXPECT_GT(e4 / e5, 5.0) << "first order in the lag: 10x per decade";
  EXPECT_LT(e4 / e5, 20.0) << "first order in the lag: 10x per decade";
}
