// heavesim validate CASE --out DIR [--integrator ida|cvode-bdf|cvode-adams|rk4]
//                              [--rtol R --atol A | --dt H] [--linear-solver dense|klu] [--project]
// Runs a physics validation case and writes its results to DIR. Cases are a table: add a row
// to kCases (name, summary, runner) for a new one.
//   seven-body  Andrews' seven-body mechanism (closed kinematic loops), t in [0, 0.03] s:
//               DIR/seven_body.csv (t,beta,Theta,gamma,Phi,delta,Omega,epsilon; s and rad; 301 rows,
//               17 significant digits) and DIR/summary.json.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "app/common.hpp"
#include "models/seven_body/seven_body.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace heavesim::app {

int cmdValidate(int argc, char** argv);
int validateAll(const fs::path& out, Verbosity level);  // validate_all.cpp

namespace {

struct Settings {
  std::string integrator;
  bool tolerances_given = false, dt_given = false;
  double rtol = 1e-10, atol = 1e-10, dt = 1e-5;
  std::string linear_solver = "dense";
  bool project = false;
};

int runSevenBody(const Settings& s, const fs::path& out) {
  seven_body::RunOptions o;
  o.integrator = seven_body::parseIntegrator(s.integrator);
  o.rtol = s.rtol;
  o.atol = s.atol;
  o.dt = s.dt;
  o.linear_solver = s.linear_solver == "klu" ? LinearSolver::Klu : LinearSolver::Dense;
  o.project = s.project;
  const seven_body::RunResult r = seven_body::run(o);

  AtomicFile csv(out / "seven_body.csv");
  csv.stream() << "t";
  for (const char* n : seven_body::kAngleNames) csv.stream() << "," << n;
  csv.stream() << "\n";
  char buf[32];
  for (size_t k = 0; k < r.t.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.17g", r.t[k]);
    csv.stream() << buf;
    for (int i = 0; i < 7; ++i) {
      std::snprintf(buf, sizeof buf, "%.17g", r.q[k][i]);
      csv.stream() << "," << buf;
    }
    csv.stream() << "\n";
  }
  csv.commit();

  const bool rk4 = o.integrator == seven_body::Integrator::Rk4;
  nlohmann::json j;
  j["case"] = "seven-body";
  j["integrator"] = seven_body::integratorName(o.integrator);
  j["rtol"] = rk4 ? nlohmann::json(nullptr) : nlohmann::json(o.rtol);
  j["atol"] = rk4 ? nlohmann::json(nullptr) : nlohmann::json(o.atol);
  j["dt_s"] = rk4 ? nlohmann::json(o.dt) : nlohmann::json(nullptr);
  if (o.integrator == seven_body::Integrator::Ida) j["linear_solver"] = s.linear_solver;
  if (o.integrator != seven_body::Integrator::Ida) {
    j["baumgarte_per_s"] = o.baumgarte;
    j["projection"] = o.project;
  }
  j["steps"] = r.stats.steps;
  j["rhs_evaluations"] = r.stats.rhs_evaluations;
  j["jacobian_evaluations"] = r.stats.jacobian_evaluations;
  j["error_test_failures"] = r.stats.error_test_failures;
  j["nonlinear_failures"] = r.stats.nonlinear_failures;
  j["wall_time_s"] = r.wall_time_s;
  j["max_constraint_residual"] = r.max_constraint_residual;
  j["units"] = {{"t", "s"}, {"angles", "rad"}, {"max_constraint_residual", "m"}, {"wall_time_s", "s"}};
  j["rows"] = r.t.size();
  j["t_final_s"] = r.t.empty() ? 0.0 : r.t.back();
  nlohmann::json fin = nlohmann::json::object();
  if (!r.q.empty())
    for (int i = 0; i < 7; ++i) fin[seven_body::kAngleNames[static_cast<size_t>(i)]] = r.q.back()[i];
  j["final"] = fin;
  j["completed"] = r.error.empty();
  if (!r.error.empty()) j["error"] = r.error;
  AtomicFile summary(out / "summary.json");
  summary.stream() << j.dump(2) << "\n";
  summary.commit();
  if (!r.error.empty()) {
    std::cerr << "heavesim validate seven-body: " << r.error << "\n(results up to the failure written to "
              << out.string() << ")\n";
    return kSolverFailure;
  }
  std::cout << "seven-body: " << r.t.size() << " rows, " << r.stats.steps << " steps, max |g| = "
            << r.max_constraint_residual << " m, wrote " << (out / "seven_body.csv").string() << " and "
            << (out / "summary.json").string() << "\n";
  return kOk;
}

struct ValidationCase {
  const char* name;
  const char* summary;
  int (*run)(const Settings&, const fs::path&);
};

const ValidationCase kCases[] = {
    {"seven-body",
     "Andrews' seven-body mechanism (3 closed loops), t in [0, 0.03] s: seven_body.csv, summary.json",
     runSevenBody},
};

}  // namespace

