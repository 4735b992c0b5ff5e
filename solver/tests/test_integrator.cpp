#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>

#include "solver/multibody_system.hpp"
#include "solver/sundials_util.hpp"
#include "solver/tests/random_models.hpp"

using namespace heavesim;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
double ellipticK(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return kPi / (2.0 * a);
}

Model pendulum(double L, double mass) {
  Model m;
  m.addBody(0, Joint::revolute(Vec3::UnitY()), rigidInertia(mass, Vec3(0, 0, -L), Mat3::Zero()), "bob");
  return m;
}

/// Mean period from the upward zero crossings of coordinate k (linear interpolation).
double measuredPeriod(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> crossings;
  for (size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] < 0.0 && y[i] >= 0.0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
  if (crossings.size() < 2) return NAN;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

double pendulumPeriod(double theta0, const IntegratorOptions& opt, double t_end, double dt_out) {
  MultibodySystem sys(pendulum(2.0, 1.0));
  Eigen::VectorXd q(1), v(1);
  q << theta0;
  v << 0.0;
  std::vector<double> t, y;
  integrate(sys, sys.state(q, v), outputTimes(0.0, t_end, dt_out), opt, [&](double tt, const Eigen::VectorXd& x) {
    t.push_back(tt);
    y.push_back(x[0]);
  });
  return measuredPeriod(t, y);
}

IntegratorOptions tight(Method m = Method::CvodeBdf) {
  IntegratorOptions o;
  o.method = m;
  o.rtol = 1e-12;
  o.atol = 1e-12;
  return o;
}

}  // namespace

TEST(Pendulum, SmallAnglePeriod) {
  const double L = 2.0, g = 9.80665, theta0 = 0.01;
  const double T0 = 2 * kPi * std::sqrt(L / g);
  const double T = pendulumPeriod(theta0, tight(), 6 * T0, 1e-4);
  EXPECT_NEAR(T / T0, 1.0, 2e-5);  // small-angle formula (correction theta0^2/16 = 6e-6)
  EXPECT_NEAR(T, 4 * std::sqrt(L / g) * ellipticK(std::sin(theta0 / 2)), 1e-7 * T0);
}

TEST(Pendulum, LargeAmplitudePeriodMatchesEllipticIntegral) {
  const double L = 2.0, g = 9.80665, theta0 = 2.5;  // 143 degrees
  const double T_exact = 4 * std::sqrt(L / g) * ellipticK(std::sin(theta0 / 2));
  const double T = pendulumPeriod(theta0, tight(), 4.2 * T_exact, 1e-4);
  EXPECT_NEAR(T, T_exact, 1e-7 * T_exact);
  EXPECT_GT(T_exact / (2 * kPi * std::sqrt(L / g)), 1.5);  // far from the small-angle value
}

TEST(Energy, ConservativeChainConservesEnergyWithCvode) {
  std::mt19937 rng(5);
  Model chain = testmodels::randomRevoluteChain(rng, 5);
  MultibodySystem sys(chain);
  const Eigen::VectorXd q0 = testmodels::randomVector(rng, chain.nq, 1.0), v0 = testmodels::randomVector(rng, chain.nv, 1.0);
  Data& d = sys.data();
  auto energy = [&](const Eigen::VectorXd& x) {
    forwardKinematics(chain, d, x.head(chain.nq), x.tail(chain.nv));
    return std::pair{kineticEnergy(chain, d), potentialEnergy(chain, d)};
  };
  const auto [T0, V0] = energy(sys.state(q0, v0));
  const double E0 = T0 + V0, scale = T0 + std::abs(V0);
  double worst = 0.0;
  IntegratorOptions opt = tight();
  opt.rtol = 1e-13;
  opt.atol = 1e-13;
  integrate(sys, sys.state(q0, v0), outputTimes(0.0, 10.0, 0.01), opt, [&](double, const Eigen::VectorXd& x) {
    const auto [T, V] = energy(x);
    worst = std::max(worst, std::abs(T + V - E0) / scale);
  });
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(scale, 1.0);
}

