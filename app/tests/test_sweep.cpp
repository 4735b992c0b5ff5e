// The sweep machinery with an in-process case runner: grids, overrides, resume, failures,
// shards and merge, atomic outputs.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "app/common.hpp"
#include "app/sweep.hpp"
#include "app/sweep_case_files.hpp"
#include "models/input/yaml_input.hpp"
#include "models/scenario.hpp"

using namespace heavesim::app;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("heavesim_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// A fake `run`: reads the two swept values from the case's scenario.yaml and writes a
/// summary with efficiency = 1 - 0.01 * factor * amplitude (fails for amplitude 8).
struct FakeRunner {
  std::atomic<int> calls{0};
  CaseResult operator()(const fs::path& dir) {
    ++calls;
    const YAML::Node s = YAML::LoadFile((dir / "scenario.yaml").string());
    const double f = s["dsc"]["apv_volume_factor"].as<double>(), a = s["waves"]["amplitude"].as<double>();
    EXPECT_EQ(s["dsc"]["kept"].as<std::string>(), "yes");  // the base scenario's other keys survive
    EXPECT_EQ(s["integrator"]["rtol"].as<double>(), 1e-7);  // --set applies to every case
    CaseResult r;
    // the run's own status (a warning at amplitude 2), and a summary key named like a swept path
    nlohmann::json j = {{"efficiency", 1.0 - 0.01 * f * a}, {"steps", 10}, {"status", a == 2.0 ? "warning" : "ok"},
                        {"dsc.apv_volume_factor", f}};
    if (a == 8.0) {
      j["error"] = "integration failed at t = 3 s: too much work";
      r.status = CaseResult::Status::Failed;
      r.error = j["error"];
    }
    std::ofstream(dir / "summary.json") << j.dump();
    r.summary = j;
    return r;
  }
};

SweepOptions options(const fs::path& out) {
  SweepOptions o;
  o.scenario_text = "dsc:\n  apv_volume_factor: 1.0\n  kept: \"yes\"\nwaves:\n  amplitude: 4\n";
  o.params = {parseSweepParam("dsc.apv_volume_factor=1.0:1.4:0.2"), parseSweepParam("waves.amplitude=1,2,8")};
  o.sets = {{"integrator.rtol", "1e-7"}};
  o.out = out;
  o.jobs = 2;
  o.quiet = true;
  return o;
}

}  // namespace

TEST(Sweep, ParsesRangesAndLists) {
  const SweepParam r = parseSweepParam("dsc.apv_volume_factor=1.0:1.8:0.1");
  EXPECT_EQ(r.path, "dsc.apv_volume_factor");
  ASSERT_EQ(r.values.size(), 9u);
  EXPECT_EQ(r.values.front(), "1");
  EXPECT_EQ(r.values[1], "1.1");
  EXPECT_EQ(r.values.back(), "1.8");
  const SweepParam l = parseSweepParam("waves.amplitude=1,2,4,8");
  EXPECT_EQ(l.values, (std::vector<std::string>{"1", "2", "4", "8"}));
  EXPECT_THROW(parseSweepParam("waves.amplitude"), UsageError);
  EXPECT_THROW(parseSweepParam("a=1:0:0.1"), UsageError);
  EXPECT_THROW(parseSweepParam("a=1:2:-1"), UsageError);
  EXPECT_THROW(parseSweepParam("a=1:x:1"), UsageError);
  EXPECT_THROW(parseSweepParam("a=1,,2"), UsageError);
  try {
    parseSweepParam("a=1:x:1");
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--param a: expected a number, got 'x'");
  }
  EXPECT_EQ(parseShard("2/8"), (std::pair<int, int>{2, 8}));
  EXPECT_THROW(parseShard("0/8"), UsageError);
  EXPECT_THROW(parseShard("9/8"), UsageError);
  EXPECT_THROW(parseShard("2-8"), UsageError);
}

TEST(Sweep, GridIsTheCartesianProductFirstParameterSlowest) {
  const auto g = sweepGrid({parseSweepParam("a=1,2"), parseSweepParam("b=x,y,z")});
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[0].values[0].second, "1");
  EXPECT_EQ(g[0].values[1].second, "x");
  EXPECT_EQ(g[2].values[1].second, "z");
  EXPECT_EQ(g[3].values[0].second, "2");
  EXPECT_EQ(g[5].index, 5);
}

