// Loop-closure constraints: derivatives against finite differences on random 3D trees, redundancy
// detection, assembly, and planar mechanisms (four-bar, slider-crank) against their analytic
// kinematics; the ODE (multipliers + Baumgarte) and DAE (GGL + IDA) formulations against each
// other and against conservation of energy.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include "solver/constrained_system.hpp"
#include "solver/tests/random_models.hpp"

#include "solver/tests/alloc_counter.hpp"

namespace {
long allocations() { return heavesim::testutil::allocationCount(); }
}  // namespace

using namespace heavesim;

namespace {

Mat6 rodInertia(double m, double length, const Vec3& com) {
  const double I = m * length * length / 12.0;
  return rigidInertia(m, com, Vec3(1e-4 * I + I, I, I).asDiagonal());
}

SE3 at(double x, double y, double z = 0.0) { return SE3(Mat3::Identity(), Vec3(x, y, z)); }

// Four-bar: ground pivots O = (0,0) and D = (d,0); crank a (body 1, absolute angle th2), coupler b
// (body 2 on the crank tip, relative angle), rocker c (body 3 about D, absolute angle th4).
// Closure: revolute between the coupler tip (b,0) and the rocker tip (c,0).
struct FourBar {
  double a = 0.3, b = 1.0, c = 0.8, d = 0.9;
  Model model;
  std::vector<LoopClosure> closures;
  FourBar() {
    model.gravity = Vec3(0, -9.81, 0);
    model.addBody(0, Joint::revolute(Vec3::UnitZ()), rodInertia(1.0, a, Vec3(a / 2, 0, 0)), "crank");
    model.addBody(1, Joint::revolute(Vec3::UnitZ(), at(a, 0)), rodInertia(2.0, b, Vec3(b / 2, 0, 0)), "coupler");
    model.addBody(0, Joint::revolute(Vec3::UnitZ(), at(d, 0)), rodInertia(1.5, c, Vec3(c / 2, 0, 0)), "rocker");
    closures.push_back({"coupler-rocker", ClosureType::Revolute, 2, at(b, 0), 3, at(c, 0)});
  }
  /// Assembles `sys` (built from this model and closures) on the open branch at crank angle
  /// 0.4 rad, crank held, crank rate `crank_rate` (rad/s).
  AssemblyResult assemble(ConstrainedMultibody& sys, double crank_rate) const {
    double th3, th4;
    angles(0.4, th3, th4);
    AssemblyOptions opt;
    opt.held = {0};
    return sys.assemble(Eigen::Vector3d(0.4, th3 - 0.4, th4), Eigen::Vector3d(crank_rate, 0, 0), opt);
  }
  // open-branch analytic position: coupler and rocker absolute angles for crank angle th2
  void angles(double th2, double& th3, double& th4) const {
    const Eigen::Vector2d A(a * std::cos(th2), a * std::sin(th2)), D(d, 0.0);
    const Eigen::Vector2d AD = D - A;
    const double e = AD.norm();
    // triangle A-B-D with |AB| = b, |BD| = c: angle at A between AD and AB
    const double alpha = std::acos((b * b + e * e - c * c) / (2 * b * e));
    const double phi = std::atan2(AD.y(), AD.x());
    th3 = phi + alpha;  // B above the line A-D
    const Eigen::Vector2d B = A + b * Eigen::Vector2d(std::cos(th3), std::sin(th3));
    th4 = std::atan2(B.y() - D.y(), B.x() - D.x());
  }
};

double wrap(double x) { return std::remainder(x, 2 * M_PI); }

}  // namespace

