// The rig with the elastic drill string (drill_string.model: elastic): static balance equals the
// rigid string's and does not drift, a very stiff elastic string reproduces the rigid rig (an
// independent formulation: earth-frame lumped masses on a spring instead of bodies fixed to the
// crown block), the sparse Jacobian pattern contains every dependence of a dense difference
// quotient and colored differences on it equal the dense ones, no allocation on the RHS, and
// parameter errors name the key. (No allocation on the RHS: test_rig.cpp, both string models.)
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "models/rig/rig.hpp"
#include "models/rig/run.hpp"
#include "solver/sparse_jacobian.hpp"
#include "models/rig/tests/rig_errors.hpp"

using namespace heavesim;

namespace {

RigParams elastic(int segments) {
  RigParams p;
  p.string_model = DrillStringModel::Elastic;
  p.elastic_string.segments = segments;
  return p;
}

}  // namespace

TEST(RigElastic, StaticBalanceEqualsRigidStringAndStateStartsAtEquilibrium) {
  const RigParams pr;
  Rig rigid(pr), rig(elastic(40));
  ASSERT_NE(rig.elasticString(), nullptr);
  EXPECT_EQ(rigid.elasticString(), nullptr);
  // the drill line carries what the rigid bodies weighed in mud: same p_G0
  EXPECT_NEAR(rig.referencePressure() / rigid.referencePressure(), 1.0, 1e-12);
  EXPECT_NEAR(rig.elasticString()->staticHookLoad(), drillStringLoad(pr.drill_string).static_load,
              1e-12 * drillStringLoad(pr.drill_string).static_load);
  RigOde ode(rig);
  EXPECT_EQ(ode.size(), RigOde(rigid).size() + 2 * 41);
  const Eigen::VectorXd x0 = rig.initialState();
  Eigen::VectorXd xd(x0.size());
  ode.rhs(0.0, x0.data(), xd.data());
  EXPECT_LT(xd.cwiseAbs().maxCoeff(), 1e-9);  // at rest: every rate vanishes
  const RigOutputs o = ode.outputs(0.0, x0);
  EXPECT_NEAR(o.hook_load, rig.elasticString()->staticHookLoad(), 1e-9 * o.hook_load);
}

TEST(RigElastic, WavesOffDoesNotDrift) {
  RigParams p = elastic(30);
  p.platform.waves = false;
  Rig rig(p);
  IntegratorOptions opt;
  opt.linear_solver = LinearSolver::Klu;
  opt.rtol = 1e-8, opt.atol = 1e-10;
  double drift = 0.0, hook = 0.0;
  const double w = rig.elasticString()->staticHookLoad();
  const RigRunSummary s = runRig(rig, opt, 600.0, 1.0, 100.0, [&](double, const RigOutputs& o) {
    drift = std::max(drift, std::abs(o.crown_heave));
    hook = std::max(hook, std::abs(o.hook_load - w));
  });
  ASSERT_TRUE(s.error.empty()) << s.error;
  EXPECT_LT(drift, 1e-6);     // m over 600 s (the rig check: < 1 mm)
  EXPECT_LT(hook, 1e-6 * w);  // N
}

TEST(RigElastic, VeryStiffStringReproducesTheRigidRig) {
  // E and the drill line 1e3 x stiffer: the string's modes move from 0.6 / 2.3 Hz to 19 / 73 Hz,
  // its dynamic amplification at 0.1 Hz drops to ~3e-5; no drag (the rigid string has none).
  RigParams pr;
  pr.platform.ramp_duration = 15.0;
  RigParams pe = pr;
  pe.string_model = DrillStringModel::Elastic;
  pe.elastic_string.segments = 10;
  pe.elastic_string.youngs_modulus *= 1e3;
  pe.elastic_string.drill_line_stiffness *= 1e3;
  pe.elastic_string.drill_line_damping = 1e5;  // damps the 73 Hz line mode that the ramp barely excites
  pe.elastic_string.linear_drag = pe.elastic_string.quadratic_drag = 0.0;
  IntegratorOptions opt;
  opt.rtol = 1e-9, opt.atol = 1e-11;
  std::vector<double> zc_r, zc_e, h_r, h_e;
  Rig rr(pr), re(pe);
  const double mb = pr.drill_string.top_drive_mass + pr.drill_string.travelling_block_mass, g = pr.drill_string.gravity;
  runRig(rr, opt, 30.0, 0.1, 10.0, [&](double, const RigOutputs& o) {
    zc_r.push_back(o.crown_heave);
    h_r.push_back(o.hook_load);
  });
  opt.linear_solver = LinearSolver::Klu;
  const RigRunSummary s = runRig(re, opt, 30.0, 0.1, 10.0, [&](double, const RigOutputs& o) {
    zc_e.push_back(o.crown_heave);
    // line tension = string hook load + blocks' weight and inertia (they move with the crown block)
    h_e.push_back(o.hook_load - mb * (g + o.platform.zdd + o.stroke_acceleration));
  });
  ASSERT_TRUE(s.error.empty()) << s.error;
  ASSERT_EQ(zc_r.size(), zc_e.size());
  double amp = 0.0, dz = 0.0, dh = 0.0;
  for (size_t k = 0; k < zc_r.size(); ++k) {
    amp = std::max(amp, std::abs(zc_r[k]));
    dz = std::max(dz, std::abs(zc_r[k] - zc_e[k]));
    dh = std::max(dh, std::abs(h_r[k] - h_e[k]));
  }
  EXPECT_GT(amp, 5e-3);  // the crown block moves (~0.02 m), so the comparison means something
  std::printf("crown heave: max |rigid - elastic| = %.3g m of %.3g m; hook load %.3g N\n", dz, amp, dh);
  EXPECT_LT(dz, 1e-4 * amp);
  EXPECT_LT(dh, 1e-5 * h_r[0]);
}

