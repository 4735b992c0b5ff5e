// platform.rao_file in scenarios: loaded relative to the scenario file, checked against the sea,
// every bad input reported at the scenario key (file:line:column) and the table's own line.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <unistd.h>

#include "hydro/io/rao_file.hpp"
#include "hydro/io/rao_table.hpp"
#include "models/scenario.hpp"

using namespace heavesim;

namespace {

std::filesystem::path dir() {
  const auto d = std::filesystem::temp_directory_path() / ("heavesim_rao_scenario_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const auto p = dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string heaveTable() {
  RaoTable t;
  t.period = {5.0, 10.0, 20.0};
  t.amplitude.assign(3, Vec6::Zero());
  t.phase.assign(3, Vec6::Zero());
  for (auto& a : t.amplitude) a(2) = 0.1491;
  return raoTableCsv(t);
}

/// The error of loading scenario `yaml` written beside the table files.
std::string errorOf(const std::string& yaml) {
  const std::string path = write("s.yaml", yaml);
  try {
    loadScenarioFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ScenarioRaoFile, LoadsRelativeToTheScenarioAndRoundTrips) {
  write("heave.csv", heaveTable());
  const Scenario s = loadScenarioFile(write("s.yaml", "platform: {rao_file: heave.csv}\n"));
  ASSERT_TRUE(s.rig.platform.rao_table);
  EXPECT_EQ(s.rig.platform.rao_file, (dir() / "heave.csv").string());
  EXPECT_NEAR(std::abs(s.rig.platform.rao_table->at(2 * 3.14159265358979 / 10.0, 0.0)(2)), 0.1491, 1e-12);
  // the effective scenario names the absolute path and reads back anywhere
  const std::string yaml = scenarioYaml(s);
  EXPECT_NE(yaml.find("rao_file: '" + (dir() / "heave.csv").string() + "'"), std::string::npos);
  EXPECT_EQ(scenarioYaml(loadScenarioString(yaml, "effective.yaml")), yaml);
  EXPECT_NE(scenarioYaml(Scenario{}).find("rao_file: none"), std::string::npos);
}

TEST(ScenarioRaoFile, MissingFile) {
  const std::string e = errorOf("platform:\n  rao_file: nothere.csv\n");
  EXPECT_NE(e.find("s.yaml:2:13: platform.rao_file: expected an existing file"), std::string::npos) << e;
}

TEST(ScenarioRaoFile, MalformedRowNamesTheTablesLine) {
  std::string t = heaveTable();
  t.insert(t.find('\n', t.find('\n') + 1) + 1, "10,0.6,abc\n");
  write("bad_row.csv", t);
  const std::string e = errorOf("platform:\n  rao_file: bad_row.csv\n");
  EXPECT_NE(e.find("s.yaml:2:13: platform.rao_file: expected a readable RAO table"), std::string::npos) << e;
  EXPECT_NE(e.find("bad_row.csv:3: columns: malformed row: expected 14 cells, found 3"), std::string::npos) << e;
}

TEST(ScenarioRaoFile, PeriodsNotCoveringTheSea) {
  write("heave.csv", heaveTable());
  const std::string e = errorOf("platform: {rao_file: heave.csv}\nwaves:\n  period: 25\n");
  EXPECT_NE(e.find("s.yaml:3:11: waves.period: expected a sea inside the RAO table"), std::string::npos) << e;
  EXPECT_NE(e.find("period 25 s outside the table's 5 .. 20 s"), std::string::npos) << e;
}

TEST(ScenarioRaoFile, HeadingOutsideTheTable) {
  write("heave.csv", heaveTable());
  const std::string e = errorOf("platform: {rao_file: heave.csv}\nwaves:\n  heading: 0.5\n");
  EXPECT_NE(e.find("s.yaml:3:12: waves.heading: expected a sea inside the RAO table"), std::string::npos) << e;
  EXPECT_NE(e.find("heading 0.5 rad outside the table's single heading 0 rad"), std::string::npos) << e;
}

TEST(ScenarioRaoFile, MissingDofColumns) {
  std::string t = heaveTable();
  t.replace(t.find("roll_phase_rad"), 14, "roll_phase_deg");
  write("no_dof.csv", t);
  const std::string e = errorOf("platform:\n  rao_file: no_dof.csv\n");
  EXPECT_NE(e.find("no_dof.csv:1: roll_phase_rad: column missing from the header"), std::string::npos) << e;
}

TEST(ScenarioRaoFile, NonMonotonePeriods) {
  const std::string t = heaveTable();
  const std::size_t a = t.find('\n') + 1, b = t.find('\n', a) + 1, c = t.find('\n', b) + 1;
  write("order.csv", t.substr(0, a) + t.substr(b, c - b) + t.substr(a, b - a) + t.substr(c));  // 10, 5, 20 s
  const std::string e = errorOf("platform:\n  rao_file: order.csv\n");
  EXPECT_NE(e.find("order.csv:4: period_s: periods must be strictly monotone within a heading: 20 s after 5 s"),
            std::string::npos)
      << e;
}

TEST(ScenarioRaoFile, NotWithTheHydrodynamicPlatform) {
  write("heave.csv", heaveTable());
  const std::string e = errorOf("platform:\n  mode: hydrodynamic\n  rao_file: heave.csv\n");
  EXPECT_NE(e.find("s.yaml:3:13: platform.rao_file: expected no RAO file with mode hydrodynamic"), std::string::npos) << e;
}
