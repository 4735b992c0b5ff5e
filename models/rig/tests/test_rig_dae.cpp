// The rig's DAE form (RigDae, y = (q, v, e, lambda, mu), IDA): consistent initial values, the
// structural Jacobian pattern against a finite-difference Jacobian, no allocation on the residual
// path, agreement with the ODE form under CVODE BDF, constraint residual without drift.
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "models/rig/dae.hpp"
#include "models/rig/rig.hpp"
#include "models/rig/run.hpp"
#include "solver/tests/alloc_counter.hpp"

using namespace heavesim;

namespace {

RigParams activeRig() {
  RigParams p;
  p.friction_enabled = true;
  p.ahc.params.enabled = true;
  p.ahc.params.friction_compensation = 0.8;  // the AHC's rates depend on the stroke rate through it too
  return p;
}

/// A moving, consistent state at t = 70 s (platform in full waves): stroke 0.3 m, stroke rate
/// 0.2 m/s, AHC states nonzero (other extra states 0).
struct MovingState {
  double t = 70.0;
  Eigen::VectorXd q, v, e;
};
MovingState movingState(Rig& rig) {
  const Rig::Statics st = rig.statics(0.3);
  MovingState s;
  s.q = st.q;
  s.v = 0.2 * st.tangent;
  s.e.setZero(rig.extraLayout().size);
  s.e[rig.extraLayout().ahc] = 0.01;      // m s
  s.e[rig.extraLayout().ahc + 1] = 5e3;   // N
  return s;
}

/// The active rig's DAE at the consistent (y, y') of movingState.
struct MovingDae {
  Rig rig{activeRig()};
  RigDae dae{rig};
  MovingState s = movingState(rig);
  Eigen::VectorXd y, yp;
  MovingDae() { dae.initialValues(s.t, s.q, s.v, s.e, y, yp); }
};

double maxAbs(const Eigen::VectorXd& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace

TEST(RigDae, ResidualVanishesAtConsistentInitialValuesAndMatchesTheOdeForm) {
  Rig rig(activeRig());
  RigDae dae(rig);
  const Model& m = rig.system().model();
  const int nq = m.nq, nv = m.nv, ne = rig.extraLayout().size, nc = rig.system().nc();
  ASSERT_EQ(dae.size(), nq + nv + ne + 2 * nc);
  Eigen::VectorXd y, yp, res(dae.size());
  // the rig's own initial state (at rest, assembled, t = 0) and a moving state in full waves
  dae.initialValues(y, yp);
  dae.residual(0.0, y.data(), yp.data(), res.data());
  const double force_scale = maxAbs(rig.system().forces());
  ASSERT_GT(force_scale, 1e5);  // N: the hook load
  EXPECT_LT(maxAbs(res.head(nq)), 1e-14);
  EXPECT_LT(maxAbs(res.segment(nq, nv)), 1e-12 * force_scale);
  EXPECT_LT(maxAbs(res.tail(ne + 2 * nc)), 1e-13);

  const MovingState s = movingState(rig);
  dae.initialValues(s.t, s.q, s.v, s.e, y, yp);
  dae.residual(s.t, y.data(), yp.data(), res.data());
  EXPECT_LT(maxAbs(res.head(nq)), 1e-14);
  EXPECT_LT(maxAbs(res.segment(nq, nv)), 1e-12 * force_scale);
  EXPECT_LT(maxAbs(res.segment(nq + nv, ne)), 1e-12 * (1.0 + maxAbs(yp.segment(nq + nv, ne))));
  EXPECT_LT(maxAbs(res.tail(2 * nc)), 1e-13);
  EXPECT_GT(std::abs(yp[nq + nv + 1]), 1.0) << "the AHC force rate (N/s) is exercised";
  // the ODE form (Baumgarte terms vanish at g = 0, G v = 0) gives the same x' from the shared
  // non-mechanical part: the two formulations see the same inputs
  RigOde ode(rig);
  Eigen::VectorXd x = dae.odeState(y), xd(ode.size());
  ode.rhs(s.t, x.data(), xd.data());
  EXPECT_LT(maxAbs(xd - yp.head(ode.size())), 1e-9 * (1.0 + maxAbs(xd)));
  // a wrong y' is seen
  yp[nq + rig.layout().v_stroke] += 1e-3;
  dae.residual(s.t, y.data(), yp.data(), res.data());
  EXPECT_GT(maxAbs(res.segment(nq, nv)), 1.0);
}

namespace {
/// Every entry of dF/dy and dF/dy' (central differences at (t, y, y'), significant above 1e-6 of
/// its row's largest) lies in the DAE's structural pattern; returns dF/dy.
Eigen::MatrixXd expectPatternCoversFiniteDifferences(RigDae& dae, double t, Eigen::VectorXd& y, Eigen::VectorXd& yp,
                                                     double max_fill) {
  const int n = dae.size();
  std::set<std::pair<int, int>> pattern;
  for (const auto& ij : dae.jacobianPattern()) pattern.insert(ij);
  for (int k = 0; k < n; ++k) pattern.insert({k, k});  // integrateDae adds the diagonal
  EXPECT_LT(static_cast<double>(pattern.size()), max_fill * n * n) << "the pattern is not dense";
  // dF/dy and dF/dy' by central differences; an entry counts as nonzero above 1e-6 of its row's largest
  Eigen::MatrixXd Jy(n, n), Jyp(n, n);
  Eigen::VectorXd rp(n), rm(n);
  for (int j = 0; j < n; ++j) {
    for (int which = 0; which < 2; ++which) {
      Eigen::VectorXd& z = which == 0 ? y : yp;
      const double h = 1e-6 * (1.0 + std::abs(z[j])), z0 = z[j];
      z[j] = z0 + h;
      dae.residual(t, y.data(), yp.data(), rp.data());
      z[j] = z0 - h;
      dae.residual(t, y.data(), yp.data(), rm.data());
      z[j] = z0;
      (which == 0 ? Jy : Jyp).col(j) = (rp - rm) / (2.0 * h);
    }
  }
  int nonzeros = 0;
  for (const Eigen::MatrixXd* J : {&Jy, &Jyp}) {
    for (int i = 0; i < n; ++i) {
      const double row = J->row(i).cwiseAbs().maxCoeff();
      for (int j = 0; j < n; ++j) {
        if (!(std::abs((*J)(i, j)) > 1e-6 * row)) continue;
        ++nonzeros;
        EXPECT_TRUE(pattern.count({i, j})) << "dF/d" << (J == &Jy ? "y" : "y'") << " (" << i << ", " << j
                                           << ") = " << (*J)(i, j) << " outside the pattern: row "
                                           << dae.componentName(i) << ", column " << dae.componentName(j);
      }
    }
  }
  EXPECT_GT(nonzeros, n);
  return Jy;
}
}  // namespace

TEST(RigDae, JacobianPatternCoversTheFiniteDifferenceJacobian) {
  MovingDae md;
  Rig& rig = md.rig;
  RigDae& dae = md.dae;
  md.y.tail(rig.system().nc()).setConstant(1e-3);  // mu != 0: the G^T mu term of the q rows
  const Eigen::MatrixXd Jy = expectPatternCoversFiniteDifferences(dae, md.s.t, md.y, md.yp, 0.6);
  // the AHC actuator force F acts on the stroke's v row
  const int v_stroke = rig.system().model().nq + rig.layout().v_stroke;
  EXPECT_NE(Jy(v_stroke, dae.extraOffset() + rig.extraLayout().ahc + 1), 0.0);
}

TEST(RigDae, ResidualDoesNotAllocate) {
  MovingDae md;
  Eigen::VectorXd res(md.dae.size());
  md.dae.residual(md.s.t, md.y.data(), md.yp.data(), res.data());  // warm-up
  const long before = testutil::allocationCount();
  for (int k = 0; k < 100; ++k) md.dae.residual(md.s.t + 0.01 * k, md.y.data(), md.yp.data(), res.data());
  EXPECT_EQ(testutil::allocationCount() - before, 0);
  EXPECT_TRUE(res.allFinite());
}

// The hydrodynamic platform with the elastic string: radiation and string states, the platform's
// force element bound and released per evaluation, the feed-forward pass: still no allocation, in
// the DAE residual and in the ODE right-hand side.
TEST(RigDae, ResidualAndRhsDoNotAllocateOnTheHydrodynamicPlatformWithTheElasticString) {
  RigParams p = activeRig();
  p.hydrodynamic.enabled = true;
  p.string_model = DrillStringModel::Elastic;
  p.elastic_string.segments = 20;
  Rig rig(p);
  RigDae dae(rig);
  const MovingState s = movingState(rig);
  Eigen::VectorXd y, yp, res(dae.size());
  dae.initialValues(s.t, s.q, s.v, s.e, y, yp);
  dae.residual(s.t, y.data(), yp.data(), res.data());  // warm-up
  const long before = testutil::allocationCount();
  for (int k = 0; k < 100; ++k) dae.residual(s.t + 0.01 * k, y.data(), yp.data(), res.data());
  EXPECT_EQ(testutil::allocationCount() - before, 0);
  EXPECT_TRUE(res.allFinite());
  // and the ODE form's right-hand side
  RigOde ode(rig);
  Eigen::VectorXd x = dae.odeState(y), xd(ode.size());
  ode.rhs(s.t, x.data(), xd.data());
  const long before_ode = testutil::allocationCount();
  for (int k = 0; k < 100; ++k) ode.rhs(s.t + 0.01 * k, x.data(), xd.data());
  EXPECT_EQ(testutil::allocationCount() - before_ode, 0);
  EXPECT_TRUE(xd.allFinite());
}

namespace {
struct Trace {
  std::vector<double> t, crown, stroke, g;
  RigRunSummary summary;
};
Trace runFor(const RigParams& p, IntegratorOptions o, double duration) {
  Rig rig(p);
  Trace tr;
  tr.summary = runRig(rig, o, duration, 0.05, 0.5 * duration, [&](double t, const RigOutputs& out) {
    tr.t.push_back(t);
    tr.crown.push_back(out.crown_heave);
    tr.stroke.push_back(out.stroke);
    tr.g.push_back(out.constraint_residual);
  });
  return tr;
}
double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

IntegratorOptions tolerances(Method m, double tol) {
  IntegratorOptions o;
  o.method = m;
  o.rtol = tol;
  o.atol = 0.1 * tol;  // m, m/s, ...: the scenario's ratio
  o.ida_nonlinear_convergence = 0.03;
  return o;
}

double windowMax(const Trace& tr, double t0, double t1) {
  double g = 0.0;
  for (size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= t0 && tr.t[k] <= t1) g = std::max(g, tr.g[k]);
  return g;
}

}  // namespace

TEST(RigDae, IdaAgreesWithCvodeBdfWithinTheTolerance) {
  // the default rig (passive, prescribed platform, waves ramped up over 60 s), crown-block heave
  // and stroke over 60 s: the two formulations differ by integration error, which shrinks with
  // the tolerance (global error ~ 10..1000 rtol x the 0.6 m stroke amplitude)
  double previous = 0.0;
  for (double tol : {1e-6, 1e-8}) {
    const Trace bdf = runFor(RigParams{}, tolerances(Method::CvodeBdf, tol), 60.0);
    const Trace ida = runFor(RigParams{}, tolerances(Method::Ida, tol), 60.0);
    ASSERT_TRUE(bdf.summary.error.empty()) << bdf.summary.error;
    ASSERT_TRUE(ida.summary.error.empty()) << ida.summary.error;
    ASSERT_EQ(ida.crown.size(), bdf.crown.size());
    EXPECT_GT(ida.summary.stats.steps, 0);
    EXPECT_GT(ida.summary.stats.rhs_evaluations, ida.summary.stats.steps);
    EXPECT_GT(ida.summary.stats.jacobian_evaluations, 0);
    const double amplitude = maxAbs(Eigen::Map<const Eigen::VectorXd>(bdf.stroke.data(), bdf.stroke.size()));
    ASSERT_GT(amplitude, 0.3);  // m
    const double dc = maxDiff(ida.crown, bdf.crown), ds = maxDiff(ida.stroke, bdf.stroke);
    std::printf("tolerance %g: IDA - CVODE BDF over 60 s: crown heave %.3g m, stroke %.3g m\n", tol, dc, ds);
    EXPECT_LT(dc, 1e3 * tol * amplitude) << tol;
    EXPECT_LT(ds, 1e3 * tol * amplitude) << tol;
    if (previous > 0.0) {
      EXPECT_LT(dc, 0.1 * previous) << "100x tighter tolerance, a much smaller difference";
    }
    previous = dc;
  }
}

TEST(RigDae, IdaKeepsTheConstraintsWithoutDrift) {
  // max |g| at the outputs over 120 s (waves from 60 s on), rtol 1e-8: IDA solves g = 0 with the
  // Newton iteration, |g| stays below the tolerance scale rtol x 1 m + atol and does not grow;
  // the ODE form without Baumgarte stabilisation drifts (grows with time), Baumgarte bounds it
  const double tol = 1e-8;
  const Trace ida = runFor(RigParams{}, tolerances(Method::Ida, tol), 120.0);
  RigParams free;
  free.baumgarte_alpha = free.baumgarte_beta = 0.0;
  const Trace drift = runFor(free, tolerances(Method::CvodeBdf, tol), 120.0);
  const Trace baumgarte = runFor(RigParams{}, tolerances(Method::CvodeBdf, tol), 120.0);
  ASSERT_TRUE(ida.summary.error.empty() && drift.summary.error.empty() && baumgarte.summary.error.empty());
  const double g_ida = ida.summary.max_constraint_residual;
  std::printf("max |g| over 120 s: IDA %.3g m, CVODE BDF Baumgarte %.3g m, no stabilisation %.3g m\n", g_ida,
              baumgarte.summary.max_constraint_residual, drift.summary.max_constraint_residual);
  EXPECT_LT(g_ida, tol * 1.0 + 0.1 * tol);
  EXPECT_LE(windowMax(ida, 80.0, 120.0), 1.5 * windowMax(ida, 40.0, 80.0)) << "no drift";
  EXPECT_GT(windowMax(drift, 80.0, 120.0), 1.2 * windowMax(drift, 40.0, 80.0)) << "the unstabilised ODE drifts";
  EXPECT_GT(drift.summary.max_constraint_residual, 100.0 * g_ida);
  EXPECT_GT(baumgarte.summary.max_constraint_residual, 5.0 * g_ida);
}

TEST(RigDae, KluAndDenseIdaAgree) {
  // KLU factors the Newton matrix on RigDae::jacobianPattern (colored differences): the same
  // trajectory as IDA's dense difference quotients, to well within the tolerance
  IntegratorOptions o = tolerances(Method::Ida, 1e-8);
  const Trace dense = runFor(RigParams{}, o, 30.0);
  o.linear_solver = LinearSolver::Klu;
  const Trace klu = runFor(RigParams{}, o, 30.0);
  ASSERT_TRUE(dense.summary.error.empty() && klu.summary.error.empty()) << dense.summary.error << klu.summary.error;
  ASSERT_EQ(klu.crown.size(), dense.crown.size());
  EXPECT_LT(maxDiff(klu.crown, dense.crown), 1e-7);
  EXPECT_GT(klu.summary.stats.jacobian_evaluations, 0);
  // colored differences: fewer residuals per Jacobian than the DAE has columns
  Rig rig{RigParams{}};
  const long columns = RigDae(rig).size();
  EXPECT_GT(klu.summary.stats.jacobian_groups, 0);
  EXPECT_LT(klu.summary.stats.jacobian_groups, columns);
  EXPECT_EQ(klu.summary.stats.jacobian_rhs_evaluations,
            klu.summary.stats.jacobian_groups * klu.summary.stats.jacobian_evaluations);
}

// The hydrodynamic platform in the DAE form: the radiation states are extra states written by the
// platform's force element during the dynamics evaluation, and the AHC's acceleration feed-forward
// uses the accelerations (the solved ones in the ODE form, the trial v' in the DAE form): at a
// consistent moving state both forms give the same x', and a wrong platform v' changes the AHC's
// state rates.
TEST(RigDae, HydrodynamicPlatformMatchesTheOdeFormIncludingFeedForward) {
  RigParams p = activeRig();
  p.hydrodynamic.enabled = true;
  p.ahc.params.feedforward_acceleration_gain = 2e5;  // kg
  p.ahc.params.force_limit = 1e8;                    // N: unsaturated at this state
  Rig rig(p);
  RigDae dae(rig);
  const Model& m = rig.system().model();
  const int nq = m.nq, nv = m.nv, ne = rig.extraLayout().size;
  ASSERT_GT(rig.extraLayout().radiation_states, 0);
  MovingState s = movingState(rig);
  const int vp = m.idx_v[rig.layout().platform];
  s.v[vp + 5] = 0.5;  // platform heave velocity (free joint: angular first, body frame), m/s
  s.v[m.idx_v[rig.layout().string]] += 0.5;  // and the hanging string with the hook (its closure row)
  for (int k = 0; k < rig.extraLayout().radiation_states; ++k)
    s.e[rig.extraLayout().radiation + k] = 1e4 * std::sin(1.0 + k);  // nonzero radiation states
  Eigen::VectorXd y, yp, res(dae.size());
  dae.initialValues(s.t, s.q, s.v, s.e, y, yp);
  dae.residual(s.t, y.data(), yp.data(), res.data());
  EXPECT_LT(maxAbs(res.segment(nq + nv, ne)), 1e-12 * (1.0 + maxAbs(yp.segment(nq + nv, ne))));
  RigOde ode(rig);
  Eigen::VectorXd x = dae.odeState(y), xd(ode.size());
  ode.rhs(s.t, x.data(), xd.data());
  EXPECT_LT(maxAbs(xd - yp.head(ode.size())), 1e-9 * (1.0 + maxAbs(xd)));
  EXPECT_GT(maxAbs(xd.segment(nq + nv + rig.extraLayout().radiation, rig.extraLayout().radiation_states)), 1.0)
      << "the radiation rates are exercised";
  // the feed-forward reads the platform's v': a different trial heave acceleration changes the
  // AHC rows of the residual, not the radiation rows
  const Eigen::VectorXd res0 = res;
  yp[nq + vp + 5] += 0.1;  // platform heave acceleration, m/s^2
  dae.residual(s.t, y.data(), yp.data(), res.data());
  const int ahc = nq + nv + rig.extraLayout().ahc;
  EXPECT_GT(std::abs(res[ahc + 1] - res0[ahc + 1]), 1.0);  // N/s
  EXPECT_EQ(res.segment(nq + nv + rig.extraLayout().radiation, rig.extraLayout().radiation_states),
            res0.segment(nq + nv + rig.extraLayout().radiation, rig.extraLayout().radiation_states));
}

// The elastic drill string in the DAE form: its states are extra states of RigExtras (rates and the
// drill-line load on the crown block), the same x' as the ODE form at a moving state with a
// deformed string, and the DAE pattern (string band, top node <- stroke, accelerations <- line
// tension) covers the finite-difference Jacobian.
// With the hydrodynamic platform too: the top node then follows the crown block's earth-frame heave
// from the platform's free joint, and the line tension loads the hull through the mechanism.
TEST(RigDae, ElasticStringMatchesTheOdeFormAndItsPatternCoversTheJacobian) {
  for (const bool hydro : {false, true}) {
  SCOPED_TRACE(hydro ? "hydrodynamic platform" : "prescribed platform");
  RigParams p = activeRig();
  p.string_model = DrillStringModel::Elastic;
  p.elastic_string.segments = 6;
  p.elastic_string.rayleigh_beta = 0.01;
  p.hydrodynamic.enabled = hydro;
  Rig rig(p);
  RigDae dae(rig);
  const Model& m = rig.system().model();
  const RigExtraLayout& X = rig.extraLayout();
  ASSERT_EQ(X.string_states, rig.elasticString()->stateSize());
  MovingState s = movingState(rig);
  for (int k = 0; k < X.string_states; ++k) s.e[X.string + k] = 1e-3 * std::cos(0.7 * k);  // m, m/s
  Eigen::VectorXd y, yp, res(dae.size());
  dae.initialValues(s.t, s.q, s.v, s.e, y, yp);
  dae.residual(s.t, y.data(), yp.data(), res.data());
  const int oe = m.nq + m.nv;
  EXPECT_LT(maxAbs(res.segment(oe, X.size)), 1e-12 * (1.0 + maxAbs(yp.segment(oe, X.size))));
  RigOde ode(rig);
  Eigen::VectorXd x = dae.odeState(y), xd(ode.size());
  ode.rhs(s.t, x.data(), xd.data());
  EXPECT_LT(maxAbs(xd - yp.head(ode.size())), 1e-9 * (1.0 + maxAbs(xd)));
  EXPECT_GT(maxAbs(xd.segment(oe + X.string, X.string_states)), 1e-3) << "the string rates are exercised";
  const Eigen::MatrixXd Jy = expectPatternCoversFiniteDifferences(dae, s.t, y, yp, hydro ? 0.9 : 0.6);
  // the line tension (top node u_0) acts on the stroke's acceleration row
  EXPECT_NE(Jy(m.nq + rig.layout().v_stroke, oe + X.string), 0.0);
  if (hydro) {  // ... and on the platform's heave acceleration row (free joint: linear z is v index 5)
    EXPECT_NE(Jy(m.nq + m.idx_v[rig.layout().platform] + 5, oe + X.string), 0.0);
  }
  }
}
