// heavesim run [SCENARIO.yaml] --out DIR [--set key=value ...]
// Runs the heave compensation rig (models/rig/) for a scenario (default: the built-in note's
// case) and writes DIR/timeseries.csv and DIR/summary.json.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "app/plot.hpp"
#include "app/run_statistics.hpp"
#include "app/vtk.hpp"
#include "models/rig/run.hpp"
#include "models/rig/statics.hpp"
#include "models/scenario.hpp"
#include "solver/format.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace heavesim::app {

namespace {

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// The whole motion of each signal over the analysis window as flat summary keys
/// (<signal>_<figure>_<unit>), so that sweep.csv takes them as columns.
void addMotion(nlohmann::json& s, const RigRunSummary& r) {
  struct Item {
    const char* name;
    const char* unit;
    const SignalStats* stats;
  };
  std::vector<Item> items = {{"platform_heave", "m", &r.platform_heave}, {"crown_block_heave", "m", &r.crown_heave},
                             {"stroke", "m", &r.stroke},         {"hook_load", "n", &r.hook_load},
                             {"gas_pressure", "pa", &r.gas_pressure}};
  if (r.has_weight_on_bit) items.push_back({"weight_on_bit", "n", &r.weight_on_bit});
  for (const Item& it : items) {
    const std::string n = it.name, u = std::string("_") + it.unit;
    const SignalStats& x = *it.stats;
    s[n + "_mean" + u] = numberOrNull(x.mean);
    s[n + "_min" + u] = numberOrNull(x.min);
    s[n + "_max" + u] = numberOrNull(x.max);
    s[n + "_peak_to_peak" + u] = numberOrNull(x.peak_to_peak);
    s[n + "_std" + u] = numberOrNull(x.std);
    s[n + "_first_harmonic" + u] = numberOrNull(x.first_harmonic);
    s[n + "_low_frequency_peak_to_peak" + u] = numberOrNull(x.lf_peak_to_peak);
    s[n + "_low_frequency_period_s"] = numberOrNull(x.lf_period);
  }
}

/// The console table of the whole motion (kN, MPa).
void printMotion(std::ostream& out, const RigRunSummary& r, bool irregular) {
  if (!std::isfinite(r.window_start)) return;
  out << "  analysis window " << shortest(r.window_start) << " .. " << shortest(r.window_end) << " s, sampled every "
      << shortest(r.analysis_step) << " s (independent of the output step)\n";
  if (std::isfinite(r.efficiency) && !irregular)
    out << "  efficiency " << 100.0 * r.efficiency << " % (first harmonic), " << 100.0 * r.efficiency_std
        << " % (standard deviation), " << 100.0 * r.efficiency_peak_to_peak << " % (peak to peak)\n";
  out << "  " << std::left << std::setw(22) << "" << std::right;
  for (const char* h : {"mean", "min", "max", "p-p", "std", "1st harm.", "low-f p-p", "low-f T"}) out << std::setw(11) << h;
  out << "\n";
  auto row = [&](const char* name, const char* unit, double scale, const SignalStats& x) {
    out << "  " << std::left << std::setw(22) << (std::string(name) + " (" + unit + ")") << std::right;
    for (double v : {x.mean, x.min, x.max, x.peak_to_peak, x.std, x.first_harmonic, x.lf_peak_to_peak})
      out << std::setw(11) << std::setprecision(4) << v / scale;
    out << std::setw(11) << (std::isfinite(x.lf_period) ? std::to_string(static_cast<int>(std::lround(x.lf_period))) + " s" : "-")
        << std::setprecision(6) << "\n";
  };
  row("platform heave", "m", 1.0, r.platform_heave);
  row("crown-block heave", "m", 1.0, r.crown_heave);
  row("stroke", "m", 1.0, r.stroke);
  row("hook load", "kN", 1e3, r.hook_load);
  if (r.has_weight_on_bit) row("weight on bit", "kN", 1e3, r.weight_on_bit);
  row("gas pressure", "MPa", 1e6, r.gas_pressure);
  out << "  whole run: stroke " << r.stroke_min << " .. " << r.stroke_max << " m, gas pressure "
      << r.min_gas_pressure / 1e6 << " .. " << r.max_gas_pressure / 1e6 << " MPa, peak forces: cylinder "
      << r.max_cylinder_force / 1e3 << " kN, seal friction " << r.max_friction_force / 1e3 << " kN, end stop "
      << r.max_end_stop_force / 1e3 << " kN";
  if (r.ahc_force_limit > 0.0)
    out << ", AHC " << r.max_ahc_force / 1e3 << " kN of " << r.ahc_force_limit / 1e3 << " kN ("
        << 100.0 * r.ahc_saturated_fraction << " % of the window at the limit)";
  out << "\n";
}

std::string percent(double fraction) {
  std::ostringstream o;
  o << 100.0 * fraction << " %";
  return o.str();
}

/// --verbose: the rig's derived figures and the integrator settings, before the run.
void printRigSettings(std::ostream& out, const Scenario& sc, Rig& rig) {
  const RigLinearResponse lin = linearResponse(sc.rig, sc.rig.platform.period);
  const GasSpringParams& gas = rig.gas();
  double vessels = 0.0;
  for (int k = 0; k < gas.vessels; ++k) vessels += gas.vessel_volume[k];
  out << "scenario: " << sc.name << " (platform " << sc.platform_mode << ")\n"
      << "  gas: p_G0 " << rig.referencePressure() << " Pa at mid-stroke, V_G0 "
      << gas.apv_factor * vessels + gas.cylinders * gas.cylinder_gas_volume << " m^3 (" << gas.vessels
      << " vessel(s) x APV factor " << gas.apv_factor << " + cylinder gas), n " << gas.polytropic_exponent << "\n"
      << "  moving mass at mid-stroke " << rig.movingMass() << " kg, drill-string buoyancy " << rig.buoyancy()
      << " N\n"
      << "  linearised at mid-stroke: stiffness " << lin.stiffness << " N/m, natural period " << lin.natural_period
      << " s, efficiency at " << sc.rig.platform.period << " s "
      << (irregularSea(sc.rig) ? std::string("- (irregular sea: no single period)") : percent(lin.efficiency)) << "\n"
      << "  constraints: " << rig.system().nc() << " active rows, " << rig.redundancy().dropped.size()
      << " redundant rows removed\n"
      << "  integrator: " << methodName(sc.integrator.method);
  if (sc.integrator.method == Method::RK4)
    out << ", step " << sc.integrator.dt << " s";
  else
    out << ", rtol " << sc.integrator.rtol << ", atol " << sc.integrator.atol << ", max step "
        << sc.integrator.max_step << " s (0 = unlimited)";
  out << "; " << sc.duration << " s simulated, outputs every " << sc.output_step << " s\n";
}

/// The outputs of a previous run in `out` go before this run writes (summary.json first): none is
/// left beside the new summary, and a run that fails leaves no summary claiming success.
void removeRunOutputs(const fs::path& out) {
  std::error_code ec;
  fs::remove(out / "summary.json", ec);
  if (ec) throw OutputError("cannot remove " + (out / "summary.json").string() + ": " + ec.message());
  fs::remove(out / "timeseries.csv", ec);
  fs::remove(out / "psd.csv", ec);
  for (const char* f : {"heave", "stroke", "gas_pressure", "forces", "psd"})
    for (const char* ext : {".png", ".svg", ".gp"}) fs::remove(out / (std::string(f) + ext), ec);
  if (fs::is_directory(out / "vtk")) fs::remove_all(out / "vtk", ec);
}

}  // namespace

