#include "app/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>

#include "app/common.hpp"
#include "app/sweep_case_files.hpp"
#include "app/sweep_interrupt.hpp"
#include "app/sweep_table.hpp"
#include "models/input/yaml_input.hpp"
#include "models/scenario.hpp"

namespace fs = std::filesystem;

namespace heavesim::app {

namespace {

nlohmann::json definitionOf(const SweepOptions& o) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : o.params) params.push_back({{"path", p.path}, {"values", p.values}});
  nlohmann::json sets = nlohmann::json::array();
  for (const auto& s : o.sets) sets.push_back({s.first, s.second});
  return {{"scenario", o.scenario.empty() ? "<built-in default>" : o.scenario.string()},
          {"scenario_hash", std::to_string(std::hash<std::string>{}(o.scenario_text))},
          {"params", params},
          {"set", sets}};
}

/// DIR/sweep.json: written for a new sweep; a different sweep's definition there is refused.
void claimSweepDirectory(const SweepOptions& o) {
  makeOutputDirectory(o.out);
  const nlohmann::json def = definitionOf(o);
  const fs::path def_path = o.out / "sweep.json";
  if (fs::exists(def_path)) {
    const nlohmann::json old = readJson(def_path);
    if (!old.is_object() || old.value("definition", nlohmann::json()) != def)
      throw UsageError("--out: " + o.out.string() +
                       " holds a different sweep (sweep.json differs): choose another directory");
  } else {
    writeTextAtomic(def_path,
                    nlohmann::json({{"definition", def}, {"shard", {o.shard, o.shards}}}).dump(2) + "\n");
  }
}

std::string caseLabel(const SweepCase& c) {
  std::string label = caseName(c.index);
  for (const auto& v : c.values) label += " " + v.first + "=" + v.second;
  return label;
}

/// The base scenario with the --set values; `name` names it in messages as `run --set` does.
struct SettledScenario {
  InputNode tree;
  std::string name;
  std::string base_dir;  ///< the scenario file's directory (empty: the working directory), for its relative paths
};

/// The complete scenario of case `c` (YAML, with a comment header naming the case): the case's
/// values set in `settled` (the base with the --set values) as `run --set` sets them
/// (InputNode::withSettings), its relative file paths made absolute (the case file lives in its
/// case directory). A value that is not YAML or a path through a non-map: UsageError naming the
/// case and the --param.
InputNode caseTree(const SettledScenario& settled, const SweepCase& c) {
  try {
    return withAbsoluteFilePaths(settled.tree.withSettings(c.values, settled.name, "--param"), settled.base_dir, settled.name);
  } catch (const InputError& e) {
    throw UsageError("nothing was run or written: " + caseLabel(c) + ": " + e.what());
  }
}

std::string caseScenario(const SettledScenario& settled, const SweepCase& c) {
  const std::string yaml = caseTree(settled, c).toYaml();
  std::string header = "# heavesim sweep case " + std::to_string(c.index) + ":";
  for (const auto& v : c.values) header += " " + v.first + "=" + v.second;
  return header + "\n" + yaml;
}

/// The one validation pass over the whole request, before anything is written: swept paths
/// unique, the grid within its limit, every case's scenario valid (SweepOptions::validate_case).
void validateRequest(const SweepOptions& o, const SettledScenario& settled) {
  for (size_t a = 0; a < o.params.size(); ++a) {
    for (size_t b = 0; b < a; ++b)
      if (o.params[a].path == o.params[b].path)
        throw UsageError("--param " + o.params[a].path + ": the same path is swept twice (give all its values in one --param)");
    // the same key, or one inside the other (--param waves={...} would drop --set waves.amplitude)
    auto within = [](const std::string& inner, const std::string& outer) { return inner.rfind(outer + ".", 0) == 0; };
    for (const auto& s : o.sets)
      if (s.first == o.params[a].path || within(s.first, o.params[a].path) || within(o.params[a].path, s.first))
        throw UsageError("--param " + o.params[a].path + ": also fixed by --set " + s.first + " (choose one)");
  }
  double cases = 1.0;
  for (const auto& p : o.params) cases *= static_cast<double>(p.values.size());
  if (cases > static_cast<double>(o.max_cases))
    throw UsageError("sweep: the grid has " + std::to_string(static_cast<long long>(cases)) + " cases, more than the limit of " +
                     std::to_string(o.max_cases) + " (--max-cases N raises it)");
  if (o.jobs < 1 || o.jobs > kMaxJobs)
    throw UsageError("--jobs: expected 1 to " + std::to_string(kMaxJobs) + ", got " + std::to_string(o.jobs));
  for (const SweepCase& c : sweepGrid(o.params)) {
    if (sweepInterrupted()) return;
    if (c.index % o.shards != o.shard - 1) continue;
    const InputNode tree = caseTree(settled, c);
    if (o.validate_case) o.validate_case(tree, caseLabel(c));
  }
}

/// The cases of this shard not finished yet, each with its scenario.yaml and case.json written.
std::vector<SweepCase> prepareCases(const SweepOptions& o, const SettledScenario& settled, SweepOutcome& outcome) {
  std::vector<SweepCase> pending;
  for (const SweepCase& c : sweepGrid(o.params)) {
    if (sweepInterrupted()) break;  // SIGINT / SIGTERM while preparing: stop here
    if (c.index % o.shards != o.shard - 1) continue;
    ++outcome.total;
    const fs::path dir = caseDirectory(o.out, c.index);
    if (fs::exists(dir / "summary.json")) {
      ++outcome.skipped;
      continue;
    }
    // the case directory is the sweep's: whatever an interrupted or earlier run left there goes
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir, ec);
    if (ec) throw OutputError("cannot create " + dir.string() + ": " + ec.message());
    nlohmann::json values = nlohmann::json::object();
    for (const auto& v : c.values) values[v.first] = v.second;
    writeTextAtomic(dir / "scenario.yaml", caseScenario(settled, c));
    writeTextAtomic(dir / "case.json", nlohmann::json({{"index", c.index}, {"values", values}}).dump(2) + "\n");
    pending.push_back(c);
  }
  return pending;
}

}  // namespace