TEST(Constraints, JacobianAndBiasMatchFiniteDifferencesOnRandomTrees) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 4; ++trial) {
    testmodels::RandomTreeOptions o;
    o.nbodies = 7;
    Model model = testmodels::randomTree(rng, o);
    std::vector<LoopClosure> closures;
    const ClosureType types[] = {ClosureType::Revolute, ClosureType::Prismatic, ClosureType::Spherical,
                                 ClosureType::Fixed, ClosureType::InPlane};
    for (int k = 0; k < 5; ++k) {
      std::uniform_int_distribution<int> pick(0, model.nbodies() - 1);
      int a = pick(rng), b = pick(rng);
      while (b == a) b = pick(rng);
      closures.push_back({"c" + std::to_string(k), types[k], a, testmodels::randomTransform(rng), b,
                          testmodels::randomTransform(rng)});
    }
    ConstraintSet set(model, closures);
    EXPECT_EQ(set.nrows(), 5 + 5 + 3 + 6 + 1);
    Data data(model);
    ConstraintData cd(model, set);
    const Eigen::VectorXd q = testmodels::randomConfiguration(rng, model);
    const Eigen::VectorXd v = testmodels::randomVector(rng, model.nv);
    forwardKinematics(model, data, q, v, Eigen::VectorXd::Zero(model.nv));
    evaluateConstraints(model, data, set, cd, true, true);
    const Eigen::MatrixXd G = cd.G_all;
    const Eigen::VectorXd bias = cd.bias_all;
    // along the constant-velocity path q(t) = q (+) v t: dg/dt = G v, d(G v)/dt = Gdot v
    const double h = 1e-5;
    Eigen::VectorXd qp(model.nq), qm(model.nq);
    integrateConfiguration(model, q, v, h, qp);
    integrateConfiguration(model, q, v, -h, qm);
    forwardKinematics(model, data, qp);
    evaluateConstraints(model, data, set, cd, true, false);
    const Eigen::VectorXd gp = cd.g_all, Gvp = cd.G_all * v;
    forwardKinematics(model, data, qm);
    evaluateConstraints(model, data, set, cd, true, false);
    const Eigen::VectorXd gm = cd.g_all, Gvm = cd.G_all * v;
    const Eigen::VectorXd dg = (gp - gm) / (2 * h), dGv = (Gvp - Gvm) / (2 * h);
    const Eigen::VectorXd Gv = G * v;
    for (int r = 0; r < set.nrows(); ++r) {
      EXPECT_NEAR(Gv[r], dg[r], 1e-7 * (1.0 + std::abs(Gv[r]))) << set.describe(r);
      EXPECT_NEAR(bias[r], dGv[r], 1e-6 * (1.0 + std::abs(bias[r]))) << set.describe(r);
    }
  }
}

TEST(Constraints, FourBarRedundantRowsDroppedAndReported) {
  FourBar fb;
  ConstrainedMultibody sys(fb.model, fb.closures, {});
  double th3, th4;
  fb.angles(0.7, th3, th4);
  Eigen::Vector3d q(0.7, th3 - 0.7 + 0.05, th4 - 0.04);  // approximate guess
  AssemblyOptions opt;
  opt.held = {0};
  const AssemblyResult r = sys.assemble(q, Eigen::Vector3d(1.0, 0, 0), opt);
  EXPECT_EQ(sys.constraints().nrows(), 5);
  EXPECT_EQ(r.redundancy.rank, 2);
  EXPECT_EQ(sys.nc(), 2);
  ASSERT_EQ(r.redundancy.messages.size(), 3u);
  EXPECT_EQ(r.redundancy.messages[0],
            "redundant constraint row dropped: closure 'coupler-rocker' (revolute): translation along world z");
  EXPECT_EQ(r.redundancy.messages[1],
            "redundant constraint row dropped: closure 'coupler-rocker' (revolute): rotation about joint x");
  EXPECT_EQ(r.redundancy.messages[2],
            "redundant constraint row dropped: closure 'coupler-rocker' (revolute): rotation about joint y");
  EXPECT_EQ(sys.rowName(0), "closure 'coupler-rocker' (revolute): translation along world x");
}

TEST(Constraints, FourBarAssemblyAndVelocityProjectionMatchAnalyticKinematics) {
  FourBar fb;
  for (double th2 : {0.0, 0.7, 2.0, -2.5}) {
    ConstrainedMultibody sys(fb.model, fb.closures, {});
    double th3, th4;
    fb.angles(th2, th3, th4);
    const double w2 = 1.7;
    AssemblyOptions opt;
    opt.held = {0};
    const AssemblyResult r =
        sys.assemble(Eigen::Vector3d(th2, th3 - th2 + 0.1, th4 + 0.08), Eigen::Vector3d(w2, 0.3, -0.2), opt);
    EXPECT_EQ(r.q[0], th2);
    EXPECT_NEAR(wrap(r.q[0] + r.q[1] - th3), 0.0, 1e-12);
    EXPECT_NEAR(wrap(r.q[2] - th4), 0.0, 1e-12);
    EXPECT_LT(r.residual, 1e-13);
    // velocity closure: w3 = a w2 sin(th4 - th2) / (b sin(th3 - th4)), w4 = a w2 sin(th2 - th3) / (c sin(th4 - th3))
    const double w3 = fb.a * w2 * std::sin(th4 - th2) / (fb.b * std::sin(th3 - th4));
    const double w4 = fb.a * w2 * std::sin(th2 - th3) / (fb.c * std::sin(th4 - th3));
    EXPECT_EQ(r.v[0], w2);
    EXPECT_NEAR(r.v[0] + r.v[1], w3, 1e-12);
    EXPECT_NEAR(r.v[2], w4, 1e-12);
  }
}

