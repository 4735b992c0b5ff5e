// heavesim sweep [SCENARIO.yaml] --param PATH=... [--param ...] [--set PATH=VALUE ...] --out DIR
//                [--jobs N] [--shard K/N] [--no-plots] [--quiet]
// heavesim sweep merge SHARD_DIR... --out DIR
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <boost/program_options.hpp>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "app/plot.hpp"
#include "app/sweep.hpp"
#include "app/sweep_case_files.hpp"
#include "app/sweep_summary.hpp"
#include "models/scenario.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace heavesim::app {

namespace {

fs::path selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot locate the heavesim executable (/proc/self/exe)");
  return p;
}

std::pair<std::string, std::string> parseSet(const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0) throw UsageError("--set: expected PATH=VALUE, got '" + s + "'");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

int cmdSweepMerge(int argc, char** argv) {
  po::options_description opts(
      "Usage: heavesim sweep merge SHARD_DIR... --out DIR\n"
      "Merges the sweep.csv of the shards of one sweep (heavesim sweep --shard K/N) into DIR/sweep.csv.\n"
      "Options");
  opts.add_options()("help,h", "show this help")("out,o", po::value<std::string>(), "merged output directory")
      ("allow-incomplete", "merge even if cases of the grid are missing (unfinished or absent shards)");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "dirs", -1, vm)) return kOk;
  if (!vm.count("out")) throw UsageError("sweep merge: --out DIR is required");
  if (!vm.count("dirs")) throw UsageError("sweep merge: no shard directories given");
  std::vector<fs::path> dirs;
  for (const auto& d : vm["dirs"].as<std::vector<std::string>>()) dirs.emplace_back(d);
  const fs::path out = vm["out"].as<std::string>();
  const int rows = mergeSweeps(dirs, out, vm.count("allow-incomplete") > 0);
  std::cout << "heavesim sweep merge: " << rows << " cases from " << dirs.size() << " shards -> "
            << (out / "sweep.csv").string() << "\n";
  // a seed sweep: the summary across seeds of the merged table (the shards' tables are partial)
  std::vector<SweepParam> params;
  const nlohmann::json def = readJson(out / "sweep.json");
  if (def.is_object() && def.contains("definition"))
    for (const auto& p : def["definition"].value("params", nlohmann::json::array()))
      params.push_back({p.value("path", ""), p.value("values", std::vector<std::string>{})});
  if (const SweepParam* seed = seedParam(params)) {
    printSeedSummary(std::cout, writeSeedSummary(out, params, seed->path));
    std::cout << "  " << (out / "sweep_summary.csv").string() << "\n";
  }
  return kOk;
}

}  // namespace

