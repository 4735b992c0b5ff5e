// End-to-end tests of the design-study commands: scenario, compare, sweep (kill + resume,
// shards + merge).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/tests/cli_harness.hpp"

using heavesim::testcli::run;
using heavesim::testcli::runShell;
using heavesim::testcli::tempDir;
using heavesim::testcli::readCsv;
using heavesim::testcli::columnIndex;
namespace fs = std::filesystem;

namespace {
const char* kShort = "--set simulation.duration=40 --set simulation.analysis_start=20 --set platform.ramp_duration=10";
}  // namespace

TEST(CliScenario, PrintDefaultRoundTripsAndCheckValidates) {
  const auto dir = tempDir("scenario");
  fs::create_directories(dir);
  const auto def = run("scenario --print-default");
  ASSERT_EQ(def.code, 0);
  std::ofstream(dir / "default.yaml") << def.output;
  auto r = run("scenario --check " + (dir / "default.yaml").string());
  EXPECT_EQ(r.code, 0) << r.output;
  r = run("scenario --check " + (dir / "default.yaml").string() + " --set dsc.piston_area=-1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("dsc.piston_area"), std::string::npos) << r.output;
  r = run("scenario");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("expected --print-default or --check SCENARIO.yaml"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(CliCompare, TableErrorsShrinkWithTolerance) {
  const auto dir = tempDir("compare");
  const auto r = run(std::string("compare ") + kShort +
                     " --integrators cvode-bdf,ida,rk4 --tolerances 1e-4,1e-8 --rk4-step 0.02 --no-plots --out " +
                     dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = readCsv(dir / "compare.csv");
  ASSERT_EQ(rows.size(), 6u);  // header + 2 BDF + 2 IDA + 1 RK4
  const int err = columnIndex(rows[0], "crown_heave_error_m"), name = columnIndex(rows[0], "integrator");
  ASSERT_GE(err, 0);
  ASSERT_GE(name, 0);
  for (size_t k : {1u, 3u}) {  // BDF, then IDA (the rig's DAE form): errors shrink with the tolerance
    const double loose = std::stod(rows[k][err]), tight = std::stod(rows[k + 1][err]);
    EXPECT_LT(tight, 0.1 * loose) << rows[k][name] << ": tighter tolerance, smaller error against the reference";
  }
  EXPECT_EQ(rows[3][name], "ida");
  EXPECT_LT(std::stod(rows[4][err]), 1e-5);  // IDA at 1e-8
  EXPECT_LT(std::stod(rows[5][err]), 1e-5);  // RK4 at 0.02 s on a 10 s wave is accurate
  EXPECT_EQ(run("compare --integrators euler").code, 2);
  fs::remove_all(dir);
}

TEST(CliCompare, ElasticStringWithKluAgreesWithDenseAndReportsLinearSolves) {
  const auto dir = tempDir("compare_elastic");
  const auto r = run(std::string("compare ") + kShort +
                     " --set drill_string.model=elastic --set drill_string.elastic.segments=20"
                     " --set drill_string.elastic.rayleigh_beta=0.01 --integrators cvode-bdf,cvode-bdf-klu,rk4"
                     " --tolerances 1e-8 --rk4-step 0.01 --rk4-stable-fractions 0.5 --reference-rtol 1e-11"
                     " --no-plots --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("elastic drill string, 20 segments, 62 states, RK4 stable step"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("reference: cvode-bdf-klu"), std::string::npos) << r.output;
  const auto rows = readCsv(dir / "compare.csv");
  ASSERT_EQ(rows.size(), 5u);  // header + dense + KLU + 2 RK4
  const int name = columnIndex(rows[0], "integrator"), err = columnIndex(rows[0], "crown_heave_relative_error"),
            solves = columnIndex(rows[0], "linear_solves"), jrhs = columnIndex(rows[0], "jacobian_rhs_evaluations");
  ASSERT_GE(err, 0);
  ASSERT_GE(solves, 0);
  ASSERT_GE(jrhs, 0);
  EXPECT_EQ(rows[1][name], "cvode-bdf");
  EXPECT_EQ(rows[2][name], "cvode-bdf-klu");
  for (int k = 1; k <= 4; ++k) EXPECT_LT(std::stod(rows[k][err]), 1e-4) << rows[k][name];
  EXPECT_GT(std::stol(rows[2][solves]), 0);
  // dense and KLU both take the colored difference quotient on the system's pattern (solver/integrator:
  // Auto): the same RHS evaluations per Jacobian, far fewer than one per state (62)
  const int jev = columnIndex(rows[0], "jacobian_evaluations");
  ASSERT_GE(jev, 0);
  const double per_dense = std::stod(rows[1][jrhs]) / std::stod(rows[1][jev]);
  const double per_klu = std::stod(rows[2][jrhs]) / std::stod(rows[2][jev]);
  EXPECT_DOUBLE_EQ(per_dense, per_klu);
  EXPECT_LT(per_klu, 0.5 * 62);
  EXPECT_EQ(run("compare --reference rk4").code, 2);
  fs::remove_all(dir);
}

TEST(CliSweep, KilledSweepResumesAndShardsMerge) {
  const auto dir = tempDir("sweep");
  const std::string args = std::string("sweep ") + kShort +
                           " --param waves.amplitude=1,2,4,8 --param dsc.apv_factor=1.0,1.2 --jobs 1 --no-plots";
  // start it in the background and kill it once two cases have finished
  const std::string cmd = std::string(HEAVESIM_EXE) + " " + args + " --out " + dir.string() +
                          " > /dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  int pid = 0;
  ASSERT_EQ(fscanf(p, "%d", &pid), 1);
  pclose(p);
  auto finished = [&]() {
    int n = 0;
    if (fs::exists(dir / "cases"))
      for (const auto& e : fs::directory_iterator(dir / "cases")) n += fs::exists(e.path() / "summary.json");
    return n;
  };
  for (int k = 0; k < 600 && finished() < 2; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(finished(), 2);
  kill(pid, SIGTERM);
  for (int k = 0; k < 200 && kill(pid, 0) == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const int done_before = finished();
  ASSERT_LT(done_before, 8) << "the sweep should have been interrupted";
  // every row of the interrupted sweep.csv is a finished case; no truncated summary
  auto rows = readCsv(dir / "sweep.csv");
  EXPECT_EQ(static_cast<int>(rows.size()) - 1, done_before);
  std::map<std::string, fs::file_time_type> stamps;
  for (const auto& e : fs::directory_iterator(dir / "cases"))
    if (fs::exists(e.path() / "summary.json")) {
      std::ifstream in(e.path() / "summary.json");
      EXPECT_FALSE(nlohmann::json::parse(in, nullptr, false).is_discarded()) << e.path();
      stamps[e.path().filename().string()] = fs::last_write_time(e.path() / "summary.json");
    }
  // rerun the same command: finishes the rest, leaves the finished ones alone
  const auto r = run(args + " --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  rows = readCsv(dir / "sweep.csv");
  ASSERT_EQ(rows.size(), 9u);
  for (const auto& [name, t] : stamps) EXPECT_EQ(fs::last_write_time(dir / "cases" / name / "summary.json"), t) << name;
  // physics: the passive compensator is linear, so the efficiency does not depend on the amplitude
  const int eff = columnIndex(rows[0], "efficiency"), fac = columnIndex(rows[0], "dsc.apv_factor");
  ASSERT_GE(eff, 0);
  for (size_t k = 2; k < rows.size(); ++k)
    if (rows[k][fac] == rows[1][fac]) {
      EXPECT_NEAR(std::stod(rows[k][eff]), std::stod(rows[1][eff]), 2e-3) << k;
    }
  // shards of the same sweep merge into the same table
  const auto s1 = tempDir("shard1"), s2 = tempDir("shard2"), merged = tempDir("merged");
  ASSERT_EQ(run(args + " --shard 1/2 --out " + s1.string()).code, 0);
  ASSERT_EQ(run(args + " --shard 2/2 --out " + s2.string()).code, 0);
  const auto m = run("sweep merge " + s1.string() + " " + s2.string() + " --out " + merged.string());
  ASSERT_EQ(m.code, 0) << m.output;
  const auto mrows = readCsv(merged / "sweep.csv");
  ASSERT_EQ(mrows.size(), rows.size());
  // every column but the run-specific ones (wall time, the case's own scenario path)
  const int wall = columnIndex(rows[0], "wall_time_s"), scen = columnIndex(rows[0], "scenario");
  EXPECT_EQ(mrows[0], rows[0]);
  for (size_t k = 1; k < rows.size(); ++k)
    for (size_t c = 0; c < rows[k].size(); ++c)
      if (static_cast<int>(c) != wall && static_cast<int>(c) != scen) {
        EXPECT_EQ(mrows[k][c], rows[k][c]) << "row " << k << " column " << rows[0][c];
      }
  for (const auto& d : {dir, s1, s2, merged}) fs::remove_all(d);
}

TEST(CliSweep, BadParametersAreUsageErrors) {
  auto r = run("sweep --param waves.amplitude=1:0:1 --out /tmp/never_created_heavesim");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--param waves.amplitude: expected START <= STOP and STEP > 0"), std::string::npos) << r.output;
  r = run("sweep --out /tmp/never_created_heavesim");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("at least one --param"), std::string::npos);
  r = run("sweep --param a=1 --shard 3/2 --out /tmp/never_created_heavesim");
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists("/tmp/never_created_heavesim"));
}

// sweep sets --set and --param values as run sets --set values (one mechanism,
// InputNode::withSettings): the same refusals with the same message, and the same scenario.
TEST(CliSweep, SetAndParamValuesAreSetAsRunSetsThem) {
  const auto dir = tempDir("sweep_set");
  const std::string dup = " --set 'waves={amplitude: 2, amplitude: 8}'";
  const auto ran = run("run" + dup + " --out " + (dir / "run").string());
  const auto swept = run("sweep" + dup + " --param dsc.apv_factor=1,1.2 --out " + (dir / "sweep").string());
  EXPECT_EQ(ran.code, 2) << ran.output;
  EXPECT_EQ(swept.code, 2) << swept.output;  // yaml-cpp kept the first amplitude: the sweep ran
  EXPECT_NE(ran.output.find("waves.amplitude: duplicate key"), std::string::npos) << ran.output;
  EXPECT_EQ(swept.output, ran.output);
  EXPECT_FALSE(fs::exists(dir / "sweep"));
  // an override under an aliased map: the alias's other user keeps the anchored value in both
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "drill_string:\n  drill_pipe: &pipe {length: 1200, linear_mass: 35, steel_area: 0.003403}\n"
                                   "  heavy_weight_pipe: *pipe\n";
  const std::string tiny = " --set simulation.duration=2 --set simulation.analysis_start=1 --set platform.ramp_duration=0.5 --no-plots ";
  const std::string base = (dir / "s.yaml").string() + tiny;
  ASSERT_EQ(run("run " + base + "--set drill_string.drill_pipe.length=1300 --out " + (dir / "run").string()).code, 0);
  const auto r = run("sweep " + base + "--param drill_string.drill_pipe.length=1300 --quiet --out " + (dir / "sweep").string());
  ASSERT_EQ(r.code, 0) << r.output;
  // the effective scenario each run writes (after its first line, which names its source)
  auto effective = [](const fs::path& p) {
    const std::string text = heavesim::testcli::readText(p);
    return text.substr(std::min(text.find('\n'), text.size()));
  };
  const std::string expected = effective(dir / "run" / "scenario.yaml");
  EXPECT_NE(expected.find("heavy_weight_pipe: {length: 1200,"), std::string::npos) << expected;
  EXPECT_EQ(effective(dir / "sweep" / "cases" / "case_00000" / "scenario.yaml"), expected);
  fs::remove_all(dir);
}

// A scenario's relative file paths are relative to its file, in a sweep as in run: each case's
// scenario.yaml (in its case directory) names them absolute, and the cases run; so does the
// effective scenario a run writes, quoted (a directory named with ' #' reads back).
TEST(CliSweep, RelativeFilePathsAreRelativeToTheScenarioFile) {
  const auto dir = tempDir("sweep_paths") / "study #1";
  fs::create_directories(dir / "study");
  {
    std::ofstream eta(dir / "study" / "eta.csv");
    eta << "t_s,elevation_m\n";
    for (int i = 0; i <= 40; ++i) eta << 0.1 * i << "," << std::sin(0.2 * std::numbers::pi * 0.1 * i) << "\n";
  }
  std::ofstream(dir / "study" / "s.yaml") << "waves: {type: elevation_file, elevation_file: eta.csv}\n"
                                             "simulation: {duration: 3, analysis_start: 1}\nplatform: {ramp_duration: 0.5}\n";
  auto quoted = [](const fs::path& p) { return "'" + p.string() + "'"; };
  const std::string scenario = quoted(dir / "study" / "s.yaml");
  ASSERT_EQ(run("run " + scenario + " --no-plots --quiet --out " + quoted(dir / "run")).code, 0);
  const auto r = run("sweep " + scenario + " --param dsc.apv_factor=1,1.2 --quiet --out " + quoted(dir / "sweep"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string absolute = fs::absolute(dir / "study" / "eta.csv").lexically_normal().string();
  for (const char* c : {"case_00000", "case_00001"}) {
    const fs::path case_dir = dir / "sweep" / "cases" / c;
    EXPECT_TRUE(fs::exists(case_dir / "summary.json")) << c;
    EXPECT_NE(heavesim::testcli::readText(case_dir / "scenario.yaml").find("elevation_file: '" + absolute + "'"), std::string::npos) << c;
  }
  // the effective scenario run writes names the file absolute too, and runs again from elsewhere
  EXPECT_NE(heavesim::testcli::readText(dir / "run" / "scenario.yaml").find("elevation_file: '" + absolute + "'"), std::string::npos);
  fs::copy_file(dir / "run" / "scenario.yaml", dir / "again.yaml");
  const auto again = run("run " + quoted(dir / "again.yaml") + " --no-plots --quiet --out " + quoted(dir / "again"));
  EXPECT_EQ(again.code, 0) << again.output;
  // the base is taken with the --set values, as run takes it: a value they replace is not checked
  std::ofstream(dir / "bad.yaml") << "waves: {amplitude: -1}\nsimulation: {duration: 3, analysis_start: 1}\nplatform: {ramp_duration: 0.5}\n";
  const std::string mended = quoted(dir / "bad.yaml") + " --set waves.amplitude=2 --no-plots --quiet --out ";
  EXPECT_EQ(run("run " + mended + quoted(dir / "bad_run")).code, 0);
  const auto swept = run("sweep " + mended + quoted(dir / "bad_sweep") + " --param dsc.apv_factor=1");
  EXPECT_EQ(swept.code, 0) << swept.output;
  fs::remove_all(dir.parent_path());
}

TEST(CliRun, PlotsAndVtkAnimation) {
  const auto dir = tempDir("vtk");
  const auto r = run(std::string("run ") + kShort + " --vtk --vtk-step 1 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"heave.png", "heave.svg", "stroke.png", "gas_pressure.png", "forces.svg"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream pvd(dir / "vtk" / "animation.pvd");
  std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("timestep=\"40\" group=\"\" part=\"0\" file=\"frame_00040.vtp\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "vtk" / "frame_00000.vtp"));
  // --no-plots skips them
  const auto d2 = tempDir("noplots");
  ASSERT_EQ(run(std::string("run ") + kShort + " --no-plots --out " + d2.string()).code, 0);
  EXPECT_FALSE(fs::exists(d2 / "heave.png"));
  EXPECT_EQ(run(std::string("run ") + kShort + " --vtk --vtk-step 0 --out " + d2.string()).code, 2);
  fs::remove_all(dir);
  fs::remove_all(d2);
}

// Issue 16: bad --param values are refused before anything is written, with exit 2.
TEST(CliSweep, ABadCaseValueLeavesNothingBehind) {
  const auto dir = tempDir("badvalue");
  const auto r = run(std::string("sweep ") + kShort + " --param waves.amplitude=2,-1 --out " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("waves.amplitude"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "cases/, sweep.csv, sweep.json left behind";
  const auto twice = run("sweep --param dsc.apv_factor=1,1.2 --param dsc.apv_factor=1.4 --out " + dir.string());
  EXPECT_EQ(twice.code, 2) << twice.output;
  EXPECT_NE(twice.output.find("swept twice"), std::string::npos) << twice.output;
  const auto jobs = run("sweep --param dsc.apv_factor=1,1.2 --jobs 1000 --out " + dir.string());
  EXPECT_EQ(jobs.code, 2) << jobs.output;
  const auto grid = run("sweep --param waves.amplitude=1:1000:0.01 --param dsc.apv_factor=1:2:0.1 --out " + dir.string());
  EXPECT_EQ(grid.code, 2) << grid.output;
  EXPECT_NE(grid.output.find("more than the limit of 10000 (--max-cases N raises it)"), std::string::npos) << grid.output;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(CliSweep, ASweepWhoseCasesAllFailedExitsSix) {
  const auto dir = tempDir("allfailed");
  // a step limit far too small for 40 s: every case fails in the solver
  const auto r = run(std::string("sweep ") + kShort + " --set integrator.max_steps=10 --param dsc.apv_factor=1,1.2 --jobs 2 --out " +
                     dir.string());
  EXPECT_EQ(r.code, 6) << r.output;
  EXPECT_NE(r.output.find("all 2 cases failed"), std::string::npos) << r.output;
  // and the cases rendered no plots (child runs get --no-plots unless --case-plots)
  EXPECT_FALSE(fs::exists(dir / "cases" / "case_00000" / "heave.png"));
  fs::remove_all(dir);
}

// Output I/O failures: exit 5 naming the file, no summary.json claiming success (HEAVESIM_FAIL_WRITE
// makes the named file's write fail as on a full disk; a tmpfs of 200 kB is a real full disk).
TEST(CliIo, WriteFailuresExitFiveNamingTheFile) {
  const auto dir = tempDir("iofail");
  auto r = runShell(std::string("env HEAVESIM_FAIL_WRITE=timeseries.csv ") + HEAVESIM_EXE + " run " + kShort +
               " --no-plots --out " + dir.string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (dir / "timeseries.csv").string() + ": No space left on device"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  // a previous run's summary does not survive a failed rerun
  ASSERT_EQ(run(std::string("run ") + kShort + " --no-plots --out " + dir.string()).code, 0);
  ASSERT_TRUE(fs::exists(dir / "summary.json"));
  r = runShell(std::string("env HEAVESIM_FAIL_WRITE=summary.json ") + HEAVESIM_EXE + " run " + kShort +
          " --no-plots --out " + dir.string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  // a rerun with the time series off leaves no stale timeseries.csv
  ASSERT_EQ(run(std::string("run ") + kShort + " --no-plots --out " + dir.string()).code, 0);
  ASSERT_EQ(run(std::string("run ") + kShort + " --set outputs.timeseries=false --no-plots --out " + dir.string()).code, 0);
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv"));
  // sweep: a failing sweep.csv write ends in exit 5, not SIGABRT, and leaves no .tmp
  const auto sw = tempDir("iofail_sweep");
  r = runShell(std::string("env HEAVESIM_FAIL_WRITE=sweep.csv ") + HEAVESIM_EXE + " sweep " + kShort +
          " --param dsc.apv_factor=1,1.2 --jobs 2 --no-plots --out " + sw.string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (sw / "sweep.csv").string()), std::string::npos) << r.output;
  for (const auto& e : fs::recursive_directory_iterator(sw)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  // hydro fit: fit.json not written
  const auto hy = tempDir("iofail_hydro");
  r = runShell(std::string("env HEAVESIM_FAIL_WRITE=fit.json ") + HEAVESIM_EXE + " hydro fit " + HEAVESIM_SOURCE_ROOT +
          "/hydro/data/volturnus_s/IEA-15-240-RWT-UMaineSemi.1 --out " + hy.string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (hy / "fit.json").string()), std::string::npos) << r.output;
  for (const auto& d : {dir, sw, hy}) fs::remove_all(d);
}

TEST(CliIo, AFullFilesystemIsReportedForRunSweepAndHydro) {
  const auto mnt = tempDir("tmpfs");
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=200k heavesim_full " + mnt.string() + " 2>/dev/null").c_str()) != 0) {
    fs::remove_all(mnt);
    GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  }
  auto r = run(std::string("run ") + kShort + " --set simulation.output_step=0.01 --no-plots --out " + (mnt / "run").string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (mnt / "run" / "timeseries.csv").string() + ": No space left on device"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(mnt / "run" / "summary.json"));
  r = run(std::string("sweep ") + kShort + " --set simulation.output_step=0.01 --param dsc.apv_factor=1,1.2 --jobs 2 --out " +
          (mnt / "sweep").string());
  EXPECT_NE(r.code, 134) << r.output;  // SIGABRT before
  EXPECT_TRUE(r.code == 5 || r.code == 6) << r.code << r.output;
  std::system(("dd if=/dev/zero of=" + (mnt / "fill").string() + " bs=4k 2>/dev/null").c_str());  // no room left
  r = run(std::string("hydro fit ") + HEAVESIM_SOURCE_ROOT + "/hydro/data/volturnus_s/IEA-15-240-RWT-UMaineSemi.1 --out " +
          (mnt / "hydro").string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_FALSE(fs::exists(mnt / "hydro" / "fit.json"));
  EXPECT_EQ(std::system(("umount " + mnt.string()).c_str()), 0);
  fs::remove_all(mnt);
}

// A read-only filesystem as the output directory itself (it exists, nothing can be written in it):
// exit 5 naming the file, for run, sweep and hydro.
TEST(CliIo, AReadOnlyFilesystemIsReportedForRunSweepAndHydro) {
  const auto mnt = tempDir("rofs");
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o ro,size=64k heavesim_ro " + mnt.string() + " 2>/dev/null").c_str()) != 0) {
    fs::remove_all(mnt);
    GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  }
  auto r = run(std::string("run ") + kShort + " --no-plots --out " + mnt.string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find(mnt.string() + "/"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Read-only file system"), std::string::npos) << r.output;
  r = run(std::string("sweep ") + kShort + " --param dsc.apv_factor=1,1.2 --jobs 2 --out " + mnt.string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("cannot write " + mnt.string() + "/"), std::string::npos) << r.output;
  r = run(std::string("hydro fit ") + HEAVESIM_SOURCE_ROOT + "/hydro/data/volturnus_s/IEA-15-240-RWT-UMaineSemi.1 --out " +
          mnt.string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (mnt / "fit.json").string()), std::string::npos) << r.output;
  r = run(std::string("run ") + kShort + " --no-plots --out " + (mnt / "sub").string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("cannot create directory"), std::string::npos) << r.output;
  EXPECT_EQ(std::system(("umount " + mnt.string()).c_str()), 0);
  fs::remove_all(mnt);
}

namespace {
/// sweep.csv rows without the run-specific columns (wall time, the case's scenario path), keyed by case.
std::map<std::string, std::vector<std::string>> comparableRows(const fs::path& csv) {
  const auto rows = readCsv(csv);
  std::map<std::string, std::vector<std::string>> out;
  if (rows.empty()) return out;
  const int wall = columnIndex(rows[0], "wall_time_s"), scen = columnIndex(rows[0], "scenario");
  for (size_t k = 1; k < rows.size(); ++k) {
    std::vector<std::string> r;
    for (size_t c = 0; c < rows[k].size(); ++c)
      if (static_cast<int>(c) != wall && static_cast<int>(c) != scen) r.push_back(rows[k][c]);
    EXPECT_FALSE(out.count(rows[k][0])) << "case " << rows[k][0] << " twice in " << csv;
    out[rows[k][0]] = r;
  }
  return out;
}
const char* kTiny = "--set simulation.duration=20 --set simulation.analysis_start=10 --set platform.ramp_duration=5";
}  // namespace

// Kill soak: SIGKILL at random moments 20 times, resume each time; the final table has each case
// once, every row equal to a clean run's.
TEST(CliSweep, KillSoakResumesToTheCleanTable) {
  const auto clean = tempDir("soak_clean"), dir = tempDir("soak");
  const std::string args = std::string("sweep ") + kTiny + " --param dsc.apv_factor=1.0,1.2,1.4 --param waves.amplitude=1,2 " +
                           "--jobs 2 --no-plots --quiet --out ";
  ASSERT_EQ(run(args + clean.string()).code, 0);
  const auto expected = comparableRows(clean / "sweep.csv");
  ASSERT_EQ(expected.size(), 6u);
  std::srand(16);
  for (int kill_no = 0; kill_no < 20; ++kill_no) {
    const std::string cmd = std::string(HEAVESIM_EXE) + " " + args + dir.string() + " > /dev/null 2>&1 & echo $!";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    int pid = 0;
    ASSERT_EQ(fscanf(p, "%d", &pid), 1);
    pclose(p);
    std::this_thread::sleep_for(std::chrono::milliseconds(std::rand() % 400));
    kill(pid, SIGKILL);
    for (int k = 0; k < 100 && kill(pid, 0) == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    // whatever the moment, sweep.csv (if any) parses and every row is a clean run's row
    if (fs::exists(dir / "sweep.csv"))
      for (const auto& [c, row] : comparableRows(dir / "sweep.csv")) EXPECT_EQ(row, expected.at(c)) << "kill " << kill_no;
  }
  ASSERT_EQ(run(args + dir.string()).code, 0);
  EXPECT_EQ(comparableRows(dir / "sweep.csv"), expected);
  for (const auto& e : fs::recursive_directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  fs::remove_all(clean);
  fs::remove_all(dir);
}

// Shards through an existing engine: GNU parallel runs the two shards, merge joins them.
TEST(CliSweep, ShardsThroughGnuParallelMergeToTheSingleMachineTable) {
  if (std::system("command -v parallel > /dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel not installed (scripts/install-deps.sh)";
  const auto single = tempDir("par_single"), shards = tempDir("par_shards"), merged = tempDir("par_merged");
  const std::string sweep = std::string("sweep ") + kTiny + " --param dsc.apv_factor=1.0,1.2,1.4 --param waves.amplitude=1,2 " +
                            "--jobs 1 --no-plots --quiet";
  ASSERT_EQ(run(sweep + " --out " + single.string()).code, 0);
  fs::create_directories(shards);
  const auto r = runShell("parallel --will-cite --halt now,fail=1 -j 2 '" + std::string(HEAVESIM_EXE) + " " + sweep + " --out " +
                          shards.string() + "/shard_{} --shard {}/2' ::: 1 2");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto m = run("sweep merge " + (shards / "shard_1").string() + " " + (shards / "shard_2").string() + " --out " +
                     merged.string());
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_EQ(comparableRows(merged / "sweep.csv"), comparableRows(single / "sweep.csv"));
  EXPECT_EQ(comparableRows(merged / "sweep.csv").size(), 6u);
  // one shard alone is incomplete: refused unless --allow-incomplete
  const auto one = run("sweep merge " + (shards / "shard_1").string() + " --out " + (merged / "one").string());
  EXPECT_EQ(one.code, 2) << one.output;
  EXPECT_NE(one.output.find("3 of the 6 cases are in no shard's sweep.csv"), std::string::npos) << one.output;
  EXPECT_EQ(run("sweep merge " + (shards / "shard_1").string() + " --allow-incomplete --out " + (merged / "one").string()).code, 0);
  for (const auto& d : {single, shards, merged}) fs::remove_all(d);
}

namespace {
/// A chain of `n` revolute pendulum links, as a model file.
std::string chainModel(int n) {
  std::string m = "gravity: [0, 0, -9.81]\nbodies:\n";
  for (int k = 0; k < n; ++k)
    m += "  - {name: b" + std::to_string(k) + ", parent: " + (k ? "b" + std::to_string(k - 1) : std::string("world")) +
         ", joint: {type: revolute, axis: [0, 1, 0], position: [0, 0, -1]}, mass: 1, com: [0, 0, -0.5], "
         "inertia: [0.1, 0.1, 0.01, 0, 0, 0]}\n";
  return m;
}
}  // namespace

TEST(CliDynamics, LargeMassMatricesArePrintedOnlyOnRequest) {
  const auto dir = tempDir("dyn");
  fs::create_directories(dir);
  std::ofstream(dir / "chain.yaml") << chainModel(100);
  auto r = runShell(std::string(HEAVESIM_EXE) + " dynamics " + (dir / "chain.yaml").string() + " 2>/dev/null");
  ASSERT_EQ(r.code, 0) << r.output.substr(0, 500);
  auto j = nlohmann::json::parse(r.output);
  EXPECT_TRUE(j["mass_matrix"].is_string()) << j["mass_matrix"].dump().substr(0, 200);
  EXPECT_EQ(j["qdd"].size(), 100u);
  r = runShell(std::string(HEAVESIM_EXE) + " dynamics " + (dir / "chain.yaml").string() + " --mass-matrix 2>/dev/null");
  ASSERT_EQ(r.code, 0);
  j = nlohmann::json::parse(r.output);
  ASSERT_TRUE(j["mass_matrix"].is_array());
  EXPECT_EQ(j["mass_matrix"].size(), 100u);
  fs::remove_all(dir);
}
