// Sea states: the generated irregular sea against its spectrum, reproducibility per seed, the
// decomposition of an elevation record, the tabulated harmonic sum against the direct one, the ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "hydro/errors.hpp"
#include "hydro/harmonic_series.hpp"
#include "hydro/sea_state.hpp"

using namespace heavesim;

namespace {
constexpr double kG = 9.80665, kPi = std::numbers::pi;

/// Time-domain variance of the elevation at the origin over [0, T] (samples every dt).
double sampledVariance(const WaveField& w, double T, double dt) {
  double s = 0.0, s2 = 0.0;
  const int n = static_cast<int>(T / dt);
  for (int i = 0; i < n; ++i) {
    const double e = w.elevation(i * dt, 0.0, 0.0);
    s += e, s2 += e * e;
  }
  return s2 / n - (s / n) * (s / n);
}
}  // namespace

TEST(SeaState, IrregularSeaHoldsTheSpectralVarianceAndHs) {
  for (double gamma : {1.0, 3.3}) {
    const Spectrum S = makeSpectrum(6.0, 12.0, gamma);
    const double wp = 2 * kPi / 12.0, m0 = 36.0 / 16.0;
    const WaveField w = irregularWave(S, 200, 0.5 * wp, 5.0 * wp, 11);
    // deterministic amplitudes sqrt(2 x the bin's integral of S): sum a^2/2 is the spectral
    // integral over the range (to the quadratures' 1e-6), which holds all but 0.2 % of m0 (the
    // omega^-5 tail above 5 wp: 5 / (4 5^4) of m0 for PM)
    const double in_range = spectralVariance(S, 0.5 * wp, 5.0 * wp);
    EXPECT_NEAR(seaVariance(w) / in_range, 1.0, 1e-6) << gamma;
    EXPECT_NEAR(in_range / m0, 1.0, 3e-3) << gamma;
    EXPECT_NEAR(4.0 * std::sqrt(seaVariance(w)) / 6.0, 1.0, 3e-3) << gamma;  // Hs = 4 sqrt(m0)
    // the time series over 3 h: the cross terms of different components average out as
    // 1 / (dw T) (dw T = 150 here), so the sampled variance is sum a^2/2 within 2 %
    EXPECT_NEAR(sampledVariance(w, 10800.0, 0.5) / seaVariance(w), 1.0, 0.02) << gamma;
  }
}

TEST(SeaState, SeedsReproduceAndTheGeneratorIsTheStandardMersenneTwister) {
  const Spectrum S = makeSpectrum(4.0, 10.0, 3.3);
  const WaveField a = irregularWave(S, 50, 0.3, 3.0, 7), b = irregularWave(S, 50, 0.3, 3.0, 7);
  const WaveField c = irregularWave(S, 50, 0.3, 3.0, 8);
  ASSERT_EQ(a.components.size(), 50u);
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(a.components[k].phase, b.components[k].phase);
    EXPECT_EQ(a.components[k].omega, b.components[k].omega);
    EXPECT_NE(a.components[k].phase, c.components[k].phase);
  }
  // the documented mapping: per component, first the frequency shift then the phase, each
  // u = (mt19937_64() >> 11) 2^-53 (std::mt19937_64 is specified bit for bit by the standard)
  std::mt19937_64 rng(7);
  const double dw = (3.0 - 0.3) / 50;
  const double u1 = static_cast<double>(rng() >> 11) * 0x1.0p-53, u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  EXPECT_EQ(a.components[0].omega, 0.3 + 0.5 * dw + (u1 - 0.5) * dw);
  EXPECT_EQ(a.components[0].phase, 2 * kPi * u2);
  std::mt19937_64 std_check;  // the standard's requirement on the 10000th output of the default seed
  std_check.discard(9999);
  EXPECT_EQ(std_check(), 9981545732273789042ull);
}

TEST(SeaState, AnElevationRecordOfARegularWaveIsThatWave) {
  // whole periods, sampled without the end point: one component, amplitude and phase exact
  const double A = 2.5, T = 10.0, ph = 0.4, dt = 0.05;
  std::vector<double> t, eta;
  for (int i = 0; i < 12000; ++i) t.push_back(i * dt), eta.push_back(A * std::cos(2 * kPi / T * i * dt + ph));
  const WaveField w = elevationRecordWave(t, eta, 0.3, 0.0, 0.0, kG);
  ASSERT_EQ(w.components.size(), 1u);
  EXPECT_NEAR(w.components[0].amplitude, A, 1e-12);
  EXPECT_NEAR(w.components[0].omega, 2 * kPi / T, 1e-15);
  EXPECT_NEAR(std::remainder(w.components[0].phase - ph, 2 * kPi), 0.0, 1e-12);
  EXPECT_EQ(w.components[0].heading, 0.3);
}