int cmdSweep(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "merge") return cmdSweepMerge(argc - 1, argv + 1);
  po::options_description opts(
      "Usage: heavesim sweep [SCENARIO.yaml] --param PATH=VALUES [--param ...] --out DIR [options]\n"
      "       heavesim sweep merge SHARD_DIR... --out DIR\n"
      "Runs the cartesian grid of the swept scenario values (default scenario: the built-in one), each case\n"
      "with `heavesim run` in DIR/cases/case_NNNNN/, and writes DIR/sweep.csv (one row per finished case) as\n"
      "cases finish. Rerunning the same command resumes: finished cases are skipped. Values are in the\n"
      "scenario's SI units (see docs/scenario.md). A swept seed (--param waves.seed=1:50:1) adds DIR/sweep_summary.csv\n"
      "and a printed table: per combination of the other parameters the mean and the 90th percentile (10th\n"
      "for efficiencies and minima) of the statistics over the seeds.\n"
      "Options");
  opts.add_options()("help,h", "show this help")
      ("param,p", po::value<std::vector<std::string>>(), "swept value: PATH=START:STOP:STEP or PATH=V1,V2,...")
      ("set", po::value<std::vector<std::string>>(), "fixed override for every case: PATH=VALUE")
      ("out,o", po::value<std::string>(), "sweep directory (created if missing)")
      ("jobs,j", po::value<int>()->default_value(static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))),
       ("cases run in parallel (default: all cores; at most " + std::to_string(kMaxJobs) + ")").c_str())
      ("max-cases", po::value<long>()->default_value(kDefaultMaxCases), "largest grid accepted (cases)")
      ("case-plots", "render each case's time-series plots (default: none, as with run --no-plots)")
      ("shard", po::value<std::string>(), "run only shard K of N (K/N): cases with index % N == K - 1")
      ("no-plots", "do not render the efficiency plots");
  addVerbosityOptions(opts, "no progress output");
  po::variables_map vm;
  if (!parseCommandLine(argc, argv, opts, "scenario", 1, vm)) return kOk;
  if (!vm.count("out")) throw UsageError("sweep: --out DIR is required");
  if (!vm.count("param")) throw UsageError("sweep: at least one --param PATH=VALUES is required");
  SweepOptions o;
  for (const auto& p : vm["param"].as<std::vector<std::string>>()) o.params.push_back(parseSweepParam(p));
  if (vm.count("set"))
    for (const auto& s : vm["set"].as<std::vector<std::string>>()) o.sets.push_back(parseSet(s));
  if (vm.count("scenario")) {
    o.scenario = vm["scenario"].as<std::string>();
    std::ifstream in(o.scenario);
    if (!in) throw UsageError(o.scenario.string() + ": cannot open file");
    std::stringstream buf;
    buf << in.rdbuf();
    o.scenario_text = buf.str();
  }
  o.out = vm["out"].as<std::string>();
  o.jobs = vm["jobs"].as<int>();
  o.max_cases = vm["max-cases"].as<long>();
  if (o.max_cases < 1) throw UsageError("--max-cases: expected at least 1");
  // each case as run would take it (the file with the --set and the case's --param values): the
  // base alone is not checked (a --set or --param may mend it, as --set does for run)
  o.validate_case = [](const InputNode& scenario, const std::string& label) {
    try {
      parseScenario(scenario);
    } catch (const InputError& e) {
      throw UsageError("nothing was run or written: " + label + ": " + e.what());
    }
  };
  if (vm.count("shard")) std::tie(o.shard, o.shards) = parseShard(vm["shard"].as<std::string>());
  const Verbosity level = verbosity(vm);
  o.quiet = level == Verbosity::Quiet;
  o.verbose = level == Verbosity::Verbose;
  o.progress_bar = isatty(2) != 0;
  installInterruptHandlers();
  std::vector<std::string> child_args{"--quiet"};
  if (!vm.count("case-plots")) child_args.push_back("--no-plots");
  const SweepOutcome r = runSweep(o, processRunner(selfExecutable(), child_args));
  if (!o.quiet)
    std::cerr << "heavesim sweep: " << r.total << " cases, " << r.skipped << " already done, " << r.ran << " run, "
              << r.failed << " ended in an error, " << r.design_failed << " with status failed, " << r.design_warning
              << " with status warning" << (r.interrupted ? " (interrupted: rerun the same command to resume)" : "")
              << "\n  " << (o.out / "sweep.csv").string() << "\n";
  if (r.interrupted) return kInterrupted;
  // a seed sweep (--param waves.seed=...): mean and 90th percentile over the seeds per combination
  // of the other parameters, DIR/sweep_summary.csv (a shard's table is partial: `sweep merge` does it)
  if (const SweepParam* seed = seedParam(o.params); seed && o.shards == 1 && r.table_ok + r.table_failed > 0) {
    const SeedSummary sum = writeSeedSummary(o.out, o.params, seed->path);
    if (!o.quiet) {
      printSeedSummary(std::cout, sum);
      std::cout << "  " << (o.out / "sweep_summary.csv").string() << "\n";
    }
  }
  const SweepParam* seed = seedParam(o.params);
  if (!vm.count("no-plots") && o.shards == 1 && seed && o.params.size() <= 2) {
    // a seed sweep: the efficiency over the seeds (one parameter), or its mean and 10th percentile
    // over the seeds against the other parameter (sweep_summary.csv): no curve per seed
    std::string msg;
    const SweepParam* other = o.params.size() == 2 ? (seed == &o.params[0] ? &o.params[1] : &o.params[0]) : nullptr;
    PlotSpec spec{other ? "efficiency vs " + other->path + " over the seeds (" + seed->path + ")"
                        : "efficiency per " + seed->path,
                  other ? other->path : seed->path, "efficiency (-)", other ? other->path : seed->path, {}, true};
    if (other)
      spec.curves = {{"mean_efficiency", "mean over the seeds"}, {"p10_efficiency", "10th percentile over the seeds"}};
    else
      spec.y_columns = {"efficiency"};
    std::string name = (other ? other : seed)->path;
    std::replace(name.begin(), name.end(), '.', '_');
    if (!renderPlot(o.out / (other ? "sweep_summary.csv" : "sweep.csv"), spec, o.out / ("efficiency_vs_" + name), msg))
      std::cerr << "heavesim sweep: " << msg << "\n";
  } else if (!vm.count("no-plots") && o.shards == 1 && !seed) {
    std::string msg;
    for (const auto& p : o.params) {
      PlotSpec spec{"efficiency vs " + p.path, p.path, "efficiency (-)", p.path, {"efficiency"}, true};
      if (o.params.size() == 2) {  // one curve per value of the other parameter, with a legend
        const SweepParam& q = &p == &o.params[0] ? o.params[1] : o.params[0];
        spec.y_columns.clear();
        spec.title += " (one curve per " + q.path + ")";
        for (const std::string& v : q.values)
          spec.curves.push_back({"efficiency", q.path + " = " + v, 1.0, false, q.path, v});
      }
      std::string name = p.path;
      std::replace(name.begin(), name.end(), '.', '_');
      if (!renderPlot(o.out / "sweep.csv", spec, o.out / ("efficiency_vs_" + name), msg)) {
        std::cerr << "heavesim sweep: " << msg << "\n";
        break;
      }
    }
  }
  if (r.table_ok == 0 && r.table_failed > 0) {
    std::cerr << "heavesim sweep: all " << r.table_failed << " cases failed (see the error column of "
              << (o.out / "sweep.csv").string() << ")\n";
    return kAllCasesFailed;
  }
  return kOk;
}

}  // namespace heavesim::app
