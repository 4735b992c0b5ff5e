// Floating-platform validation (issue 4): heave free decay against the added-mass natural
// period, regular-wave steady state against the frequency-domain RAO of the same database, and
// state-space radiation against direct convolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "hydro/io/wamit.hpp"
#include "hydro/platform.hpp"
#include "models/vessel/vessel_ode.hpp"
#include "models/vessel/volturnus.hpp"

using namespace heavesim;

namespace {

constexpr double kPi = std::numbers::pi;

std::string database() {
  const char* s = std::getenv("HEAVESIM_SOURCE_DIR");
  return std::string(s ? s : ".") + "/hydro/data/volturnus_s/IEA-15-240-RWT-UMaineSemi.1";
}

struct Fixture {
  HydroDatabase db = loadWamitDatabase(database());
  PlatformParams params = volturnusDrillingPlatform(db);
  RadiationFit fit = fitRadiation(db);
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

IntegratorOptions cvode(double max_step = 0.0) {
  IntegratorOptions o;
  o.method = Method::CvodeBdf;
  o.rtol = 1e-8;
  o.atol = 1e-9;
  o.max_step = max_step;
  return o;
}

// Fourier amplitude (complex) of samples y at frequency w over the given samples.
Complex fourier(const std::vector<double>& t, const std::vector<double>& y, double w) {
  Complex s = 0.0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double h = t[k + 1] - t[k];
    s += 0.5 * h * (y[k] * std::polar(1.0, -w * t[k]) + y[k + 1] * std::polar(1.0, -w * t[k + 1]));
  }
  return 2.0 * s / (t.back() - t.front());
}

}  // namespace

TEST(HydroPlatform, CalmWaterEquilibriumHolds) {
  const Fixture& f = fixture();
  FloatingPlatform sys(f.db, f.params, f.fit, {});
  const Eigen::VectorXd x0 = sys.initialState(Vec6::Zero(), Vec6::Zero());
  double max_dev = 0.0;
  integrate(sys, x0, outputTimes(0.0, 100.0, 1.0), cvode(),
            [&](double, const Eigen::VectorXd& x) { max_dev = std::max(max_dev, sys.displacement(x).head<3>().norm()); });
  EXPECT_LT(max_dev, 1e-6);  // weight balances buoyancy: no drift
}

TEST(HydroPlatform, HeaveFreeDecayPeriodMatchesAddedMassNaturalPeriod) {
  const Fixture& f = fixture();
  FloatingPlatform sys(f.db, f.params, f.fit, {});
  Vec6 eta0 = Vec6::Zero();
  eta0(2) = 1.0;
  std::vector<double> up;  // upward zero crossings
  double t_prev = 0.0, z_prev = 1.0;
  integrate(sys, sys.initialState(eta0, Vec6::Zero()), outputTimes(0.0, 150.0, 0.05), cvode(),
            [&](double t, const Eigen::VectorXd& x) {
              const double z = sys.displacement(x)(2);
              if (z_prev < 0.0 && z >= 0.0) up.push_back(t_prev + (t - t_prev) * (-z_prev) / (z - z_prev));
              t_prev = t;
              z_prev = z;
            });
  ASSERT_GE(up.size(), 4u);
  const double T_sim = (up.back() - up.front()) / (up.size() - 1);
  // closed form: w_n = sqrt(C33 / (m + A33(w_n))), damped by zeta: T_d = T_n / sqrt(1 - zeta^2)
  const double C33 = totalRestoring(f.db, f.params)(2, 2);
  double w = 0.3;
  for (int it = 0; it < 100; ++it) w = std::sqrt(C33 / (f.params.mass + f.db.addedMass(w)(2, 2)));
  const double zeta = (f.params.B_linear(2, 2) + f.db.damping(w)(2, 2)) / (2.0 * (f.params.mass + f.db.addedMass(w)(2, 2)) * w);
  const double T_ref = 2 * kPi / w / std::sqrt(1.0 - zeta * zeta);
  std::printf("heave free decay: T_sim = %.4f s, T_ref = %.4f s (w_n = %.4f rad/s, zeta = %.4f)\n", T_sim, T_ref, w, zeta);
  EXPECT_NEAR(T_sim / T_ref, 1.0, 0.01);
}

