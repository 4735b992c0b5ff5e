// Design-study sweeps: a cartesian grid of scenario overrides, run case by case (in parallel,
// resumable, shardable), with one summary row per case in DIR/sweep.csv.
//
// Layout of a sweep directory:
//   DIR/sweep.json              the sweep's definition (scenario, parameters, shard); a rerun of a
//                               different sweep into the same DIR is refused
//   DIR/sweep.csv               one row per finished case, rewritten atomically as cases finish
//   DIR/cases/case_NNNNN/       each case's scenario.yaml and its run outputs; a case is finished
//                               when its summary.json exists (written atomically by `run`)
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace heavesim::app {

/// One swept parameter: a dotted scenario path and its values (as YAML scalars).
struct SweepParam {
  std::string path;
  std::vector<std::string> values;
};

/// Parses "a.b=1.0:1.8:0.1" (start:stop:step, stop included within 1e-9 of a step) or
/// "a.b=1,2,4,8" (a list). Throws UsageError naming the option.
SweepParam parseSweepParam(const std::string& text);

/// "K/N" with 1 <= K <= N.
std::pair<int, int> parseShard(const std::string& text);

struct SweepCase {
  int index = 0;                                            ///< 0-based position in the full grid
  std::vector<std::pair<std::string, std::string>> values;  ///< (path, value) per parameter
};

/// The full cartesian grid, the first parameter varying slowest.
std::vector<SweepCase> sweepGrid(const std::vector<SweepParam>& params);

/// Sets `path` (dotted; map keys only) to the YAML scalar `value` in `root`, creating missing maps.
/// Throws UsageError if a path element is not a map.
void applyOverride(YAML::Node& root, const std::string& path, const std::string& value);

/// The outcome of one case.
struct CaseResult {
  enum class Status { Ok, Failed, BadInput } status = Status::Ok;
  nlohmann::json summary;  ///< summary.json of the case (may hold an "error" on failure)
  std::string error;       ///< why it failed
};

/// Runs one case: writes its outputs into `case_dir` (scenario.yaml already there).
using CaseRunner = std::function<CaseResult(const std::filesystem::path& case_dir)>;

struct SweepOptions {
  std::filesystem::path scenario;  ///< base scenario file ("" = the built-in default)
  std::string scenario_text;       ///< its contents
  std::vector<SweepParam> params;
  std::vector<std::pair<std::string, std::string>> sets;  ///< fixed --set overrides
  std::filesystem::path out;
  int jobs = 1;
  int shard = 1, shards = 1;
  bool progress_bar = false;       ///< terminal progress bar; plain lines otherwise
  bool quiet = false;
  bool verbose = false;            ///< also a line per case started and finished, above the progress bar
};

struct SweepOutcome {
  int total = 0, skipped = 0, ran = 0, failed = 0;
  bool interrupted = false;
};

/// Runs the sweep (see the file comment). Cases already finished in `out` are skipped.
/// SIGINT / SIGTERM stop launching new cases; running ones are awaited (their child
/// processes get the signal too) and sweep.csv is left consistent.
SweepOutcome runSweep(const SweepOptions& options, const CaseRunner& runner);

/// Rewrites DIR/sweep.csv from the finished cases under DIR/cases (atomically).
void writeSweepCsv(const std::filesystem::path& dir, const std::vector<SweepParam>& params);

/// Merges the sweep.csv files of shard directories into out/sweep.csv (rows by case index);
/// the shards must come from the same sweep definition. Returns the number of rows.
int mergeSweeps(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out);

/// The default runner: `heavesim run DIR/scenario.yaml --out DIR --quiet` as a child process
/// of this executable (`self` = path of the heavesim binary).
CaseRunner processRunner(const std::filesystem::path& self, const std::vector<std::string>& extra_args);

/// Installs SIGINT/SIGTERM handlers that set the flag sweepInterrupted() reads.
void installInterruptHandlers();
bool sweepInterrupted();

}  // namespace heavesim::app
