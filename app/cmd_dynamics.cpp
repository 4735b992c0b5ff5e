// heavesim dynamics MODEL.yaml [--q ...] [--v ...] [--tau ...] [--qdd ...]
// Prints, as JSON, ABA accelerations, the CRBA mass matrix, the bias forces and the RNEA
// inverse dynamics: the numbers a user compares with another multibody code.
#include <iostream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "models/input/model_file.hpp"
#include "solver/algorithms.hpp"

namespace po = boost::program_options;

namespace heavesim::app {

namespace {
/// Above this many velocities the nv x nv mass matrix is printed only with --mass-matrix.
constexpr int kMassMatrixPrintLimit = 60;
nlohmann::json toJson(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
nlohmann::json toJson(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) rows.push_back(toJson(Eigen::VectorXd(M.row(r).transpose())));
  return rows;
}
Eigen::VectorXd vectorOption(const po::variables_map& vm, const char* name, const Eigen::VectorXd& fallback,
                             const char* what) {
  if (!vm.count(name)) return fallback;
  const Eigen::VectorXd v = parseNumberList(vm[name].as<std::string>(), std::string("--") + name);
  if (v.size() != fallback.size())
    throw UsageError(std::string("--") + name + ": expected " + std::to_string(fallback.size()) + " values (" + what +
                     "), got " + std::to_string(v.size()));
  return v;
}
}  // namespace

int cmdDynamics(int argc, char** argv) {
  po::options_description opts(
      "Usage: heavesim dynamics MODEL.yaml [options]\n"
      "Evaluates the model at one state and prints JSON: joint accelerations (ABA), mass matrix (CRBA),\n"
      "bias forces C(q,v) + gravity, and inverse-dynamics forces (RNEA) for --qdd.\n"
      "Units: rad and m for q, rad/s and m/s for v, N m and N for tau; quaternions as w,x,y,z.\n"
      "Options");
  opts.add_options()("help,h", "show this help")
      ("q", po::value<std::string>(), "configuration, nq values (default: neutral; quaternions normalised)")
      ("v", po::value<std::string>(), "velocities, nv values (default: zero)")
      ("tau", po::value<std::string>(), "applied joint forces, nv values, N m or N (default: zero)")
      ("qdd", po::value<std::string>(), "accelerations for inverse dynamics, nv values (default: the ABA result)")
      ("passive", "add the model's joint springs and dampers to tau")
      ("mass-matrix", ("print the mass matrix also when nv > " + std::to_string(kMassMatrixPrintLimit) +
                       " (it is printed by default up to that size)").c_str());
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "model", 1, vm)) return kOk;
  if (!vm.count("model")) throw UsageError("missing MODEL.yaml");
  const Model model = loadModelFile(vm["model"].as<std::string>());
  Eigen::VectorXd q = vectorOption(vm, "q", model.neutralConfiguration(), "nq");
  normalizeConfiguration(model, q);
  const Eigen::VectorXd v = vectorOption(vm, "v", Eigen::VectorXd::Zero(model.nv), "nv");
  Eigen::VectorXd tau = vectorOption(vm, "tau", Eigen::VectorXd::Zero(model.nv), "nv");
  if (vm.count("passive")) passiveJointForces(model, q, v, tau);
  const bool print_matrix = model.nv <= kMassMatrixPrintLimit || vm.count("mass-matrix");
  Data data(model, print_matrix);  // the dense nv x nv matrix only when printed (800 MB at nv = 10,000)
  const Eigen::VectorXd qdd = aba(model, data, q, v, tau);
  const Eigen::VectorXd qdd_in = vectorOption(vm, "qdd", qdd, "nv");
  const Eigen::VectorXd tau_id = rnea(model, data, q, v, qdd_in);
  const Eigen::VectorXd nle = nonLinearEffects(model, data, q, v);
  nlohmann::json out;
  out["nq"] = model.nq;
  out["nv"] = model.nv;
  out["q"] = toJson(q);
  out["v"] = toJson(v);
  out["tau"] = toJson(tau);
  out["qdd"] = toJson(qdd);
  if (print_matrix)
    out["mass_matrix"] = toJson(crba(model, data, q));
  else
    out["mass_matrix"] = "omitted: nv = " + std::to_string(model.nv) + " > " + std::to_string(kMassMatrixPrintLimit) +
                         " (pass --mass-matrix to print it)";
  out["bias_forces"] = toJson(nle);
  out["inverse_dynamics"] = {{"qdd", toJson(qdd_in)}, {"tau", toJson(tau_id)}};
  std::vector<std::string> names;
  for (int i = 1; i < model.nbodies(); ++i) names.push_back(model.name[i] + " (" + jointTypeName(model.joint[i].type) + ")");
  out["bodies"] = names;
  std::cout << out.dump(2) << "\n";
  return kOk;
}

}  // namespace heavesim::app