TEST(Constraints, UnassemblableMechanismIsReported) {
  FourBar fb;
  // coupler 0.2 m, rocker 0.1 m: |A D| >= d - a = 0.6 m > b + c = 0.3 m, the loop cannot close
  fb.closures[0].X_a_joint = at(0.2, 0);
  fb.closures[0].X_b_joint = at(0.1, 0);
  Model m = fb.model;
  ConstrainedMultibody sys(m, fb.closures, {});
  try {
    sys.assemble(Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::Vector3d::Zero());
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("cannot assemble the mechanism"), std::string::npos) << s;
    EXPECT_NE(s.find("closure 'coupler-rocker'"), std::string::npos) << s;
  }
  // the crank held where the loop cannot close although other crank angles would
  FourBar fb2;
  fb2.a = 0.6;
  fb2.closures.clear();
  Model m2;
  m2.addBody(0, Joint::revolute(Vec3::UnitZ()), rodInertia(1.0, 0.6, Vec3(0.3, 0, 0)), "crank");
  m2.addBody(1, Joint::revolute(Vec3::UnitZ(), at(0.6, 0)), rodInertia(2.0, 0.2, Vec3(0.1, 0, 0)), "coupler");
  m2.addBody(0, Joint::revolute(Vec3::UnitZ(), at(0.9, 0)), rodInertia(1.5, 0.2, Vec3(0.1, 0, 0)), "rocker");
  ConstrainedMultibody sys2(m2, {{"tip", ClosureType::Revolute, 2, at(0.2, 0), 3, at(0.2, 0)}}, {});
  AssemblyOptions held;
  held.held = {0};
  try {
    sys2.assemble(Eigen::Vector3d(M_PI, 0.0, 0.0), Eigen::Vector3d::Zero(), held);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("held coordinates may over-determine it"), std::string::npos) << e.what();
  }
}

TEST(Constraints, BadInputIsRejectedWithClearMessages) {
  FourBar fb;
  auto expectMessage = [&](std::vector<LoopClosure> c, const std::string& text) {
    try {
      ConstraintSet s(fb.model, c);
      FAIL() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expectMessage({{"x", ClosureType::Revolute, 2, SE3(), 9, SE3()}}, "loop closure 0 'x': body index 9 outside 0..3");
  expectMessage({{"x", ClosureType::Revolute, 2, SE3(), 2, SE3()}}, "connects body 2 to itself");
  expectMessage({{"x", ClosureType::Fixed, 1, SE3(), 2, SE3()}, {"x", ClosureType::Fixed, 1, SE3(), 3, SE3()}},
                "loop closure 1 'x': duplicate name");
  expectMessage({{"", ClosureType::Fixed, 1, SE3(), 2, SE3()}}, "needs a name");
  expectMessage({{"skew", ClosureType::Fixed, 1, SE3(2.0 * Mat3::Identity(), Vec3::Zero()), 2, SE3()}},
                "joint frame orientation is not a rotation matrix");
  ConstrainedMultibody sys(fb.model, fb.closures, {});
  AssemblyOptions opt;
  opt.held = {5};
  try {
    sys.assemble(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), opt);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("held coordinate 5 is not a velocity index 0..2"), std::string::npos) << e.what();
  }
  try {
    sys.assemble(Eigen::Vector2d::Zero(), Eigen::Vector3d::Zero());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q has 2 entries (model nq = 3)"), std::string::npos) << e.what();
  }
}

