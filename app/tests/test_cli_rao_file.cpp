// End-to-end: a user's own RAO file driving the rig (README example): `heavesim hydro rao` writes
// it, `heavesim run` and `heavesim platform` take it as platform.rao_file; every bad RAO file is
// exit 2 with file:line and nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/tests/cli_harness.hpp"

using heavesim::testcli::run;
using heavesim::testcli::tempDir;
using heavesim::testcli::readJson;
using heavesim::testcli::readText;
namespace fs = std::filesystem;

namespace {
const std::string kDb = std::string(HEAVESIM_SOURCE_ROOT) + "/hydro/data/volturnus_s/IEA-15-240-RWT-UMaineSemi.1";
const char* kShort = " --set simulation.duration=60 --set simulation.analysis_start=40 --set platform.ramp_duration=20";

}  // namespace

TEST(CliRaoFile, HydroRaoTableDrivesTheRigAndThePlatform) {
  const auto dir = tempDir("rao_file");
  auto r = run("hydro rao " + kDb + " --out " + (dir / "hull").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string hull_output = r.output;
  const std::string table = (dir / "hull" / "rao.csv").string();
  EXPECT_EQ(readText(table).rfind("heading_rad,period_s,omega_rad_s,surge_amp_m_per_m", 0), 0u);
  r = run("run --set platform.rao_file=" + table + kShort + " --no-plots --out " + (dir / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = readJson(dir / "run" / "summary.json");
  EXPECT_GT(s["platform_heave_amplitude_m"].get<double>(), 0.1);
  EXPECT_NE(readText(dir / "run" / "scenario.yaml").find("rao_file: '" + table + "'"), std::string::npos);
  // the platform alone: the table's motion (no integration), its first harmonic the table's at 10 s
  r = run("platform --set platform.rao_file=" + table + kShort + " --out " + (dir / "platform").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto p = readJson(dir / "platform" / "summary.json");
  EXPECT_EQ(p["platform"]["motion"], "prescribed");
  // hydro rao prints the table's heave at 10 s (4 decimals), the same interpolation
  const std::size_t at = hull_output.find("at T = 10 s heave ");
  ASSERT_NE(at, std::string::npos) << hull_output;
  const double heave10 = std::stod(hull_output.substr(at + 18));
  EXPECT_NEAR(p["first_harmonic"]["heave"]["amplitude"].get<double>(), heave10, 1e-4);
  fs::remove_all(dir);
}

TEST(CliRaoFile, BadTablesAreExit2WithTheLineAndNothingWritten) {
  const auto dir = tempDir("rao_bad");
  fs::create_directories(dir);
  auto r = run("hydro rao " + kDb + " --out " + (dir / "hull").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string good = readText(dir / "hull" / "rao.csv");
  std::vector<std::string> lines;
  for (std::stringstream ss(good); std::getline(ss, lines.emplace_back());) {
  }
  lines.pop_back();
  auto join = [](const std::vector<std::string>& v) {
    std::string o;
    for (const auto& l : v) o += l + "\n";
    return o;
  };
  std::vector<std::string> malformed = lines, order = lines, nodof = lines;
  malformed[5] = "1,2,3";
  std::swap(order[10], order[11]);
  nodof[0].replace(nodof[0].find("pitch_amp_rad_per_m"), 19, "pitch_amp_deg_per_m");
  struct Case {
    std::string name, csv, set, expect;
  };
  const std::vector<Case> cases = {
      {"missing", "", "", "platform.rao_file: expected an existing file"},
      {"malformed", join(malformed), "", "malformed.csv:6: columns: malformed row"},
      {"periods", good, " --set waves.period=200", "period 200 s outside the table's"},
      {"heading", good, " --set waves.heading=1", "heading 1 rad outside the table's single heading 0 rad"},
      {"nodof", join(nodof), "", "nodof.csv:1: pitch_amp_rad_per_m: column missing"},
      {"order", join(order), "", "order.csv:12: period_s: periods must be strictly monotone"},
  };
  for (const Case& c : cases) {
    const fs::path csv = dir / (c.name + ".csv");
    if (!c.csv.empty()) std::ofstream(csv) << c.csv;
    for (const char* cmd : {"run", "platform"}) {
      const fs::path out = dir / (c.name + "_" + cmd);
      r = run(std::string(cmd) + " --set platform.rao_file=" + csv.string() + c.set + " --out " + out.string());
      EXPECT_EQ(r.code, 2) << c.name << " " << cmd << ": " << r.output;
      EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.name << " " << cmd << ": " << r.output;
      EXPECT_FALSE(fs::exists(out)) << c.name << " " << cmd;
    }
  }
  fs::remove_all(dir);
}
