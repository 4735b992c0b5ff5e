// Airy waves, dispersion, spectra and excitation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "hydro/errors.hpp"
#include "hydro/waves.hpp"

using namespace heavesim;

namespace {
constexpr double kG = 9.80665, kPi = std::numbers::pi;

double simpson(const Spectrum& s, double a, double b, int n, int moment = 0) {
  const double h = (b - a) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = a + i * h;
    const double c = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += c * s.density(w) * std::pow(w, moment);
  }
  return sum * h / 3.0;
}
}  // namespace

TEST(Waves, DeepWaterTenSecondWavelengthIs156m) {
  const double k = waveNumber(2 * kPi / 10.0, 0.0, kG);
  EXPECT_NEAR(2 * kPi / k, 156.08, 0.01);  // g T^2 / (2 pi), g = 9.80665 (156.1 m in the note)
  EXPECT_DOUBLE_EQ(waveNumber(2 * kPi / 10.0, 3600.0, kG), k);  // 3600 m is deep
}

TEST(Waves, FiniteDepthDispersionInvertsTheClosedForm) {
  for (double h : {5.0, 20.0, 50.0, 200.0}) {
    for (double k : {0.001, 0.01, 0.05, 0.2, 1.0}) {
      const double omega = std::sqrt(kG * k * std::tanh(k * h));
      EXPECT_NEAR(waveNumber(omega, h, kG) / k, 1.0, 1e-12) << h << " " << k;
    }
  }
  // shallow-water limit: phase speed sqrt(g h)
  const double h = 2.0, omega = 2 * kPi / 60.0;
  EXPECT_NEAR(omega / waveNumber(omega, h, kG) / std::sqrt(kG * h), 1.0, 1e-3);
}

TEST(Waves, PiersonMoskowitzAndJonswapMoments) {
  const Spectrum pm = makeSpectrum(4.0, 10.0, 1.0);
  EXPECT_NEAR(simpson(pm, 1e-3, 20.0, 200000) / (16.0 / 16.0), 1.0, 1e-4);  // m0 = Hs^2/16 = 1
  // the peak is at wp
  double best = 0, wbest = 0;
  for (double w = 0.3; w < 1.0; w += 1e-4)
    if (pm.density(w) > best) best = pm.density(w), wbest = w;
  EXPECT_NEAR(wbest, 2 * kPi / 10.0, 2e-4);
  const Spectrum js = makeSpectrum(4.0, 10.0, 3.3);
  EXPECT_NEAR(simpson(js, 1e-3, 20.0, 200000), 1.0, 1e-4);
  // normalisation against the published approximation alpha = 1 - 0.287 ln(gamma) (DNV-RP-C205)
  EXPECT_NEAR(js.alpha / (1.0 - 0.287 * std::log(3.3)), 1.0, 0.02);
  // the JONSWAP peak is gamma alpha times the PM peak
  EXPECT_NEAR(js.density(2 * kPi / 10.0) / pm.density(2 * kPi / 10.0), 3.3 * js.alpha, 1e-12);
  // mean period T1 = 2 pi m0 / m1 of PM: 0.772 Tp
  EXPECT_NEAR(2 * kPi * simpson(pm, 1e-3, 40.0, 400000) / simpson(pm, 1e-3, 40.0, 400000, 1) / 10.0, 0.772, 0.002);
}

TEST(Waves, IrregularSeaVarianceAndSeeds) {
  const Spectrum js = makeSpectrum(6.0, 12.0, 3.3);
  const WaveField a = irregularWave(js, 400, 0.1, 3.0, 42);
  double var = 0.0;
  for (const auto& c : a.components) var += 0.5 * c.amplitude * c.amplitude;
  EXPECT_NEAR(var / (36.0 / 16.0), 1.0, 0.01);
  // a 3 h record has the variance of its components (ergodic within a few percent)
  double s2 = 0.0;
  const int n = 108000;
  for (int i = 0; i < n; ++i) {
    const double e = a.elevation(i * 0.1, 0.0, 0.0);
    s2 += e * e;
  }
  EXPECT_NEAR(s2 / n / var, 1.0, 0.05);
  const WaveField b = irregularWave(js, 400, 0.1, 3.0, 42), c = irregularWave(js, 400, 0.1, 3.0, 43);
  EXPECT_EQ(a.components[17].phase, b.components[17].phase);
  EXPECT_NE(a.components[17].phase, c.components[17].phase);
}