// A case's scenario is the base with the --set and the case's values set as `run --set` sets them
// (InputNode::withSettings): an alias elsewhere keeps the anchored value, maps are created, and
// a bad value is refused with run's message before anything is written.
TEST(Sweep, CaseScenariosAreSetAsRunSetsThem) {
  const fs::path dir = freshDir("settings");
  auto runner = [&](const fs::path& d) {
    std::ofstream(d / "summary.json") << R"({"efficiency": 0.5})";
    return CaseResult{};
  };
  SweepOptions o;
  o.scenario = "base.yaml";
  o.scenario_text = "dsc: &d {apv_volume_factor: 1.0, kept: x}\nspare: *d\n";
  o.params = {parseSweepParam("dsc.apv_volume_factor=1.2,1.4")};
  o.sets = {{"a.b.c", "[1, 2]"}};
  o.out = dir;
  o.quiet = true;
  runSweep(o, runner);
  for (const auto& [c, f] : {std::pair{0, 1.2}, std::pair{1, 1.4}}) {
    const YAML::Node s = YAML::LoadFile((caseDirectory(dir, c) / "scenario.yaml").string());
    EXPECT_EQ(s["dsc"]["apv_volume_factor"].as<double>(), f) << c;
    EXPECT_EQ(s["dsc"]["kept"].as<std::string>(), "x") << c;
    EXPECT_EQ(s["spare"]["apv_volume_factor"].as<double>(), 1.0) << c;  // yaml-cpp's shared node changed both
    EXPECT_EQ(s["a"]["b"]["c"].size(), 2u) << c;
  }
  fs::remove_all(dir);
  // refused as run refuses them (InputError, run's message), nothing written
  auto runError = [](const std::vector<std::string>& sets) {
    try {
      heavesim::loadScenario(nullptr, sets);
    } catch (const heavesim::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"waves", "{amplitude: 2, amplitude: 8}"},
                                   {"dsc.apv_factor.x", "1"}, {"waves.amplitude", "[1"}}) {
    o.scenario.clear();
    o.scenario_text.clear();
    o.sets = {{key, value}};
    std::string error = "accepted";
    try {
      runSweep(o, runner);
    } catch (const heavesim::InputError& e) {
      error = e.what();
    }
    EXPECT_EQ(error, runError({key + "=" + value})) << key;
    EXPECT_NE(error, "accepted") << key;
    EXPECT_FALSE(fs::exists(dir)) << key;
  }
  // a swept value that is not YAML: refused naming the case, nothing written
  o.sets.clear();
  o.params = {parseSweepParam("waves.amplitude=1,[2")};
  try {
    runSweep(o, runner);
    ADD_FAILURE() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).find("nothing was run or written: case_00001 waves.amplitude=[2: --param waves.amplitude: "
                                         "expected a YAML value, got '[2'"),
              0u)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Sweep, RunsRecordsFailuresAndResumes) {
  const fs::path dir = freshDir("resume");
  FakeRunner fake;
  auto runner = [&](const fs::path& d) { return fake(d); };
  SweepOutcome r = runSweep(options(dir), runner);
  EXPECT_EQ(r.total, 9);
  EXPECT_EQ(r.ran, 9);
  EXPECT_EQ(r.failed, 3);  // amplitude 8 fails, the sweep goes on
  auto csv = lines(dir / "sweep.csv");
  ASSERT_EQ(csv.size(), 10u);
  EXPECT_EQ(csv[0], "case,status,dsc.apv_volume_factor,waves.amplitude,efficiency,steps,error");
  // each column once, the run's status, numbers in the shortest round-trip form (not 0.98999999999999999)
  EXPECT_EQ(csv[1], "0,ok,1,1,0.99,10,");
  EXPECT_EQ(csv[2], "1,warning,1,2,0.98,10,");
  EXPECT_EQ(csv[3].substr(0, 17), "2,failed,1,8,0.92");
  EXPECT_NE(csv[3].find("too much work"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "sweep.csv.tmp"));
  // rerun: everything finished is skipped
  r = runSweep(options(dir), runner);
  EXPECT_EQ(fake.calls, 9);
  EXPECT_EQ(r.skipped, 9);
  // an interrupted case (no summary) is rerun, and only it
  fs::remove(dir / "cases" / "case_00004" / "summary.json");
  r = runSweep(options(dir), runner);
  EXPECT_EQ(fake.calls, 10);
  EXPECT_EQ(r.ran, 1);
  EXPECT_EQ(lines(dir / "sweep.csv"), csv);
  // a different sweep into the same directory is refused
  SweepOptions other = options(dir);
  other.params[1] = parseSweepParam("waves.amplitude=1,2");
  EXPECT_THROW(runSweep(other, runner), UsageError);
  fs::remove_all(dir);
}

