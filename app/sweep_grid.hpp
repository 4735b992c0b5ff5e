// The grid of a design-study sweep: swept parameters parsed from the command line, the cartesian
// grid of cases, and shards. (sweep_runner.cpp sets a case's values in the scenario as `run --set`
// does: InputNode::withSettings.)
// No files, no processes (sweep_runner.hpp runs the grid, sweep_table.hpp tabulates it).
#pragma once

#include <string>
#include <utility>
#include <vector>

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

/// `s` without leading and trailing blanks (spaces, tabs).
std::string trimBlanks(const std::string& s);

}  // namespace heavesim::app