namespace {

struct SteadyResult {
  Vec6c td, fd;
};

// Regular wave of amplitude a and period T at heading 0, started in the frequency-domain
// steady state; returns the Fourier amplitudes of the last `periods` periods.
SteadyResult steadyState(RadiationModel rad, double T, double a, int settle, int periods) {
  const Fixture& f = fixture();
  const double w = 2 * kPi / T;
  PlatformOptions o;
  o.radiation = rad;
  o.waves = regularWave(a, T, 0.0);
  FloatingPlatform sys(f.db, f.params, f.fit, o);
  const Vec6c xi = a * solveRao(f.db, rigidBodyMassMatrix(f.params), totalRestoring(f.db, f.params),
                                additionalDamping(f.params), w, 0.0);
  const Vec6c u_hat = Complex(0.0, w) * xi;
  Eigen::VectorXd x0 = sys.initialState(xi.real(), u_hat.real());
  sys.setSteadyRadiation(x0, w, u_hat, 0.0);
  std::vector<double> ts;
  std::vector<std::vector<double>> ys(6);
  const double dt = rad == RadiationModel::Convolution ? sys.historyStep() : T / 40;
  const double t_start = settle * T;
  // outputs at the history step for the convolution model (each output is recorded)
  const std::vector<double> times = outputTimes(0.0, (settle + periods) * T, dt);
  integrate(sys, x0, times, cvode(rad == RadiationModel::Convolution ? dt : 0.0), [&](double t, const Eigen::VectorXd& x) {
    if (t > 0.0) sys.recordAccepted(t, x);
    if (t >= t_start - 1e-9) {
      ts.push_back(t);
      const Vec6 eta = sys.displacement(x);
      for (int i = 0; i < 6; ++i) ys[i].push_back(eta(i));
    }
  });
  SteadyResult r;
  for (int i = 0; i < 6; ++i) r.td(i) = fourier(ts, ys[i], w);
  r.fd = xi;
  return r;
}

}  // namespace

TEST(HydroPlatform, RegularWaveResponseEqualsFrequencyDomainRao) {
  for (double T : {6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0}) {
    const int periods = std::max(2, static_cast<int>(std::ceil(60.0 / T)));
    const SteadyResult r = steadyState(RadiationModel::StateSpace, T, 0.2, 2, periods);
    for (int i : {0, 2, 4}) {
      const double td = std::abs(r.td(i)), fd = std::abs(r.fd(i));
      std::printf("T %5.1f dof %d  TD %.6g  FD %.6g  ratio %.5f\n", T, i + 1, td / 0.2, fd / 0.2, td / fd);
      EXPECT_NEAR(td / fd, 1.0, 0.01) << "T = " << T << " s, dof " << i + 1;
    }
  }
}

namespace {

// Heave decay from 1 m with the given radiation model; heave sampled every 0.05 s.
std::vector<double> heaveDecay(RadiationModel rad, double t_end) {
  const Fixture& f = fixture();
  PlatformOptions o;
  o.radiation = rad;
  FloatingPlatform sys(f.db, f.params, f.fit, o);
  Vec6 eta0 = Vec6::Zero();
  eta0(2) = 1.0;
  std::vector<double> z;
  const double dt = 0.05;  // = the kernel step: every output is recorded in the history
  integrate(sys, sys.initialState(eta0, Vec6::Zero()), outputTimes(0.0, t_end, dt), cvode(dt),
            [&](double t, const Eigen::VectorXd& x) {
              if (t > 0.0) sys.recordAccepted(t, x);
              z.push_back(sys.displacement(x)(2));
            });
  return z;
}

}  // namespace

TEST(HydroPlatform, StateSpaceRadiationMatchesDirectConvolutionInHeaveDecay) {
  const std::vector<double> ss = heaveDecay(RadiationModel::StateSpace, 120.0);
  const std::vector<double> cv = heaveDecay(RadiationModel::Convolution, 120.0);
  const std::vector<double> none = heaveDecay(RadiationModel::None, 120.0);
  ASSERT_EQ(ss.size(), cv.size());
  double err = 0.0, memory_effect = 0.0;
  for (std::size_t k = 0; k < ss.size(); ++k) {
    err = std::max(err, std::abs(ss[k] - cv[k]));
    memory_effect = std::max(memory_effect, std::abs(ss[k] - none[k]));
  }
  std::printf("heave decay: max |state space - convolution| = %.5f m, radiation memory effect %.4f m (1 m start)\n",
              err, memory_effect);
  EXPECT_LT(err, 0.01);             // within 1 % of the amplitude
  EXPECT_GT(memory_effect, 10 * err);  // and the comparison is not trivial: memory matters
}

