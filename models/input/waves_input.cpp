#include "models/input/waves_input.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "hydro/errors.hpp"
#include "hydro/io/elevation_record.hpp"
#include "hydro/sea_state.hpp"
#include "solver/format.hpp"

namespace heavesim {

namespace {
constexpr double kPi = std::numbers::pi;
/// Default frequency range of an irregular sea, in multiples of the peak frequency: below 0.5 wp
/// the spectra hold exp(-20) of their peak; above 5 wp lies 0.2 % of the variance (the omega^-5 tail).
constexpr double kDefaultLow = 0.5, kDefaultHigh = 5.0;
/// Least fraction of a sea's variance the response range must cover.
constexpr double kMinCovered = 0.99;

std::string fmt(double v) { return shortest(v); }
/// Three significant digits (a range, a percentage in a message).
std::string sig3(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}
std::string pct(double f) { return (f < 1e-9 ? std::string("0") : sig3(100.0 * f)) + " %"; }
/// The key if present, else the map.
InputNode at(const InputNode& waves, const char* key) { return waves.has(key) ? waves[key] : waves; }
}  // namespace

const char* seaTypeName(SeaType t) {
  return t == SeaType::Irregular ? "irregular" : t == SeaType::ElevationFile ? "elevation_file" : "regular";
}

void parseSeaKeys(const InputNode& n, SeaSpec& s, const std::string& base_dir) {
  if (auto c = n.optional("type")) {
    const std::string t = c->asChoice({"regular", "irregular", "elevation_file"});
    s.type = t == "irregular" ? SeaType::Irregular : t == "elevation_file" ? SeaType::ElevationFile : SeaType::Regular;
  }
  auto word = [](const InputNode& c, const char* w) { return c.isScalar() && c.asString() == w; };
  if (auto c = n.optional("ramp_duration"); c && !word(*c, "platform")) s.ramp_duration = c->asDouble(0.0, 1e300);
  if (auto c = n.optional("spectrum")) s.spectrum = c->asChoice({"jonswap", "pierson-moskowitz"});
  if (auto c = n.optional("hs")) s.hs = c->asPositive();
  if (auto c = n.optional("tp")) s.tp = c->asPositive();
  if (auto c = n.optional("gamma")) s.gamma = c->asDouble(1.0, 20.0);
  if (auto c = n.optional("seed")) s.seed = static_cast<std::uint64_t>(c->asInt(0, 9007199254740992L));
  if (auto c = n.optional("components")) s.components = static_cast<int>(c->asInt(1, 100000));
  if (auto c = n.optional("omega_min")) s.omega_min = word(*c, "auto") ? 0.0 : c->asPositive();
  if (auto c = n.optional("omega_max")) s.omega_max = word(*c, "auto") ? 0.0 : c->asPositive();
  if (s.omega_min > 0.0 && s.omega_max > 0.0 && !(s.omega_min < s.omega_max))
    n["omega_max"].failMessage("expected omega_max above omega_min (" + fmt(s.omega_min) + " rad/s), got " +
                               fmt(s.omega_max) + " rad/s");
  if (auto c = n.optional("elevation_file"); c && !word(*c, "none")) {
    s.elevation_file = resolvePath(c->asString(), base_dir);
    if (s.type == SeaType::ElevationFile && !std::filesystem::is_regular_file(s.elevation_file))
      c->failMessage("expected an existing file, got '" + s.elevation_file + "' (not found)");
  }
  if (s.type == SeaType::ElevationFile && s.elevation_file.empty())
    n.failMessage("expected waves.elevation_file (a CSV of t in s and elevation in m) with type elevation_file");
}

WaveField buildSea(const InputNode& n, const SeaSpec& s, double heading, double depth, double g, double ramp_time,
                   double duration, const ResponseRange& range) {
  const std::string in_range = "[" + sig3(range.lo) + ", " + sig3(range.hi) + "] rad/s of " + range.what;
  const double table_end = 1.05 * duration + 10.0;
  if (s.type == SeaType::Irregular) {
    const double gamma = s.spectrum == "pierson-moskowitz" ? 1.0 : s.gamma;
    const Spectrum S = makeSpectrum(s.hs, s.tp, gamma);
    const double wp = 2.0 * kPi / s.tp, m0 = s.hs * s.hs / 16.0;
    // the response range must hold the sea: no energy inside, or less than 99 % of it, is an error
    if (std::isfinite(range.hi) || range.lo > 0.0) {
      const double covered =
          spectralVariance(S, std::max(range.lo, 1e-3 * wp), std::min(range.hi, 50.0 * wp)) / m0;
      if (!(covered >= kMinCovered))
        at(n, "tp").failMessage("expected a sea inside the frequencies " + in_range + " (at least " +
                                pct(kMinCovered) + " of its variance), got " + pct(covered) + " for Hs " + fmt(s.hs) +
                                " m, Tp " + fmt(s.tp) + " s" + (covered < 1e-6 ? " (no energy inside)" : ""));
    }
    double lo = s.omega_min > 0.0 ? s.omega_min : std::max(kDefaultLow * wp, range.lo);
    double hi = s.omega_max > 0.0 ? s.omega_max : std::min(kDefaultHigh * wp, range.hi);
    if (s.omega_min > 0.0 && lo < range.lo)
      n["omega_min"].failMessage("expected omega_min inside " + in_range + ", got " + fmt(lo) + " rad/s");
    if (s.omega_max > 0.0 && hi > range.hi)
      n["omega_max"].failMessage("expected omega_max inside " + in_range + ", got " + fmt(hi) + " rad/s");
    if (!(lo < hi))
      at(n, s.omega_max > 0.0 ? "omega_max" : "omega_min")
          .failMessage("expected omega_min below omega_max, got " + fmt(lo) + " and " + fmt(hi) + " rad/s");
    WaveField w = irregularWave(S, s.components, lo, hi, s.seed, heading, depth, ramp_time, g);
    w.table_end = table_end;
    return w;
  }
  if (s.type == SeaType::ElevationFile) {
    const InputNode key = at(n, "elevation_file");
    ElevationRecord rec;
    try {
      rec = readElevationRecord(s.elevation_file);
    } catch (const HydroInputError& e) {
      key.failMessage(std::string("expected a readable elevation record: ") + e.what());
    }
    const std::size_t N = rec.t.size();
    const double dt = (rec.t.back() - rec.t.front()) / static_cast<double>(N - 1);
    const double t_end = rec.t.front() + static_cast<double>(N) * dt;  // the record's periodic extension
    if (rec.t.front() > 0.0 || t_end < duration * (1.0 - 1e-12))
      key.failMessage("expected a record covering the run [0, " + fmt(duration) + "] s (the record repeats after " +
                      fmt(N * dt) + " s: t0 + N dt), got " + fmt(rec.t.front()) + " .. " + fmt(t_end) + " s in " +
                      s.elevation_file);
    const double cut = s.omega_max > 0.0 ? s.omega_max : 0.0;
    WaveField all = elevationRecordWave(rec.t, rec.eta, heading, depth, ramp_time, g, cut);
    const double total = seaVariance(all);
    if (!(total > 0.0)) key.failMessage("expected a record with waves, got a constant elevation in " + s.elevation_file);
    WaveField w = all;
    w.components.clear();
    for (const WaveComponent& c : all.components)
      if (c.omega >= range.lo && c.omega <= range.hi) w.components.push_back(c);
    const double covered = seaVariance(w) / total;
    if (!(covered >= kMinCovered))
      key.failMessage("expected a record inside the frequencies " + in_range + " (at least " + pct(kMinCovered) +
                      " of its variance), got " + pct(covered) + " in " + s.elevation_file);
    w.table_end = table_end;
    return w;
  }
  WaveField w;
  w.depth = depth;
  w.g = g;
  w.ramp_time = ramp_time;
  return w;
}

double coveredFraction(const WaveField& w, const ResponseRange& range) {
  double in = 0.0, all = 0.0;
  for (const WaveComponent& c : w.components) {
    all += c.amplitude * c.amplitude;
    if (c.omega >= range.lo && c.omega <= range.hi) in += c.amplitude * c.amplitude;
  }
  return all > 0.0 ? in / all : 1.0;
}

double representativePeriod(const SeaSpec& s, const WaveField& w) {
  if (s.type == SeaType::Irregular) return s.tp;
  const WaveComponent* big = nullptr;
  for (const WaveComponent& c : w.components)
    if (!big || c.amplitude > big->amplitude) big = &c;
  return big ? 2.0 * kPi / big->omega : 10.0;
}

std::string seaYaml(const SeaSpec& s) {
  std::ostringstream o;
  o << "  type: " << seaTypeName(s.type) << "              # regular | irregular | elevation_file\n"
       "  ramp_duration: " << (s.ramp_duration ? fmt(*s.ramp_duration) : std::string("platform"))
    << "    # raised-cosine ramp of the sea, s (platform: platform.ramp_duration with its shape)\n"
       "  spectrum: " << s.spectrum << "            # irregular: jonswap | pierson-moskowitz\n"
       "  hs: " << fmt(s.hs) << "                     # irregular: significant wave height, m\n"
       "  tp: " << fmt(s.tp) << "                    # irregular: peak period, s\n"
       "  gamma: " << fmt(s.gamma) << "                 # irregular, jonswap: peak enhancement, 1..20\n"
       "  seed: " << s.seed << "                    # irregular: random phases and frequencies (std::mt19937_64)\n"
       "  components: " << s.components << "            # irregular: number of wave components\n"
       "  omega_min: " << (s.omega_min > 0.0 ? fmt(s.omega_min) : std::string("auto"))
    << "             # irregular: lowest frequency, rad/s (auto: 0.5 x peak, within the database's range)\n"
       "  omega_max: " << (s.omega_max > 0.0 ? fmt(s.omega_max) : std::string("auto"))
    << "             # irregular, elevation_file: highest frequency, rad/s (auto: 5 x peak / all bins, within the database's range)\n"
       "  elevation_file: " << (s.elevation_file.empty() ? std::string("none") : yamlQuoted(s.elevation_file))
    << "        # elevation_file: CSV of t (s), elevation at the origin (m)\n";
  return o.str();
}

}  // namespace heavesim