TEST(SeaState, AnElevationRecordIsReproducedAtItsSamples) {
  // an irregular record starting before t = 0, not uniform: resampled, then exact at the samples
  const WaveField sea = irregularWave(makeSpectrum(3.0, 9.0, 3.3), 80, 0.3, 3.5, 3);
  std::vector<double> t, eta;
  for (int i = 0; i < 3001; ++i) t.push_back(-20.0 + 0.1 * i), eta.push_back(sea.elevation(t.back(), 0.0, 0.0) + 0.7);
  const WaveField w = elevationRecordWave(t, eta, 0.0, 0.0, 0.0, kG);
  double mean = 0.0, var = 0.0;
  for (double e : eta) mean += e / static_cast<double>(eta.size());
  for (double e : eta) var += (e - mean) * (e - mean) / static_cast<double>(eta.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::abs(w.elevation(t[i], 0.0, 0.0) - (eta[i] - mean)));
  EXPECT_LT(worst, 1e-11);  // the record's mean is removed
  // the variance of the components is the record's (Parseval)
  EXPECT_NEAR(seaVariance(w) / var, 1.0, 1e-12);
  EXPECT_THROW(elevationRecordWave({0, 1, 2}, {0, 1, 0}, 0, 0, 0, kG), HydroInputError);
}

TEST(SeaState, TabulatedSumMatchesTheDirectSumWithinItsStatedError) {
  const WaveField sea = irregularWave(makeSpectrum(4.0, 10.0, 3.3), 200, 0.3, 3.2, 5);
  std::vector<double> w;
  std::vector<Vec6c> A;
  double sumA = 0.0, sumAw = 0.0, sumAw2 = 0.0;
  for (const WaveComponent& c : sea.components) {
    w.push_back(c.omega);
    Vec6c a;
    for (int i = 0; i < 6; ++i) a(i) = c.amplitude * std::polar(1.0 + i, c.phase + 0.3 * i);
    A.push_back(a);
    sumA += 6 * c.amplitude, sumAw += 6 * c.amplitude * c.omega, sumAw2 += 6 * c.amplitude * c.omega * c.omega;
  }
  const HarmonicSeries s(w, A, 700.0);
  ASSERT_TRUE(s.tabulated());
  EXPECT_NEAR(s.tableStep(), 2 * kPi / (32 * sea.components.back().omega), 1e-12);
  double e0 = 0.0, e1 = 0.0, e2 = 0.0;
  for (double t = 0.0; t < 700.0; t += 0.0137) {
    Vec6 y, yd, ydd, y0, yd0, ydd0;
    s.evaluate(t, &y, &yd, &ydd);
    s.evaluateDirect(t, &y0, &yd0, &ydd0);
    e0 = std::max(e0, (y - y0).cwiseAbs().maxCoeff());
    e1 = std::max(e1, (yd - yd0).cwiseAbs().maxCoeff());
    e2 = std::max(e2, (ydd - ydd0).cwiseAbs().maxCoeff());
  }
  // per component: value <= |A| (w h)^6 / 46080 = 1.3e-9 |A| (w h = 2 pi / 32 at the highest);
  // the sum of all components' bounds (times 6 for the 6 channels' largest amplitude) bounds it
  EXPECT_LT(e0, 1.3e-9 * sumA);
  EXPECT_LT(e1, 2.6e-8 * sumAw);
  EXPECT_LT(e2, 5e-7 * sumAw2);
  // beyond the table and before 0: the direct sum
  Vec6 y, y0;
  s.evaluate(1e4, &y, nullptr, nullptr);
  s.evaluateDirect(1e4, &y0, nullptr, nullptr);
  EXPECT_EQ(y, y0);
  s.evaluate(-3.0, &y, nullptr, nullptr);
  s.evaluateDirect(-3.0, &y0, nullptr, nullptr);
  EXPECT_EQ(y, y0);
}

