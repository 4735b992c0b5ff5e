#include "hydro/waves.hpp"

#include "hydro/block_rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "hydro/errors.hpp"

namespace heavesim {

namespace {
constexpr double kPi = std::numbers::pi;

double rampFactor(double t, double T) {
  if (T <= 0.0 || t >= T) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * t / T));
}
}  // namespace

double waveNumber(double omega, double depth, double g) {
  if (!(omega > 0.0)) throw std::invalid_argument("waveNumber: omega must be positive");
  const double k_deep = omega * omega / g;
  if (depth <= 0.0 || k_deep * depth > 20.0) return k_deep;  // tanh(20) = 1 - 8e-18
  // start from the shallow/deep blend and Newton-iterate f(k) = g k tanh(kh) - omega^2
  double k = k_deep / std::sqrt(std::tanh(k_deep * depth));
  for (int it = 0; it < 50; ++it) {
    const double th = std::tanh(k * depth);
    const double f = g * k * th - omega * omega;
    const double df = g * th + g * k * depth * (1.0 - th * th);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) <= 1e-15 * k) break;
  }
  return k;
}

double WaveField::ramp(double t) const { return rampFactor(t, ramp_time); }

double WaveField::elevation(double t, double x, double y) const {
  double eta = 0.0;
  for (const WaveComponent& c : components)
    eta += c.amplitude * std::cos(c.omega * t - c.k * (x * std::cos(c.heading) + y * std::sin(c.heading)) + c.phase);
  return ramp(t) * eta;
}

std::vector<double> WaveField::elevations(const std::vector<double>& t, double x, double y) const {
  const std::size_t n = t.size();
  std::vector<double> eta(n, 0.0);
  std::vector<double> phase0(components.size());
  for (std::size_t k = 0; k < components.size(); ++k) {
    const WaveComponent& c = components[k];
    phase0[k] = c.phase - c.k * (x * std::cos(c.heading) + y * std::sin(c.heading));
  }
  // block by block of kRotationBlock samples, every component into the block
  forEachRotationBlock(n, [&](std::size_t m0, std::size_t m1) {
    // evenly spaced within a few ulps (t[m] = t0 + m dt rounded)? then rotate, else cosines
    const double dt = m1 - m0 > 1 ? (t[m1 - 1] - t[m0]) / static_cast<double>(m1 - 1 - m0) : 0.0;
    bool even = true;
    for (std::size_t m = m0; m < m1 && even; ++m)
      even = std::abs(t[m] - (t[m0] + static_cast<double>(m - m0) * dt)) <=
             16.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t[m]), std::abs(t[m0]));
    for (std::size_t k = 0; k < components.size(); ++k) {
      const WaveComponent& c = components[k];
      if (!even) {
        for (std::size_t m = m0; m < m1; ++m) eta[m] += c.amplitude * std::cos(c.omega * t[m] + phase0[k]);
        continue;
      }
      rotateBlock(std::polar(c.amplitude, c.omega * t[m0] + phase0[k]), std::polar(1.0, c.omega * dt), m1 - m0,
                  [&](std::size_t m, Complex rot) { eta[m0 + m] += rot.real(); });
    }
  });
  for (std::size_t m = 0; m < n; ++m) eta[m] *= ramp(t[m]);
  return eta;
}

WaveField regularWave(double amplitude, double period, double heading, double phase, double depth,
                      double ramp_time, double g) {
  if (!(period > 0.0)) throw HydroInputError("waves", 0, "period", "must be positive (s), got " + std::to_string(period));
  if (!(amplitude >= 0.0)) throw HydroInputError("waves", 0, "amplitude", "must be >= 0 (m), got " + std::to_string(amplitude));
  if (ramp_time < 0.0) throw HydroInputError("waves", 0, "ramp_time", "must be >= 0 (s)");
  WaveField w;
  w.depth = depth;
  w.g = g;
  w.ramp_time = ramp_time;
  const double omega = 2.0 * kPi / period;
  w.components.push_back({amplitude, omega, waveNumber(omega, depth, g), heading, phase});
  return w;
}