SweepOutcome runSweep(const SweepOptions& o, const CaseRunner& runner) {
  // the base scenario with the --set values, as loadScenario makes it for `run --set` (without a
  // file: the built-in scenario's YAML), so its errors (a value that is not YAML, a key given twice
  // in it, a path through a non-map) read as run's; reported once, not per case
  const bool built_in = o.scenario.empty() && o.scenario_text.empty();
  const std::string file = built_in ? std::string("<built-in default>") : o.scenario.string();
  const std::string name = file + " with --set";
  const InputNode base = InputNode::loadString(built_in ? scenarioYaml(Scenario{}) : o.scenario_text, built_in ? name : file);
  const SettledScenario settled{base.withSettings(o.sets, name), name, built_in ? std::string() : o.scenario.parent_path().string()};
  validateRequest(o, settled);
  SweepOutcome outcome;
  if (sweepInterrupted()) {
    outcome.interrupted = true;
    return outcome;
  }
  claimSweepDirectory(o);
  const std::vector<SweepCase> pending = prepareCases(o, settled, outcome);
  writeSweepCsv(o.out, o.params);

  std::mutex mutex;
  std::atomic<size_t> next{0};
  int running = 0, done_now = 0;
  const auto start = std::chrono::steady_clock::now();
  auto report = [&](const std::string& line) {
    if (o.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int finished = outcome.skipped + done_now;
    const int left = outcome.total - finished;
    const double eta = done_now > 0 ? elapsed / done_now * left : 0.0;
    std::ostringstream s;
    s << finished << "/" << outcome.total << " done, " << running << " running, " << outcome.failed << " errors, ETA "
      << static_cast<long>(eta) << " s";
    if (o.progress_bar) {
      if (o.verbose && !line.empty()) std::cerr << "\r\033[K" << "sweep: " << line << "\n";
      const int width = 30, filled = outcome.total ? width * finished / outcome.total : width;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << s.str()
                << "   " << std::flush;
    } else if (!line.empty()) {
      std::cerr << "sweep: " << line << " (" << s.str() << ")\n";
    }
  };
  std::atomic<bool> bad_input{false};
  std::string bad_input_message;
  std::exception_ptr worker_error;  // the first exception of a worker, rethrown after the join
  std::atomic<bool> worker_failed{false};
  auto work = [&]() {
    for (;;) {
      if (sweepInterrupted() || bad_input || worker_failed) return;
      const size_t k = next++;
      if (k >= pending.size()) return;
      const SweepCase& c = pending[k];
      const fs::path dir = caseDirectory(o.out, c.index);
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++running;
        report(o.verbose ? caseName(c.index) + " started in " + dir.string() : std::string());
      }
      CaseResult r = runner(dir);
      std::lock_guard<std::mutex> lock(mutex);
      --running;
      if (sweepInterrupted() && r.status != CaseResult::Status::Ok && !fs::exists(dir / "summary.json")) {
        fs::remove(dir / "error.txt");  // cut short by the interrupt: not a result, rerun next time
        continue;
      }
      ++done_now;
      ++outcome.ran;
      const std::string label = caseLabel(c);
      if (r.status == CaseResult::Status::BadInput) {
        bad_input = true;
        bad_input_message = r.error;
        ++outcome.failed;
      } else if (r.status == CaseResult::Status::Failed) {
        ++outcome.failed;
        report(label + " failed: " + r.error);
      } else {
        // the run finished: report its own status (ok, warning, failed: a failed compensator is a
        // finished run, not an "ok" one)
        const std::string st = r.summary.contains("status") && r.summary["status"].is_string()
                                   ? r.summary["status"].get<std::string>()
                                   : std::string("ok");
        std::string codes;
        if (r.summary.contains("warnings") && r.summary["warnings"].is_array())
          for (const auto& w : r.summary["warnings"])
            if (w.is_object() && w.contains("code") && w["code"].is_string())
              codes += (codes.empty() ? "" : ", ") + w["code"].get<std::string>();
        if (st == "failed") ++outcome.design_failed;
        if (st == "warning") ++outcome.design_warning;
        report(label + " " + st + (codes.empty() ? std::string() : " (" + codes + ")"));
      }
      writeSweepCsv(o.out, o.params);
    }
  };
  auto worker = [&]() {  // no exception escapes a worker thread (it would abort the process)
    try {
      work();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!worker_error) worker_error = std::current_exception();
      worker_failed = true;
    }
  };
  std::atomic<bool> all_done{false};
  std::thread watcher([&]() {  // forwards an interrupt to the running children, once
    bool sent = false;
    while (!all_done) {
      if (sweepInterrupted() && !sent) {
        terminateChildProcesses();
        sent = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, o.jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  all_done = true;
  watcher.join();
  if (o.progress_bar && !o.quiet) std::cerr << "\n";
  if (worker_error) std::rethrow_exception(worker_error);
  std::tie(outcome.table_ok, outcome.table_failed) = writeSweepCsv(o.out, o.params);
  outcome.interrupted = sweepInterrupted();
  if (bad_input) throw UsageError("a sweep case has bad input: " + bad_input_message);
  return outcome;
}

}  // namespace heavesim::app
