// heavesim simulate [MODEL.yaml] --out DIR
// Simulates a multibody model file (default: the built-in triple pendulum demo) and writes its
// time series and a summary. (The rig itself is `heavesim run`.)
#include <chrono>
#include <iostream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "models/input/model_file.hpp"
#include "solver/multibody_system.hpp"

namespace po = boost::program_options;

namespace heavesim::app {

namespace {
const char* kDemoModel = R"(# built-in demo: a triple pendulum (3 revolute joints about y)
gravity: [0, 0, -9.80665]
bodies:
  - {name: link1, parent: world, joint: {type: revolute, axis: [0, 1, 0]}, mass: 1.0, com: [0, 0, -0.5], inertia: [0.02, 0.02, 0.001, 0, 0, 0]}
  - {name: link2, parent: link1, joint: {type: revolute, axis: [0, 1, 0], position: [0, 0, -1]}, mass: 1.0, com: [0, 0, -0.5], inertia: [0.02, 0.02, 0.001, 0, 0, 0]}
  - {name: link3, parent: link2, joint: {type: revolute, axis: [0, 1, 0], position: [0, 0, -1]}, mass: 1.0, com: [0, 0, -0.5], inertia: [0.02, 0.02, 0.001, 0, 0, 0]}
)";
}  // namespace

int cmdSimulate(int argc, char** argv) {
  po::options_description opts(
      "Usage: heavesim simulate [MODEL.yaml] --out DIR [options]\n"
      "Simulates a multibody model (default: the built-in triple-pendulum demo, released from rest at\n"
      "q0 = 1.2 rad for every joint) and writes DIR/timeseries.csv and DIR/summary.json.\n"
      "Options");
  opts.add_options()("help,h", "show this help")
      ("out,o", po::value<std::string>(), "output directory (created if missing)")
      ("duration", po::value<double>()->default_value(10.0), "simulated time, s")
      ("output-step", po::value<double>()->default_value(0.01), "output interval, s")
      ("q0", po::value<std::string>(), "initial configuration, nq values (rad, m)")
      ("integrator", po::value<std::string>()->default_value("cvode-bdf"), "rk4 | cvode-adams | cvode-bdf")
      ("rtol", po::value<double>()->default_value(1e-10), "CVODE relative tolerance (-)")
      ("atol", po::value<double>()->default_value(1e-10), "CVODE absolute tolerance (state units)")
      ("dt", po::value<double>()->default_value(1e-3), "RK4 step, s");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "model", 1, vm)) return kOk;
  if (!vm.count("out")) throw UsageError("simulate: --out DIR is required");
  const double duration = vm["duration"].as<double>(), dt_out = vm["output-step"].as<double>();
  if (!(duration > 0.0)) throw UsageError("--duration: expected a positive time in s");
  if (!(dt_out > 0.0)) throw UsageError("--output-step: expected a positive time in s");
  IntegratorOptions opt;
  try {
    opt.method = parseMethod(vm["integrator"].as<std::string>());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--integrator: ") + e.what());
  }
  if (opt.method == Method::Ida)
    throw UsageError("--integrator: expected rk4, cvode-adams or cvode-bdf (simulate integrates the model as an "
                     "ODE), got ida");
  opt.rtol = vm["rtol"].as<double>();
  opt.atol = vm["atol"].as<double>();
  opt.dt = vm["dt"].as<double>();
  if (!(opt.rtol > 0.0) || !(opt.atol > 0.0)) throw UsageError("--rtol/--atol: expected positive tolerances");
  if (!(opt.dt > 0.0)) throw UsageError("--dt: expected a positive step in s");

  const bool demo = !vm.count("model");
  const std::string model_name = demo ? "built-in triple pendulum" : vm["model"].as<std::string>();
  Model model = demo ? loadModelString(kDemoModel, "<built-in demo>") : loadModelFile(model_name);
  Eigen::VectorXd q0 = model.neutralConfiguration();
  if (demo) q0.setConstant(1.2);
  if (vm.count("q0")) {
    q0 = parseNumberList(vm["q0"].as<std::string>(), "--q0");
    if (q0.size() != model.nq) throw UsageError("--q0: expected " + std::to_string(model.nq) + " values");
  }
  const std::filesystem::path out = vm["out"].as<std::string>();
  makeOutputDirectory(out);

  MultibodySystem sys(std::move(model));
  const Model& m = sys.model();
  Data data(m);
  AtomicFile csv(out / "timeseries.csv");
  csv.stream() << "t_s";
  for (int i = 1; i < m.nbodies(); ++i)
    for (int k = 0; k < m.joint[i].nq(); ++k)
      csv.stream() << ",q_" << m.name[i] << (m.joint[i].nq() > 1 ? "_" + std::to_string(k) : "")
                   << (m.joint[i].type == JointType::Prismatic ? "_m" : m.joint[i].type == JointType::Revolute ? "_rad" : "");
  csv.stream() << ",kinetic_energy_J,potential_energy_J,total_energy_J\n";
  double E0 = 0.0, max_drift = 0.0;
  bool first = true;
  const auto start = std::chrono::steady_clock::now();
  IntegratorStats stats;
  std::string failure;
  try {
    stats = integrate(sys, sys.state(q0, Eigen::VectorXd::Zero(m.nv)), outputTimes(0.0, duration, dt_out), opt,
                      [&](double t, const Eigen::VectorXd& x) {
                        Eigen::VectorXd q = x.head(m.nq);
                        normalizeConfiguration(m, q);
                        forwardKinematics(m, data, q, x.segment(m.nq, m.nv));
                        const double T = kineticEnergy(m, data), V = potentialEnergy(m, data);
                        if (first) E0 = T + V, first = false;
                        max_drift = std::max(max_drift, std::abs(T + V - E0));
                        csv.stream() << t;
                        for (int k = 0; k < m.nq; ++k) csv.stream() << "," << q[k];
                        csv.stream() << "," << T << "," << V << "," << T + V << "\n";
                      });
  } catch (const IntegrationError& e) {
    failure = e.what();
    stats = e.stats;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  csv.commit();
  nlohmann::json s;
  s["model"] = model_name;
  s["integrator"] = methodName(opt.method);
  s["rtol"] = opt.rtol;
  s["atol"] = opt.atol;
  if (opt.method == Method::RK4) s["dt_s"] = opt.dt;
  s["duration_s"] = duration;
  s["steps"] = stats.steps;
  s["rhs_evaluations"] = stats.rhs_evaluations;
  s["jacobian_evaluations"] = stats.jacobian_evaluations;
  s["wall_time_s"] = wall;
  s["initial_energy_J"] = E0;
  s["max_energy_drift_J"] = max_drift;
  if (!failure.empty()) s["error"] = failure;
  AtomicFile js(out / "summary.json");
  js.stream() << s.dump(2) << "\n";
  js.commit();
  std::cout << "heavesim simulate: " << model_name << ", " << duration << " s with " << methodName(opt.method) << " in "
            << wall << " s wall (" << stats.steps << " steps, " << stats.rhs_evaluations << " RHS evaluations)\n"
            << "  energy drift max |E - E0| = " << max_drift << " J of |E0| = " << std::abs(E0) << " J\n"
            << "  wrote " << (out / "timeseries.csv").string() << " and " << (out / "summary.json").string() << "\n";
  if (!failure.empty()) {
    std::cerr << "heavesim simulate: " << failure << "\n";
    return kSolverFailure;
  }
  return kOk;
}

}  // namespace heavesim::app
