// The table of a sweep: DIR/sweep.csv written from the finished cases of a sweep directory, and
// the merge of the tables of a sweep's shards. Reads the case files (sweep_case_files.hpp);
// runs nothing.
#pragma once

#include <filesystem>
#include <utility>
#include <vector>

#include "app/sweep_grid.hpp"

namespace heavesim::app {

/// Rewrites DIR/sweep.csv from the finished cases under DIR/cases (atomically): columns case,
/// status, the swept parameters, the preferred summary figures, the other scalar summary keys
/// (sorted), error. Returns the number of rows (run completed, run ended in an error).
std::pair<int, int> writeSweepCsv(const std::filesystem::path& dir, const std::vector<SweepParam>& params);

/// Merges the sweep.csv files of shard directories into out/sweep.csv (rows by case index);
/// the shards must come from the same sweep definition, each shard once, `out` none of them. Unless
/// `allow_incomplete`, every case of the grid must be in exactly one shard's table (UsageError
/// listing the missing cases otherwise). Returns the number of rows.
int mergeSweeps(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out,
                bool allow_incomplete = false);

}  // namespace heavesim::app
