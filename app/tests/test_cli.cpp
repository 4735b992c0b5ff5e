// End-to-end tests of the heavesim command line: exit codes, messages, outputs.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

namespace {

struct Result {
  int code;
  std::string output;  // stdout and stderr
};

Result run(const std::string& args) {
  const std::string cmd = std::string(HEAVESIM_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::filesystem::path tempDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("heavesim_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace

TEST(Cli, HelpVersionAndUnknownCommand) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_NE(run("--help").output.find("dynamics"), std::string::npos);
  const Result v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.output.rfind("heavesim ", 0), 0u);
  const Result u = run("frobnicate");
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.output.find("unknown command 'frobnicate'"), std::string::npos);
}

TEST(Cli, DynamicsPrintsAbaCrbaRneaAsJson) {
  const Result r = run("dynamics examples/models/double_pendulum.yaml --q 0.3,-0.7 --v 0.1,0.2 --tau 1,0.5");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["nv"], 2);
  // inverse dynamics of the ABA accelerations returns the applied forces
  EXPECT_NEAR(j["inverse_dynamics"]["tau"][0].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["inverse_dynamics"]["tau"][1].get<double>(), 0.5, 1e-12);
  // M qdd + C = tau
  const double Mq0 = j["mass_matrix"][0][0].get<double>() * j["qdd"][0].get<double>() +
                     j["mass_matrix"][0][1].get<double>() * j["qdd"][1].get<double>();
  EXPECT_NEAR(Mq0 + j["bias_forces"][0].get<double>(), 1.0, 1e-12);
}

TEST(Cli, DynamicsErrors) {
  Result r = run("dynamics examples/models/double_pendulum.yaml --q 1,2,3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--q: expected 2 values (nq), got 3"), std::string::npos) << r.output;
  r = run("dynamics examples/models/double_pendulum.yaml --v 1,x");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--v: expected a list of numbers, got 'x'"), std::string::npos) << r.output;
  r = run("dynamics /nonexistent.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/nonexistent.yaml: cannot open file"), std::string::npos) << r.output;
  r = run("dynamics");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("missing MODEL.yaml"), std::string::npos) << r.output;
  r = run("dynamics examples/models/double_pendulum.yaml --bogus");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unrecognised option '--bogus'"), std::string::npos) << r.output;
}

TEST(Cli, RunDemoWritesTimeSeriesAndSummary) {
  const auto dir = tempDir("run");
  const Result r = run("run --duration 2 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream csv(dir / "timeseries.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "t_s,q_link1_rad,q_link2_rad,q_link3_rad,kinetic_energy_J,potential_energy_J,total_energy_J");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 201);
  std::ifstream js(dir / "summary.json");
  const auto s = nlohmann::json::parse(js);
  EXPECT_EQ(s["integrator"], "cvode-bdf");
  EXPECT_GT(s["steps"].get<long>(), 0);
  // a conservative system: energy drift tiny relative to the energy
  EXPECT_LT(s["max_energy_drift_J"].get<double>(), 1e-5 * std::abs(s["initial_energy_J"].get<double>()));
  EXPECT_FALSE(std::filesystem::exists(dir / "timeseries.csv.tmp"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, RunRejectsBadOptionsBeforeWritingAnything) {
  const auto dir = tempDir("bad");
  Result r = run("run --integrator euler --out " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown integrator 'euler'"), std::string::npos) << r.output;
  r = run("run --rtol -1 --out " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--rtol/--atol: expected positive tolerances"), std::string::npos) << r.output;
  r = run("run");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--out DIR is required"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(Cli, RunReportsSolverFailureWithExitCode3AndKeepsResults) {
  // RK4 with a step far beyond the stability limit of a stiff joint spring blows up
  const auto dir = tempDir("fail");
  std::filesystem::create_directories(dir);
  {
    std::ofstream m(dir / "stiff.yaml");
    m << "gravity: [0, 0, 0]\nbodies:\n  - {name: s, parent: world, joint: {type: prismatic, axis: [1, 0, 0], "
         "stiffness: 1.0e8}, mass: 1.0}\n";
  }
  const Result r = run("run " + (dir / "stiff.yaml").string() + " --q0 0.01 --integrator rk4 --dt 0.01 --duration 50 --out " +
                       (dir / "out").string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  std::ifstream js(dir / "out" / "summary.json");
  const auto s = nlohmann::json::parse(js);
  EXPECT_TRUE(s.contains("error"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "timeseries.csv"));
  std::filesystem::remove_all(dir);
}