namespace {

// Slider-crank: crank r (body 1 about O), rod l (body 2 on the crank tip), slider (body 3,
// prismatic along world x). Closure: revolute between the rod tip and the slider.
// Analytic: x = r cos th + sqrt(l^2 - r^2 sin^2 th), xdot = -r w sin th (1 + r cos th / sqrt(...)).
struct SliderCrank {
  double r = 0.2, l = 0.7;
  Model model;
  std::vector<LoopClosure> closures;
  explicit SliderCrank(bool prismatic_closure) {
    model.gravity = Vec3(0, -9.81, 0);
    model.addBody(0, Joint::revolute(Vec3::UnitZ()), rodInertia(1.0, r, Vec3(r / 2, 0, 0)), "crank");
    model.addBody(1, Joint::revolute(Vec3::UnitZ(), at(r, 0)), rodInertia(1.5, l, Vec3(l / 2, 0, 0)), "rod");
    if (!prismatic_closure) {
      model.addBody(0, Joint::prismatic(Vec3::UnitX()), rigidInertia(0.8, Vec3::Zero(), 1e-3 * Mat3::Identity()),
                    "slider");
      closures.push_back({"rod-slider", ClosureType::Revolute, 2, at(l, 0), 3, SE3()});
    } else {
      // slider hinged to the rod in the tree; the guide is a prismatic closure to the world
      // (joint z axis of the ground frame along world x)
      model.addBody(2, Joint::revolute(Vec3::UnitZ(), at(l, 0)),
                    rigidInertia(0.8, Vec3::Zero(), 1e-3 * Mat3::Identity()), "slider");
      const Mat3 z_along_x = axisAngle(Vec3::UnitY(), M_PI / 2);
      closures.push_back({"guide", ClosureType::Prismatic, 0, SE3(z_along_x, Vec3::Zero()), 3,
                          SE3(z_along_x, Vec3::Zero())});
    }
  }
  double x(double th) const { return r * std::cos(th) + std::sqrt(l * l - r * r * std::sin(th) * std::sin(th)); }
  double xdot(double th, double w) const {
    const double s = std::sqrt(l * l - r * r * std::sin(th) * std::sin(th));
    return -r * w * std::sin(th) * (1.0 + r * std::cos(th) / s);
  }
};

}  // namespace

TEST(Constraints, SliderCrankBothClosureTypesMatchAnalyticKinematics) {
  for (bool prismatic : {false, true}) {
    SliderCrank sc(prismatic);
    ConstrainedMultibody sys(sc.model, sc.closures, {});
    const double th = 0.9, w = -2.3;
    const double phi = std::asin(-sc.r * std::sin(th) / sc.l);  // rod absolute angle
    Eigen::Vector3d q0(th, phi - th + 0.05, prismatic ? -(phi - 0.03) : sc.x(th) + 0.02);
    AssemblyOptions opt;
    opt.held = {0};
    const AssemblyResult r = sys.assemble(q0, Eigen::Vector3d(w, 0, 0), opt);
    EXPECT_EQ(sys.nc(), 2) << (prismatic ? "prismatic" : "revolute");
    forwardKinematics(sys.model(), sys.data(), r.q, r.v);
    const Vec3 p = pointPosition(sys.data(), 3, Vec3::Zero());
    const Vec3 pv = pointVelocity(sys.data(), 3, Vec3::Zero());
    EXPECT_NEAR(p.x(), sc.x(th), 1e-12);
    EXPECT_NEAR(p.y(), 0.0, 1e-12);
    EXPECT_NEAR(pv.x(), sc.xdot(th, w), 1e-12);
    EXPECT_NEAR(pv.y(), 0.0, 1e-12);
  }
}