TEST(Sweep, ShardsMergeIntoTheFullTable) {
  const fs::path full = freshDir("full"), s1 = freshDir("s1"), s2 = freshDir("s2"), merged = freshDir("merged");
  FakeRunner fake;
  auto runner = [&](const fs::path& d) { return fake(d); };
  runSweep(options(full), runner);
  SweepOptions o1 = options(s1), o2 = options(s2);
  o1.shard = 1, o1.shards = 2;
  o2.shard = 2, o2.shards = 2;
  EXPECT_EQ(runSweep(o1, runner).total, 5);
  EXPECT_EQ(runSweep(o2, runner).total, 4);
  EXPECT_EQ(mergeSweeps({s1, s2}, merged), 9);
  EXPECT_EQ(lines(merged / "sweep.csv"), lines(full / "sweep.csv"));
  // shards of different sweeps do not merge
  const fs::path s3 = freshDir("s3");
  SweepOptions o3 = options(s3);
  o3.sets = {{"integrator.rtol", "1e-7"}, {"waves.period", "12"}};
  EXPECT_THROW(
      {
        try {
          runSweep(o3, [](const fs::path& d) {
            std::ofstream(d / "summary.json") << "{}";
            return CaseResult{};
          });
          mergeSweeps({s1, s3}, merged);
        } catch (const UsageError& e) {
          EXPECT_NE(std::string(e.what()).find("different sweep"), std::string::npos) << e.what();
          throw;
        }
      },
      UsageError);
  for (const auto& d : {full, s1, s2, s3, merged}) fs::remove_all(d);
}

// Issue 16: one validation pass over the whole request before anything is written.
TEST(Sweep, BadRequestsAreRefusedBeforeAnythingIsWritten) {
  const fs::path dir = freshDir("refused");
  FakeRunner fake;
  auto runner = [&](const fs::path& d) { return fake(d); };
  auto refused = [&](const SweepOptions& o, const std::string& expected) {
    try {
      runSweep(o, runner);
      ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir)) << expected;
    EXPECT_EQ(fake.calls, 0) << expected;
  };
  SweepOptions o = options(dir);
  o.params.push_back(parseSweepParam("waves.amplitude=4"));
  refused(o, "--param waves.amplitude: the same path is swept twice");
  o = options(dir);
  o.sets.push_back({"waves.amplitude", "3"});
  refused(o, "--param waves.amplitude: also fixed by --set waves.amplitude");
  o = options(dir);
  o.sets.push_back({"waves", "{period: 9}"});  // a --set of the whole section the --param is in
  refused(o, "--param waves.amplitude: also fixed by --set waves");
  o = options(dir);
  o.max_cases = 8;
  refused(o, "the grid has 9 cases, more than the limit of 8 (--max-cases N raises it)");
  o = options(dir);
  o.jobs = 1000;
  refused(o, "--jobs: expected 1 to 256, got 1000");
  // a case whose scenario is invalid: the whole sweep is refused, no case ran, nothing written
  o = options(dir);
  int checked = 0;
  o.validate_case = [&](const heavesim::InputNode& scenario, const std::string& label) {
    ++checked;
    if (scenario["waves"]["amplitude"].asDouble() == 8.0) throw UsageError(label + ": bad amplitude");
  };
  refused(o, "case_00002 dsc.apv_volume_factor=1 waves.amplitude=8: bad amplitude");
  EXPECT_EQ(checked, 3);
}

