// heavesim platform [SCENARIO.yaml] --out DIR [--set PATH=VALUE ...]
// The floating platform alone (no rig): the scenario's platform.* and waves.* keys, motions.csv
// and summary.json (first harmonic per unit wave amplitude, free-decay periods, integrator
// statistics, wall time).
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "app/run_statistics.hpp"
#include "hydro/waves.hpp"
#include "models/rig/prescribed_base.hpp"
#include "models/rig/run.hpp"
#include "models/scenario.hpp"
#include "models/vessel/vessel.hpp"
#include "models/vessel/vessel_ode.hpp"
#include "solver/integrator.hpp"
#include "solver/statistics.hpp"

namespace po = boost::program_options;

namespace heavesim::app {

namespace {

constexpr const char* kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/// Period from the mean interval between up-crossings of `mean` and the logarithmic decrement
/// from successive maxima (NaN when fewer than two up-crossings / maxima).
nlohmann::json decay(const std::vector<double>& t, const std::vector<double>& y, double mean) {
  std::vector<double> up, peaks;
  for (size_t k = 1; k < y.size(); ++k)
    if (y[k - 1] < mean && y[k] >= mean) up.push_back(t[k - 1] + (mean - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]));
  for (size_t k = 1; k + 1 < y.size(); ++k)
    if (y[k] > y[k - 1] && y[k] >= y[k + 1] && y[k] > mean) peaks.push_back(y[k] - mean);
  const double period = up.size() >= 2 ? (up.back() - up.front()) / static_cast<double>(up.size() - 1) : NAN;
  const double logdec =
      peaks.size() >= 2 ? std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1) : NAN;
  return {{"period_s", period}, {"log_decrement", logdec}};
}

/// A JSON number as the console prints it; "-" for null (not applicable, e.g. no zero crossing).
std::string orDash(const nlohmann::json& v) {
  if (!v.is_number()) return "-";
  std::ostringstream o;
  o << v.get<double>();
  return o.str();
}

}  // namespace

