// Numbers as text (solver/format.hpp): the shortest form that reads back to the same double; and the
// integrator's derivative observer (solver/integrator.hpp).
#include <cmath>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "solver/format.hpp"

using heavesim::shortest;

TEST(Format, ShortestFormsAsWritten) {
  EXPECT_EQ(shortest(1.4), "1.4");
  EXPECT_EQ(shortest(1e-9), "1e-09");
  EXPECT_EQ(shortest(0.967), "0.967");
  EXPECT_EQ(shortest(600.0), "600");
  EXPECT_EQ(shortest(200000.0), "200000");  // not 2e+05: YAML 1.1 readers take that for a string
  EXPECT_EQ(shortest(1e9), "1000000000");
  EXPECT_EQ(shortest(1e300), "1e+300");
  EXPECT_EQ(shortest(-3.81), "-3.81");
  EXPECT_EQ(shortest(0.1 + 0.2), "0.30000000000000004");  // not 0.3: that is another double
  EXPECT_EQ(shortest(std::nan("")), "nan");
  EXPECT_EQ(shortest(-1.0 / 0.0), "-inf");
}

TEST(Format, RoundTripsEveryDouble) {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<int> ex(-300, 300);
  std::uniform_real_distribution<double> m(-10.0, 10.0);
  for (int k = 0; k < 20000; ++k) {
    const double v = m(rng) * std::pow(10.0, ex(rng));
    EXPECT_EQ(std::strtod(shortest(v).c_str(), nullptr), v) << shortest(v);
  }
  EXPECT_EQ(std::strtod(shortest(4.9e-324).c_str(), nullptr), 4.9e-324);
}

// ---- the derivative observer (integrate with x'(t)): same steps, x' = f(t, x) at every point ----

#include <Eigen/Core>

#include "solver/integrator.hpp"

namespace {
/// x'' = -w^2 x as (x, v).
class Oscillator : public heavesim::OdeSystem {
 public:
  int size() const override { return 2; }
  void rhs(double, const double* x, double* f) override { f[0] = x[1], f[1] = -4.0 * x[0]; }
};
}  // namespace

TEST(DerivativeObserver, SameStatesAsThePlainObserverAndTheDerivativeIsTheRightHandSide) {
  using namespace heavesim;
  for (Method m : {Method::RK4, Method::CvodeAdams, Method::CvodeBdf}) {
    Oscillator sys;
    IntegratorOptions o;
    o.method = m;
    o.dt = 1e-3;
    o.rtol = o.atol = 1e-10;
    const std::vector<double> times = outputTimes(0.0, 5.0, 0.37);
    std::vector<Eigen::VectorXd> plain, dense, deriv;
    const IntegratorStats a = integrate(sys, Eigen::Vector2d(1.0, 0.0), times, o,
                                        [&](double, const Eigen::VectorXd& x) { plain.push_back(x); });
    const IntegratorStats b = integrate(sys, Eigen::Vector2d(1.0, 0.0), times, o,
                                        DerivativeObserver([&](double, const Eigen::VectorXd& x, const Eigen::VectorXd& xd) {
                                          dense.push_back(x), deriv.push_back(xd);
                                        }));
    ASSERT_EQ(plain.size(), dense.size());
    EXPECT_EQ(a.steps, b.steps) << methodName(m);
    for (size_t k = 0; k < plain.size(); ++k) {
      EXPECT_EQ(plain[k], dense[k]) << methodName(m);  // the derivative changes nothing
      Eigen::Vector2d f;
      sys.rhs(0.0, dense[k].data(), f.data());
      // RK4: f itself; CVODE: its interpolant's derivative, to about the tolerance
      EXPECT_NEAR(deriv[k][0], f[0], m == Method::RK4 ? 0.0 : 1e-6) << methodName(m) << " t " << times[k];
      EXPECT_NEAR(deriv[k][1], f[1], m == Method::RK4 ? 0.0 : 1e-6) << methodName(m) << " t " << times[k];
    }
  }
}