int cmdValidate(int argc, char** argv) {
  std::string cases;
  for (const ValidationCase& c : kCases) cases += std::string("\n  ") + c.name + "  " + c.summary;
  po::options_description opts(
      "Usage: heavesim validate [--out DIR]\n"
      "       heavesim validate CASE --out DIR [--integrator ida|cvode-bdf|cvode-adams|rk4]\n"
      "                         [--rtol R --atol A | --dt H] [--linear-solver dense|klu] [--project]\n"
      "Without CASE: runs every validation check of the project (seven-body mechanism, floating platform,\n"
      "rig) and prints case, quantity, reference, measured, error, tolerance, pass/fail; --out DIR writes\n"
      "DIR/validation.csv and DIR/validation.json. Exit code 4 when a check fails.\n"
      "With CASE: runs that case and writes its results to DIR.\nCases:" +
      cases + "\nOptions");
  opts.add_options()("help,h", "show this help")
      ("out", po::value<std::string>(), "output directory (created if missing)")
      ("integrator", po::value<std::string>()->default_value("ida"),
       "ida (stabilised index-2 DAE), cvode-bdf, cvode-adams or rk4 (ODE with multipliers + Baumgarte)")
      ("rtol", po::value<double>(), "relative tolerance (ida, cvode-*; default 1e-10)")
      ("atol", po::value<double>(), "absolute tolerance, rad and rad/s (ida, cvode-*; default 1e-10)")
      ("dt", po::value<double>(), "fixed step, s (rk4 only; default 1e-5)")
      ("linear-solver", po::value<std::string>()->default_value("dense"), "dense or klu (ida only)")
      ("project", "coordinate projection onto g = 0, G v = 0 at every output time (cvode-*, rk4)");
  addVerbosityOptions(opts, "without CASE: no table, only the exit code (4 when a check fails)");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "case", 1, vm)) return kOk;
  const Verbosity level = verbosity(vm);
  if (!vm.count("case"))
    return validateAll(vm.count("out") ? fs::path(vm["out"].as<std::string>()) : fs::path(), level);
  const std::string name = vm["case"].as<std::string>();
  const ValidationCase* vc = nullptr;
  for (const ValidationCase& c : kCases)
    if (name == c.name) vc = &c;
  if (!vc) throw UsageError("validate: unknown case '" + name + "' (cases:" + cases + ")");
  if (!vm.count("out")) throw UsageError("validate: --out DIR is required");

  Settings s;
  s.integrator = vm["integrator"].as<std::string>();
  try {
    seven_body::parseIntegrator(s.integrator);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--integrator: ") + e.what());
  }
  const bool rk4 = s.integrator == "rk4";
  s.tolerances_given = vm.count("rtol") || vm.count("atol");
  s.dt_given = vm.count("dt") > 0;
  if (rk4 && s.tolerances_given)
    throw UsageError("--rtol/--atol do not apply to --integrator rk4 (fixed step): use --dt");
  if (!rk4 && s.dt_given)
    throw UsageError("--dt applies to --integrator rk4 only: use --rtol and --atol with " + s.integrator);
  if (vm.count("rtol")) s.rtol = vm["rtol"].as<double>();
  if (vm.count("atol")) s.atol = vm["atol"].as<double>();
  if (vm.count("dt")) s.dt = vm["dt"].as<double>();
  if (!(s.rtol > 0.0) || !(s.rtol < 1.0)) throw UsageError("--rtol must be in (0, 1), got " + std::to_string(s.rtol));
  if (!(s.atol > 0.0)) throw UsageError("--atol must be > 0 (rad), got " + std::to_string(s.atol));
  if (!(s.dt > 0.0) || !(s.dt <= 1e-4))
    throw UsageError("--dt must be in (0, 1e-4] s (the output spacing), got " + std::to_string(s.dt));
  s.linear_solver = vm["linear-solver"].as<std::string>();
  if (s.linear_solver != "dense" && s.linear_solver != "klu")
    throw UsageError("--linear-solver must be dense or klu, got '" + s.linear_solver + "'");
  if (s.integrator != "ida" && !vm["linear-solver"].defaulted())
    throw UsageError("--linear-solver applies to --integrator ida only");
  s.project = vm.count("project") > 0;
  if (s.project && s.integrator == "ida")
    throw UsageError("--project applies to the ODE integrators (cvode-bdf, cvode-adams, rk4); ida solves g = 0");
  const fs::path out = vm["out"].as<std::string>();
  makeOutputDirectory(out);
  return vc->run(s, out);
}

}  // namespace heavesim::app
