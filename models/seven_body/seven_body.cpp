#include "models/seven_body/seven_body.hpp"

#include <chrono>
#include <stdexcept>

namespace heavesim::seven_body {

namespace {
// data of reference/seven_body.md (SI)
constexpr double m1 = 0.04325, m2 = 0.00365, m3 = 0.02373, m4 = 0.00706, m5 = 0.07050, m6 = 0.00706,
                 m7 = 0.05498;
constexpr double I1 = 2.194e-6, I2 = 4.410e-7, I3 = 5.255e-6, I4 = 5.667e-7, I5 = 1.169e-5, I6 = 5.667e-7,
                 I7 = 1.912e-5;
constexpr double xa = -0.06934, ya = -0.00227, xb = -0.03635, yb = 0.03273, xc = 0.014, yc = 0.072;
constexpr double d = 0.028, da = 0.0115, e = 0.02, ea = 0.01421, rr = 0.007, ra = 0.00092, ss = 0.035,
                 sa = 0.01874, sb = 0.01043, sc = 0.018, sd = 0.02, ta = 0.02308, tb = 0.00916, u = 0.04,
                 ua = 0.01228, ub = 0.00449, zf = 0.02, zt = 0.04, fa = 0.01421;
constexpr double c0 = 4530.0, l0 = 0.07785, mom = 0.033;

SE3 at(double x, double y) { return SE3(Mat3::Identity(), Vec3(x, y, 0.0)); }

// planar body: rotational inertia Iz about the centre of mass for the in-plane rotation; the
// out-of-plane moments (which planar motion never excites) are set to Iz as well
Mat6 body(double m, double Iz, double cx, double cy) { return rigidInertia(m, Vec3(cx, cy, 0.0), Iz * Mat3::Identity()); }
}  // namespace

const std::array<const char*, 7> kAngleNames = {"beta", "Theta", "gamma", "Phi", "delta", "Omega", "epsilon"};
// kernel order: beta, Theta, gamma, delta, Phi, epsilon, Omega
const std::array<int, 7> kKernelIndex = {0, 1, 2, 4, 3, 6, 5};

Angles toLiterature(const Eigen::VectorXd& qk) {
  Angles q;
  for (int i = 0; i < 7; ++i) q[i] = qk[kKernelIndex[static_cast<size_t>(i)]];
  return q;
}

Eigen::VectorXd fromLiterature(const Angles& q) {
  Eigen::VectorXd qk(7);
  for (int i = 0; i < 7; ++i) qk[kKernelIndex[static_cast<size_t>(i)]] = q[i];
  return qk;
}

Angles initialAngles() {
  Angles q;
  q << -0.0617138900142764496358948458001, 0.0, 0.455279819163070380255912382449,
      0.222668390165885884674473185609, 0.487364979543842550225598953530, -0.222668390165885884674473185609,
      1.23054744454982119249735015568;
  return q;
}

std::unique_ptr<ConstrainedMultibody> build(AssemblyResult* assembly) {
  Model model;
  model.gravity.setZero();
  const Vec3 z = Vec3::UnitZ();
  // Body frames: origin at the joint, x axis along the body's literature angle. Centres of mass
  // are placed as the closed-form mass matrix requires: body 2 at -da along x (towards F),
  // body 4 at -(e - ea) along y (towards F), body 6 at (zf - fa) along x (towards F); bodies
  // 1, 3, 5, 7 rotate about fixed points, so only their distances ra, |(sa, sb)|, |(ta, tb)|,
  // |(ua, ub)| enter.
  const int b1 = model.addBody(0, Joint::revolute(z), body(m1, I1, ra, 0.0), "body1");              // beta
  const int b2 = model.addBody(b1, Joint::revolute(z, at(rr, 0.0)), body(m2, I2, -da, 0.0), "body2");  // Theta
  const int b3 = model.addBody(0, Joint::revolute(z, at(xb, yb)), body(m3, I3, sa, sb), "body3");    // gamma
  const int b5 = model.addBody(0, Joint::revolute(z, at(xa, ya)), body(m5, I5, ta, tb), "body5");    // delta
  const int b4 = model.addBody(b5, Joint::revolute(z, at(zt, 0.0)), body(m4, I4, 0.0, -(e - ea)), "body4");  // Phi
  const int b7 = model.addBody(0, Joint::revolute(z, at(xa, ya)), body(m7, I7, ua, ub), "body7");    // epsilon
  const int b6 = model.addBody(b7, Joint::revolute(z, at(0.0, -u)), body(m6, I6, zf - fa, 0.0), "body6");  // Omega
  // point F: (-d, 0) on body 2, (0, -ss) on body 3, (0, -e) on body 4, (zf, 0) on body 6. Body 2
  // is the second body of each closure so that g = p_F(body 2) - p_F(other), the literature's g.
  std::vector<LoopClosure> closures = {
      {"F body3-body2", ClosureType::Revolute, b3, at(0.0, -ss), b2, at(-d, 0.0)},
      {"F body4-body2", ClosureType::Revolute, b4, at(0.0, -e), b2, at(-d, 0.0)},
      {"F body6-body2", ClosureType::Revolute, b6, at(zf, 0.0), b2, at(-d, 0.0)},
  };
  std::vector<std::shared_ptr<const AppliedForces>> forces = {
      std::make_shared<PointToPointSpring>(b3, Vec3(sd, -sc, 0.0), 0, Vec3(xc, yc, 0.0), c0, l0),
      std::make_shared<ConstantJointForce>(model.idx_v[b1], mom),
  };
  auto sys = std::make_unique<ConstrainedMultibody>(std::move(model), std::move(closures), std::move(forces));
  AssemblyOptions opt;
  opt.held = {0};  // beta
  AssemblyResult r = sys->assemble(fromLiterature(initialAngles()), Eigen::VectorXd::Zero(7), opt);
  if (assembly) *assembly = std::move(r);
  return sys;
}

const char* integratorName(Integrator m) {
  switch (m) {
    case Integrator::Ida: return "ida";
    case Integrator::CvodeBdf: return "cvode-bdf";
    case Integrator::CvodeAdams: return "cvode-adams";
    case Integrator::Rk4: return "rk4";
  }
  return "?";
}

Integrator parseIntegrator(const std::string& s) {
  for (Integrator m : {Integrator::Ida, Integrator::CvodeBdf, Integrator::CvodeAdams, Integrator::Rk4})
    if (s == integratorName(m)) return m;
  throw std::invalid_argument("unknown integrator '" + s + "' (expected ida, cvode-bdf, cvode-adams or rk4)");
}

RunResult run(const RunOptions& opt) {
  if (!(opt.t_end > 0.0)) throw std::invalid_argument("seven-body: end time must be > 0 s");
  if (opt.intervals < 1) throw std::invalid_argument("seven-body: need at least one output interval");
  auto sys = build();
  const Eigen::VectorXd q0 = fromLiterature(initialAngles()), v0 = Eigen::VectorXd::Zero(7);
  std::vector<double> times(static_cast<size_t>(opt.intervals) + 1);
  for (int k = 0; k <= opt.intervals; ++k) times[static_cast<size_t>(k)] = opt.t_end * k / opt.intervals;
  RunResult res;
  auto record = [&](double t, const Eigen::VectorXd& q) {
    res.t.push_back(t);
    res.q.push_back(toLiterature(q));
    res.max_constraint_residual = std::max(res.max_constraint_residual, sys->positionResidual(q));
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    if (opt.integrator == Integrator::Ida) {
      ConstrainedDae dae(*sys);
      Eigen::VectorXd y0, yp0;
      dae.initialValues(0.0, q0, v0, y0, yp0);
      DaeOptions d;
      d.rtol = opt.rtol;
      d.atol = opt.atol;
      d.atol_per_component = dae.absoluteTolerances(opt.atol, opt.multiplier_atol);
      d.linear_solver = opt.linear_solver;
      d.initial_step = opt.ida_initial_step;
      d.nonlinear_convergence = opt.ida_nonlinear_convergence;
      res.stats = integrateDae(dae, y0, yp0, times, d,
                               [&](double t, const Eigen::VectorXd& y, const Eigen::VectorXd&) { record(t, y.head(7)); });
    } else {
      ConstrainedOde ode(*sys, opt.baumgarte, opt.baumgarte);
      IntegratorOptions o;
      o.method = opt.integrator == Integrator::Rk4        ? Method::RK4
                 : opt.integrator == Integrator::CvodeBdf ? Method::CvodeBdf
                                                          : Method::CvodeAdams;
      o.rtol = opt.rtol;
      o.atol = opt.atol;
      o.dt = opt.dt;
      double drift = 0.0;
      try {
        res.stats = integrateConstrained(ode, ode.state(q0, v0), times, o, opt.project,
                                         [&](double t, const Eigen::VectorXd& x) { record(t, x.head(7)); }, &drift);
      } catch (...) {
        res.max_constraint_residual = std::max(res.max_constraint_residual, drift);
        throw;
      }
      res.max_constraint_residual = std::max(res.max_constraint_residual, drift);
    }
  } catch (const IntegrationError& err) {
    res.stats = err.stats;
    res.error = err.what();
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace heavesim::seven_body