TEST(Constraints, FourBarIdaAndOdeAgreeConserveEnergyAndFollowAnalyticKinematics) {
  FourBar fb;
  ConstrainedMultibody sys(fb.model, fb.closures, {});
  const AssemblyResult as = fb.assemble(sys, 3.0);
  auto energy = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    forwardKinematics(sys.model(), sys.data(), q, v);
    return kineticEnergy(sys.model(), sys.data()) + potentialEnergy(sys.model(), sys.data());
  };
  const double E0 = energy(as.q, as.v);
  const std::vector<double> times = outputTimes(0.0, 2.0, 0.1);

  // reference: the ODE path with CVODE BDF at rtol = atol = 1e-13
  std::vector<Eigen::VectorXd> ref;
  {
    ConstrainedOde ode(sys, 20.0, 20.0);
    IntegratorOptions iopt;
    iopt.rtol = 1e-13;
    iopt.atol = 1e-13;
    integrate(ode, ode.state(as.q, as.v), times, iopt, [&](double, const Eigen::VectorXd& x) { ref.push_back(x.head(3)); });
  }
  // DAE with IDA, dense and KLU linear solvers
  ConstrainedDae dae(sys);
  Eigen::VectorXd y0, yp0;
  dae.initialValues(0.0, as.q, as.v, y0, yp0);
  for (LinearSolver ls : {LinearSolver::Dense, LinearSolver::Klu}) {
    DaeOptions dopt;
    dopt.rtol = 1e-10;
    dopt.atol = 1e-10;
    dopt.atol_per_component = dae.absoluteTolerances(1e-10, 1.0);
    dopt.linear_solver = ls;
    double max_g = 0.0, max_dE = 0.0, max_kin = 0.0, max_dq = 0.0, swing = 0.0;
    size_t k = 0;
    integrateDae(dae, y0, yp0, times, dopt, [&](double, const Eigen::VectorXd& y, const Eigen::VectorXd&) {
      const Eigen::VectorXd q = y.head(3), v = y.segment(3, 3);
      max_dq = std::max(max_dq, (q - ref[k++]).cwiseAbs().maxCoeff());
      swing = std::max(swing, std::abs(q[0] - as.q[0]));
      max_g = std::max(max_g, sys.positionResidual(q));
      max_dE = std::max(max_dE, std::abs(energy(q, v) - E0));
      double a3, a4;
      fb.angles(q[0], a3, a4);
      max_kin = std::max({max_kin, std::abs(wrap(q[0] + q[1] - a3)), std::abs(wrap(q[2] - a4))});
    });
    const char* name = ls == LinearSolver::Dense ? "dense" : "klu";
    EXPECT_GT(swing, 0.5) << name;  // the mechanism really moves
    EXPECT_LT(max_g, 1e-10) << name;
    EXPECT_LT(max_kin, 1e-9) << name;  // positions follow the analytic loop closure
    EXPECT_LT(max_dE, 1e-7 * std::abs(E0)) << name;
    // global error of a 2 s run at rtol 1e-10 (measured ~5e-8)
    EXPECT_LT(max_dq, 1e-6) << name;
  }
  // ODE with CVODE BDF and Baumgarte stabilisation at the same tolerance
  ConstrainedOde ode(sys, 20.0, 20.0);
  IntegratorOptions iopt;
  iopt.method = Method::CvodeBdf;
  iopt.rtol = 1e-10;
  iopt.atol = 1e-10;
  size_t k = 0;
  double dq = 0.0, max_g_ode = 0.0;
  integrate(ode, ode.state(as.q, as.v), times, iopt, [&](double, const Eigen::VectorXd& x) {
    dq = std::max(dq, (x.head(3) - ref[k++]).cwiseAbs().maxCoeff());
    max_g_ode = std::max(max_g_ode, sys.positionResidual(x.head(3)));
  });
  EXPECT_LT(dq, 1e-6);
  EXPECT_LT(max_g_ode, 1e-8);  // Baumgarte keeps the drift at the tolerance level
}

TEST(Constraints, RightHandSideAndResidualDoNotAllocate) {
  SliderCrank sc(true);
  auto spring = std::make_shared<PointToPointSpring>(2, Vec3(0.3, 0, 0), 0, Vec3(0.1, 0.5, 0), 50.0, 0.3, 0.5);
  ConstrainedMultibody sys(sc.model, sc.closures, {spring, std::make_shared<ConstantJointForce>(0, 1.5)});
  AssemblyOptions opt;
  opt.held = {0};
  const AssemblyResult r = sys.assemble(Eigen::Vector3d(0.9, -1.2, 0.3), Eigen::Vector3d(1.0, 0, 0), opt);
  ConstrainedOde ode(sys, 5.0, 5.0);
  ConstrainedDae dae(sys);
  Eigen::VectorXd x = ode.state(r.q, r.v), xdot(x.size()), y, yp;
  dae.initialValues(0.0, r.q, r.v, y, yp);
  Eigen::VectorXd res(y.size());
  Eigen::VectorXd q = r.q, v = r.v;
  ode.rhs(0.0, x.data(), xdot.data());  // warm up
  const long before = allocations();
  ode.rhs(0.1, x.data(), xdot.data());
  dae.residual(0.1, y.data(), yp.data(), res.data());
  sys.project(q, v);
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-9);  // consistent initial values satisfy the DAE
}