double Spectrum::density(double omega) const {
  if (omega <= 0.0) return 0.0;
  const double wp = 2.0 * kPi / Tp;
  const double r = wp / omega;
  const double pm = 5.0 / 16.0 * Hs * Hs * std::pow(wp, 4) * std::pow(omega, -5) * std::exp(-1.25 * r * r * r * r);
  if (gamma == 1.0) return pm;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double e = std::exp(-(omega - wp) * (omega - wp) / (2.0 * sigma * sigma * wp * wp));
  return alpha * pm * std::pow(gamma, e);
}

Spectrum makeSpectrum(double Hs, double Tp, double gamma) {
  if (!(Hs > 0.0)) throw HydroInputError("waves", 0, "Hs", "significant wave height must be positive (m)");
  if (!(Tp > 0.0)) throw HydroInputError("waves", 0, "Tp", "peak period must be positive (s)");
  if (!(gamma >= 1.0 && gamma <= 20.0)) throw HydroInputError("waves", 0, "gamma", "must be in 1..20");
  Spectrum s{Hs, Tp, gamma, 1.0};
  if (gamma != 1.0) {
    // m0 by composite Simpson on omega in (0, 20 wp]; the integrand vanishes faster than any
    // power at 0 and decays as omega^-5 (tail above 20 wp: < 1e-6 of m0)
    const double wp = 2.0 * kPi / Tp;
    const int n = 20000;
    const double h = 20.0 * wp / n;
    double sum = 0.0;
    for (int i = 1; i <= n; ++i) sum += (i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * s.density(i * h);
    const double m0 = sum * h / 3.0;
    s.alpha = Hs * Hs / 16.0 / m0;
  }
  return s;
}

WaveField irregularWave(const Spectrum& s, int n, double omega_min, double omega_max, std::uint64_t seed,
                        double heading, double depth, double ramp_time, double g, bool jitter) {
  if (n < 1) throw HydroInputError("waves", 0, "components", "need at least one component");
  if (!(omega_min > 0.0 && omega_max > omega_min))
    throw HydroInputError("waves", 0, "omega_max", "need 0 < omega_min < omega_max (rad/s)");
  std::mt19937_64 rng(seed);
  auto uniform = [&rng]() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  WaveField w;
  w.depth = depth;
  w.g = g;
  w.ramp_time = ramp_time;
  const double dw = (omega_max - omega_min) / n;
  for (int k = 0; k < n; ++k) {
    const double shift = jitter ? (uniform() - 0.5) * dw : 0.0;
    const double omega = omega_min + (k + 0.5) * dw + shift;
    // the bin's variance (Simpson, 16 intervals) at the bin's random frequency: sum a^2 / 2 is the
    // spectral integral over [omega_min, omega_max] whatever the shifts
    const double lo = omega_min + k * dw, hb = dw / 16.0;
    double m = s.density(lo) + s.density(lo + dw);
    for (int i = 1; i < 16; ++i) m += (i % 2 ? 4.0 : 2.0) * s.density(lo + i * hb);
    const double a = std::sqrt(2.0 * m * hb / 3.0);
    w.components.push_back({a, omega, waveNumber(omega, depth, g), heading, 2.0 * kPi * uniform()});
  }
  return w;
}

WaveExcitation makeExcitation(const HydroDatabase& db, const WaveField& waves) {
  WaveExcitation e;
  e.ramp_time = waves.ramp_time;
  for (const WaveComponent& c : waves.components) {
    e.aX.push_back(c.amplitude * std::polar(1.0, c.phase) * db.excitation(c.omega, c.heading));
    e.omega.push_back(c.omega);
  }
  if (waves.table_end > 0.0 && e.omega.size() > 1) e.series = HarmonicSeries(e.omega, e.aX, waves.table_end);
  return e;
}

Vec6 WaveExcitation::force(double t) const {
  if (!series.empty()) return rampFactor(t, ramp_time) * series.value(t);
  Vec6 f = Vec6::Zero();
  const std::size_t n = omega.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double c = std::cos(omega[k] * t), s = std::sin(omega[k] * t);
    // Re(aX (c + i s)) = Re(aX) c - Im(aX) s
    f += aX[k].real() * c - aX[k].imag() * s;
  }
  return rampFactor(t, ramp_time) * f;
}

}  // namespace heavesim
