// `heavesim hydro fit` and `heavesim hydro rao` (app/cmd_hydro.cpp) called in-process.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "app/common.hpp"
#include "hydro/io/rao_file.hpp"
#include "hydro/bem/shapes.hpp"
#include "hydro/io/wamit.hpp"
#include "models/input/yaml_input.hpp"
#include "models/vessel/volturnus.hpp"

namespace heavesim::app {
int cmdHydro(int argc, char** argv);
}

using namespace heavesim;

namespace {

std::string database() {
  const char* s = std::getenv("HEAVESIM_SOURCE_DIR");
  return std::string(s ? s : ".") + "/hydro/data/volturnus_s/IEA-15-240-RWT-UMaineSemi.1";
}

std::filesystem::path outDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("heavesim_hydro_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

int hydro(std::vector<std::string> args) {
  args.insert(args.begin(), "hydro");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return app::cmdHydro(static_cast<int>(argv.size()), argv.data());
}

std::vector<std::string> lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(HydroCli, FitWritesJsonAndCsvOfEverySignificantPair) {
  const auto dir = outDir("fit");
  testing::internal::CaptureStdout();
  ASSERT_EQ(hydro({"fit", database(), "--out", dir.string()}), app::kOk);
  const std::string out = testing::internal::GetCapturedStdout();
  // the coupled blocks are not passive (hydro/README.md): the report says what that means for a run
  EXPECT_NE(out.find("NOT passive as a 6x6 matrix"), std::string::npos) << out;
  EXPECT_NE(out.find("not passive means: Re K(jw) has a negative eigenvalue"), std::string::npos) << out;
  std::ifstream in(dir / "fit.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["pairs"].size(), 10u);
  bool heave = false;
  int states = 0;
  for (const auto& p : j["pairs"]) {
    states += p["order"].get<int>();
    EXPECT_GE(p["r2_damping"].get<double>(), 0.99);
    EXPECT_GE(p["r2_added_mass"].get<double>(), 0.99);
    EXPECT_EQ(p["poles"].size(), p["order"].get<std::size_t>());
    for (const auto& pole : p["poles"]) EXPECT_LT(pole[0].get<double>(), 0.0);
    if (p["i"] == 3 && p["j"] == 3) {
      heave = true;
      EXPECT_TRUE(p["passive"].get<bool>());
    }
  }
  EXPECT_TRUE(heave);
  EXPECT_EQ(j["total_states"].get<int>(), states);
  const auto k = lines(dir / "kernel.csv");
  ASSERT_EQ(k.size(), 1u + 1201u);  // 60 s at 0.05 s
  EXPECT_EQ(k[0].rfind("t_s,K11_data_N_per_m,K11_fit_N_per_m,K15_data_N,", 0), 0u) << k[0];
  const auto b = lines(dir / "damping.csv");
  EXPECT_EQ(b.size(), 101u);
  EXPECT_NE(b[0].find("B55_fit_N_m_s"), std::string::npos);
  EXPECT_NE(lines(dir / "added_mass.csv")[0].find("A33_ogilvie_kg"), std::string::npos);
}

// A database of n frequencies cut from the bundled one (frequencies 40 .. 40 + n - 1).
std::string smallDatabase(const std::filesystem::path& dir, int n) {
  std::filesystem::create_directories(dir);
  const std::string base = database().substr(0, database().size() - 2);
  WamitRadiation rad = readWamit1(base + ".1");
  WamitExcitation exc = readWamit3(base + ".3");
  const std::size_t nh = exc.heading.size(), k0 = 40;
  rad.omega = {rad.omega.begin() + k0, rad.omega.begin() + k0 + n};
  rad.A = {rad.A.begin() + k0, rad.A.begin() + k0 + n};
  rad.B = {rad.B.begin() + k0, rad.B.begin() + k0 + n};
  exc.omega = rad.omega;
  exc.X = {exc.X.begin() + k0 * nh, exc.X.begin() + (k0 + n) * nh};
  const std::string p = (dir / "small").string();
  writeWamit1(p + ".1", rad);
  writeWamit3(p + ".3", exc);
  writeWamitHst(p + ".hst", readWamitHst(base + ".hst"));
  return p + ".1";
}

TEST(HydroCli, FitRefusesTooFewFrequenciesAndFlagsAnInterpolatingFit) {
  const auto dir = outDir("fit_small");
  for (int n : {1, 2}) {
    const std::string db = smallDatabase(dir / std::to_string(n), n);
    try {
      hydro({"fit", db, "--out", (dir / "out").string()});
      ADD_FAILURE() << n << " frequencies: accepted";
    } catch (const app::UsageError& e) {
      EXPECT_EQ(std::string(e.what()), db + ": " + std::to_string(n) +
                                           " frequencies; a radiation fit needs at least 3");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
  // 3 frequencies (7 data values per pair): fits; any pair whose order has as many parameters
  // (2 per pole) as data values is named on stderr
  const std::string db = smallDatabase(dir / "3", 3);
  testing::internal::CaptureStderr();
  // (a strict R^2 threshold drives the order up until the model interpolates)
  ASSERT_EQ(hydro({"fit", db, "--out", (dir / "out3").string(), "--r2", "0.99999999"}), app::kOk);
  const std::string err = testing::internal::GetCapturedStderr();
  std::ifstream in(dir / "out3" / "fit.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  int interpolating = 0;
  for (const auto& p : j["pairs"]) {
    const std::string name = "K" + std::to_string(p["i"].get<int>()) + std::to_string(p["j"].get<int>()) +
                             " order " + std::to_string(p["order"].get<int>()) + " has ";
    const bool flagged = err.find(db + ": " + name) != std::string::npos;
    EXPECT_EQ(flagged, 2 * p["order"].get<int>() >= 7) << name << "\n" << err;
    interpolating += flagged;
  }
  EXPECT_GT(interpolating, 0) << err;
  EXPECT_NE(err.find("its R^2 says nothing about its accuracy"), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

TEST(HydroCli, RaoWritesTableThatReadsBackAndTendsToOneInLongWaves) {
  const auto dir = outDir("rao");
  ASSERT_EQ(hydro({"rao", database(), "--out", dir.string()}), app::kOk);
  const RaoTable t = readRaoFile((dir / "rao.csv").string()).tables[0];
  ASSERT_EQ(t.period.size(), 100u);
  // 125.7 s waves: the platform follows the surface (heave RAO -> 1) and barely pitches
  EXPECT_NEAR(t.amplitude.back()(2), 1.0, 0.03);
  EXPECT_NEAR(t.phase.back()(2), 0.0, 0.05);
  // the same numbers as the library's frequency-domain solve
  const HydroDatabase db = loadWamitDatabase(database());
  const PlatformParams p = volturnusDrillingPlatform(db);
  const double w = db.omega[50];
  const Vec6c xi = solveRao(db, rigidBodyMassMatrix(p), totalRestoring(db, p), additionalDamping(p), w, 0.0);
  const Vec6c h = t.at(w);
  EXPECT_NEAR(std::abs(h(2)), std::abs(xi(2)), 1e-8);
  EXPECT_NEAR(std::abs(h(0)), std::abs(xi(0)), 1e-8);
}

TEST(HydroCli, BadInputIsReportedWithExitCodeOrUsageError) {
  const auto dir = outDir("bad");
  EXPECT_THROW(hydro({"fit"}), app::UsageError);
  EXPECT_THROW(hydro({"fit", database()}), app::UsageError);  // no --out
  EXPECT_THROW(hydro({"fit", database(), "--out", dir.string(), "--r2", "1.5"}), app::UsageError);
  EXPECT_THROW(hydro({"plot", database()}), app::UsageError);
  for (const auto& [opt, what] : {std::pair<std::string, std::string>{"--rho", "--rho: must be positive (kg/m^3)"},
                                  {"--g", "--g: must be positive (m/s^2)"}, {"--ulen", "--ulen: must be positive (m)"}})
    for (const char* verb : {"fit", "rao"}) {
      try {
        hydro({verb, database(), "--out", dir.string(), opt, "-2"});
        ADD_FAILURE() << verb << " " << opt;
      } catch (const app::UsageError& e) {
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      }
    }
  testing::internal::CaptureStderr();
  EXPECT_EQ(hydro({"rao", "/nonexistent/x.1", "--out", dir.string()}), app::kBadInput);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("/nonexistent/x.1: file: cannot open"), std::string::npos) << err;
  testing::internal::CaptureStderr();
  EXPECT_EQ(hydro({"rao", database(), "--out", dir.string(), "--mass", "-5"}), app::kBadInput);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("platform: mass: must be positive"), std::string::npos);
}

// heavesim hydro bem (issue 13): a coarse hemisphere through the whole chain, and its bad inputs.
TEST(HydroCli, BemWritesADatabaseThatReadsBack) {
  const auto dir = outDir("bem");
  std::filesystem::create_directories(dir);
  bem::PanelMesh m = bem::hemisphereMesh(2.0, 4, 4, true, false);
  const std::string gdf = (dir / "hemi.gdf").string();
  writeGdf(gdf, m, "hemisphere a = 2 m");
  testing::internal::CaptureStdout();
  EXPECT_EQ(hydro({"bem", gdf, "--out", (dir / "out").string(), "--omega", "1.0:2.0:0.5", "--headings", "0,45"}), app::kOk);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("16 body panels"), std::string::npos) << out;
  const HydroDatabase db = loadWamitDatabase((dir / "out" / "hemi.1").string());
  ASSERT_EQ(db.nfreq(), 3);
  EXPECT_NEAR(db.omega[1], 1.5, 1e-6);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(db.A[k](2, 2), 0.0);
    EXPECT_GT(db.B[k](2, 2), 0.0);
  }
  // hydrostatics: C33 = rho g pi a^2 of the (faceted) waterplane, within the faceting
  EXPECT_NEAR(db.C_buoyancy(2, 2), 1025.0 * 9.80665 * 3.14159265 * 4.0, 0.12 * 1025.0 * 9.80665 * 3.14159265 * 4.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "bem.log"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "hemi.gdf"));  // the mesh with the lid used
  // finite depth: the log names it; 40 radii deep is deep water at these frequencies
  testing::internal::CaptureStdout();
  EXPECT_EQ(hydro({"bem", gdf, "--out", (dir / "deep").string(), "--omega", "1.0:2.0:0.5", "--depth", "80"}), app::kOk);
  const std::string out80 = testing::internal::GetCapturedStdout();
  EXPECT_NE(out80.find("water depth: 80 m"), std::string::npos) << out80;
  const HydroDatabase d80 = loadWamitDatabase((dir / "deep" / "hemi.1").string());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d80.A[k](2, 2), db.A[k](2, 2), 1e-3 * db.A[k](2, 2));
}

TEST(HydroCli, BemBadInput) {
  const auto dir = outDir("bembad");
  std::filesystem::create_directories(dir);
  const std::string gdf = (dir / "hemi.gdf").string();
  writeGdf(gdf, bem::hemisphereMesh(1.0, 2, 2, true, false), "hemisphere");
  auto usage = [&](std::vector<std::string> args, const std::string& what) {
    args.insert(args.begin(), "bem");
    try {
      hydro(args);
      ADD_FAILURE() << "no error for " << what;
    } catch (const app::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const std::string o = (dir / "o").string();
  usage({gdf}, "missing --out");
  usage({gdf, "--out", o, "--depth", "0.5"}, "at or below the sea bed");  // the hemisphere reaches z = -1 m
  usage({gdf, "--out", o, "--depth", "-3"}, "--depth: must be > 0 m or inf");
  usage({gdf, "--out", o, "--depth", "20m"}, "--depth: expected a depth in m or inf");
  usage({gdf, "--out", o, "--depth", "deep"}, "--depth: expected a depth in m or inf");
  usage({gdf, "--out", o, "--lid", "maybe"}, "--lid: expected auto or none");
  usage({gdf, "--out", o, "--formulation", "direct"}, "--formulation: expected source or potential");
  usage({gdf, "--out", o, "--omega", "2:1:0.1"}, "--omega: expected START:STOP:STEP");
  usage({gdf, "--out", o, "--omega", "0,1"}, "--omega: frequencies must be > 0");
  usage({gdf, "--out", o, "--jobs", "0"}, "--jobs: must be >= 1");
  // the options shared with hydro fit and rao (app/common.cpp addHydroOptions / hydroConstants)
  usage({gdf, "--out", o, "--rho", "-1"}, "--rho: must be positive (kg/m^3)");
  usage({gdf, "--out", o, "--g", "0"}, "--g: must be positive (m/s^2)");
  // a bad mesh is refused naming the file, line and panel; nothing written
  std::ofstream(dir / "up.gdf") << "above\n1 9.80665\n0 0\n1\n0 0 0.5\n1 0 0.5\n1 1 0.5\n0 1 0.5\n";
  testing::internal::CaptureStderr();
  EXPECT_EQ(hydro({"bem", (dir / "up.gdf").string(), "--out", o}), app::kBadInput);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("up.gdf:5: panel 1"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(o));
}

// `heavesim hydro hull`: the example hull meshed, written as a .gdf that reads back through the
// panel reader and its checks, with the lid (WAMIT IRR = 1 convention: in the same file).
TEST(HydroCli, HullWritesACheckedGdfWithItsLid) {
  const char* s = std::getenv("HEAVESIM_SOURCE_DIR");
  const std::string example = std::string(s ? s : ".") + "/examples/semi_hull.yaml";
  const auto dir = outDir("hull");
  std::filesystem::create_directories(dir);
  const std::string gdf = (dir / "semi.gdf").string();
  ASSERT_EQ(hydro({"hull", example, "--out", gdf, "--panel-size", "3"}), app::kOk);
  const GdfMesh g = readGdfPanels(gdf);
  EXPECT_FALSE(g.mesh.isx);
  EXPECT_TRUE(g.mesh.isy);  // the example is symmetric about y = 0
  EXPECT_GT(g.mesh.bodyCount(), 250);
  EXPECT_GT(g.mesh.size() - g.mesh.bodyCount(), 25);
  ASSERT_EQ(hydro({"hull", example, "--out", gdf, "--panel-size", "3", "--symmetry", "none"}), app::kOk);
  const GdfMesh full = readGdfPanels(gdf);
  EXPECT_FALSE(full.mesh.isx || full.mesh.isy);
  EXPECT_NEAR(static_cast<double>(full.mesh.bodyCount()) / g.mesh.bodyCount(), 2.0, 0.05);
  ASSERT_EQ(hydro({"hull", example, "--out", gdf, "--lid", "none"}), app::kOk);
  EXPECT_EQ(readGdfPanels(gdf).mesh.bodyCount(), readGdfPanels(gdf).mesh.size());
  EXPECT_THROW(hydro({"hull", example, "--out", gdf, "--lid", "maybe"}), app::UsageError);
  EXPECT_THROW(hydro({"hull", example}), app::UsageError);
  // a bad hull file: InputError (exit code 2 in main) naming file:line:column and the key
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "draft: 20\npontoon_height: 7\ncolumns:\n  - {shape: circle, x: 0, y: 0, radius: 5, z_top: 15, colour: red}\n";
  try {
    hydro({"hull", bad, "--out", gdf});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":4:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("colour"), std::string::npos) << e.what();
  }
}