TEST(Constraints, CoordinateProjectionRemovesDriftOfTheUnstabilisedOde) {
  FourBar fb;
  ConstrainedMultibody sys(fb.model, fb.closures, {});
  const AssemblyResult as = fb.assemble(sys, 3.0);
  ConstrainedOde ode(sys);  // no Baumgarte: the position constraint drifts
  IntegratorOptions iopt;
  iopt.method = Method::RK4;
  iopt.dt = 2e-3;
  const std::vector<double> times = outputTimes(0.0, 5.0, 0.05);
  double drift_free = 0.0, drift_proj = 0.0, g_after = 0.0, gv_after = 0.0;
  integrateConstrained(ode, ode.state(as.q, as.v), times, iopt, false, [](double, const Eigen::VectorXd&) {},
                       &drift_free);
  const IntegratorStats st = integrateConstrained(
      ode, ode.state(as.q, as.v), times, iopt, true,
      [&](double, const Eigen::VectorXd& x) {
        g_after = std::max(g_after, sys.positionResidual(x.head(3)));
        gv_after = std::max(gv_after, sys.velocityResidual(x.head(3), x.tail(3)));
      },
      &drift_proj);
  EXPECT_EQ(st.steps, 2500);  // 100 intervals of 0.05 s at 2e-3 s
  EXPECT_GT(drift_free, 1e-9);            // RK4 truncation error accumulates in g
  EXPECT_LT(drift_proj, 0.1 * drift_free);  // projected: only one interval's drift at a time
  EXPECT_LT(g_after, 1e-14);
  EXPECT_LT(gv_after, 1e-12);
}

namespace {
// An extra differential state driving a force: a first-order actuator lag F' = (u(t) - F) / tau
// with the ramp input u = U t, pushing a free slider of mass m (no closures). Closed form from rest:
//   F = U (t - tau + tau e^{-t/tau}),  x = U/m (t^3/6 - tau t^2/2 + tau^2 t - tau^3 (1 - e^{-t/tau})).
struct LagInput {
  double force = 0.0;  ///< N
};
class LagForce : public AppliedForces {
 public:
  explicit LagForce(const LagInput& in) : in_(in) {}
  void apply(double, const Model&, const Data&, const ConstVecRef&, const ConstVecRef&, VecRef tau,
             Force*) const override {
    tau[0] += in_.force;
  }

 private:
  const LagInput& in_;
};
class LagState : public ExtraStates {
 public:
  LagState(LagInput& in, double U, double tau) : in_(in), U_(U), tau_(tau) {}
  int size() const override { return 1; }
  void evaluate(double t, const ConstVecRef&, const ConstVecRef&, const double* e, double* e_rate) override {
    in_.force = e[0];
    e_rate[0] = (U_ * t - e[0]) / tau_;
  }

 private:
  LagInput& in_;
  double U_, tau_;
};
}  // namespace

TEST(Constraints, DaeWithExtraStatesLagForceClosedForm) {
  const double m = 2.5, U = 3.0, tau = 0.4;
  Model model;
  model.gravity = Vec3::Zero();
  model.addBody(0, Joint::prismatic(Vec3::UnitX()), rigidInertia(m, Vec3::Zero(), (m * Mat3::Identity()).eval()),
                "slider");
  LagInput in;
  ConstrainedMultibody sys(model, {}, {std::make_shared<LagForce>(in)});
  LagState lag(in, U, tau);
  ConstrainedDae dae(sys, &lag);
  ASSERT_EQ(dae.size(), 3);  // q, v, F
  EXPECT_EQ(dae.extraOffset(), 2);
  EXPECT_EQ(dae.multiplierOffset(), 3);
  double id[3];
  dae.differentialIds(id);
  EXPECT_EQ(id[2], 1.0);
  Eigen::VectorXd y0, yp0;
  dae.initialValues(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), y0, yp0);
  EXPECT_THROW(dae.initialValues(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), y0, yp0),
               std::invalid_argument);  // the extra state's initial value is missing
  for (LinearSolver ls : {LinearSolver::Dense, LinearSolver::Klu}) {  // KLU on the default (dense) extras pattern
    DaeOptions opt;
    opt.rtol = 1e-10;
    opt.atol = 1e-12;
    opt.linear_solver = ls;
    double err_x = 0.0, err_f = 0.0;
    integrateDae(dae, y0, yp0, outputTimes(0.0, 2.0, 0.1), opt,
                 [&](double t, const Eigen::VectorXd& y, const Eigen::VectorXd&) {
                   const double ex = std::exp(-t / tau);
                   const double x = U / m * (t * t * t / 6 - tau * t * t / 2 + tau * tau * t - tau * tau * tau * (1 - ex));
                   err_x = std::max(err_x, std::abs(y[0] - x));
                   err_f = std::max(err_f, std::abs(y[2] - U * (t - tau + tau * ex)));
                 });
    EXPECT_LT(err_x, 1e-7) << (ls == LinearSolver::Klu ? "klu" : "dense");
    EXPECT_LT(err_f, 1e-7) << (ls == LinearSolver::Klu ? "klu" : "dense");
  }
  EXPECT_EQ(dae.componentName(2), "e[0]");
}