// The elevation on an output grid by rotation (WaveField::elevations) against a cosine per
// component and sample (elevation): 600 s every 0.05 s plus a last sample off the grid, ramped,
// away from the origin; 200 components: differences at the rounding level of the sum.
TEST(Waves, ElevationsOnAGridEqualTheDirectSum) {
  WaveField a = irregularWave(makeSpectrum(4.0, 10.0, 3.3), 200, 0.314, 3.14, 7, 0.4);
  a.ramp_time = 30.0;
  std::vector<double> t = {0.0};
  while (t.back() < 600.0) t.push_back(0.05 * static_cast<double>(t.size()));
  t.push_back(600.0123);  // uneven last block: cosines
  double amp = 0.0;
  for (const WaveComponent& c : a.components) amp += c.amplitude;
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{35.0, -12.0}}) {
    const std::vector<double> e = a.elevations(t, x, y);
    ASSERT_EQ(e.size(), t.size());
    double err = 0.0;
    for (std::size_t m = 0; m < t.size(); ++m) err = std::max(err, std::abs(e[m] - a.elevation(t[m], x, y)));
    EXPECT_LT(err, 1e-13 * amp) << "at (" << x << ", " << y << ")";
  }
  const WaveField r = regularWave(2.0, 10.0, 0.0, 0.3);
  EXPECT_NEAR(r.elevations({0.0, 2.5, 5.0}, 0.0, 0.0)[1], 2.0 * std::cos(kPi / 2 + 0.3), 1e-15);
  EXPECT_TRUE(r.elevations({}, 0.0, 0.0).empty());
}

TEST(Waves, RegularWaveElevationRampAndErrors) {
  const WaveField w = regularWave(2.0, 10.0, kPi / 2, 0.3, 0.0, 20.0);
  const double k = waveNumber(2 * kPi / 10, 0, kG);
  EXPECT_NEAR(w.elevation(30.0, 5.0, 7.0), 2.0 * std::cos(2 * kPi / 10 * 30.0 - k * 7.0 + 0.3), 1e-12);
  EXPECT_EQ(w.ramp(0.0), 0.0);
  EXPECT_EQ(w.ramp(20.0), 1.0);
  EXPECT_NEAR(w.ramp(10.0), 0.5, 1e-15);
  EXPECT_NEAR((w.ramp(1e-4) - w.ramp(0.0)) / 1e-4, 0.0, 1e-4);  // smooth start
  EXPECT_THROW(regularWave(1.0, 0.0, 0.0), HydroInputError);
  EXPECT_THROW(regularWave(-1.0, 10.0, 0.0), HydroInputError);
  EXPECT_THROW(makeSpectrum(0.0, 10.0, 1.0), HydroInputError);
  try {
    makeSpectrum(2.0, 10.0, 0.5);
    FAIL();
  } catch (const HydroInputError& e) {
    EXPECT_STREQ(e.what(), "waves: gamma: must be in 1..20");
  }
}

TEST(Waves, ExcitationFollowsWamitPhaseConvention) {
  HydroDatabase db;
  db.omega = {0.5, 1.0};
  db.A = {Mat6::Zero(), Mat6::Zero()};
  db.B = db.A;
  db.heading = {0.0};
  Vec6c x = Vec6c::Zero();
  x(2) = std::polar(1.0e6, 0.4);
  db.X = {x, x};
  const WaveField w = regularWave(1.5, 2 * kPi / 0.75, 0.0, 0.2);
  const WaveExcitation e = makeExcitation(db, w);
  for (double t : {0.0, 1.0, 3.7}) EXPECT_NEAR(e.force(t)(2), 1.5e6 * std::cos(0.75 * t + 0.2 + 0.4), 1e-6);
}
