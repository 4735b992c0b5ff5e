// Running a sweep: the cases of the grid (or of one shard) prepared in their directories, the
// finished ones skipped (resume), the others run by a CaseRunner on a pool of worker threads,
// with progress reports and sweep.csv rewritten as cases finish. How one case is run is the
// CaseRunner's business (sweep_process.hpp: `heavesim run` as a child process; tests: in-process).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/sweep_grid.hpp"
#include "models/input/yaml_input.hpp"

namespace heavesim::app {

/// The outcome of one case.
struct CaseResult {
  enum class Status { Ok, Failed, BadInput } status = Status::Ok;
  nlohmann::json summary;  ///< summary.json of the case (may hold an "error" on failure)
  std::string error;       ///< why it failed
};

/// Runs one case: writes its outputs into `case_dir` (scenario.yaml already there).
using CaseRunner = std::function<CaseResult(const std::filesystem::path& case_dir)>;

/// Limits of a sweep request (README): larger grids and more jobs are refused with exit 2.
inline constexpr long kDefaultMaxCases = 10000;  ///< raised with --max-cases
inline constexpr int kMaxJobs = 256;

struct SweepOptions {
  std::filesystem::path scenario;  ///< base scenario file ("" = the built-in default)
  std::string scenario_text;       ///< its contents
  std::vector<SweepParam> params;
  std::vector<std::pair<std::string, std::string>> sets;  ///< fixed --set overrides
  std::filesystem::path out;
  int jobs = 1;
  int shard = 1, shards = 1;
  long max_cases = kDefaultMaxCases;         ///< grid size limit (kDefaultMaxCases; --max-cases)
  bool progress_bar = false;       ///< terminal progress bar; plain lines otherwise
  bool quiet = false;
  bool verbose = false;            ///< also a line per case started and finished, above the progress bar
  /// Checks one case's complete scenario (the tree its scenario.yaml is written from, its
  /// positions in the scenario file or the --set / --param text; relative paths already absolute;
  /// `label` names the case): throws the input error. Called for every case of the shard before
  /// anything is written (null: no check).
  std::function<void(const InputNode& scenario, const std::string& label)> validate_case;
};


struct SweepOutcome {
  int total = 0, skipped = 0, ran = 0, failed = 0;  ///< failed: runs that ended in an error
  int design_warning = 0, design_failed = 0;          ///< runs this call finished with status warning / failed
  int table_ok = 0, table_failed = 0;  ///< rows of the final sweep.csv: runs completed, runs that ended in an error
  bool interrupted = false;
};

/// Runs the sweep (see sweep.hpp). Cases already finished in `out` are skipped.
/// SIGINT / SIGTERM (sweep_interrupt.hpp) stop launching new cases; running ones are awaited
/// (their child processes get the signal too) and sweep.csv is left consistent.
SweepOutcome runSweep(const SweepOptions& options, const CaseRunner& runner);

}  // namespace heavesim::app