int cmdPlatform(int argc, char** argv) {
  po::options_description opts(
      "Usage: heavesim platform [SCENARIO.yaml] --out DIR [--set PATH=VALUE ...]\n"
      "The floating platform alone (no rig), defined by the scenario's platform.* keys (docs/scenario.md; the\n"
      "default: the bundled VolturnUS-S drilling variant) in its waves.* (regular, irregular or an elevation\n"
      "record: waves.type; waves.enabled false: calm water). Writes DIR/motions.csv (t, wave elevation at the origin, the six displacements and\n"
      "velocities of the WAMIT reference point, SI units) and DIR/summary.json (first_harmonic per free DOF per unit\n"
      "wave amplitude over [simulation.analysis_start, end], phase relative to the wave at the origin; decay\n"
      "period and logarithmic decrement per DOF with waves off; statistics per DOF over the same window: mean,\n"
      "std, 4 std, min, max, zero-up-crossing period Tz, most probable maximum; integrator statistics; wall time).\n"
      "Options");
  opts.add_options()("help,h", "show this help")("out", po::value<std::string>(), "output directory (created if missing)")
      ("set", po::value<std::vector<std::string>>()->composing(), "override a scenario key (repeatable)");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "scenario", 1, vm)) return kOk;
  if (!vm.count("out")) throw UsageError("platform: missing --out DIR");
  const std::vector<std::string> sets =
      vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  const std::string path = vm.count("scenario") ? vm["scenario"].as<std::string>() : std::string();
  const auto wall0 = std::chrono::steady_clock::now();
  const Scenario sc = loadScenario(vm.count("scenario") ? &path : nullptr, sets);
  const PlatformMotion& w = sc.rig.platform;
  const std::vector<double> times = outputTimes(0.0, sc.duration, sc.output_step);
  std::vector<double> ts, eta;
  std::vector<Vec6> disp, vel;
  IntegratorStats stats;
  double integration_s = 0.0;
  const bool prescribed = w.rao_table && !sc.rig.hydrodynamic.enabled;
  DofMask dofs = kAllDofs;     // the free DOFs (prescribed: the table's six)
  int radiation_states = 0;    // of the floating platform's state-space radiation
  bool fit_cached = false;     // the radiation fit was read from the cache (radiationCacheDirectory)
  Method method = sc.integrator.method;  // the one used (platformOnlyIntegrator)
  if (prescribed) {
    // platform.rao_file: the table's motion of the reference point (no integration)
    const PrescribedBase base = makePrescribedBase(sc.rig);
    const double om = 2.0 * std::numbers::pi / w.period, a = w.waves ? w.amplitude : 0.0;
    const WaveField* sea = w.waves ? sc.rig.hydrodynamic.sea.get() : nullptr;  // irregular or a record
    for (double t : times) {
      const MotionSample m = base.motion.evaluate(t);
      double r, rd, rdd;
      base.motion.ramp().evaluate(t, r, rd, rdd);
      ts.push_back(t);
      if (!sea) eta.push_back(r * a * std::cos(om * t + w.phase));
      disp.push_back(m.x);
      vel.push_back(m.v);
    }
    if (sea) eta = sea->elevations(ts, 0.0, 0.0);
  } else {
  VesselParams vp = sc.rig.hydrodynamic;
  vp.wave = {w.waves ? w.amplitude : 0.0, w.period, w.phase, w.ramp_duration};
  vp.radiation_cache_dir = radiationCacheDirectory();
  Vessel vessel(vp);
  if (vp.sea) {  // a sea parsed in prescribed mode has not met the database yet
    const HydroDatabase& db = vessel.database();
    const double covered = coveredFraction(*vp.sea, {db.omega.front(), db.omega.back(), "the WAMIT database"});
    if (!(covered >= 0.99))
      throw InputError(sc.name + ": waves: expected a sea inside the frequencies [" + std::to_string(db.omega.front()) +
                       ", " + std::to_string(db.omega.back()) + "] rad/s of the WAMIT database (at least 99 % of its "
                       "variance), got " + std::to_string(100.0 * covered) + " %");
  }
  dofs = vp.dofs;
  // a free-floating body must balance its weight with buoyancy (and the pretension); with heave
  // held the constraint takes the difference
  const PlatformParams& p = vessel.elementParams();
  const double imbalance = vessel.database().rho * vessel.database().g * vessel.displacedVolume() -
                           p.mass * vessel.database().g + p.vertical_force;
  if (dofs[2] && std::abs(imbalance) > 1e-6 * p.mass * vessel.database().g)
    throw InputError(sc.name + ": platform.mass: expected weight and buoyancy in balance at rest (or platform.pretension), "
                     "got a net vertical force of " + std::to_string(imbalance) + " N");
  FloatingPlatform sys(vessel);
  const Eigen::VectorXd x0 = sys.initialState(sc.rig.hydrodynamic.initial_displacement, Vec6::Zero());
  // direct convolution: the velocity history is recorded from the integrator's accepted output at
  // every kernel step (PlatformHydrodynamics::recordAccepted), so the integration runs on the union
  // of the kernel grid and the output times, with steps of at most one kernel step
  const bool convolution = vp.radiation == RadiationModel::Convolution;
  const double dt_h = convolution ? sys.historyStep() : 0.0;
  std::vector<double> grid = times;
  std::vector<char> is_output(times.size(), 1), is_history;
  IntegratorOptions integ = platformOnlyIntegrator(sc);  // integrator.method auto: CVODE Adams
  method = integ.method;
  if (convolution) {
    const std::vector<double> hist = outputTimes(0.0, sc.duration, dt_h);
    grid.clear();
    is_output.clear();
    size_t i = 0, k = 0;
    const double tol = 1e-9 * dt_h;
    while (i < times.size() || k < hist.size()) {
      const bool take_out = i < times.size() && (k >= hist.size() || times[i] <= hist[k] + tol);
      const bool take_hist = k < hist.size() && (i >= times.size() || hist[k] <= times[i] + tol);
      grid.push_back(take_hist ? hist[k] : times[i]);
      is_output.push_back(take_out);
      is_history.push_back(take_hist);
      i += take_out;
      k += take_hist;
    }
    if (integ.max_step <= 0.0 || integ.max_step > dt_h) integ.max_step = dt_h;
  }
  ts.reserve(times.size());
  const auto& waves = vessel.hydrodynamics().options().waves;
  const auto int0 = std::chrono::steady_clock::now();
  size_t n_obs = 0;
  stats = integrate(sys, x0, grid, integ, [&](double t, const Eigen::VectorXd& x) {
    const size_t k = n_obs++;
    if (convolution && is_history[k] && k > 0) sys.recordAccepted(t, x);
    if (!is_output[k]) return;
    ts.push_back(t);
    disp.push_back(sys.displacement(x));
    vel.push_back(sys.velocity(x));
  });
  integration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - int0).count();
  // the wave at the origin on the output grid (a rotation per component and sample, no cosine)
  eta = waves ? waves->elevations(ts, 0.0, 0.0) : std::vector<double>(ts.size(), 0.0);
  radiation_states = sys.stateSpace().nstates;
  fit_cached = vessel.radiationFitFromCache();
  }

  const std::filesystem::path dir = vm["out"].as<std::string>();
  makeOutputDirectory(dir);
  {
    AtomicFile f(dir / "motions.csv");
    f.stream() << "t_s,wave_elevation_m,surge_m,sway_m,heave_m,roll_rad,pitch_rad,yaw_rad,surge_velocity_m_per_s,"
                  "sway_velocity_m_per_s,heave_velocity_m_per_s,roll_rate_rad_per_s,pitch_rate_rad_per_s,"
                  "yaw_rate_rad_per_s\n";
    // 10 significant digits (printf's %.10g, as the stream's precision(10) wrote them), formatted by
    // std::to_chars into one buffer (iostream took ~8 % of the whole command here, perf)
    std::string text;
    text.reserve(ts.size() * 14 * 18);
    auto put = [&text](double v, char sep) {
      char b[32];
      const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 10);
      text.append(b, r.ptr);
      text.push_back(sep);
    };
    for (size_t k = 0; k < ts.size(); ++k) {
      put(ts[k], ',');
      put(eta[k], ',');
      for (int i = 0; i < 6; ++i) put(disp[k](i), ',');
      for (int i = 0; i < 6; ++i) put(vel[k](i), i < 5 ? ',' : '\n');
    }
    f.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
    f.commit();
  }
  nlohmann::json summary;
  summary["scenario"] = sc.name;
  {
    nlohmann::json free = nlohmann::json::array();
    for (int i = 0; i < 6; ++i)
      if (dofs[i]) free.push_back(kDof[i]);
    summary["dofs"] = free;
    const RadiationModel rad = sc.rig.hydrodynamic.radiation;
    if (!prescribed) {
      summary["radiation"] = rad == RadiationModel::None ? "none" : rad == RadiationModel::Convolution ? "convolution" : "state-space";
      summary["radiation_states"] = radiation_states;
      if (rad != RadiationModel::None) summary["radiation_fit"] = fit_cached ? "cache" : "computed";
    }
  }
  if (w.waves && w.amplitude > 0.0 && sc.sea.type == SeaType::Regular) {
    // the wave at the origin is A cos(w t + phase) = A sin(w t + phase + pi/2)
    const HarmonicFit we = firstHarmonic(ts, eta, w.period, sc.analysis_start);
    nlohmann::json fh;
    for (int i = 0; i < 6; ++i) {
      if (!dofs[i]) continue;
      std::vector<double> y(ts.size());
      for (size_t k = 0; k < ts.size(); ++k) y[k] = disp[k](i);
      const HarmonicFit h = firstHarmonic(ts, y, w.period, sc.analysis_start);
      const double ph = std::remainder(h.phase - we.phase, 2.0 * std::numbers::pi);
      fh[kDof[i]] = {{"amplitude", h.amplitude / w.amplitude}, {"phase", ph}};
    }
    summary["first_harmonic"] = fh;
    summary["first_harmonic_units"] = "m/m (surge, sway, heave), rad/m (roll, pitch, yaw); phase rad relative to the wave at the origin";
    summary["analysis_window_s"] = {we.window_start, we.window_end};
  } else if (!prescribed && !sc.rig.hydrodynamic.initial_displacement.isZero()) {
    nlohmann::json d;
    for (int i = 0; i < 6; ++i) {
      std::vector<double> y(ts.size());
      for (size_t k = 0; k < ts.size(); ++k) y[k] = disp[k](i);
      if (sc.rig.hydrodynamic.initial_displacement(i) != 0.0) d[kDof[i]] = decay(ts, y, 0.0);
    }
    summary["decay"] = d;
  }
  // statistics per DOF over [analysis_start, end] (the output samples, every output_step)
  const bool irregular = irregularSea(sc.rig);
  summary["sea"] = irregular ? "irregular" : "regular";
  nlohmann::json dof_stats;
  size_t k0 = 0;
  while (k0 < ts.size() && ts[k0] < sc.analysis_start - 1e-9 * sc.output_step) ++k0;
  if (ts.size() > k0 + 1) {
    for (int i = 0; i < 6; ++i) {
      std::vector<double> y(ts.size() - k0);
      for (size_t k = k0; k < ts.size(); ++k) y[k - k0] = disp[k](i);
      dof_stats[kDof[i]] = statisticsJson(responseStatistics(y, sc.output_step), i < 3 ? "m" : "rad");
    }
    summary["statistics"] = dof_stats;
    summary["statistics_window_s"] = {ts[k0], ts.back()};
    summary["statistics_definitions"] = statisticsDefinitions();
    summary["statistics_definitions"]["window"] =
        "[simulation.analysis_start, end] (statistics_window_s), the output samples every simulation.output_step";
  }
  if (prescribed) summary["platform"] = {{"motion", "prescribed"}, {"rao_file", w.rao_file}};
  summary["integrator"] = {{"method", prescribed ? "none (prescribed motion)" : methodName(method)}, {"steps", stats.steps},
                           {"rhs_evaluations", stats.rhs_evaluations}, {"jacobian_evaluations", stats.jacobian_evaluations},
                           {"error_test_failures", stats.error_test_failures}, {"nonlinear_failures", stats.nonlinear_failures}};
  summary["integration_wall_time_s"] = integration_s;
  summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!prescribed) summary["real_time_factor"] = sc.duration / integration_s;
  {
    AtomicFile f(dir / "summary.json");
    f.stream() << summary.dump(2) << "\n";
    f.commit();
  }
  if (prescribed)
    std::cout << "platform: " << sc.duration << " s of the prescribed motion of " << w.rao_file << "; wrote "
              << (dir / "motions.csv").string() << ", " << (dir / "summary.json").string() << "\n";
  else
    std::cout << "platform: " << sc.duration << " s simulated in " << integration_s << " s (" << sc.duration / integration_s
              << "x real time); wrote " << (dir / "motions.csv").string() << ", " << (dir / "summary.json").string() << "\n";
  if (summary.contains("first_harmonic")) {
    std::cout << "  first harmonic at T = " << w.period << " s:";
    for (auto& [k, v] : summary["first_harmonic"].items())
      std::cout << " " << k << " " << v["amplitude"].get<double>() << (k == "surge" || k == "sway" || k == "heave" ? " m/m" : " rad/m");
    std::cout << "\n";
  }
  if (irregular && summary.contains("statistics")) {
    std::cout << "  statistics over " << ts.back() - ts[k0] << " s (m, rad; Tz s; MPM = std sqrt(2 ln(window / Tz))):\n";
    for (int i = 0; i < 6; ++i) {
      if (!dofs[i]) {  // held: no motion, so no zero crossings (Tz, MPM not applicable)
        std::cout << "    " << kDof[i] << ": held\n";
        continue;
      }
      const nlohmann::json& d = summary["statistics"][kDof[i]];
      const std::string u = i < 3 ? "_m" : "_rad";
      std::cout << "    " << kDof[i] << ": mean " << orDash(d["mean" + u]) << ", std " << orDash(d["std" + u])
                << ", 4 std " << orDash(d["significant" + u]) << ", min " << orDash(d["min" + u]) << ", max "
                << orDash(d["max" + u]) << ", Tz " << orDash(d["tz_s"]) << ", MPM " << orDash(d["mpm" + u]) << "\n";
    }
  }
  if (summary.contains("decay"))
    for (auto& [k, v] : summary["decay"].items())
      std::cout << "  " << k << " decay period " << orDash(v["period_s"]) << " s\n";
  return kOk;
}

}  // namespace heavesim::app