TEST(Energy, TorqueFreeBodyIntermediateAxis) {
  Model m;
  m.gravity.setZero();
  const Mat3 I = Vec3(1.0, 2.0, 3.0).asDiagonal();
  m.addBody(0, Joint::free(), rigidInertia(5.0, Vec3::Zero(), I), "box");
  MultibodySystem sys(m);
  Eigen::VectorXd q = m.neutralConfiguration(), v(6);
  v << 0.01, 2.0, 0.005, 0.3, -0.2, 0.1;  // spin about the intermediate axis
  auto invariants = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd qq = x.head(7);
    normalizeConfiguration(m, qq);
    const Mat3 R = Quat(qq[3], qq[4], qq[5], qq[6]).toRotationMatrix();
    const Vec3 w = x.segment<3>(7);
    return std::pair{0.5 * w.dot(I * w), Vec3(R * I * w)};
  };
  const auto [E0, h0] = invariants(sys.state(q, v));
  double dE = 0.0, dh = 0.0, min_wy = 1e9, max_qnorm_error = 0.0;
  integrate(sys, sys.state(q, v), outputTimes(0.0, 20.0, 0.01), tight(), [&](double, const Eigen::VectorXd& x) {
    const auto [E, h] = invariants(x);
    dE = std::max(dE, std::abs(E - E0) / E0);
    dh = std::max(dh, (h - h0).norm() / h0.norm());
    min_wy = std::min(min_wy, x[8]);
    max_qnorm_error = std::max(max_qnorm_error, std::abs(x.segment<4>(3).norm() - 1.0));
  });
  EXPECT_LT(dE, 1e-9);
  EXPECT_LT(dh, 1e-9);
  EXPECT_LT(min_wy, -1.5);  // the spin flips (Dzhanibekov effect)
  EXPECT_LT(max_qnorm_error, 1e-9);
}

TEST(Rk4, FourthOrderConvergence) {
  // mass on a prismatic joint spring (no gravity): x = x0 cos(w t) + v0 / w sin(w t)
  Model m;
  m.gravity.setZero();
  Joint j = Joint::prismatic(Vec3(1.0, 1.0, 0.0));
  const double k = 40.0, mass = 2.0, w = std::sqrt(k / mass);
  j.stiffness = k;
  m.addBody(0, j, rigidInertia(mass, Vec3(0.1, 0.0, 0.0), Mat3::Identity()), "slider");
  MultibodySystem sys(m);
  Eigen::VectorXd q(1), v(1);
  q << 0.3;
  v << -0.5;
  const double T = 2.0;
  const double x_exact = 0.3 * std::cos(w * T) - 0.5 / w * std::sin(w * T);
  const double v_exact = -0.3 * w * std::sin(w * T) - 0.5 * std::cos(w * T);
  std::vector<double> err;
  for (double dt : {0.04, 0.02, 0.01, 0.005}) {
    IntegratorOptions o;
    o.method = Method::RK4;
    o.dt = dt;
    Eigen::VectorXd xe;
    const IntegratorStats st = integrate(sys, sys.state(q, v), {0.0, T}, o, [&](double, const Eigen::VectorXd& x) { xe = x; });
    EXPECT_EQ(st.rhs_evaluations, 4 * st.steps);
    EXPECT_EQ(st.steps, std::lround(T / dt));
    err.push_back(std::hypot(xe[0] - x_exact, (xe[1] - v_exact) / w));
  }
  for (size_t i = 1; i < err.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    std::printf("RK4 dt halving %zu: error %.3e -> %.3e, observed order %.3f\n", i, err[i - 1], err[i], order);
    EXPECT_NEAR(order, 4.0, 0.1) << "dt halving " << i;
  }
}

TEST(Cvode, AdamsAndBdfAgreeWithFineRk4) {
  std::mt19937 rng(9);
  Model chain = testmodels::randomRevoluteChain(rng, 4);
  MultibodySystem sys(chain);
  const Eigen::VectorXd x0 = sys.state(testmodels::randomVector(rng, 4, 1.0), testmodels::randomVector(rng, 4, 1.0));
  const std::vector<double> times{0.0, 0.5, 1.0};
  auto run = [&](IntegratorOptions o) {
    Eigen::VectorXd xe;
    integrate(sys, x0, times, o, [&](double, const Eigen::VectorXd& x) { xe = x; });
    return xe;
  };
  IntegratorOptions rk;
  rk.method = Method::RK4;
  rk.dt = 2e-4;
  const Eigen::VectorXd x_rk = run(rk);
  for (Method m : {Method::CvodeAdams, Method::CvodeBdf}) {
    IntegratorOptions o = tight(m);
    o.rtol = o.atol = 1e-11;
    EXPECT_LT((run(o) - x_rk).norm(), 1e-8 * (1.0 + x_rk.norm())) << methodName(m);
  }
}

namespace {
struct Blowup : OdeSystem {  // x' = x^2, x(0) = 1: x = 1 / (1 - t), singular at t = 1
  int size() const override { return 1; }
  void rhs(double, const double* x, double* xd) override { xd[0] = x[0] * x[0]; }
  std::string componentName(int) const override { return "blowup"; }
};
struct Throws : OdeSystem {
  int size() const override { return 1; }
  void rhs(double t, const double*, double* xd) override {
    if (t > 0.5) throw std::runtime_error("gas volume became negative");
    xd[0] = 1.0;
  }
};
}  // namespace

