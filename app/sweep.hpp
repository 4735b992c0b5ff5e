// Design-study sweeps: a cartesian grid of scenario overrides, run case by case (in parallel,
// resumable, shardable), with one summary row per case in DIR/sweep.csv. This header gathers the
// sweep's parts:
//   sweep_grid.hpp        the grid: swept parameters, cases, shards
//   sweep_runner.hpp      running the grid: case scenarios, resume, the worker pool, progress (CaseRunner)
//   sweep_process.hpp     the default CaseRunner: `heavesim run` as a child process
//   sweep_interrupt.hpp   SIGINT / SIGTERM: stop launching, forward to the children
//   sweep_table.hpp       DIR/sweep.csv from the finished cases; merging shards
//   sweep_case_files.hpp  the files of a sweep directory, shared by the runner and the table
//   sweep_summary.hpp     a seed sweep's summary: mean and percentiles over the seeds
//
// Layout of a sweep directory:
//   DIR/sweep.json              the sweep's definition (scenario, parameters, shard); a rerun of a
//                               different sweep into the same DIR is refused
//   DIR/sweep.csv               one row per finished case, rewritten atomically as cases finish
//   DIR/sweep_summary.csv       a seed sweep: per combination of the other parameters, mean and
//                               percentiles over the seeds
//   DIR/cases/case_NNNNN/       each case's scenario.yaml and its run outputs; a case is finished
//                               when its summary.json exists (written atomically by `run`)
#pragma once

#include "app/sweep_grid.hpp"
#include "app/sweep_interrupt.hpp"
#include "app/sweep_process.hpp"
#include "app/sweep_runner.hpp"
#include "app/sweep_summary.hpp"
#include "app/sweep_table.hpp"