TEST(SeaState, DirectAndTabulatedSumsDriveTheSameChannels) {
  // heave and pitch driven only (a head-sea vessel without surge): both paths hold the other four
  // channels at exactly +0, and the direct sum equals an independent cosine sum in the driven ones
  const std::vector<double> w = {0.4, 0.9, 1.7};
  std::vector<Vec6c> A(3, Vec6c::Zero());
  for (int k = 0; k < 3; ++k) {
    A[static_cast<size_t>(k)](2) = std::polar(0.5 + k, 0.3 * k);
    A[static_cast<size_t>(k)](4) = std::polar(0.01 * (k + 1), -0.7 * k);
  }
  const HarmonicSeries tab(w, A, 200.0), direct(w, A, 0.0);
  ASSERT_TRUE(tab.tabulated());
  ASSERT_FALSE(direct.tabulated());
  for (const HarmonicSeries* s : {&tab, &direct}) {
    ASSERT_EQ(s->drivenChannels(), 2);
    EXPECT_EQ(s->drivenChannel(0), 2);
    EXPECT_EQ(s->drivenChannel(1), 4);
  }
  for (double t : {0.0, 3.3, 57.1, 199.0, 250.0}) {
    Vec6 y[2], yd[2], ydd[2];
    tab.evaluate(t, &y[0], &yd[0], &ydd[0]);
    direct.evaluate(t, &y[1], &yd[1], &ydd[1]);
    for (int p = 0; p < 2; ++p)
      for (int i : {0, 1, 3, 5}) {
        EXPECT_EQ(y[p](i), 0.0);
        EXPECT_FALSE(std::signbit(y[p](i)));
        EXPECT_EQ(yd[p](i), 0.0);
        EXPECT_EQ(ydd[p](i), 0.0);
      }
    for (int i : {2, 4}) {
      double ref = 0.0;
      for (int k = 0; k < 3; ++k) ref += std::abs(A[static_cast<size_t>(k)](i)) * std::cos(w[static_cast<size_t>(k)] * t + std::arg(A[static_cast<size_t>(k)](i)));
      EXPECT_NEAR(y[1](i), ref, 1e-13) << t;
      EXPECT_NEAR(y[0](i), ref, 1e-8) << t;
    }
  }
}

TEST(SeaState, RaisedCosineRampAndComponentMotion) {
  EXPECT_EQ(raisedCosineRamp(-1.0, 20.0).r, 0.0);
  EXPECT_EQ(raisedCosineRamp(25.0, 20.0).r, 1.0);
  EXPECT_NEAR(raisedCosineRamp(10.0, 20.0).r, 0.5, 1e-15);
  const double h = 1e-5;
  for (double t : {1.0, 7.0, 13.0, 19.0}) {
    EXPECT_NEAR((raisedCosineRamp(t + h, 20.0).r - raisedCosineRamp(t - h, 20.0).r) / (2 * h), raisedCosineRamp(t, 20.0).rd, 1e-9);
    EXPECT_NEAR((raisedCosineRamp(t + h, 20.0).rd - raisedCosineRamp(t - h, 20.0).rd) / (2 * h), raisedCosineRamp(t, 20.0).rdd, 1e-8);
  }
  WaveField sea = irregularWave(makeSpectrum(4.0, 10.0, 3.3), 100, 0.3, 3.0, 2, 0.0, 0.0, 30.0);
  const ComponentMotion m(sea, [](double, double) { Vec6c r = Vec6c::Zero(); r(2) = 0.5; return r; }, 200.0);
  Vec6 x, v, a;
  m.evaluate(0.0, &x, &v, &a);
  EXPECT_EQ(x.norm() + v.norm() + a.norm(), 0.0);
  m.evaluate(31.0, &x, &v, &a);  // after the ramp: heave = RAO x elevation
  EXPECT_NEAR(x(2), 0.5 * sea.elevation(31.0, 0.0, 0.0), 1e-9);
  EXPECT_EQ(x(0), 0.0);
  for (double t : {5.0, 15.0, 29.0, 60.0}) {  // velocity and acceleration are the derivatives
    Vec6 xp, xm, vp, vm;
    m.evaluate(t + 1e-4, &xp, &vp, nullptr);
    m.evaluate(t - 1e-4, &xm, &vm, nullptr);
    m.evaluate(t, &x, &v, &a);
    EXPECT_NEAR((xp(2) - xm(2)) / 2e-4, v(2), 1e-6);
    EXPECT_NEAR((vp(2) - vm(2)) / 2e-4, a(2), 1e-5);
  }
}