TEST(Sweep, AnExceptionInAWorkerIsReportedNotAnAbort) {
  const fs::path dir = freshDir("throwing");
  std::atomic<int> calls{0};
  auto runner = [&](const fs::path& d) -> CaseResult {
    if (++calls == 2) throw OutputError("cannot write " + (d / "summary.json").string() + ": No space left on device");
    std::ofstream(d / "summary.json") << R"({"efficiency": 0.5})";
    return CaseResult{};
  };
  EXPECT_THROW(runSweep(options(dir), runner), OutputError);  // std::terminate (SIGABRT) before
  // sweep.csv is the last good table: every row a finished case
  const auto rows = lines(dir / "sweep.csv");
  ASSERT_GE(rows.size(), 2u);
  for (size_t k = 1; k < rows.size(); ++k) EXPECT_NE(rows[k].find(",ok,"), std::string::npos) << rows[k];
  for (const auto& e : fs::recursive_directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  fs::remove_all(dir);
}

TEST(Sweep, ARerunCaseStartsFromAnEmptyDirectoryAndTheTableCountsFailures) {
  const fs::path dir = freshDir("stale");
  auto failing = [](const fs::path& d) {
    std::ofstream(d / "timeseries.csv") << "stale\n";
    return CaseResult{CaseResult::Status::Failed, {}, "diverged"};
  };
  SweepOptions o = options(dir);
  const SweepOutcome r = runSweep(o, [&](const fs::path& d) {
    const CaseResult c = failing(d);
    std::ofstream(d / "error.txt") << c.error;
    return c;
  });
  EXPECT_EQ(r.table_ok, 0);
  EXPECT_EQ(r.table_failed, 9);  // cmd_sweep exits kAllCasesFailed on this
  // the failed cases are rerun: their directories hold nothing of the previous attempt
  runSweep(o, [&](const fs::path& d) {
    EXPECT_FALSE(fs::exists(d / "timeseries.csv")) << d;
    EXPECT_FALSE(fs::exists(d / "error.txt")) << d;
    std::ofstream(d / "summary.json") << R"({"efficiency": 0.5})";
    return CaseResult{};
  });
  fs::remove_all(dir);
}

TEST(Sweep, MergeRefusesIncompleteOrDuplicatedShardsAndAShardAsOutput) {
  const fs::path s1 = freshDir("m1"), s2 = freshDir("m2"), merged = freshDir("mout");
  auto ok = [](const fs::path& d) {
    std::ofstream(d / "summary.json") << R"({"efficiency": 0.5})";
    return CaseResult{};
  };
  SweepOptions o1 = options(s1), o2 = options(s2);
  o1.shard = 1, o1.shards = 2;
  o2.shard = 2, o2.shards = 2;
  runSweep(o1, ok);
  runSweep(o2, ok);
  auto refused = [&](const std::vector<fs::path>& dirs, const fs::path& out, const std::string& expected) {
    try {
      mergeSweeps(dirs, out);
      ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused({s1}, merged, "4 of the 9 cases are in no shard's sweep.csv (cases 1, 3, 5, 7)");
  refused({s1, s1}, merged, "is given twice");
  refused({s1, s2}, s2, "is one of the shards");
  EXPECT_FALSE(fs::exists(merged));
  EXPECT_EQ(mergeSweeps({s1}, merged, /*allow_incomplete=*/true), 5);
  EXPECT_EQ(mergeSweeps({s1, s2}, merged), 9);
  for (const auto& d : {s1, s2, merged}) fs::remove_all(d);
}

TEST(Sweep, AHugeRangeIsReportedWithItsSizeNotAsNoValues) {
  try {
    parseSweepParam("waves.amplitude=0:1e300:1");
    ADD_FAILURE() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--param waves.amplitude: '0:1e300:1' gives 1e+300 values, more than 100000");
  }
}

// ---- the summary across seeds (app/sweep_summary.hpp) ----

#include "app/sweep_summary.hpp"

TEST(SweepSummary, FindsTheSeedParameter) {
  const std::vector<SweepParam> p = {parseSweepParam("dsc.apv_factor=1,1.4"), parseSweepParam("waves.seed=1:3:1")};
  ASSERT_NE(seedParam(p), nullptr);
  EXPECT_EQ(seedParam(p)->path, "waves.seed");
  EXPECT_EQ(seedParam({parseSweepParam("waves.amplitude=1,2")}), nullptr);
  EXPECT_EQ(seedParam({parseSweepParam("seedling=1,2")}), nullptr);
}

TEST(SweepSummary, MeanAndPercentilesPerCombinationOfTheOtherParameters) {
  // two APV factors x seeds 1..10; efficiency = 0.9 + 0.01 seed (+ 0.05 for APV 1.4), crown MPM = 0.1 seed,
  // hook load min = -1000 seed; seed 4 of APV 1 failed with no figures (left out of its group's figures)
  const std::vector<SweepParam> params = {parseSweepParam("dsc.apv_factor=1,1.4"), parseSweepParam("waves.seed=1:10:1")};
  const std::vector<std::string> header = {"case", "status", "dsc.apv_factor", "waves.seed", "efficiency",
                                           "crown_block_heave_mpm_m", "hook_load_min_n", "unrelated_column"};
  std::vector<std::vector<std::string>> rows;
  int index = 0;
  for (const std::string f : {"1", "1.4"})
    for (int seed = 1; seed <= 10; ++seed) {
      const double e = 0.9 + 0.01 * seed + (f == "1.4" ? 0.05 : 0.0);
      const bool failed = f == "1" && seed == 4;
      rows.push_back({std::to_string(index++), failed ? "failed" : seed == 7 ? "warning" : "ok", f, std::to_string(seed),
                      failed ? "" : std::to_string(e), failed ? "" : std::to_string(0.1 * seed),
                      failed ? "" : std::to_string(-1000.0 * seed), "x"});
    }
  const SeedSummary s = summariseSeeds(header, rows, params, "waves.seed");
  EXPECT_EQ(s.group_paths, std::vector<std::string>{"dsc.apv_factor"});
  EXPECT_EQ(s.figures, (std::vector<std::string>{"efficiency", "crown_block_heave_mpm_m", "hook_load_min_n"}));
  ASSERT_EQ(s.groups.size(), 2u);
  const SeedSummary::Group& b = s.groups[1];
  EXPECT_EQ(b.values, std::vector<std::string>{"1.4"});
  EXPECT_EQ(b.cases, 10);
  EXPECT_EQ(b.not_ok, 1);
  // values 1..10: mean 5.5, p90 at h = 8.1: 9.1, p10 at h = 0.9: 1.9
  EXPECT_NEAR(b.mean[0], 0.9 + 0.055 + 0.05, 1e-12);
  EXPECT_NEAR(b.p90[0], 0.9 + 0.091 + 0.05, 1e-12);
  EXPECT_NEAR(b.p10[0], 0.9 + 0.019 + 0.05, 1e-12);
  EXPECT_NEAR(b.mean[1], 0.55, 1e-12);
  EXPECT_NEAR(b.p90[1], 0.91, 1e-12);
  EXPECT_NEAR(b.p10[2], -9100.0, 1e-9);  // the low tail of a minimum
  // APV 1 without seed 4: values 1 2 3 5 6 7 8 9 10 (9 of them): mean 51/9, p90 at h = 7.2: 9.2
  const SeedSummary::Group& a = s.groups[0];
  EXPECT_EQ(a.cases, 10);
  EXPECT_EQ(a.not_ok, 2);
  EXPECT_NEAR(a.mean[1], 0.1 * 51.0 / 9.0, 1e-12);
  EXPECT_NEAR(a.p90[1], 0.92, 1e-12);
}

TEST(SweepSummary, WritesTheTableWithUnitsAndPrintsOneRowPerCombination) {
  const fs::path dir = freshDir("seed_summary");
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "sweep.csv");
    f << "case,status,waves.seed,efficiency,crown_block_heave_significant_m,gas_pressure_max_pa\n";
    for (int seed = 1; seed <= 5; ++seed)
      f << seed - 1 << ",ok," << seed << "," << 0.9 + 0.01 * seed << "," << 0.01 * seed << "," << 1e6 * seed << "\n";
  }
  const std::vector<SweepParam> params = {parseSweepParam("waves.seed=1:5:1")};
  const SeedSummary s = writeSeedSummary(dir, params, "waves.seed");
  const auto l = lines(dir / "sweep_summary.csv");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], "cases,cases_not_ok,mean_efficiency,p90_efficiency,p10_efficiency,mean_crown_block_heave_significant_m,"
                  "p90_crown_block_heave_significant_m,mean_gas_pressure_max_pa,p90_gas_pressure_max_pa");
  // seeds 1..5: mean 3, p90 at h = 3.6: 4.6, p10 at h = 0.4: 1.4
  std::vector<double> v;
  std::stringstream row(l[1]);
  for (std::string x; std::getline(row, x, ',');) v.push_back(std::stod(x));
  const std::vector<double> expected = {5, 0, 0.93, 0.946, 0.914, 0.03, 0.046, 3e6, 4.6e6};
  ASSERT_EQ(v.size(), expected.size()) << l[1];
  for (size_t k = 0; k < v.size(); ++k) EXPECT_NEAR(v[k], expected[k], 1e-12 * std::max(1.0, expected[k])) << k;
  std::ostringstream out;
  printSeedSummary(out, s);
  EXPECT_NE(out.str().find("93 / 91.4"), std::string::npos) << out.str();  // efficiency in %: mean / p10
  EXPECT_NE(out.str().find("3 / 4.6"), std::string::npos) << out.str();    // gas pressure in MPa: mean / p90
  fs::remove_all(dir);
}