TEST(RigElastic, SparsePatternHoldsEveryDependenceAndColoredDifferencesMatchDense) {
  Rig rig(elastic(12));
  RigOde ode(rig);
  const int n = ode.size();
  Eigen::VectorXd x = rig.initialState();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = ode.stringOffset(); k < n; ++k) x[k] = (k % 2 == 0 ? 1e-2 : 1e-1) * u(gen);
  x[rig.system().model().nq + rig.layout().v_stroke] = 0.2;
  const double t = 70.0;
  Eigen::VectorXd f0(n), f1(n), inc(n);
  ode.rhs(t, x.data(), f0.data());
  for (int j = 0; j < n; ++j) inc[j] = 1e-7 * std::max(1.0, std::abs(x[j]));
  Eigen::MatrixXd D(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x;
    xp[j] += inc[j];
    ode.rhs(t, xp.data(), f1.data());
    D.col(j) = (f1 - f0) / inc[j];
  }
  const CscPattern pat = compressPattern(n, ode.jacobianPattern());
  Eigen::MatrixXi in = Eigen::MatrixXi::Zero(n, n);
  for (int c = 0; c < n; ++c)
    for (int k = pat.colptr[c]; k < pat.colptr[c + 1]; ++k) in(pat.rowind[k], c) = 1;
  ColoredDifferences cd(pat);
  EXPECT_LT(cd.groups(), rig.system().model().nq + rig.system().model().nv + 12);  // not one RHS per column
  std::vector<double> values(pat.nnz());
  cd.evaluate(ode, t, x.data(), f0.data(), inc.data(), values.data());
  int outside = 0;
  for (int r = 0; r < n; ++r) {
    const double scale = D.row(r).cwiseAbs().maxCoeff();
    for (int c = 0; c < n; ++c)
      if (!in(r, c) && std::abs(D(r, c)) > 1e-6 * scale + 1e-9) {
        ++outside;
        ADD_FAILURE() << "dependence outside the pattern: " << ode.componentName(r) << " on " << ode.componentName(c)
                      << " = " << D(r, c);
      }
  }
  EXPECT_EQ(outside, 0);
  for (int c = 0; c < n; ++c)
    for (int k = pat.colptr[c]; k < pat.colptr[c + 1]; ++k) {
      const int r = pat.rowind[k];
      const double scale = D.row(r).cwiseAbs().maxCoeff();
      EXPECT_NEAR(values[k], D(r, c), 1e-6 * scale + 1e-9) << ode.componentName(r) << " / " << ode.componentName(c);
    }
  // the couplings are really there (so the test can fail): line tension on the stroke
  // acceleration, crown-block heave on the top node
  const int nq = rig.system().model().nq, s = rig.layout().v_stroke, u0 = ode.stringOffset();
  EXPECT_GT(std::abs(D(nq + s, u0)), 1.0);
  EXPECT_GT(std::abs(D(u0 + 1, s)), 1.0);
}

