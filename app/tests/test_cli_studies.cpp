// End-to-end tests of the design-study commands: scenario, compare, sweep (kill + resume,
// shards + merge).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/tests/cli_harness.hpp"

using heavesim::testcli::run;
using heavesim::testcli::tempDir;
namespace fs = std::filesystem;

namespace {
std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    rows.push_back(f);
  }
  return rows;
}
int column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return static_cast<int>(k);
  return -1;
}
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
  const int err = column(rows[0], "crown_heave_error_m"), name = column(rows[0], "integrator");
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
  const int name = column(rows[0], "integrator"), err = column(rows[0], "crown_heave_relative_error"),
            solves = column(rows[0], "linear_solves"), jrhs = column(rows[0], "jacobian_rhs_evaluations");
  ASSERT_GE(err, 0);
  ASSERT_GE(solves, 0);
  ASSERT_GE(jrhs, 0);
  EXPECT_EQ(rows[1][name], "cvode-bdf");
  EXPECT_EQ(rows[2][name], "cvode-bdf-klu");
  for (int k = 1; k <= 4; ++k) EXPECT_LT(std::stod(rows[k][err]), 1e-4) << rows[k][name];
  EXPECT_GT(std::stol(rows[2][solves]), 0);
  // colored differences: far fewer RHS per Jacobian than the dense difference quotient (one per state)
  EXPECT_LT(std::stod(rows[2][jrhs]), 0.5 * std::stod(rows[1][jrhs]));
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
  const int eff = column(rows[0], "efficiency"), fac = column(rows[0], "dsc.apv_factor");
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
  const int wall = column(rows[0], "wall_time_s"), scen = column(rows[0], "scenario");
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