TEST(HydroPlatform, StateSpaceRadiationMatchesDirectConvolutionInRegularWaves) {
  for (double T : {6.0, 10.0, 15.0, 20.0}) {
    const int periods = std::max(2, static_cast<int>(std::ceil(40.0 / T)));
    const SteadyResult ss = steadyState(RadiationModel::StateSpace, T, 0.2, 2, periods);
    const SteadyResult cv = steadyState(RadiationModel::Convolution, T, 0.2, 2, periods);
    for (int i : {0, 2, 4}) {
      const double r = std::abs(cv.td(i)) / std::abs(ss.td(i));
      std::printf("T %5.1f dof %d  state space %.6g  convolution %.6g  ratio %.5f\n", T, i + 1, std::abs(ss.td(i)) / 0.2,
                  std::abs(cv.td(i)) / 0.2, r);
      EXPECT_NEAR(std::abs(cv.td(i) - ss.td(i)) / std::abs(ss.td(i)), 0.0, 0.01) << "T = " << T << " s, dof " << i + 1;
    }
  }
}

TEST(HydroPlatform, NonlinearHydrostaticsAgreesWithLinearForSmallMotion) {
  // the pressure-integrated hull (closed gdf mesh) against the .hst matrix: heave decay from
  // 0.2 m and a 0.2 m regular wave at 10 s; differences must stay at the level of the 2 %
  // stiffness agreement and the mesh's 0.005 % volume difference
  const Fixture& f = fixture();
  const std::string gdf = database().substr(0, database().rfind('/')) + "/IEA-15-240-RWT.gdf";
  const TriMesh hull = closeAboveWaterline(readGdf(gdf), 15.0);
  std::vector<double> z[2];
  for (int m = 0; m < 2; ++m) {
    PlatformOptions o;
    o.hydrostatics = m == 0 ? HydrostaticsModel::Linear : HydrostaticsModel::Nonlinear;
    o.hull = hull;
    FloatingPlatform sys(f.db, f.params, f.fit, o);
    Vec6 eta0 = Vec6::Zero();
    eta0(2) = 0.2;
    IntegratorOptions opt = cvode();
    opt.method = Method::CvodeAdams;  // non-stiff: no finite-difference Jacobians of the costly RHS
    integrate(sys, sys.initialState(eta0, Vec6::Zero()), outputTimes(0.0, 60.0, 0.5), opt,
              [&](double, const Eigen::VectorXd& x) { z[m].push_back(sys.displacement(x)(2)); });
  }
  double err = 0.0;
  for (std::size_t k = 0; k < z[0].size(); ++k) err = std::max(err, std::abs(z[0][k] - z[1][k]));
  std::printf("heave decay from 0.2 m: max |linear - nonlinear hydrostatics| = %.5f m\n", err);
  EXPECT_LT(err, 0.02 * 0.2);
}

TEST(HydroPlatform, IrregularSeaResponseEqualsSuperposedRaos) {
  // JONSWAP sea (Hs 1 m, Tp 10 s, gamma 3.3), 60 seeded components; after a 240 s ramp (twice the
  // 120 s surge period, so the start-up hardly excites the slow surge mode) and the
  // decay of the start-up transient, the time-domain motion equals the superposition of the
  // frequency-domain responses of the components
  const Fixture& f = fixture();
  const WaveField sea = irregularWave(makeSpectrum(1.0, 10.0, 3.3), 60, 0.3, 1.5, 2024, 0.0, 0.0, 240.0);
  PlatformOptions o;
  o.waves = sea;
  FloatingPlatform sys(f.db, f.params, f.fit, o);
  const Mat6 M = rigidBodyMassMatrix(f.params), C = totalRestoring(f.db, f.params), B = additionalDamping(f.params);
  std::vector<Vec6c> xi;
  for (const WaveComponent& c : sea.components)
    xi.push_back(c.amplitude * std::polar(1.0, c.phase) * solveRao(f.db, M, C, B, c.omega, c.heading));
  double se[3] = {0, 0, 0}, sr[3] = {0, 0, 0};
  integrate(sys, sys.initialState(Vec6::Zero(), Vec6::Zero()), outputTimes(0.0, 900.0, 0.5), cvode(),
            [&](double t, const Eigen::VectorXd& x) {
              if (t < 500.0) return;
              const Vec6 eta = sys.displacement(x);
              Vec6 ref = Vec6::Zero();
              for (std::size_t k = 0; k < xi.size(); ++k) ref += (xi[k] * std::polar(1.0, sea.components[k].omega * t)).real();
              const int dof[3] = {0, 2, 4};
              for (int d = 0; d < 3; ++d) {
                se[d] += (eta(dof[d]) - ref(dof[d])) * (eta(dof[d]) - ref(dof[d]));
                sr[d] += ref(dof[d]) * ref(dof[d]);
              }
            });
  for (int d = 0; d < 3; ++d) {
    const double rel = std::sqrt(se[d] / sr[d]);
    std::printf("irregular sea, dof %d: rms(time domain - superposed RAOs) / rms = %.4f\n", 2 * d + 1, rel);
    EXPECT_LT(rel, 0.02);
  }
}