TEST(RigElastic, ParameterErrorsNameTheField) {
  const auto expectError = testutil::expectRigError;
  const std::string b = "drill_string.elastic.";
  RigParams p = elastic(2);
  expectError(p, b + "segments", "expected an integer number of segments in [3, 100000] (at least one per non-empty section), got 2");
  struct Case {
    double ElasticStringParams::*field;
    double value;
    const char* key;
    const char* text;
  };
  const Case cases[] = {
      {&ElasticStringParams::youngs_modulus, 0.0, "youngs_modulus", "expected a modulus > 0 Pa, got 0"},
      {&ElasticStringParams::drill_line_stiffness, -1.0, "drill_line_stiffness", "expected a stiffness > 0 N/m, got -1"},
      {&ElasticStringParams::drill_line_damping, -1.0, "drill_line_damping", "expected a damping >= 0 N s/m, got -1"},
      {&ElasticStringParams::linear_drag, -1.0, "linear_drag",
       "expected a drag coefficient >= 0 N s/m per m of string, got -1"},
      {&ElasticStringParams::quadratic_drag, -1.0, "quadratic_drag",
       "expected a drag coefficient >= 0 N s^2/m^2 per m of string, got -1"},
      {&ElasticStringParams::rayleigh_alpha, -1.0, "rayleigh_alpha",
       "expected a mass-proportional damping >= 0 1/s, got -1"},
      {&ElasticStringParams::rayleigh_beta, -1.0, "rayleigh_beta",
       "expected a stiffness-proportional damping >= 0 s, got -1"},
      {&ElasticStringParams::bottom_mass, -1.0, "bottom_mass", "expected a mass >= 0 kg, got -1"},
      {&ElasticStringParams::contact_stiffness, 0.0, "contact_stiffness", "expected a stiffness > 0 N/m, got 0"},
      {&ElasticStringParams::contact_damping, -1.0, "contact_damping", "expected a damping >= 0 N s/m, got -1"},
      {&ElasticStringParams::weight_on_bit, -1.0, "weight_on_bit", "expected a force >= 0 N, got -1"},
  };
  for (const Case& c : cases) {
    p = elastic(10);
    p.elastic_string.*c.field = c.value;
    expectError(p, b + c.key, c.text);
  }
  p = elastic(10);
  p.elastic_string.bottom = StringBottom::OnBottom;
  p.elastic_string.weight_on_bit = 1e7;
  expectError(p, b + "weight_on_bit", "expected a weight on bit below the buoyed string weight");
  p = elastic(10);
  p.drill_string.top_drive_mass = p.drill_string.travelling_block_mass = 0.0;
  expectError(p, "masses.top_drive", "expected a top drive + travelling block mass > 0 kg");
  p = elastic(10);
  p.drill_string.drill_pipe.length = p.drill_string.heavy_weight_pipe.length = p.drill_string.drill_collars.length = 0.0;
  expectError(p, "drill_string.drill_pipe", "expected a string of length > 0 m with drill_string.model elastic");
  // the same values are fine with the rigid string (they are only checked in elastic mode)
  p = RigParams{};
  p.elastic_string.segments = 0;
  EXPECT_NO_THROW(Rig{p});
}

// Energy balance of the coupled rig with damping off (no drag, no structural or drill-line
// damping, no friction, no AHC, waves off), started 0.5 m off mid-stroke: the mechanism's kinetic,
// potential and gas energies, the static hook load's work on the crown block and the string's
// dynamic energies (kinetic + strain of segments and drill line, about its static equilibrium)
// add up to a constant. A wrong sign or point of the line tension, or a string top that does not
// follow the crown block, breaks it.
TEST(RigElastic, CoupledEnergyIsConservedWithDampingOff) {
  RigParams p = elastic(10);
  p.platform.waves = false;
  p.initial_stroke = 0.5;
  p.elastic_string.linear_drag = 0.0;
  p.elastic_string.quadratic_drag = 0.0;
  Rig rig(p);
  const double W = rig.elasticString()->staticHookLoad();
  IntegratorOptions opt;
  opt.linear_solver = LinearSolver::Klu;
  opt.rtol = 1e-10, opt.atol = 1e-12;
  std::vector<double> E;
  double ke_max = 0.0, string_max = 0.0;
  const RigRunSummary s = runRig(rig, opt, 20.0, 0.05, 10.0, [&](double, const RigOutputs& o) {
    E.push_back(o.kinetic_energy + o.potential_energy + o.gas_energy + W * (o.crown_heave - p.initial_stroke) +
                o.string_kinetic_energy + o.string_elastic_energy);
    ke_max = std::max(ke_max, o.kinetic_energy + o.string_kinetic_energy);
    string_max = std::max(string_max, o.string_kinetic_energy + o.string_elastic_energy);
  });
  ASSERT_TRUE(s.error.empty()) << s.error;
  double worst = 0.0;
  for (double e : E) worst = std::max(worst, std::abs(e - E.front()));
  std::printf("[ coupled energy, damping off: max |E - E(0)| %.3g J, max kinetic %.4g J, max string energy %.4g J ]\n",
              worst, ke_max, string_max);
  EXPECT_GT(ke_max, 100.0);    // J: the rig does move
  EXPECT_GT(string_max, 10.0); // J: and excites the string
  EXPECT_LT(worst, 1e-4 * ke_max);
}