int cmdRun(int argc, char** argv) {
  po::options_description opts(
      "Usage: heavesim run [SCENARIO.yaml] --out DIR [options]\n"
      "Simulates the heave compensation rig for a scenario (docs/scenario.md; default: the built-in note's\n"
      "case, regular wave 4 m / 10 s, platform heave RAO 0.1491 m/m) and writes DIR/timeseries.csv (SI\n"
      "units in the column names), DIR/psd.csv and psd.png (Welch spectra of platform and crown-block heave,\n"
      "m^2 s/rad, and their ratio) and DIR/summary.json (amplitudes, efficiency and its definition,\n"
      "statistics: mean, std, 4 std, min, max, Tz, most probable maximum; stroke and pressure ranges,\n"
      "integrator statistics, end-stop hits).\n"
      "Options");
  opts.add_options()("help,h", "show this help")
      ("out,o", po::value<std::string>(), "output directory (created if missing)")
      ("set", po::value<std::vector<std::string>>()->composing(),
       "override a scenario key, e.g. --set waves.amplitude=8 (m) --set dsc.apv_factor=1.4 (repeatable)")
      ("strict", "exit 7 when the run's status is not ok (any warning or failed check, summary.json warnings)")
      ("no-plots", "do not render the PNG/SVG plots (gnuplot) of the time series")
      ("vtk", "write a VTK time series of the mechanism (DIR/vtk/animation.pvd + .vtp frames, earth frame) for ParaView")
      ("vtk-step", po::value<double>()->default_value(0.25, "0.25"), "interval of the VTK frames, s");
  addVerbosityOptions(opts, "no report on stdout");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "scenario", 1, vm)) return kOk;
  if (!vm.count("out")) throw UsageError("--out DIR is required");
  const std::vector<std::string> sets = vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  Scenario sc = scenarioOf(vm);
  const Verbosity level = verbosity(vm);
  Rig rig(sc.rig);
  const bool quiet = level == Verbosity::Quiet;
  if (level == Verbosity::Verbose) printRigSettings(std::cerr, sc, rig);
  const std::filesystem::path out = vm["out"].as<std::string>();
  makeOutputDirectory(out);
  removeRunOutputs(out);
  {
    AtomicFile y(out / "scenario.yaml");  // the effective scenario: file and overrides, every key
    y.stream() << "# effective scenario of this run: " << sc.name;
    for (const std::string& k : sets) y.stream() << " --set " << k;
    y.stream() << "\n" << scenarioYaml(sc);
    y.commit();
  }

  std::unique_ptr<AtomicFile> csv;
  if (sc.write_timeseries) {
    csv = std::make_unique<AtomicFile>(out / "timeseries.csv");
    csv->stream() << "t_s,platform_heave_m,platform_heave_rate_m_s,crown_block_heave_m,crown_block_heave_rate_m_s,"
                     "stroke_m,stroke_rate_m_s,cylinder_extension_m,gas_volume_m3,gas_pressure_Pa,cylinder_force_N,"
                     "friction_force_N,end_stop_force_N,ahc_force_N,hook_load_N,constraint_residual_m,"
                     "kinetic_energy_J,potential_energy_J,gas_energy_J"
                  << (rig.hydrodynamic() ? ",platform_surge_m,platform_sway_m,platform_roll_rad,platform_pitch_rad,platform_yaw_rad" : "")
                  << (rig.elasticString() ? ",string_kinetic_energy_J,string_elastic_energy_J" : "")
                  << "\n"
                  << std::setprecision(10);
  }
  std::unique_ptr<VtkSeries> vtk;
  const double vtk_step = vm["vtk-step"].as<double>();
  if (vm.count("vtk")) {
    if (!(vtk_step > 0.0)) throw UsageError("--vtk-step: expected a positive interval in s");
    vtk = std::make_unique<VtkSeries>(out / "vtk", rig.system().model());
  }
  double next_frame = 0.0;
  std::vector<SE3> poses;
  const RigRunSummary r = runRig(rig, sc.integrator, sc.duration, sc.output_step, sc.analysis_start,
                                 [&](double t, const RigOutputs& o) {
                                   if (vtk && t >= next_frame - 1e-9) {
                                     // the output evaluation left this state's kinematics in the
                                     // system's Data; lift the platform frame by its heave (the
                                     // hydrodynamic platform's tree is in the earth frame already)
                                     poses = rig.system().data().X_world_body;
                                     if (!rig.hydrodynamic())
                                       for (SE3& X : poses) X.p.z() += o.platform.z;
                                     vtk->frame(t, poses);
                                     next_frame += vtk_step;
                                   }
                                   if (!csv) return;
                                   csv->stream() << t << ',' << o.platform.z << ',' << o.platform.zd << ','
                                                 << o.crown_heave << ',' << o.crown_heave_rate << ',' << o.stroke << ','
                                                 << o.stroke_rate << ',' << o.extension[0] << ',' << o.gas_volume << ','
                                                 << o.gas_pressure << ',' << o.cylinder_force << ','
                                                 << o.friction_force << ',' << o.end_stop_force << ',' << o.ahc_force
                                                 << ',' << o.hook_load << ',' << o.constraint_residual << ','
                                                 << o.kinetic_energy << ',' << o.potential_energy << ','
                                                 << o.gas_energy;
                                   if (rig.hydrodynamic()) {
                                     const Vec6& e = o.platform_displacement;
                                     csv->stream() << ',' << e(0) << ',' << e(1) << ',' << e(3) << ',' << e(4) << ','
                                                   << e(5);
                                   }
                                   if (rig.elasticString())
                                     csv->stream() << ',' << o.string_kinetic_energy << ',' << o.string_elastic_energy;
                                   csv->stream() << '\n';
                                 },
                                 sc.checks);
  if (csv) csv->commit();
  if (vtk) vtk->finish();
  if (csv && !vm.count("no-plots")) {
    const fs::path ts = out / "timeseries.csv";
    const EndStopParams& es = sc.rig.end_stops;
    const PlotSpec plots[] = {
        {"platform and crown-block heave (earth frame)", "t (s)", "heave (m)", "t_s", {}, false,
         {{"platform_heave_m", "platform heave (m)"}, {"crown_block_heave_m", "crown-block heave (m)"}}},
        {"compensator stroke and its end stops", "t (s)", "stroke (m)", "t_s", {}, false,
         {{"stroke_m", "stroke (m)"}},
         {{es.upper_limit, "upper end stop (" + shortest(es.upper_limit) + " m)"},
          {es.lower_limit, "lower end stop (" + shortest(es.lower_limit) + " m)"}}},
        {"gas pressure", "t (s)", "pressure (MPa)", "t_s", {}, false, {{"gas_pressure_Pa", "gas pressure (MPa)", 1e-6}}},
        {"forces (hook load on the right-hand axis)", "t (s)", "force (kN)", "t_s", {}, false,
         {{"cylinder_force_N", "cylinder gas force, each (kN)", 1e-3},
          {"friction_force_N", "seal friction (kN)", 1e-3},
          {"end_stop_force_N", "end-stop force (kN)", 1e-3},
          {"ahc_force_N", "AHC force (kN)", 1e-3},
          {"hook_load_N", "hook load (kN, right axis)", 1e-3, true}},
         {},
         "hook load (kN)"},
    };
    const char* names[] = {"heave", "stroke", "gas_pressure", "forces"};
    std::string msg;
    const bool gnuplot = gnuplotAvailable();
    for (int k = 0; k < 4; ++k) {
      if (!renderPlot(ts, plots[k], out / names[k], msg)) {
        // no gnuplot: a warning; gnuplot there but no plot: an output failure, and no summary.json
        if (gnuplot) throw OutputError("cannot write " + (out / names[k]).string() + ".png/.svg: " + msg);
        std::cerr << "heavesim run: " << msg << "\n";
        break;
      }
      for (const char* ext : {".png", ".svg"}) requireNonEmpty(out / (std::string(names[k]) + ext));
    }
  }

  // irregular-sea statistics and the heave spectra (app/run_statistics.hpp)
  const bool irregular = irregularSea(sc.rig);
  const HeaveSpectra spectra = heaveSpectra(r);
  {
    std::string msg;
    if (!writePsd(out, spectra, !vm.count("no-plots"), msg) && !quiet) std::cerr << "heavesim run: " << msg << "\n";
  }

  const RigLinearResponse lin = linearResponse(sc.rig, sc.rig.platform.period);
  nlohmann::json s;
  s["scenario"] = sc.name;
  s["status"] = r.status();
  s["platform_mode"] = sc.platform_mode;
  // the main inputs under their scenario keys (an object: sweep.csv, which takes the scalar keys,
  // has them once, as the swept columns)
  s["inputs"] = {{"waves.enabled", sc.rig.platform.waves},
                 {"waves.amplitude", sc.rig.platform.amplitude},
                 {"waves.period", sc.rig.platform.period},
                 {"platform.heave_rao", sc.rig.platform.heave_rao},
                 {"platform.rao_period", sc.rig.platform.rao_period},
                 {"dsc.apv_factor", sc.rig.gas.apv_factor},
                 {"friction.enabled", sc.rig.friction_enabled},
                 {"ahc.enabled", rig.ahc().enabled},
                 {"simulation.output_step", sc.output_step}};
  s["reference_pressure_pa"] = rig.referencePressure();
  s["moving_mass_kg"] = rig.movingMass();
  s["static_load_n"] = rig.gas().piston_area * rig.referencePressure() * 2.0;
  s["stiffness_mid_stroke_n_per_m"] = lin.stiffness;
  s["natural_period_s"] = numberOrNull(lin.natural_period);
  // the linearised mechanism's crown-block / platform heave ratio at the wave period: independent
  // of the platform's RAO (heave_rao or rao_file: the ratio does not depend on the heave amplitude);
  // an irregular sea has no single wave period (its waves.period is only representative): null
  s["linear_efficiency"] = irregular ? nlohmann::json(nullptr) : nlohmann::json(lin.efficiency);
  s["platform_heave_amplitude_m"] = numberOrNull(r.platform.amplitude);
  s["crown_block_heave_amplitude_m"] = numberOrNull(r.crown.amplitude);
  s["efficiency"] = numberOrNull(r.efficiency);
  s["efficiency_std"] = numberOrNull(r.efficiency_std);
  s["efficiency_peak_to_peak"] = numberOrNull(r.efficiency_peak_to_peak);
  s["analysis_window_s"] = {numberOrNull(r.window_start), numberOrNull(r.window_end)};
  s["analysis_step_s"] = r.analysis_step;
  addMotion(s, r);
  addRunStatistics(s, r, spectra, irregular);  // the headline efficiency and its definition, the statistics
  s["stroke_min_m"] = r.stroke_min;
  s["stroke_max_m"] = r.stroke_max;
  s["stroke_range_m"] = r.stroke_max - r.stroke_min;
  s["min_gas_pressure_pa"] = r.min_gas_pressure;
  s["max_gas_pressure_pa"] = r.max_gas_pressure;
  s["gas_pressure_rating_pa"] = r.gas_pressure_rating;
  s["min_hook_load_n"] = r.min_hook_load;
  s["max_hook_load_n"] = r.max_hook_load;
  s["max_cylinder_force_n"] = r.max_cylinder_force;
  s["cylinder_force_rating_n"] = r.cylinder_force_rating;
  s["max_end_stop_force_n"] = r.max_end_stop_force;
  s["max_friction_force_n"] = r.max_friction_force;
  if (rig.ahc().enabled) {
    s["max_ahc_force_n"] = r.max_ahc_force;
    s["ahc_force_limit_n"] = r.ahc_force_limit;
    s["ahc_saturated_fraction"] = r.ahc_saturated_fraction;
  }
  s["max_constraint_residual"] = r.max_constraint_residual;
  s["end_stop_hits"] = r.end_stop_hits.size();
  nlohmann::json hits = nlohmann::json::array();
  for (const EndStopHit& h : r.end_stop_hits)
    hits.push_back({{"t_s", h.time}, {"stop", h.upper ? "upper" : "lower"}, {"between_samples", h.between_samples}});
  s["end_stop_hit_list"] = hits;
  nlohmann::json warnings = nlohmann::json::array();
  std::string codes;
  for (const RunWarning& w : r.warnings) {
    warnings.push_back({{"code", w.code}, {"failure", w.failure}, {"message", w.message}});
    codes += (codes.empty() ? "" : " ") + w.code;
  }
  s["warnings"] = warnings;
  s["warning_codes"] = codes;
  nlohmann::json dropped = nlohmann::json::array();
  for (const std::string& m : rig.redundancy().messages) dropped.push_back(m);
  s["redundant_constraint_rows"] = dropped;
  s["integrator"] = methodName(sc.integrator.method);
  s["rtol"] = sc.integrator.rtol;
  s["atol"] = sc.integrator.atol;
  if (sc.integrator.method == Method::RK4) {
    s["rk4_step_s"] = sc.integrator.dt;
    s["rk4_step_used_s"] = r.rk4_step_used;
  }
  if (sc.integrator.method == Method::Ida || sc.integrator.method == Method::CvodeBdf)
    // the rig resolves auto to dense (RigOde does not prefer KLU; IDA: dense unless asked)
    s["linear_solver"] = sc.integrator.linear_solver == LinearSolver::Klu ? "klu" : "dense";
  if (sc.integrator.method == Method::Ida) s["multiplier_atol"] = sc.integrator.multiplier_atol;
  s["drill_string_model"] = sc.rig.string_model == DrillStringModel::Elastic ? "elastic" : "rigid";
  if (const ElasticString* es = rig.elasticString()) s["drill_string_segments"] = es->segments();
  s["duration_s"] = sc.duration;
  s["t_end_s"] = r.t_end;
  s["steps"] = r.stats.steps;
  s["rhs_evaluations"] = r.stats.rhs_evaluations;
  s["jacobian_evaluations"] = r.stats.jacobian_evaluations;
  s["wall_time_s"] = r.wall_time;
  if (!r.error.empty()) s["error"] = r.error;
  AtomicFile js(out / "summary.json");
  js.stream() << s.dump(2) << "\n";
  js.commit();
  if (!quiet) {
    std::cout << "heavesim run: " << sc.name << ": " << r.t_end << " s with " << methodName(sc.integrator.method)
              << " in " << r.wall_time << " s wall (" << r.stats.steps << " steps, " << r.stats.rhs_evaluations
              << " RHS evaluations)\n";
    if (!sets.empty()) {
      std::cout << "  overrides:";
      for (const std::string& k : sets) std::cout << " " << k;
      std::cout << "\n";
    }
    std::cout << "  " << rig.redundancy().dropped.size() << " redundant planar constraint rows removed, "
              << rig.system().nc() << " active\n";
    printMotion(std::cout, r, irregular);
    if (irregular) printRunStatistics(std::cout, r, spectra);
    std::cout << "  status " << r.status() << ", end-stop hits " << r.end_stop_hits.size() << "\n"
              << "  wrote " << (csv ? (out / "timeseries.csv").string() + ", " : std::string())
              << (spectra.platform.density.empty() ? std::string() : (out / "psd.csv").string() + ", ")
              << (out / "scenario.yaml").string() << " and " << (out / "summary.json").string() << "\n";
  }
  if (level != Verbosity::Quiet)
    for (const RunWarning& w : r.warnings)
      std::cerr << "heavesim run: " << (w.failure ? "FAILED" : "warning") << " (" << w.code << "): " << w.message << "\n";
  if (level == Verbosity::Verbose) {
    std::cerr << "integrator statistics (" << methodName(sc.integrator.method) << "):\n";
    printStats(std::cerr, r.stats);
    std::cerr << "  max constraint residual: " << r.max_constraint_residual << " m\n";
  }
  if (!r.error.empty()) {
    std::cerr << "heavesim run: " << r.error << "\n";
    return kSolverFailure;
  }
  if (vm.count("strict") && r.status() != "ok") return kStrictWarnings;
  return kOk;
}

}  // namespace heavesim::app