TEST(Cvode, FailureReportsTimeComponentAndKeepsOutputs) {
  Blowup sys;
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  IntegratorOptions o;
  o.method = Method::CvodeBdf;
  o.rtol = 1e-8;
  o.atol = 1e-8;
  o.max_steps = 2000;
  double last_t = -1.0;
  try {
    integrate(sys, x0, outputTimes(0.0, 2.0, 0.1), o, [&](double t, const Eigen::VectorXd&) { last_t = t; });
    FAIL() << "expected an IntegrationError";
  } catch (const IntegrationError& e) {
    EXPECT_GT(e.t, 0.9);
    EXPECT_LE(e.t, 1.0 + 1e-6);
    EXPECT_EQ(e.component, "blowup");
    EXPECT_FALSE(e.reason.empty());
    EXPECT_GT(e.stats.steps, 0);
  }
  EXPECT_NEAR(last_t, 0.9, 1e-12);  // outputs up to the failure were delivered
}

TEST(Cvode, ExceptionInRightHandSideIsRethrownAfterTheCall) {
  Throws sys;
  Eigen::VectorXd x0(1);
  x0 << 0.0;
  for (Method m : {Method::CvodeBdf, Method::CvodeAdams, Method::RK4}) {
    IntegratorOptions o;
    o.method = m;
    o.dt = 0.01;
    try {
      integrate(sys, x0, outputTimes(0.0, 1.0, 0.1), o, [](double, const Eigen::VectorXd&) {});
      FAIL() << "expected an IntegrationError";
    } catch (const IntegrationError& e) {
      EXPECT_NE(std::string(e.what()).find("gas volume became negative"), std::string::npos) << methodName(m);
      EXPECT_GT(e.t, 0.5) << methodName(m);  // the time of the evaluation that threw
    }
  }
}

TEST(Integrator, RejectsBadOptions) {
  Blowup sys;
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  IntegratorOptions o;
  o.rtol = -1.0;
  EXPECT_THROW(integrate(sys, x0, {0.0, 0.1}, o, [](double, const Eigen::VectorXd&) {}), std::invalid_argument);
  o = IntegratorOptions{};
  EXPECT_THROW(integrate(sys, x0, {0.0, 0.0}, o, [](double, const Eigen::VectorXd&) {}), std::invalid_argument);
  o.method = Method::RK4;
  o.dt = 0.0;
  EXPECT_THROW(integrate(sys, x0, {0.0, 0.1}, o, [](double, const Eigen::VectorXd&) {}), std::invalid_argument);
  EXPECT_THROW(parseMethod("euler"), std::invalid_argument);
}

// Energy of a conservative revolute chain under RK4 converges at order 4, both with ABA and with
// CRBA + RNEA (qdd = M^-1 (tau - C)): an M inconsistent with the bias forces, or joint transforms
// that are not smooth in q, leave an energy error that does not shrink with the step.
TEST(Energy, Rk4EnergyErrorOfAConservativeChainConvergesAtOrderFour) {
  struct CrbaChain : OdeSystem {
    Model m;
    Data d;
    Eigen::VectorXd zero;
    explicit CrbaChain(Model model) : m(std::move(model)), d(m), zero(Eigen::VectorXd::Zero(m.nv)) {}
    int size() const override { return m.nq + m.nv; }
    void rhs(double, const double* x, double* xd) override {
      const Eigen::Map<const Eigen::VectorXd> q(x, m.nq), v(x + m.nq, m.nv);
      const Eigen::MatrixXd& M = crba(m, d, q);
      const Eigen::VectorXd& C = nonLinearEffects(m, d, q, v);
      Eigen::Map<Eigen::VectorXd>(xd, m.nq) = v;
      Eigen::Map<Eigen::VectorXd>(xd + m.nq, m.nv) = M.ldlt().solve(-C);
    }
  };
  std::mt19937 rng(17);
  const Model chain = testmodels::randomRevoluteChain(rng, 5);
  const Eigen::VectorXd q0 = testmodels::randomVector(rng, chain.nq, 1.0), v0 = testmodels::randomVector(rng, chain.nv, 2.0);
  Eigen::VectorXd x0(chain.nq + chain.nv);
  x0 << q0, v0;
  Data d(chain);
  auto energy = [&](const Eigen::VectorXd& x) {
    forwardKinematics(chain, d, x.head(chain.nq), x.tail(chain.nv));
    return kineticEnergy(chain, d) + potentialEnergy(chain, d);
  };
  const double E0 = energy(x0);
  MultibodySystem aba_sys(chain);
  CrbaChain crba_sys(chain);
  for (OdeSystem* sys : {static_cast<OdeSystem*>(&aba_sys), static_cast<OdeSystem*>(&crba_sys)}) {
    std::vector<double> err;
    for (double dt : {4e-3, 2e-3, 1e-3, 5e-4}) {
      IntegratorOptions o;
      o.method = Method::RK4;
      o.dt = dt;
      Eigen::VectorXd xe;
      integrate(*sys, x0, {0.0, 1.0}, o, [&](double, const Eigen::VectorXd& x) { xe = x; });
      err.push_back(std::abs(energy(xe) - E0));
    }
    for (size_t i = 1; i < err.size(); ++i)
      EXPECT_NEAR(std::log2(err[i - 1] / err[i]), 4.0, 0.3)
          << (sys == &aba_sys ? "aba" : "crba+rnea") << " dt halving " << i << ": " << err[i - 1] << " -> " << err[i];
  }
}