TEST(SweepSummary, SeedSweepTableFromTheRunsSummaries) {
  // a grid of 2 APV factors x 5 seeds run in-process: sweep.csv from the cases' summary.json files,
  // then the summary over the seeds, one row per factor
  const fs::path out = freshDir("seed_sweep");
  SweepOptions o;
  o.scenario_text = "dsc:\n  apv_factor: 1.0\n";
  o.params = {parseSweepParam("dsc.apv_factor=1,1.4"), parseSweepParam("waves.seed=1:5:1")};
  o.out = out;
  o.jobs = 2;
  o.quiet = true;
  const SweepOutcome r = runSweep(o, [](const fs::path& dir) {
    const YAML::Node s = YAML::LoadFile((dir / "scenario.yaml").string());
    const double f = s["dsc"]["apv_factor"].as<double>(), seed = s["waves"]["seed"].as<double>();
    CaseResult c;
    c.summary = {{"efficiency", 0.9 - 0.1 * (f - 1.0) + 0.01 * seed}, {"crown_block_heave_mpm_m", 0.01 * seed * f},
                 {"status", "ok"}};
    std::ofstream(dir / "summary.json") << c.summary.dump();
    return c;
  });
  EXPECT_EQ(r.table_ok, 10);
  const SeedSummary s = writeSeedSummary(out, o.params, seedParam(o.params)->path);
  ASSERT_EQ(s.groups.size(), 2u);
  EXPECT_EQ(s.groups[1].values, std::vector<std::string>{"1.4"});
  EXPECT_EQ(s.groups[1].cases, 5);
  EXPECT_EQ(s.figures, (std::vector<std::string>{"efficiency", "crown_block_heave_mpm_m"}));
  EXPECT_NEAR(s.groups[1].mean[0], 0.86 + 0.03, 1e-12);          // 0.86 + 0.01 x mean seed 3
  EXPECT_NEAR(s.groups[1].p10[0], 0.86 + 0.014, 1e-12);          // seeds 1..5: p10 1.4
  EXPECT_NEAR(s.groups[0].p90[1], 0.01 * 4.6, 1e-12);            // p90 4.6
  const auto l = lines(out / "sweep_summary.csv");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0].rfind("dsc.apv_factor,cases,cases_not_ok,mean_efficiency,p90_efficiency,p10_efficiency,", 0), 0u) << l[0];
  fs::remove_all(out);
}
