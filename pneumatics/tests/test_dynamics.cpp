// The force models inside time integrations with heavesim::integrate: the 1-DOF gas-spring
// oscillator (omega_n^2 = n g A_C / V_G0), the limits of the thermal model, end-stop bounces and
// the closed-loop response of the active heave compensator against analytic solutions.
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "pneumatics/active_compensator.hpp"
#include "pneumatics/end_stop.hpp"
#include "pneumatics/gas_spring.hpp"
#include "pneumatics/gas_thermal.hpp"
#include "solver/integrator.hpp"

using namespace heavesim;
using std::numbers::pi;

namespace {

constexpr double kG = 9.80665;

/// OdeSystem of N states around a callable f(t, x, xdot).
template <int N, class F>
class Ode : public OdeSystem {
 public:
  explicit Ode(F f) : f_(f) {}
  int size() const override { return N; }
  void rhs(double t, const double* x, double* xdot) override { f_(t, x, xdot); }

 private:
  F f_;
};
template <int N, class F>
Ode<N, F> makeOde(F f) {
  return Ode<N, F>(f);
}

struct Trajectory {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> x;
};

template <class Sys>
Trajectory run(Sys& sys, const Eigen::VectorXd& x0, double t1, double dt_out, Method m = Method::CvodeBdf,
        double rtol = 1e-10, double atol = 1e-12) {
  IntegratorOptions o;
  o.method = m;
  o.rtol = rtol;
  o.atol = atol;
  o.max_step = dt_out;
  Trajectory r;
  integrate(sys, x0, outputTimes(0.0, t1, dt_out), o, [&](double t, const Eigen::VectorXd& x) {
    r.t.push_back(t);
    r.x.push_back(x);
  });
  return r;
}

/// Complex first-harmonic amplitude at angular frequency w of component k over [t_from, end),
/// which must span whole periods on the uniform output grid.
std::complex<double> firstHarmonic(const Trajectory& r, int k, double w, double t_from) {
  std::complex<double> s = 0.0;
  int n = 0;
  for (size_t i = 0; i + 1 < r.t.size(); ++i) {
    if (r.t[i] < t_from - 1e-9) continue;
    s += r.x[i][k] * std::exp(std::complex<double>(0.0, -w * r.t[i]));
    ++n;
  }
  return 2.0 * s / static_cast<double>(n);
}

/// Mean period between upward zero crossings of component k (linear interpolation).
double meanPeriod(const Trajectory& r, int k, double offset = 0.0) {
  std::vector<double> up;
  for (size_t i = 1; i < r.t.size(); ++i) {
    const double a = r.x[i - 1][k] - offset, b = r.x[i][k] - offset;
    if (a < 0.0 && b >= 0.0) up.push_back(r.t[i - 1] + (r.t[i] - r.t[i - 1]) * a / (a - b));
  }
  EXPECT_GE(up.size(), 3u);
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

}  // namespace

// ---- gas spring ------------------------------------------------------------------------------

TEST(GasSpringDynamics, StraightCylinderNaturalFrequencyIndependentOfLoad) {
  for (double n : {1.0, 1.4})
    for (double load : {1.0e5, 1.32e6, 3.336e6}) {
      GasSpringParams gas;  // one cylinder, V_G0 = 16.55 m^3
      gas.piston_area = 0.16;
      gas.polytropic_exponent = n;
      gas.reference_pressure = staticBalancePressure(load, gas);
      validate(gas);
      const double m = load / kG;
      auto sys = makeOde<2>([&](double, const double* x, double* xd) {
        xd[0] = x[1];
        xd[1] = (gasSpring(gas, x[0]).force - m * kG) / m;
      });
      const double w2 = n * kG * 0.16 / 16.55;
      const double period = 2 * pi / std::sqrt(w2);
      Eigen::VectorXd x0(2);
      x0 << 1e-3, 0.0;  // small amplitude
      const Trajectory r = run(sys, x0, 3.2 * period, period / 400);
      const double w = 2 * pi / meanPeriod(r, 0);
      // heave_rig.md asks for 1 %; the linearisation is exact to O(A_C x / V)
      EXPECT_NEAR(w * w / w2, 1.0, 1e-4) << "n " << n << " load " << load;
      // energy: kinetic + gravity + gas stays constant
      auto energy = [&](const Eigen::VectorXd& x) {
        return 0.5 * m * x[1] * x[1] + m * kG * x[0] + gasSpringEnergy(gas, x[0]);
      };
      const double e0 = energy(r.x.front());
      const double scale = 0.5 * m * w2 * 1e-6;  // oscillation energy
      for (const auto& x : r.x) EXPECT_NEAR(energy(x), e0, 1e-4 * scale);
    }
}

// ---- thermal gas model -----------------------------------------------------------------------

namespace {

GasSpringParams thermalTestGas() {
  GasSpringParams g;
  g.piston_area = 0.16;
  g.vessel_volume[0] = 16.55;
  g.reference_pressure = 1.5e7;
  return g;
}

/// Drives the gas with x = X sin(w t) and integrates its temperature; returns p(t) in component 1.
Trajectory driveThermalGas(const GasSpringParams& gas, const ThermalGasParams& th, double amplitude, double w, double t1,
                    double dt_out) {
  auto sys = makeOde<2>([&](double t, const double* x, double* xd) {
    const ThermalGasState s =
        thermalGasSpring(gas, th, amplitude * std::sin(w * t), amplitude * w * std::cos(w * t), x[0]);
    xd[0] = s.temperature_rate;
    xd[1] = 0.0;
  });
  Eigen::VectorXd x0(2);
  x0 << th.reference_temperature, 0.0;
  Trajectory r = run(sys, x0, t1, dt_out, Method::CvodeBdf, 1e-11, 1e-12);
  for (size_t i = 0; i < r.t.size(); ++i)
    r.x[i][1] = thermalGasSpring(gas, th, amplitude * std::sin(w * r.t[i]), 0.0, r.x[i][0]).pressure;
  return r;
}

}  // namespace

TEST(GasThermalDynamics, NoHeatExchangeIsTheAdiabat) {
  const GasSpringParams gas = thermalTestGas();
  ThermalGasParams th;  // hA = 0, gamma = 1.4
  const double w = 2 * pi / 10.0;
  const Trajectory r = driveThermalGas(gas, th, 3.0, w, 20.0, 0.05);
  double max_dev = 0.0;
  for (size_t i = 0; i < r.t.size(); ++i) {
    const double v = 16.55 + 0.16 * 3.0 * std::sin(w * r.t[i]);
    max_dev = std::max(max_dev, std::abs(r.x[i][1] / (1.5e7 * std::pow(16.55 / v, 1.4)) - 1.0));
  }
  EXPECT_LT(max_dev, 1e-8);
}

TEST(GasThermalDynamics, StrongHeatExchangeTendsToTheIsotherm) {
  // deviation from Boyle's law is ~ (gamma - 1) w tau (A_C X / V): it must vanish linearly in tau
  const GasSpringParams gas = thermalTestGas();
  const double w = 2 * pi / 10.0;
  double dev[2];
  const double taus[2] = {1e-2, 1e-3};
  for (int j = 0; j < 2; ++j) {
    ThermalGasParams th;
    // tau = p0 V0 / ((gamma - 1) T0 hA)
    th.heat_conductance = 1.5e7 * 16.55 / (0.4 * 293.15 * taus[j]);
    EXPECT_NEAR(thermalTimeConstant(gas, th), taus[j], 1e-12);
    const Trajectory r = driveThermalGas(gas, th, 3.0, w, 20.0, 0.05);
    dev[j] = 0.0;
    for (size_t i = 0; i < r.t.size(); ++i) {
      if (r.t[i] < 10 * taus[j]) continue;  // initial transient
      const double v = 16.55 + 0.16 * 3.0 * std::sin(w * r.t[i]);
      dev[j] = std::max(dev[j], std::abs(r.x[i][1] * v / (1.5e7 * 16.55) - 1.0));
    }
    const double bound = 0.4 * w * taus[j] * 0.16 * 3.0 / (16.55 - 0.48);
    EXPECT_LT(dev[j], 1.1 * bound) << taus[j];
  }
  EXPECT_NEAR(dev[0] / dev[1], 10.0, 0.5);
}

TEST(GasThermalDynamics, EffectivePolytropicExponentBetweenTheLimits) {
  // linear theory: dp/p0 = -n_eff dV/V0 with n_eff = (1 + i w tau gamma) / (1 + i w tau)
  const GasSpringParams gas = thermalTestGas();
  const double w = 2 * pi / 10.0;
  for (double wtau : {0.3, 1.0, 3.0}) {
    ThermalGasParams th;
    th.heat_conductance = 1.5e7 * 16.55 * w / (0.4 * 293.15 * wtau);
    const double amplitude = 0.05;  // dV/V0 = 5e-4
    const double tau = wtau / w;
    const double t_from = 10.0 * std::ceil(15.0 * tau / 10.0);  // whole periods after the transient
    const Trajectory r = driveThermalGas(gas, th, amplitude, w, t_from + 20.0, 0.01);
    // complex amplitude of p relative to that of dV/V0 = (A_C X / V0) sin(w t) = Im part ...
    const std::complex<double> pc = firstHarmonic(r, 1, w, t_from);
    const std::complex<double> vc = std::complex<double>(0.0, -1.0) * (0.16 * amplitude / 16.55);  // sin -> -i
    const std::complex<double> n_eff = -(pc / 1.5e7) / vc;
    const std::complex<double> theory = (1.0 + std::complex<double>(0.0, wtau * 1.4)) / (1.0 + std::complex<double>(0.0, wtau));
    EXPECT_NEAR(n_eff.real(), theory.real(), 2e-3) << wtau;
    EXPECT_NEAR(n_eff.imag(), theory.imag(), 2e-3) << wtau;
  }
}

// ---- end stops -------------------------------------------------------------------------------

namespace {

struct Contact {
  double start = 0.0, end = 0.0;    ///< s
  double v_in = 0.0, v_out = 0.0;   ///< m/s
  double energy_in = 0.0;           ///< kinetic energy before the contact, J
  double max_energy_rise = 0.0;     ///< largest rise of kinetic + stop spring energy between outputs, J
  double max_energy_drift = 0.0;    ///< largest |E - energy_in|, J
};

/// A free mass sliding at v0 into the lower stop (no gravity); the contact recorded from the
/// sign changes of endStopGap().
Contact bounce(const EndStopParams& stop, double m, double v0) {
  auto sys = makeOde<2>([&](double, const double* x, double* xd) {
    xd[0] = x[1];
    xd[1] = endStop(stop, x[0], x[1]).force / m;
  });
  Eigen::VectorXd x0(2);
  x0 << stop.lower_limit + 0.01, v0;
  const double t_contact = std::sqrt(m / stop.stiffness) * pi;
  const Trajectory r = run(sys, x0, 0.01 / -v0 + 3 * t_contact, t_contact / 2000, Method::CvodeBdf, 1e-10, 1e-13);
  Contact c;
  auto energy = [&](const Eigen::VectorXd& x) {
    const double d = endStopPenetration(stop, x[0]);
    return 0.5 * m * x[1] * x[1] + 0.5 * stop.stiffness * d * d;
  };
  c.energy_in = energy(r.x.front());
  int hits = 0;
  for (size_t i = 1; i < r.t.size(); ++i) {
    c.max_energy_rise = std::max(c.max_energy_rise, energy(r.x[i]) - energy(r.x[i - 1]));
    c.max_energy_drift = std::max(c.max_energy_drift, std::abs(energy(r.x[i]) - c.energy_in));
    const double a = endStopGap(stop, r.x[i - 1][0]), b = endStopGap(stop, r.x[i][0]);
    const double tc = r.t[i - 1] + (r.t[i] - r.t[i - 1]) * a / (a - b);
    if (a > 0.0 && b <= 0.0) {
      c.start = tc;
      c.v_in = r.x[i - 1][1];
      ++hits;
    } else if (a <= 0.0 && b > 0.0) {
      c.end = tc;
    }
  }
  c.v_out = r.x.back()[1];
  EXPECT_EQ(hits, 1);
  return c;
}

}  // namespace

TEST(EndStopDynamics, ElasticStopReturnsTheSpeedAfterHalfAPeriod) {
  EndStopParams stop;
  stop.damping = 0.0;
  const double m = 1.0e5;
  const Contact c = bounce(stop, m, -0.5);
  EXPECT_NEAR(c.v_out, 0.5, 1e-6);
  EXPECT_LT(c.max_energy_drift, 1e-6 * c.energy_in);
  EXPECT_NEAR(c.end - c.start, pi * std::sqrt(m / stop.stiffness), 1e-3 * pi * std::sqrt(m / stop.stiffness));
}

TEST(EndStopDynamics, DampedStopDissipates) {
  const EndStopParams stop;  // c = 1e7 N s/m, k = 1e9 N/m, m = 1e5 kg: zeta = 0.5
  const double m = 1.0e5;
  const Contact c = bounce(stop, m, -0.5);
  // it bounces back with less speed and never gains energy during the contact
  EXPECT_GT(c.v_out, 0.1 * 0.5);
  EXPECT_LT(c.v_out, 0.6 * 0.5);
  EXPECT_LT(c.max_energy_rise, 1e-9 * c.energy_in);
  EXPECT_GT(c.end, c.start);
}

// ---- active heave compensator ----------------------------------------------------------------

namespace {

/// Mass m driven by the AHC and a constant disturbance force: state (x, v, z, F).
template <class Setpoint>
Trajectory ahcOnMass(const AhcParams& ahc, double m, double disturbance, Setpoint sp, double t1, double dt) {
  auto sys = makeOde<4>([&](double t, const double* x, double* xd) {
    AhcInput in;
    in.crown_heave = x[0];
    in.crown_heave_rate = x[1];
    in.setpoint = sp(t);
    const AhcOutput o = activeHeaveCompensator(ahc, in, x + 2);
    xd[0] = x[1];
    xd[1] = (o.force + disturbance) / m;
    xd[2] = o.state_rate[0];
    xd[3] = o.state_rate[1];
  });
  return run(sys, Eigen::VectorXd::Zero(4), t1, dt);
}

}  // namespace

TEST(AhcDynamics, PdStepResponseIsTheSecondOrderClosedForm) {
  // fast actuator: x / x_sp = w^2 / (s^2 + 2 zeta w s + w^2)
  const double m = 1.0e5, f = 0.5, zeta = 0.7, step = 1e-3;
  AhcParams ahc = withPdTuning(AhcParams{}, m, f, zeta);
  ahc.actuator_time_constant = 1e-5;
  const Trajectory r = ahcOnMass(ahc, m, 0.0, [&](double) { return step; }, 6.0, 0.01);
  const double w = 2 * pi * f, wd = w * std::sqrt(1 - zeta * zeta);
  double max_err = 0.0;
  for (size_t i = 0; i < r.t.size(); ++i) {
    const double t = r.t[i];
    const double x = step * (1 - std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
    max_err = std::max(max_err, std::abs(r.x[i][0] - x));
  }
  EXPECT_LT(max_err, 1e-4 * step);  // O(w tau) = 3e-5 from the residual lag
}

TEST(AhcDynamics, StepResponseWithLagMatchesTheLinearClosedLoop) {
  // with the actuator lag and PID the closed loop is linear (small signals): x(t) from expm(A t)
  const double m = 1.0e5, tau = 0.1, step = 1e-3;
  AhcParams ahc = withPdTuning(AhcParams{}, m, 0.5, 0.8);
  ahc.actuator_time_constant = tau;
  ahc.integral_gain = 0.5 * ahc.proportional_gain;
  ahc.force_limit = 1e12;  // tanh(u / F_max) = u / F_max to 1e-17: the loop is linear
  const Trajectory r = ahcOnMass(ahc, m, 0.0, [&](double) { return step; }, 30.0, 0.05);
  // y = (x, v, z, F / m, step): y' = A y (F scaled by 1/m keeps expm well conditioned)
  Eigen::Matrix<double, 5, 5> a = Eigen::Matrix<double, 5, 5>::Zero();
  a(0, 1) = 1.0;
  a(1, 3) = 1.0;
  a(2, 0) = -1.0;
  a(2, 4) = 1.0;
  a(3, 0) = -ahc.proportional_gain / (m * tau);
  a(3, 1) = -ahc.derivative_gain / (m * tau);
  a(3, 2) = ahc.integral_gain / (m * tau);
  a(3, 3) = -1.0 / tau;
  a(3, 4) = ahc.proportional_gain / (m * tau);
  Eigen::Matrix<double, 5, 1> y0;
  y0 << 0, 0, 0, 0, step;
  double max_err = 0.0;
  for (size_t i = 0; i < r.t.size(); ++i) {
    const Eigen::Matrix<double, 5, 1> y = (a * r.t[i]).exp() * y0;
    max_err = std::max(max_err, std::abs(r.x[i][0] - y[0]));
  }
  EXPECT_LT(max_err, 1e-7 * step);
  EXPECT_NEAR(r.x.back()[0], step, 1e-3 * step);
}

TEST(AhcDynamics, IntegralActionRemovesTheSteadyStateError) {
  const double m = 1.0e5, disturbance = 5.0e3;
  AhcParams pd = withPdTuning(AhcParams{}, m, 0.5, 0.8);
  pd.actuator_time_constant = 0.05;
  const Trajectory r_pd = ahcOnMass(pd, m, disturbance, [](double) { return 0.0; }, 40.0, 0.1);
  // PD: at rest the saturated force balances the disturbance, F_max tanh(Kp x / F_max) = F_d,
  // x_ss = F_max atanh(F_d / F_max) / Kp (= F_d / Kp to 2e-4 here)
  const double x_ss = pd.force_limit * std::atanh(disturbance / pd.force_limit) / pd.proportional_gain;
  EXPECT_NEAR(r_pd.x.back()[0], x_ss, 1e-6 * x_ss);
  AhcParams pid = pd;
  pid.integral_gain = 0.5 * pd.proportional_gain;
  const Trajectory r_pid = ahcOnMass(pid, m, disturbance, [](double) { return 0.0; }, 60.0, 0.1);
  EXPECT_LT(std::abs(r_pid.x.back()[0]), 1e-6 * x_ss);
  // the integrator holds the disturbance: Ki z = -F_d
  EXPECT_NEAR(pid.integral_gain * r_pid.x.back()[2], -disturbance, 1e-3 * disturbance);
}

TEST(AhcDynamics, SaturatedForceStaysWithinTheLimit) {
  const double m = 1.0e5;
  AhcParams ahc = withPdTuning(AhcParams{}, m, 0.5, 0.7);
  const Trajectory r = ahcOnMass(ahc, m, 0.0, [](double) { return 10.0; }, 3.0, 0.01);
  double fmax = 0.0;
  for (const auto& x : r.x) fmax = std::max(fmax, std::abs(x[3]));
  EXPECT_LE(fmax, ahc.force_limit);
  EXPECT_GT(fmax, 0.99 * ahc.force_limit);
  // at most F_max / m of acceleration: x(t) <= F_max t^2 / (2 m)
  for (size_t i = 0; i < r.t.size(); ++i) EXPECT_LE(r.x[i][0], ahc.force_limit * r.t[i] * r.t[i] / (2 * m) + 1e-12);
}

TEST(AhcDynamics, FeedForwardFromPlatformMotionAgainstFrequencyResponse) {
  // crown block of mass m on a spring k to the platform (the passive compensator), AHC with PD
  // and feed-forward -k y_p; platform y_p = Y sin(w t). Closed loop (phasors):
  //   X / Y = k (1 + Kff / (k (1 + i w tau))) / (k - m w^2 + (Kp + i w Kd) / (1 + i w tau)), Kff = -k
  const double m = 2.0e5, k = 2.5e4, Y = 1.0, w = 2 * pi / 10.0;
  for (bool ff : {false, true}) {
    AhcParams ahc = withPdTuning(AhcParams{}, m, 0.05, 0.7);
    ahc.actuator_time_constant = 0.2;
    ahc.force_limit = 1e9;  // linear
    ahc.feedforward_position_gain = ff ? -k : 0.0;
    auto sys = makeOde<4>([&](double t, const double* x, double* xd) {
      AhcInput in;
      in.crown_heave = x[0];
      in.crown_heave_rate = x[1];
      in.platform_heave = Y * std::sin(w * t);
      const AhcOutput o = activeHeaveCompensator(ahc, in, x + 2);
      xd[0] = x[1];
      xd[1] = (-k * (x[0] - in.platform_heave) + o.force) / m;
      xd[2] = o.state_rate[0];
      xd[3] = o.state_rate[1];
    });
    const Trajectory r = run(sys, Eigen::VectorXd::Zero(4), 200.0, 0.02);
    const std::complex<double> iw(0.0, w);
    const std::complex<double> lag = 1.0 / (1.0 + iw * ahc.actuator_time_constant);
    const std::complex<double> h =
        (k + ahc.feedforward_position_gain * lag) / (k - m * w * w + (ahc.proportional_gain + iw * ahc.derivative_gain) * lag);
    const std::complex<double> measured = firstHarmonic(r, 0, w, 100.0) / std::complex<double>(0.0, -Y);
    EXPECT_NEAR(std::abs(measured), std::abs(h), 1e-3 * std::abs(h)) << ff;
    EXPECT_NEAR(std::arg(measured), std::arg(h), 1e-3) << ff;
  }
}