// The active-row evaluation (evaluateActiveConstraints, used by ConstrainedMultibody) gives the
// rows of the all-rows evaluation bit for bit, and the partitioned accelerations (coordinate
// partitioning with the written-out small LU and Cholesky factorisations) solve the KKT system
// M qdd + G^T lambda = f, G qdd = -Gdot v - 2 alpha G v - beta^2 g, off the constraint manifold
// (g != 0) and at velocities not tangent to it: four-bar (3 of 5 rows dropped) and slider-crank.
TEST(Constraints, ActiveRowsAndPartitionedAccelerationsSolveTheKktSystem) {
  FourBar fb;
  SliderCrank sc(true);
  auto spring = std::make_shared<PointToPointSpring>(2, Vec3(0.3, 0, 0), 0, Vec3(0.1, 0.5, 0), 50.0, 0.3, 0.5);
  struct Mech {
    ConstrainedMultibody sys;
    Eigen::Vector3d q0;
  };
  double th3, th4;
  fb.angles(0.4, th3, th4);
  std::vector<Mech> mechs;
  mechs.push_back({ConstrainedMultibody(fb.model, fb.closures, {}), Eigen::Vector3d(0.4, th3 - 0.4, th4)});
  mechs.push_back({ConstrainedMultibody(sc.model, sc.closures, {spring}), Eigen::Vector3d(0.9, -1.2, 0.3)});
  std::mt19937 rng(11);
  for (Mech& m : mechs) {
    ConstrainedMultibody& sys = m.sys;
    AssemblyOptions opt;
    opt.held = {0};
    const AssemblyResult as = sys.assemble(m.q0, Eigen::Vector3d(1.0, 0, 0), opt);
    const int nv = sys.model().nv, nc = sys.nc();
    ASSERT_LT(nc, sys.constraints().nrows());  // redundant rows were dropped
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = as.q + 1e-3 * testmodels::randomVector(rng, nv);
      const Eigen::VectorXd v = testmodels::randomVector(rng, nv, 2.0);
      const double alpha = 2.0, beta = 3.0;
      Eigen::VectorXd qdd(nv), lambda(nc);
      sys.accelerations(0.1, q, v, alpha, beta, qdd, lambda);
      EXPECT_TRUE(sys.lastSolvePartitioned());  // not the KKT LU fallback
      const Eigen::MatrixXd& M = sys.massMatrix();
      const Eigen::MatrixXd& G = sys.G();
      const Eigen::VectorXd res_v = M * qdd + G.transpose() * lambda - sys.forces();
      const Eigen::VectorXd res_c = G * qdd + sys.gdotv() + 2.0 * alpha * (G * v) + beta * beta * sys.g();
      const double scale = 1.0 + M.cwiseAbs().maxCoeff() * qdd.cwiseAbs().maxCoeff() + sys.forces().cwiseAbs().maxCoeff();
      EXPECT_LT(res_v.cwiseAbs().maxCoeff(), 1e-12 * scale);
      EXPECT_LT(res_c.cwiseAbs().maxCoeff(), 1e-12 * (1.0 + G.cwiseAbs().maxCoeff() * qdd.cwiseAbs().maxCoeff()));
      // active rows: the same numbers as the all-rows evaluation (kinematics of q, v, 0)
      Data& d = sys.data();
      forwardKinematics(sys.model(), d, q, v, Eigen::VectorXd::Zero(nv));
      ConstraintData cd(sys.model(), sys.constraints());
      evaluateConstraints(sys.model(), d, sys.constraints(), cd, true, true);
      Eigen::VectorXd g_all(nc), b_all(nc), g_act(nc), b_act(nc);
      Eigen::MatrixXd G_all(nc, nv), G_act(nc, nv);
      gatherActive(sys.constraints(), cd.g_all, g_all);
      gatherActive(sys.constraints(), cd.G_all, G_all);
      gatherActive(sys.constraints(), cd.bias_all, b_all);
      evaluateActiveConstraints(sys.model(), d, sys.constraints(), cd, true, true, g_act, G_act, b_act);
      EXPECT_EQ(g_act, g_all);
      EXPECT_EQ(G_act, G_all);
      EXPECT_EQ(b_act, b_all);
    }
  }
}

