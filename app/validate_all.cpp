// `heavesim validate` with no case named: every validation check of the project as one table
// (case, quantity, reference, measured, error, tolerance, pass/fail), the accuracy benchmark a
// user runs after installing or changing a model. Each check computes its reference
// independently (closed form, published value, or another formulation).
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/common.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/platform.hpp"
#include "models/rig/attached_rao.hpp"
#include "models/rig/run.hpp"
#include "models/rig/statics.hpp"
#include "models/scenario.hpp"
#include "models/seven_body/seven_body.hpp"
#include "models/vessel/vessel_ode.hpp"
#include "models/vessel/volturnus.hpp"

namespace fs = std::filesystem;

namespace heavesim::app {

namespace {

constexpr double kPi = std::numbers::pi;

struct Row {
  std::string case_name, quantity, unit;
  double reference = 0.0, measured = 0.0, tolerance = 0.0;
  bool relative = true;  ///< tolerance on |measured / reference - 1|, else on |measured - reference|
  double error() const {
    return relative ? std::abs(measured / reference - 1.0) : std::abs(measured - reference);
  }
  bool pass() const { return std::isfinite(measured) && error() <= tolerance; }
};

using Check = std::function<void(std::vector<Row>&)>;

// --- seven-body mechanism -------------------------------------------------------------
void sevenBody(std::vector<Row>& rows) {
  seven_body::RunOptions ida;  // IDA, rtol = atol = 1e-10
  const seven_body::RunResult a = seven_body::run(ida);
  seven_body::RunOptions bdf;
  bdf.integrator = seven_body::Integrator::CvodeBdf;
  const seven_body::RunResult b = seven_body::run(bdf);
  rows.push_back({"seven-body", "max constraint residual |g| with IDA", "m", 0.0, a.max_constraint_residual, 1e-10,
                  false});
  double diff = a.q.empty() || b.q.empty() ? NAN : 0.0;
  if (!a.q.empty() && !b.q.empty())
    for (int i = 0; i < 7; ++i) diff = std::max(diff, std::abs(a.q.back()[i] - b.q.back()[i]));
  rows.push_back({"seven-body", "q(0.03): IDA (GGL DAE) vs CVODE BDF (ODE + Baumgarte), max |difference|", "rad", 0.0,
                  diff, 1e-7, false});
  // published consistent accelerations at t = 0 (seven_body.md)
  auto sys = seven_body::build();
  const Eigen::VectorXd q0 = seven_body::fromLiterature(seven_body::initialAngles());
  Eigen::VectorXd qdd(sys->model().nv), lambda(sys->nc());
  sys->accelerations(0.0, q0, Eigen::VectorXd::Zero(sys->model().nv), 0.0, 0.0, qdd, lambda);
  const seven_body::Angles qdd_lit = seven_body::toLiterature(qdd);  // angle accelerations map linearly
  rows.push_back({"seven-body", "beta''(0), published 14222.4439199541", "rad/s^2", 14222.4439199541138705911625887,
                  qdd_lit[0], 1e-10, true});
  rows.push_back({"seven-body", "Theta''(0), published -10666.8329399656", "rad/s^2", -10666.8329399655854029433719415,
                  qdd_lit[1], 1e-10, true});
}

// --- floating platform ------------------------------------------------------------------
std::string database() {
  const char* s = std::getenv("HEAVESIM_SOURCE_DIR");
  fs::path base = s ? fs::path(s) : fs::path(HEAVESIM_SOURCE_ROOT);
  return (base / "hydro/data/volturnus_s/IEA-15-240-RWT-UMaineSemi.1").string();
}

void platform(std::vector<Row>& rows) {
  const HydroDatabase db = loadWamitDatabase(database());
  const PlatformParams params = volturnusDrillingPlatform(db);
  const RadiationFit fit = fitRadiation(db);
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-9;
  // heave free decay from 1 m: period against 2 pi / w_n with w_n = sqrt(C33 / (m + A33(w_n)))
  {
    FloatingPlatform sys(db, params, fit, {});
    Vec6 eta0 = Vec6::Zero();
    eta0(2) = 1.0;
    std::vector<double> up;
    double t_prev = 0.0, z_prev = 1.0;
    integrate(sys, sys.initialState(eta0, Vec6::Zero()), outputTimes(0.0, 150.0, 0.05), o,
              [&](double t, const Eigen::VectorXd& x) {
                const double z = sys.displacement(x)(2);
                if (z_prev < 0.0 && z >= 0.0) up.push_back(t_prev + (t - t_prev) * (-z_prev) / (z - z_prev));
                t_prev = t;
                z_prev = z;
              });
    const double T_sim = up.size() >= 2 ? (up.back() - up.front()) / static_cast<double>(up.size() - 1) : NAN;
    const double C33 = totalRestoring(db, params)(2, 2);
    double w = 0.3;
    for (int it = 0; it < 100; ++it) w = std::sqrt(C33 / (params.mass + db.addedMass(w)(2, 2)));
    const double zeta = (params.B_linear(2, 2) + db.damping(w)(2, 2)) / (2.0 * (params.mass + db.addedMass(w)(2, 2)) * w);
    rows.push_back({"platform", "heave free-decay period vs 2 pi sqrt((m + A33(w_n)) / C33) (damped)", "s",
                    2 * kPi / w / std::sqrt(1.0 - zeta * zeta), T_sim, 0.01, true});
  }
  // regular wave, T = 10 s: time-domain heave amplitude vs the frequency-domain RAO
  {
    const double T = 10.0, a = 1.0, w = 2 * kPi / T;
    PlatformOptions po;
    po.waves = regularWave(a, T, 0.0);
    FloatingPlatform sys(db, params, fit, po);
    const Vec6c xi = a * solveRao(db, rigidBodyMassMatrix(params), totalRestoring(db, params),
                                  additionalDamping(params), w, 0.0);
    // started in the frequency-domain steady state (radiation states included), so any
    // disagreement between the formulations shows as a drifting or wrong amplitude
    const Vec6c u_hat = Complex(0.0, w) * xi;
    Eigen::VectorXd x0 = sys.initialState(xi.real(), u_hat.real());
    sys.setSteadyRadiation(x0, w, u_hat, 0.0);
    std::vector<double> ts, zs;
    integrate(sys, x0, outputTimes(0.0, 8 * T, T / 40), o, [&](double t, const Eigen::VectorXd& x) {
      if (t >= 2 * T - 1e-9) ts.push_back(t), zs.push_back(sys.displacement(x)(2));
    });
    const HarmonicFit h = firstHarmonic(ts, zs, T, 2 * T);
    rows.push_back({"platform", "heave RAO at T = 10 s: time domain vs frequency domain", "m/m",
                    std::abs(xi(2)) / a, h.amplitude / a, 0.01, true});
  }
}

// --- the rig ------------------------------------------------------------------------------
RigRunSummary runScenario(Scenario sc) {
  Rig rig(sc.rig);
  return runRig(rig, sc.integrator, sc.duration, sc.output_step, sc.analysis_start);
}

void rig(std::vector<Row>& rows) {
  {
    Scenario sc;
    sc.rig.platform.waves = false;
    const RigRunSummary r = runScenario(sc);
    rows.push_back({"rig", "static balance: max |stroke drift| over 600 s, waves off", "m", 0.0,
                    std::max(std::abs(r.stroke_min), std::abs(r.stroke_max)), 1e-3, false});
  }
  double eff1 = NAN, eff8 = NAN;
  for (double a : {1.0, 8.0}) {
    Scenario sc;
    sc.rig.platform.amplitude = a;
    const RigRunSummary r = runScenario(sc);
    (a == 1.0 ? eff1 : eff8) = r.efficiency;
    if (a == 8.0) {
      rows.push_back({"rig", "platform heave amplitude at 8 m waves (note: 1.1931 m)", "m", 1.1931,
                      r.platform.amplitude, 1e-3, true});
      rows.push_back({"rig", "crown-block heave amplitude at 8 m waves (note: 0.0389 m)", "m", 0.0389,
                      r.crown.amplitude, 0.03, true});
    }
  }
  rows.push_back({"rig", "efficiency at APV factor 1.0, 1 m waves (note: 96.7 %)", "-", 0.967, eff1, 0.002, false});
  rows.push_back({"rig", "efficiency independent of amplitude: 8 m vs 1 m", "-", eff1, eff8, 0.001, true});
  {
    RigParams p = Scenario{}.rig;
    p.gas.apv_factor = 1.8;
    const double k18 = linearResponse(p, 10.0).stiffness;
    p.gas.apv_factor = 1.0;
    const double k10 = linearResponse(p, 10.0).stiffness;
    rows.push_back({"rig", "mid-stroke stiffness at APV factor 1.8 / at 1.0 (note: neutral at 1.8)", "-", 0.0,
                    k18 / k10, 1e-3, false});
  }
}

// --- the rig on the hydrodynamic platform (two-way coupled) -------------------------------
void rigHydro(std::vector<Row>& rows) {
  {
    Scenario sc;
    sc.rig.hydrodynamic.enabled = true;
    sc.rig.platform.waves = false;
    sc.integrator.method = Method::CvodeAdams;  // BDF's difference-quotient Jacobian is noise at exact rest
    Rig rig(sc.rig);
    double crown = 0.0, platform = 0.0;
    const RigRunSummary r = runRig(rig, sc.integrator, sc.duration, 1.0, 0.0, [&](double, const RigOutputs& o) {
      crown = std::max(crown, std::abs(o.crown_heave));
      platform = std::max(platform, o.platform_displacement.head<3>().cwiseAbs().maxCoeff());
    });
    if (!r.error.empty()) throw std::runtime_error(r.error);
    rows.push_back({"rig-hydro", "calm water: max |crown-block heave| over 600 s (mass budget, no drift)", "m", 0.0,
                    crown, 1e-3, false});
    rows.push_back({"rig-hydro", "calm water: max |platform x, y, z| over 600 s", "m", 0.0, platform, 1e-3, false});
  }
  {
    const double T = 10.0;
    Scenario sc;
    sc.rig.hydrodynamic.enabled = true;
    sc.rig.platform.amplitude = 1.0;
    Rig rig(sc.rig);
    const double ref = std::abs(attachedRigRao(rig, 2 * kPi / T, 0.0)(2));
    const RigRunSummary r = runRig(rig, sc.integrator, 240.0, sc.output_step, 120.0);
    if (!r.error.empty()) throw std::runtime_error(r.error);
    rows.push_back({"rig-hydro", "coupled heave at 1 m / 10 s vs frequency-domain RAO with the rig attached", "m/m", ref,
                    r.platform.amplitude, 0.01, true});
  }
}

const std::pair<const char*, Check> kChecks[] = {
    {"seven-body", sevenBody},
    {"platform", platform},
    {"rig", rig},
    {"rig-hydro", rigHydro},
};

}  // namespace

int validateAll(const fs::path& out, Verbosity level) {
  std::vector<Row> rows;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& [name, check] : kChecks) {
    const size_t before = rows.size();
    const auto case_start = std::chrono::steady_clock::now();
    try {
      check(rows);
    } catch (const std::exception& e) {
      rows.resize(before);
      rows.push_back({name, std::string("case failed to run: ") + e.what(), "", 0.0, NAN, 0.0, false});
    }
    if (level == Verbosity::Verbose)
      std::cerr << "validate: " << name << ": " << rows.size() - before << " checks in "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - case_start).count() << " s\n";
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int failed = 0;
  // --quiet: the table and messages go to a discarded stream; the exit code carries the result
  std::ostringstream discarded;
  std::ostream& report = level == Verbosity::Quiet ? static_cast<std::ostream&>(discarded) : std::cout;
  report << std::left << std::setw(11) << "case" << std::setw(74) << "quantity" << std::right << std::setw(14)
            << "reference" << std::setw(14) << "measured" << std::setw(11) << "error" << std::setw(10) << "tolerance"
            << "  result\n";
  nlohmann::json js = nlohmann::json::array();
  std::ostringstream csv;
  csv << "case,quantity,unit,reference,measured,error,tolerance,tolerance_kind,result\n";
  for (const Row& r : rows) {
    const bool ok = r.pass();
    failed += !ok;
    report << std::left << std::setw(11) << r.case_name << std::setw(74) << (r.quantity + " (" + r.unit + ")")
              << std::right << std::setprecision(6) << std::setw(14) << r.reference << std::setw(14) << r.measured
              << std::setprecision(2) << std::scientific << std::setw(11) << r.error() << std::setw(10) << r.tolerance
              << std::defaultfloat << "  " << (ok ? "pass" : "FAIL") << (r.relative ? "" : "  (absolute)") << "\n";
    csv.precision(12);
    csv << r.case_name << ",\"" << r.quantity << "\"," << r.unit << "," << r.reference << "," << r.measured << ","
        << r.error() << "," << r.tolerance << "," << (r.relative ? "relative" : "absolute") << ","
        << (ok ? "pass" : "fail") << "\n";
    js.push_back({{"case", r.case_name}, {"quantity", r.quantity}, {"unit", r.unit}, {"reference", r.reference},
                  {"measured", std::isfinite(r.measured) ? nlohmann::json(r.measured) : nlohmann::json(nullptr)},
                  {"error", r.error()}, {"tolerance", r.tolerance},
                  {"tolerance_kind", r.relative ? "relative" : "absolute"}, {"pass", ok}});
  }
  report << rows.size() - failed << " passed, " << failed << " failed (" << std::setprecision(3) << wall
            << " s)\n";
  if (!out.empty()) {
    makeOutputDirectory(out);
    AtomicFile c(out / "validation.csv");
    c.stream() << csv.str();
    c.commit();
    AtomicFile j(out / "validation.json");
    j.stream() << nlohmann::json({{"checks", js}, {"passed", rows.size() - failed}, {"failed", failed},
                                  {"wall_time_s", wall}})
                      .dump(2)
               << "\n";
    j.commit();
    report << "wrote " << (out / "validation.csv").string() << " and " << (out / "validation.json").string() << "\n";
  }
  return failed ? kValidationFailed : kOk;
}

}  // namespace heavesim::app