// solver/sundials_vector_ops.cpp against SUNDIALS' own serial operations: element-wise results
// bitwise equal (every special case of N_VLinearSum, in place and not; the fused linear
// combinations), the WRMS norm to rounding, and CVODE's clones inheriting the operations.
TEST(SundialsVectorOps, EqualTheLibrarysSerialOperations) {
  heavesim::sundials::Context ctx;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  auto same = [](N_Vector a, N_Vector b) {
    return std::memcmp(N_VGetArrayPointer(a), N_VGetArrayPointer(b), sizeof(double) * static_cast<size_t>(N_VGetLength(a))) == 0;
  };
  for (const long n : {1L, 7L, 16L, 33L, 131L}) {
    constexpr int kVec = 6;
    std::vector<std::unique_ptr<heavesim::sundials::Vector>> lib, fast;  // equal data, library / fast ops
    for (int k = 0; k < kVec; ++k) {
      lib.push_back(std::make_unique<heavesim::sundials::Vector>(n, ctx.get()));
      fast.push_back(std::make_unique<heavesim::sundials::Vector>(n, ctx.get()));
      heavesim::sundials::useFastSerialOps(fast.back()->get());
    }
    auto reset = [&]() {
      for (int k = 0; k < kVec; ++k)
        for (long i = 0; i < n; ++i) lib[k]->data()[i] = fast[k]->data()[i] = U(rng) * std::pow(10.0, U(rng));
    };
    auto L = [&](int k) { return lib[static_cast<size_t>(k)]->get(); };
    auto F = [&](int k) { return fast[static_cast<size_t>(k)]->get(); };
    const double special[] = {1.0, -1.0, 0.0, 0.37, -0.37, 2.5};
    for (double a : special)
      for (double b : special)
        for (int alias = 0; alias < 3; ++alias) {  // z distinct, z = x, z = y
          reset();
          const int z = alias == 0 ? 2 : alias == 1 ? 0 : 1;
          N_VLinearSum_Serial(a, L(0), b, L(1), L(z));
          N_VLinearSum(a, F(0), b, F(1), F(z));
          EXPECT_TRUE(same(L(z), F(z))) << "linear sum a " << a << " b " << b << " alias " << alias << " n " << n;
        }
    reset();
    for (double c : special) {
      N_VScale_Serial(c, L(0), L(2));
      N_VScale(c, F(0), F(2));
      EXPECT_TRUE(same(L(2), F(2))) << "scale " << c;
      N_VScale_Serial(c, L(3), L(3));
      N_VScale(c, F(3), F(3));
      EXPECT_TRUE(same(L(3), F(3))) << "scale in place " << c;
      N_VAddConst_Serial(L(0), c, L(4));
      N_VAddConst(F(0), c, F(4));
      EXPECT_TRUE(same(L(4), F(4))) << "add const " << c;
      N_VConst_Serial(c, L(5));
      N_VConst(c, F(5));
      EXPECT_TRUE(same(L(5), F(5))) << "const " << c;
    }
    reset();
    N_VProd_Serial(L(0), L(1), L(2)), N_VProd(F(0), F(1), F(2));
    EXPECT_TRUE(same(L(2), F(2))) << "prod";
    N_VDiv_Serial(L(0), L(1), L(3)), N_VDiv(F(0), F(1), F(3));
    EXPECT_TRUE(same(L(3), F(3))) << "div";
    N_VAbs_Serial(L(0), L(4)), N_VAbs(F(0), F(4));
    EXPECT_TRUE(same(L(4), F(4))) << "abs";
    N_VInv_Serial(L(1), L(5)), N_VInv(F(1), F(5));
    EXPECT_TRUE(same(L(5), F(5))) << "inv";
    EXPECT_EQ(N_VMaxNorm_Serial(L(0)), N_VMaxNorm(F(0)));
    const double lib_norm = N_VWrmsNorm_Serial(L(0), L(1)), fast_norm = N_VWrmsNorm(F(0), F(1));
    EXPECT_LE(std::abs(fast_norm - lib_norm), 8.0 * std::numeric_limits<double>::epsilon() * lib_norm) << n;
    EXPECT_LE(std::abs(N_VWSqrSumLocal(F(0), F(1)) - N_VWSqrSumLocal_Serial(L(0), L(1))),
              16.0 * std::numeric_limits<double>::epsilon() * N_VWSqrSumLocal_Serial(L(0), L(1)));
    // fused: z = sum c_k X_k with X[0] = z (c0 = 1 or not) and z distinct, 1..5 vectors, also
    // c1 = +-c0 (where N_VLinearSum's special cases would round differently), against the library's
    // path that CVODE took before (a serial vector's fused operations are off: the generic
    // N_VLinearCombination, a scale and then one linear sum per vector)
    double c[kVec] = {1.0, -0.37, 2.5, -1.0, 0.61, 1.7};
    for (int nvec = 1; nvec <= 5; ++nvec)
      for (int mode = 0; mode < 5; ++mode) {
        reset();
        c[0] = mode == 1 ? 1.0 : 0.83;
        c[1] = mode == 3 ? c[0] : mode == 4 ? -c[0] : -0.37;
        N_Vector XL[kVec], XF[kVec];
        for (int k = 0; k < nvec; ++k) XL[k] = L(k), XF[k] = F(k);
        const int z = mode == 2 || mode == 4 ? 5 : 0;
        N_VLinearCombination(nvec, c, XL, L(z));
        N_VLinearCombination(nvec, c, XF, F(z));
        EXPECT_TRUE(same(L(z), F(z))) << "linear combination nvec " << nvec << " mode " << mode;
      }
    {  // the pass-by-pass path: z among X[1..], and more than 16 vectors (repeated ones)
      reset();
      N_Vector XL[3] = {L(0), L(1), L(2)}, XF[3] = {F(0), F(1), F(2)};
      N_VLinearCombination(3, c, XL, L(2));
      N_VLinearCombination(3, c, XF, F(2));
      EXPECT_TRUE(same(L(2), F(2))) << "linear combination into X[2]";
      reset();
      double c17[17];
      N_Vector YL[17], YF[17];
      for (int k = 0; k < 17; ++k) {
        c17[k] = (k % 2 ? -0.1 : 0.1) * (k + 1);
        YL[k] = L(k % 5), YF[k] = F(k % 5);
      }
      N_VLinearCombination(17, c17, YL, L(5));
      N_VLinearCombination(17, c17, YF, F(5));
      EXPECT_TRUE(same(L(5), F(5))) << "linear combination of 17 vectors";
    }
    c[0] = 1.0;  // scale-add-multi with a = 1 (N_VLinearSum's special case in the library) and a != 1
    for (int nvec = 1; nvec <= 4; ++nvec)
      for (int in_place = 0; in_place < 2; ++in_place) {
        reset();
        N_Vector YL[kVec], YF[kVec], ZL[kVec], ZF[kVec];
        for (int k = 0; k < nvec; ++k) {
          YL[k] = L(1 + k), YF[k] = F(1 + k);
          ZL[k] = in_place ? YL[k] : L(5), ZF[k] = in_place ? YF[k] : F(5);
        }
        if (!in_place && nvec > 1) continue;  // one distinct output vector only
        N_VScaleAddMulti_Serial(nvec, c, L(0), YL, ZL);
        N_VScaleAddMulti(nvec, c, F(0), YF, ZF);
        for (int k = 0; k < nvec; ++k) EXPECT_TRUE(same(ZL[k], ZF[k])) << "scale add multi nvec " << nvec;
      }
  }
  heavesim::sundials::Vector v(5, ctx.get());
  heavesim::sundials::useFastSerialOps(v.get());
  N_Vector clone = N_VClone(v.get());
  EXPECT_EQ(clone->ops->nvwrmsnorm, v.get()->ops->nvwrmsnorm);
  EXPECT_EQ(clone->ops->nvlinearcombination, v.get()->ops->nvlinearcombination);
  EXPECT_NE(clone->ops->nvlinearsum, N_VLinearSum_Serial);
  N_VDestroy(clone);
}