// Where the dependent columns G_d chosen at assembly are singular but G is not (a four-bar
// configuration with those two columns parallel), the accelerations fall back to the KKT LU and
// are the KKT solution (checked with an independent full-pivoting LU); close to it the partitioned
// solve gives the same. With G itself singular (crank, coupler and rocker along one line) the
// error is reported.
TEST(Constraints, SingularDependentColumnsFallBackToTheKktSolution) {
  FourBar fb;
  ConstrainedMultibody sys(fb.model, fb.closures, {});
  fb.assemble(sys, 1.0);
  double th3, th4;
  fb.angles(0.4, th3, th4);
  const int nv = sys.model().nv, nc = sys.nc();
  ASSERT_EQ(nc, 2);
  ASSERT_EQ(sys.dependentColumns().size(), 2u);
  const int d0 = sys.dependentColumns()[0], d1 = sys.dependentColumns()[1];
  // q = (crank angle th2, coupler angle relative to the crank phi, rocker angle th4); the closure's
  // columns are z x (B - O) (crank), z x (B - A) (coupler), -z x (B_r - D) (rocker)
  const double th2 = 0.4, phi = th3 - 0.4;
  Eigen::Vector3d q_sing;
  if ((d0 == 1 && d1 == 2) || (d0 == 2 && d1 == 1)) {
    q_sing = Eigen::Vector3d(th2, phi, th2 + phi);  // rocker parallel to the coupler
  } else if ((d0 == 0 && d1 == 2) || (d0 == 2 && d1 == 0)) {
    const Eigen::Vector2d B = fb.a * Eigen::Vector2d(std::cos(th2), std::sin(th2)) +
                              fb.b * Eigen::Vector2d(std::cos(th2 + phi), std::sin(th2 + phi));
    q_sing = Eigen::Vector3d(th2, phi, std::atan2(B.y(), B.x()));  // rocker parallel to O-B
  } else {
    q_sing = Eigen::Vector3d(th2, 0.0, th4);  // coupler along the crank: O-B parallel to A-B
  }
  const Eigen::Vector3d v(1.0, -0.5, 0.7);
  const double alpha = 2.0, beta = 3.0;
  for (const double offset : {0.0, 0.1}) {
    const Eigen::Vector3d q = q_sing + Eigen::Vector3d(0.0, 0.0, offset);
    Eigen::VectorXd qdd(nv), lambda(nc);
    sys.accelerations(0.0, q, v, alpha, beta, qdd, lambda);
    EXPECT_EQ(sys.lastSolvePartitioned(), offset != 0.0) << "offset " << offset;
    const Eigen::MatrixXd& G = sys.G();
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv + nc, nv + nc);
    K.topLeftCorner(nv, nv) = sys.massMatrix();
    K.topRightCorner(nv, nc) = G.transpose();
    K.bottomLeftCorner(nc, nv) = G;
    Eigen::VectorXd rhs(nv + nc);
    rhs << sys.forces(), -sys.gdotv() - 2.0 * alpha * (G * v) - beta * beta * sys.g();
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    ASSERT_EQ(lu.rank(), nv + nc) << "offset " << offset;
    const Eigen::VectorXd x = lu.solve(rhs);
    EXPECT_LT((qdd - x.head(nv)).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + x.head(nv).cwiseAbs().maxCoeff())) << offset;
    EXPECT_LT((lambda - x.tail(nc)).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + x.tail(nc).cwiseAbs().maxCoeff())) << offset;
  }
  // G of rank 1: every column is z x (the common line), no solution to report
  Eigen::VectorXd qdd(nv), lambda(nc);
  try {
    sys.accelerations(0.0, Eigen::Vector3d(0.0, 0.0, 0.0), v, alpha, beta, qdd, lambda);
    ADD_FAILURE() << "accepted: qdd = " << qdd.transpose();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "constrained accelerations are not finite (singular constraint Jacobian or mass matrix?)");
  }
  EXPECT_FALSE(sys.lastSolvePartitioned());
}
