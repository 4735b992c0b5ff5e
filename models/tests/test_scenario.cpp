// Rig scenarios: the built-in default round-trips through its YAML, examples/rig_default.yaml is
// that YAML, overrides, and every kind of input error with its file:line:column message.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "models/scenario.hpp"
#include "models/vessel/vessel.hpp"

using namespace heavesim;

namespace {

std::string errorOf(const std::string& yaml) {
  try {
    loadScenarioString(yaml, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Scenario, DefaultIsTheNotesCaseAndRoundTripsThroughItsYaml) {
  const Scenario d;
  EXPECT_EQ(d.rig.platform.amplitude, 4.0);
  EXPECT_EQ(d.rig.platform.period, 10.0);
  EXPECT_EQ(d.rig.platform.heave_rao, 0.1491);
  EXPECT_EQ(d.platform_mode, "prescribed");
  EXPECT_EQ(d.rig.gas.vessel_volumes, std::vector<double>{16.55});
  const std::string text = scenarioYaml(d);
  const Scenario p = loadScenarioString(text, "default.yaml");
  EXPECT_EQ(scenarioYaml(p), text);  // every key written and read back
  EXPECT_EQ(p.rig.gas.piston_area, d.rig.gas.piston_area);
  EXPECT_EQ(p.rig.geometry.cylinder_offset, d.rig.geometry.cylinder_offset);
  EXPECT_EQ(p.integrator.method, d.integrator.method);
  // an empty file is the default too
  EXPECT_EQ(scenarioYaml(loadScenarioString("", "empty.yaml")), text);
}

TEST(Scenario, ExampleFileEqualsTheBuiltInDefault) {
  const char* src = std::getenv("HEAVESIM_SOURCE_DIR");
  const std::string path = std::string(src ? src : ".") + "/examples/rig_default.yaml";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream buf;
  buf << in.rdbuf();
  EXPECT_EQ(buf.str(), scenarioYaml(Scenario{}));
}

TEST(Scenario, ValuesAreRead) {
  const Scenario s = loadScenarioString(
      "waves: {amplitude: 8, period: 12}\ndsc: {apv_factor: 1.4, vessel_volumes: [8, 8.55]}\n"
      "friction: {enabled: true}\nahc: {enabled: true, bandwidth: 0.3, friction_compensation: 0.9}\n"
      "integrator: {method: rk4, rk4_step: 0.002}\nsimulation: {duration: 30, analysis_start: 10}\n",
      "s.yaml");
  EXPECT_EQ(s.rig.platform.amplitude, 8.0);
  EXPECT_EQ(s.rig.platform.period, 12.0);
  EXPECT_EQ(s.rig.gas.apv_factor, 1.4);
  EXPECT_EQ(s.rig.gas.vessel_volumes, (std::vector<double>{8.0, 8.55}));
  EXPECT_TRUE(s.rig.friction_enabled);
  EXPECT_TRUE(s.rig.ahc.params.enabled);
  EXPECT_EQ(s.rig.ahc.bandwidth_hz, 0.3);
  EXPECT_EQ(s.rig.ahc.params.friction_compensation, 0.9);
  EXPECT_EQ(s.integrator.method, Method::RK4);
  EXPECT_EQ(s.integrator.dt, 0.002);
  EXPECT_EQ(s.duration, 30.0);
  // IDA (the rig's DAE form) and its options
  const Scenario d = loadScenarioString(
      "integrator: {method: ida, linear_solver: klu, multiplier_atol: 10, nonlinear_convergence: 0.1, max_steps: 500}\n",
      "d.yaml");
  EXPECT_EQ(d.integrator.method, Method::Ida);
  EXPECT_EQ(d.integrator.linear_solver, LinearSolver::Klu);
  // the default chooses per system (KLU for the floating platform, dense for the rig)
  EXPECT_EQ(Scenario().integrator.linear_solver, LinearSolver::Auto);
  EXPECT_EQ(d.integrator.multiplier_atol, 10.0);
  EXPECT_EQ(d.integrator.ida_nonlinear_convergence, 0.1);
  EXPECT_EQ(d.integrator.max_steps, 500);
}

// integrator.method: auto (the default) is CVODE BDF for the rig and CVODE Adams for the platform
// alone, BDF there too when a BDF option is set; an explicit method is kept for both.
TEST(Scenario, IntegratorMethodAutoPerSystem) {
  const Scenario d;
  EXPECT_TRUE(d.integrator_auto);
  EXPECT_EQ(d.integrator.method, Method::CvodeBdf);
  EXPECT_EQ(platformOnlyIntegrator(d).method, Method::CvodeAdams);
  const Scenario a = loadScenarioString("integrator: {method: auto}\n", "a.yaml");
  EXPECT_EQ(a.integrator.method, Method::CvodeBdf);
  EXPECT_EQ(platformOnlyIntegrator(a).method, Method::CvodeAdams);
  for (const char* bdf_option : {"linear_solver: klu", "linear_solver: dense", "stability_limit_detection: true"}) {
    const Scenario k = loadScenarioString(std::string("integrator: {") + bdf_option + "}\n", "k.yaml");
    EXPECT_EQ(k.integrator.method, Method::CvodeBdf) << bdf_option;
    EXPECT_EQ(platformOnlyIntegrator(k).method, Method::CvodeBdf) << bdf_option;
  }
  const Scenario b = loadScenarioString("integrator: {method: cvode-bdf}\n", "b.yaml");
  EXPECT_FALSE(b.integrator_auto);
  EXPECT_EQ(platformOnlyIntegrator(b).method, Method::CvodeBdf);
  const Scenario r = loadScenarioString("integrator: {method: rk4}\n", "r.yaml");
  EXPECT_EQ(platformOnlyIntegrator(r).method, Method::RK4);
  // written back as given
  EXPECT_NE(scenarioYaml(d).find("  method: auto "), std::string::npos);
  EXPECT_NE(scenarioYaml(b).find("  method: cvode-bdf "), std::string::npos);
  EXPECT_FALSE(loadScenarioString(scenarioYaml(b), "b2.yaml").integrator_auto);
}

TEST(Scenario, SetOverridesReplaceOrAddKeys) {
  const Scenario s = loadScenario(nullptr, {"waves.amplitude=2", "dsc.apv_factor=1.6", "friction.enabled=true"});
  EXPECT_EQ(s.rig.platform.amplitude, 2.0);
  EXPECT_EQ(s.rig.gas.apv_factor, 1.6);
  EXPECT_TRUE(s.rig.friction_enabled);
  EXPECT_EQ(s.rig.platform.period, 10.0);  // untouched
  try {
    loadScenario(nullptr, {"waves.amplitude=-3"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waves.amplitude: expected an amplitude >= 0 m, got -3"), std::string::npos)
        << e.what();
  }
  try {
    loadScenario(nullptr, {"wave.amplitude=3"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wave: unknown key"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadScenario(nullptr, {"noequals"}), InputError);
  // a value is YAML read as strictly as a file; a path through a non-map is named
  auto error = [](const std::vector<std::string>& o) {
    try {
      loadScenario(nullptr, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error({"waves={amplitude: 2, amplitude: 8}"}).find("waves.amplitude: duplicate key"), std::string::npos)
      << error({"waves={amplitude: 2, amplitude: 8}"});
  EXPECT_EQ(error({"waves.amplitude.x=1"}), "--set waves.amplitude.x: expected a key inside a map, got 'amplitude' (not a map)");
  EXPECT_NE(error({"waves.amplitude=[1"}).find("--set waves.amplitude: expected a YAML value, got '[1'"), std::string::npos)
      << error({"waves.amplitude=[1"});
  // integer keys take integers in any notation (docs/scenario.md: max_steps "integer in [1, 1e9]")
  EXPECT_EQ(loadScenario(nullptr, {"integrator.max_steps=1e9"}).integrator.max_steps, 1000000000);
  EXPECT_NE(error({"integrator.max_steps=2.5"}).find("max_steps: expected an integer, got '2.5'"), std::string::npos)
      << error({"integrator.max_steps=2.5"});
  EXPECT_NE(error({"integrator.max_steps=2e9"}).find("expected an integer in [1, 1000000000], got '2e9'"), std::string::npos)
      << error({"integrator.max_steps=2e9"});
  // later settings see earlier ones; a whole map may be set
  const Scenario m = loadScenario(nullptr, {"waves={amplitude: 3, period: 12}", "waves.period=9"});
  EXPECT_EQ(m.rig.platform.amplitude, 3.0);
  EXPECT_EQ(m.rig.platform.period, 9.0);
}

TEST(Scenario, ErrorsNameFileLineColumnAndKey) {
  // unknown keys, at every level
  EXPECT_NE(errorOf("wavez: {}\n").find("s.yaml:1:1: wavez: unknown key (expected one of: platform"), std::string::npos);
  EXPECT_NE(errorOf("waves:\n  amplitud: 3\n").find("s.yaml:2:3: waves.amplitud: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("drill_string:\n  drill_pipe: {length: 1, lenght: 2}\n").find("drill_string.drill_pipe.lenght: unknown key"),
            std::string::npos);
  // wrong types
  EXPECT_NE(errorOf("waves:\n  amplitude: big\n").find("s.yaml:2:14: waves.amplitude: expected a finite number, got 'big'"),
            std::string::npos)
      << errorOf("waves:\n  amplitude: big\n");
  EXPECT_NE(errorOf("friction: {enabled: maybe}\n").find("friction.enabled: expected true or false, got 'maybe'"),
            std::string::npos);
  EXPECT_NE(errorOf("integrator: {method: euler}\n").find("integrator.method: expected one of"), std::string::npos);
  EXPECT_NE(errorOf("integrator:\n  method: cvode-adams\n  linear_solver: klu\n")
                .find("s.yaml:3:18: integrator.linear_solver: expected dense with method cvode-adams (klu needs method "
                      "cvode-bdf or ida), got klu"),
            std::string::npos)
      << errorOf("integrator:\n  method: cvode-adams\n  linear_solver: klu\n");
  EXPECT_NE(errorOf("integrator: {method: ida, linear_solver: lu}\n").find("integrator.linear_solver: expected one of"),
            std::string::npos);
  EXPECT_NE(errorOf("integrator: {method: ida, nonlinear_convergence: 2}\n").find("integrator.nonlinear_convergence: expected"),
            std::string::npos)
      << errorOf("integrator: {method: ida, nonlinear_convergence: 2}\n");
  EXPECT_NE(errorOf("integrator: {multiplier_atol: 0}\n").find("integrator.multiplier_atol: expected a positive number"),
            std::string::npos);
  EXPECT_NE(errorOf("integrator: {max_steps: 0}\n").find("integrator.max_steps: expected"), std::string::npos);
  // a vanishing maximum step is refused at its key (it failed as "gas volume -nan ... check the end stops")
  EXPECT_NE(errorOf("integrator: {max_step: 1e-300}\n").find("integrator.max_step: expected 0 (unlimited) or a maximum step >= 1e-9 s"),
            std::string::npos);
  EXPECT_NE(errorOf("waves: 3\n").find("s.yaml:1:8: waves: expected a map, got '3'"), std::string::npos)
      << errorOf("waves: 3\n");
  // physically impossible values, at the key
  EXPECT_NE(errorOf("masses:\n  crown_block: -5\n").find("s.yaml:2:16: masses.crown_block: expected a mass > 0 kg, got -5"),
            std::string::npos)
      << errorOf("masses:\n  crown_block: -5\n");
  EXPECT_NE(errorOf("dsc: {piston_area: 0}\n").find("dsc.piston_area: expected an area > 0 m^2, got 0"), std::string::npos);
  EXPECT_NE(errorOf("dsc: {vessel_volumes: [3, 0]}\n").find("dsc.vessel_volumes: expected volumes > 0 m^3, got 0"),
            std::string::npos);
  EXPECT_NE(errorOf("dsc: {reference_pressure: -1}\n").find("dsc.reference_pressure: expected an absolute pressure"),
            std::string::npos);
  EXPECT_NE(errorOf("ahc: {friction_compensation: -1}\n").find("ahc.friction_compensation: expected a gain >= 0, got -1"),
            std::string::npos)
      << errorOf("ahc: {friction_compensation: -1}\n");
  EXPECT_NE(errorOf("friction: {enabled: false}\nahc:\n  friction_compensation: 1\n")
                .find("s.yaml:3:26: ahc.friction_compensation: expected 0 with friction.enabled false (it cancels "
                      "the seal friction model), got 1"),
            std::string::npos)
      << errorOf("friction: {enabled: false}\nahc:\n  friction_compensation: 1\n");
  EXPECT_NE(errorOf("waves: {period: 0}\n").find("waves.period: expected a period > 0 s, got 0"), std::string::npos);
  EXPECT_NE(errorOf("drill_string: {mud_density: 9000}\n").find("drill_string.mud_density: expected a density below"),
            std::string::npos);
  EXPECT_NE(errorOf("simulation: {duration: -1}\n").find("simulation.duration: expected a positive number, got '-1'"),
            std::string::npos);
  EXPECT_NE(errorOf("simulation: {duration: 100, analysis_start: 200}\n").find("expected analysis_start (200 s) before"),
            std::string::npos);
  // stroke starting outside the end stops
  EXPECT_NE(errorOf("dsc:\n  initial_stroke: 4\n")
                .find("s.yaml:2:19: dsc.initial_stroke: expected a stroke inside the end stops [-3.81, 3.81] m, got 4"),
            std::string::npos)
      << errorOf("dsc:\n  initial_stroke: 4\n");
  // unassemblable mechanism: the rocker links cannot reach the crown block
  EXPECT_NE(errorOf("geometry:\n  rocker_lower_length: 1\n")
                .find("s.yaml:2:24: geometry.rocker_lower_length: expected rocker links that reach the crown-block pin"),
            std::string::npos)
      << errorOf("geometry:\n  rocker_lower_length: 1\n");
  // cross-field problem at a key left at its default: reported at the enclosing key
  EXPECT_NE(errorOf("end_stops: {lower_limit: -20, upper_limit: 3}\n")
                .find("s.yaml:1:1: (top level): geometry.cylinder_height (default or derived value): expected the "
                      "derrick pin below the crown-block pin over the whole stroke (a height > 20 m, the lower end "
                      "stop), got 12"),
            std::string::npos)
      << errorOf("end_stops: {lower_limit: -20, upper_limit: 3}\n");
  EXPECT_NE(errorOf("platform: {mode: floating}\n").find("platform.mode: expected one of"), std::string::npos)
      << errorOf("platform: {mode: floating}\n");
  EXPECT_NE(errorOf("waves: [\n").find("s.yaml:"), std::string::npos);  // YAML syntax error
}

// The hydrodynamic platform's keys (docs/scenario.md): read, written back, and each error at its key.
TEST(Scenario, HydrodynamicPlatformKeys) {
  const Scenario s = loadScenarioString(
      "platform: {mode: hydrodynamic, crown_height: 60, radiation: none, hydrostatics: nonlinear}\n"
      "waves: {heading: 0.5}\n",
      "s.yaml");
  EXPECT_TRUE(s.rig.hydrodynamic.enabled);
  EXPECT_EQ(s.platform_mode, "hydrodynamic");
  EXPECT_EQ(s.rig.hydrodynamic.crown_height, 60.0);
  EXPECT_EQ(s.rig.hydrodynamic.radiation, RadiationModel::None);
  EXPECT_EQ(s.rig.hydrodynamic.hydrostatics, HydrostaticsModel::Nonlinear);
  EXPECT_EQ(s.rig.hydrodynamic.wave_heading, 0.5);
  EXPECT_EQ(scenarioYaml(loadScenarioString(scenarioYaml(s), "again.yaml")), scenarioYaml(s));
  EXPECT_FALSE(Scenario{}.rig.hydrodynamic.enabled);  // the built-in default stays prescribed
  EXPECT_TRUE(loadScenario(nullptr, {"platform.mode=hydrodynamic"}).rig.hydrodynamic.enabled);

  EXPECT_NE(errorOf("platform:\n  mode: hydrodynamic\n  crown_height: 20\n")
                .find("s.yaml:3:17: platform.crown_height: expected the top drive above the still-water plane at the "
                      "lower end stop (a height > 28.81 m), got 20"),
            std::string::npos)
      << errorOf("platform:\n  mode: hydrodynamic\n  crown_height: 20\n");
  EXPECT_NE(errorOf("platform: {mode: hydrodynamic, crown_height: -1}\n")
                .find("platform.crown_height: expected a height above the still-water plane > 0 m, got -1"),
            std::string::npos);
  EXPECT_NE(errorOf("platform: {mode: hydrodynamic, radiation: convolution}\n")
                .find("platform.radiation: expected state-space or none with mode hydrodynamic"),
            std::string::npos)
      << errorOf("platform: {radiation: convolution}\n");
  EXPECT_NE(errorOf("platform: {hydrostatics: exact}\n").find("platform.hydrostatics: expected one of"),
            std::string::npos);
  EXPECT_NE(errorOf("platform: {crown_height: high}\n").find("platform.crown_height: expected a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("platform: {mode: hydrodynamic}\nwaves: {heading: .nan}\n").find("waves.heading: expected a finite"),
            std::string::npos)
      << errorOf("platform: {mode: hydrodynamic}\nwaves: {heading: .nan}\n");
  EXPECT_NE(errorOf("waves: {headings: 0}\n").find("waves.headings: unknown key"), std::string::npos);
  // the mass budget, checked at parse time (no radiation fit needed)
  EXPECT_NE(errorOf("platform:\n  mode: hydrodynamic\nmasses: {top_drive: 3e6}\n")
                .find("s.yaml:2:9: platform.mode: expected a usable hydrodynamic platform, got: expected rig bodies "
                      "lighter than the platform's drilling equipment"),
            std::string::npos)
      << errorOf("platform:\n  mode: hydrodynamic\nmasses: {top_drive: 3e6}\n");
}

TEST(Scenario, ElasticDrillStringKeysAreReadAndCheckedAtTheKey) {
  const Scenario s = loadScenarioString(
      "drill_string:\n  model: elastic\n  elastic: {segments: 50, drill_line_damping: 1e4, rayleigh_beta: 1e-4, "
      "bottom: on_bottom, weight_on_bit: 1e5}\nintegrator: {linear_solver: klu}\n",
      "s.yaml");
  EXPECT_EQ(s.rig.string_model, DrillStringModel::Elastic);
  EXPECT_EQ(s.rig.elastic_string.segments, 50);
  EXPECT_EQ(s.rig.elastic_string.drill_line_damping, 1e4);
  EXPECT_EQ(s.rig.elastic_string.rayleigh_beta, 1e-4);
  EXPECT_EQ(s.rig.elastic_string.bottom, StringBottom::OnBottom);
  EXPECT_EQ(s.rig.elastic_string.weight_on_bit, 1e5);
  EXPECT_EQ(s.integrator.linear_solver, LinearSolver::Klu);
  // the elastic scenario round-trips through its YAML too
  EXPECT_EQ(scenarioYaml(loadScenarioString(scenarioYaml(s), "again.yaml")), scenarioYaml(s));

  const std::string e1 = errorOf("drill_string:\n  model: flexible\n");
  EXPECT_NE(e1.find("s.yaml:2:10: drill_string.model: expected one of"), std::string::npos) << e1;
  const std::string e2 = errorOf("drill_string:\n  model: elastic\n  elastic:\n    segmentz: 3\n");
  EXPECT_NE(e2.find("s.yaml:4:5: drill_string.elastic.segmentz: unknown key"), std::string::npos) << e2;
  const std::string e3 = errorOf("drill_string:\n  model: elastic\n  elastic:\n    segments: 2.5\n");
  EXPECT_NE(e3.find("s.yaml:4:15: drill_string.elastic.segments: expected an integer"), std::string::npos) << e3;
  const std::string e4 = errorOf("drill_string:\n  model: elastic\n  elastic:\n    segments: 2\n");
  EXPECT_NE(e4.find("s.yaml:4:15: drill_string.elastic.segments: expected an integer number of segments in [3, "
                    "100000] (at least one per non-empty section), got 2"),
            std::string::npos)
      << e4;
  const std::string e5 = errorOf("drill_string:\n  model: elastic\n  elastic: {drill_line_stiffness: 0}\n");
  EXPECT_NE(e5.find("drill_string.elastic.drill_line_stiffness: expected a stiffness > 0 N/m, got 0"), std::string::npos)
      << e5;
  const std::string e6 =
      errorOf("drill_string:\n  model: elastic\n  elastic: {bottom: on_bottom, weight_on_bit: 1e8}\n");
  EXPECT_NE(e6.find("drill_string.elastic.weight_on_bit: expected a weight on bit below the buoyed string weight"),
            std::string::npos)
      << e6;
  const std::string e7 = errorOf("drill_string:\n  elastic: {bottom: sideways}\n");
  EXPECT_NE(e7.find("drill_string.elastic.bottom: expected one of"), std::string::npos) << e7;
  const std::string e9 = errorOf("integrator:\n  method: rk4\n  stability_limit_detection: true\n");
  EXPECT_NE(e9.find("s.yaml:3:30: integrator.stability_limit_detection: expected false with integrator.method rk4"),
            std::string::npos)
      << e9;
  const std::string e10 = errorOf("integrator: {max_order: 13}\n");
  EXPECT_NE(e10.find("integrator.max_order: expected an integer"), std::string::npos) << e10;
  const Scenario bdf = loadScenarioString("integrator: {max_order: 2, stability_limit_detection: true}\n", "s.yaml");
  EXPECT_EQ(bdf.integrator.max_order, 2);
  EXPECT_TRUE(bdf.integrator.stability_limit_detection);
  const std::string e8 = errorOf("integrator: {linear_solver: lapack}\n");
  EXPECT_NE(e8.find("integrator.linear_solver: expected one of"), std::string::npos) << e8;
}

namespace {

/// A scratch directory with a WAMIT .1 that lacks its .3 / .hst, for the database errors.
std::string scratchDir() {
  const std::string d = ::testing::TempDir() + "/heavesim_scenario_db";
  std::system(("mkdir -p " + d).c_str());
  return d;
}

}  // namespace

TEST(Scenario, PlatformBodyKeysAreReadAndReachTheVessel) {
  const Scenario s = loadScenarioString(
      "platform:\n  mode: hydrodynamic\n  mass: 2.0e7\n  pretension: auto\n  centre_of_mass: [0, 0, -5]\n"
      "  inertia: [1.3e10, 1.4e10, 2.3e10, 0, 0, 0]\n  linear_damping: [0, 0, 1e5, 0, 0, 0]\n"
      "  quadratic_damping: [1, 2, 3, 4, 5, 6]\n  stiffness: [1e4, 1e4, 0, 0, 0, 1e6]\n"
      "water_density: 1000\ngravity: 9.81\n",
      "s.yaml");
  const HydroPlatformSpec& h = s.rig.hydrodynamic;
  ASSERT_TRUE(h.mass && h.centre_of_mass && h.inertia && h.linear_damping && h.quadratic_damping && h.stiffness);
  EXPECT_EQ(*h.mass, 2.0e7);
  EXPECT_EQ(h.centre_of_mass->z(), -5.0);
  EXPECT_EQ((*h.inertia)(1, 1), 1.4e10);
  EXPECT_EQ((*h.linear_damping)(2, 2), 1e5);
  EXPECT_EQ((*h.linear_damping)(0, 0), 0.0);
  EXPECT_EQ((*h.quadratic_damping)(5), 6.0);
  EXPECT_EQ((*h.stiffness)(5, 5), 1e6);
  EXPECT_EQ(h.water_density, 1000.0);
  EXPECT_EQ(h.gravity, 9.81);
  // the vessel's body takes them in place of the drilling variant's (its dampers and springs too)
  const HydroDatabase db = loadVesselDatabase(h);
  EXPECT_EQ(db.rho, 1000.0);
  EXPECT_EQ(db.g, 9.81);
  const PlatformParams p = vesselBody(h, db);
  EXPECT_EQ(p.mass, 2.0e7);
  EXPECT_EQ(p.c_surge, 0.0);
  EXPECT_EQ(p.k_surge, 0.0);
  EXPECT_EQ(p.K_linear(0, 0), 1e4);
  // full matrices, 36 numbers row by row
  std::string row36 = "[";
  for (int i = 0; i < 36; ++i) row36 += (i ? ", " : "") + std::string(i == 2 * 6 + 4 ? "7" : i % 7 == 0 ? "100" : "0");
  row36 += "]";
  const Scenario f = loadScenarioString("platform:\n  stiffness: " + row36 + "\n", "f.yaml");
  EXPECT_EQ((*f.rig.hydrodynamic.stiffness)(2, 4), 7.0);
  EXPECT_EQ((*f.rig.hydrodynamic.stiffness)(4, 2), 0.0);
  EXPECT_EQ((*f.rig.hydrodynamic.stiffness)(3, 3), 100.0);
}

TEST(Scenario, TheDefaultPlatformIsPrintedInTheBodyKeysWithItsNumbers) {
  const Scenario d;
  const HydroDatabase db = loadVesselDatabase(d.rig.hydrodynamic);
  const PlatformParams drilling = vesselBody(d.rig.hydrodynamic, db);
  // the printed keys, read back, give the drilling variant (to the 10 digits printed)
  const Scenario p = loadScenarioString(scenarioYaml(d), "default.yaml");
  const PlatformParams q = vesselBody(p.rig.hydrodynamic, db);
  EXPECT_NEAR(q.mass, drilling.mass, 1e-9 * drilling.mass);
  EXPECT_NEAR(q.com.z(), drilling.com.z(), 1e-9 * std::abs(drilling.com.z()));
  EXPECT_TRUE(q.inertia_com.isApprox(drilling.inertia_com, 1e-9));
  EXPECT_TRUE(additionalDamping(q).isApprox(additionalDamping(drilling), 1e-9));
  EXPECT_TRUE(totalRestoring(db, q).isApprox(totalRestoring(db, drilling), 1e-9));
}

TEST(Scenario, PlatformBodyKeyErrorsNameFileLineColumn) {
  auto expectError = [](const std::string& yaml, const std::string& part) {
    const std::string e = errorOf(yaml);
    EXPECT_NE(e.find(part), std::string::npos) << e;
  };
  expectError("platform:\n  mass: -1\n", "s.yaml:2:9: platform.mass: expected a positive number, got '-1'");
  expectError("platform:\n  displaced_volume: 0\n",
              "s.yaml:2:21: platform.displaced_volume: expected a positive number, got '0'");
  expectError("platform:\n  inertia: [1, 1, 1, 2, 0, 0]\n",
              "s.yaml:2:12: platform.inertia: expected a positive-definite inertia matrix");
  expectError("platform:\n  inertia: [1, 1, 1]\n", "s.yaml:2:12: platform.inertia: expected a list of 6 numbers");
  expectError("platform:\n  centre_of_mass: [0, 0]\n", "platform.centre_of_mass: expected a list of 3 numbers");
  expectError("platform:\n  linear_damping: [1, 1, -1, 0, 0, 0]\n",
              "s.yaml:2:19: platform.linear_damping: expected a positive semi-definite damping matrix");
  expectError("platform:\n  linear_damping: [1, 2, 3]\n",
              "platform.linear_damping: expected a list of 6 (diagonal) or 36 (row by row) numbers");
  expectError("platform:\n  quadratic_damping: [1, 1, -1, 0, 0, 0]\n",
              "platform.quadratic_damping: expected quadratic damping >= 0");
  expectError("platform:\n  stiffness: [1, 1, x, 0, 0, 0]\n", "platform.stiffness");
  expectError("water_density: 0\n", "s.yaml:1:16: water_density: expected a positive number");
  // relative to the working directory (a string has no file), echoed absolute
  expectError("platform:\n  database: nowhere/hull.1\n",
              "s.yaml:2:13: platform.database: expected an existing file, got '" +
                  std::filesystem::absolute("nowhere/hull.1").lexically_normal().string() + "' (not found)");
  expectError("platform:\n  mesh: nowhere.gdf\n", "platform.mesh: expected an existing file");
  // a .1 without its .3 and .hst
  const std::string dir = std::filesystem::path(scratchDir()).lexically_normal().string();
  std::filesystem::remove(dir + "/lonely.3");
  std::ofstream(dir + "/lonely.1") << "-1 1 1 1\n";
  expectError("platform:\n  database: " + dir + "/lonely.1\n",
              "platform.database: expected " + dir + "/lonely.3 beside the WAMIT database");
  std::ofstream(dir + "/lonely.3") << "\n";
  expectError("platform:\n  database: " + dir + "/lonely.1\n",
              "platform.database: expected " + dir + "/lonely.hst beside the WAMIT database");
  std::ofstream(dir + "/lonely.txt") << "\n";
  expectError("platform:\n  database: " + dir + "/lonely.txt\n", "platform.database: expected a WAMIT .1 file");
}

TEST(Scenario, RelativeDatabasePathsAreRelativeToTheScenarioFile) {
  const std::string dir = scratchDir();
  const char* src = std::getenv("HEAVESIM_SOURCE_DIR");
  const std::string data = std::string(src ? src : ".") + "/hydro/data/volturnus_s";
  std::system(("mkdir -p " + dir + "/case/db && cp " + data + "/IEA-15-240-RWT-UMaineSemi.* " + dir + "/case/db/").c_str());
  std::ofstream(dir + "/case/s.yaml") << "platform:\n  database: db/IEA-15-240-RWT-UMaineSemi.1\n";
  const Scenario s = loadScenarioFile(dir + "/case/s.yaml");
  // absolute (the effective scenario written back names the same file from anywhere)
  EXPECT_EQ(s.rig.hydrodynamic.database,
            std::filesystem::path(dir + "/case/db/IEA-15-240-RWT-UMaineSemi.1").lexically_normal().string());
}

TEST(Scenario, PretensionAndInitialDisplacement) {
  const Scenario s = loadScenarioString("platform:\n  pretension: auto\n  initial_displacement: [0, 0, 1, 0, 0.01, 0]\n", "s.yaml");
  EXPECT_TRUE(s.rig.hydrodynamic.pretension_auto);
  EXPECT_EQ(s.rig.hydrodynamic.initial_displacement(4), 0.01);
  EXPECT_EQ(loadScenarioString("platform: {pretension: -3.5e6}\n", "s.yaml").rig.hydrodynamic.pretension, -3.5e6);
  // auto: the element's vertical force balances weight and buoyancy at rest
  VesselParams v;
  v.mass = 2.0e7;
  v.pretension_auto = true;
  const Vessel vessel(v);
  const PlatformParams& p = vessel.elementParams();
  EXPECT_NEAR(p.vertical_force + vessel.database().rho * vessel.database().g * vessel.displacedVolume(),
              p.mass * vessel.database().g, 1e-9 * p.mass * vessel.database().g);
  auto expectError = [](const std::string& yaml, const std::string& part) {
    const std::string e = errorOf(yaml);
    EXPECT_NE(e.find(part), std::string::npos) << e;
  };
  expectError("platform:\n  pretension: some\n", "s.yaml:2:15: platform.pretension: expected a finite number, got 'some'");
  expectError("platform:\n  initial_displacement: [0, 1]\n", "platform.initial_displacement: expected a list of 6 numbers");
  expectError("platform:\n  mode: hydrodynamic\n  pretension: 1e5\n",
              "s.yaml:3:15: platform.pretension: expected 0 or auto with mode hydrodynamic without platform.mass");
  EXPECT_EQ(errorOf("platform:\n  mode: hydrodynamic\n  pretension: auto\n"), "(no error)");
}

// platform.dofs (issue 12): a list of DOF names; the held ones' initial displacement is 0; the rig
// needs all six, and the rig takes no convolution radiation.
TEST(Scenario, PlatformDofsAndTheirErrors) {
  const Scenario s = loadScenarioString("platform:\n  dofs: [heave, pitch]\n  radiation: convolution\n", "s.yaml");
  const DofMask expected{false, false, true, false, true, false};
  EXPECT_EQ(s.rig.hydrodynamic.dofs, expected);
  EXPECT_EQ(s.rig.hydrodynamic.radiation, RadiationModel::Convolution);
  EXPECT_EQ(loadScenarioString("platform: {}\n", "s.yaml").rig.hydrodynamic.dofs, kAllDofs);
  // printed and read back
  const Scenario p = loadScenarioString(scenarioYaml(s), "p.yaml");
  EXPECT_EQ(p.rig.hydrodynamic.dofs, expected);
  EXPECT_EQ(p.rig.hydrodynamic.radiation, RadiationModel::Convolution);
  auto expectError = [](const std::string& yaml, const std::string& part) {
    const std::string e = errorOf(yaml);
    EXPECT_NE(e.find(part), std::string::npos) << e;
  };
  expectError("platform:\n  dofs: [heave, bob]\n",
              "s.yaml:2:17: platform.dofs[1]: expected one of surge, sway, heave, roll, pitch, yaw, got 'bob'");
  expectError("platform:\n  dofs: [heave, pitch, heave]\n",
              "s.yaml:2:24: platform.dofs[2]: expected each DOF once, got heave twice");
  expectError("platform:\n  dofs: []\n", "s.yaml:2:9: platform.dofs: expected a non-empty list from surge, sway");
  expectError("platform:\n  dofs: heave\n", "s.yaml:2:9: platform.dofs: expected a non-empty list from surge");
  expectError("platform:\n  dofs: [heave]\n  initial_displacement: [0, 0, 1, 0, 0.1, 0]\n",
              "s.yaml:3:38: platform.initial_displacement[4]: expected 0 for the held DOF pitch (not in platform.dofs), got 0.1");
  expectError("platform:\n  mode: hydrodynamic\n  dofs: [heave]\n",
              "s.yaml:3:9: platform.dofs: expected all six DOFs with mode hydrodynamic");
  expectError("platform:\n  mode: hydrodynamic\n  radiation: convolution\n",
              "s.yaml:3:14: platform.radiation: expected state-space or none with mode hydrodynamic");
  expectError("platform:\n  radiation: fourier\n", "platform.radiation: expected one of state-space, convolution, none");
  expectError("platform:\n  hydrostatics: quadratic\n", "s.yaml:2:17: platform.hydrostatics: expected one of linear, nonlinear");
}

// A user's platform.mass applies in the rig (issue 12): it must balance the buoyancy with the
// pretension, at platform.mass.
TEST(Scenario, RigTakesTheUsersPlatformMass) {
  auto expectError = [](const std::string& yaml, const std::string& part) {
    const std::string e = errorOf(yaml);
    EXPECT_NE(e.find(part), std::string::npos) << e;
  };
  expectError("platform:\n  mode: hydrodynamic\n  mass: 2.0e7\n",
              "s.yaml:3:9: platform.mass: expected weight and buoyancy in balance at rest with the rig");
  EXPECT_EQ(errorOf("platform:\n  mode: hydrodynamic\n  mass: 2.0e7\n  pretension: auto\n"), "(no error)");
  // platform.displaced_volume (a database other than the bundled one): its buoyancy rho V balances
  // the mass without a pretension (rho V = 2.0e7 kg with rho = 1025 kg/m^3)
  EXPECT_EQ(errorOf("platform:\n  mode: hydrodynamic\n  mass: 2.0e7\n  displaced_volume: 19512.195121951219\n"),
            "(no error)");
  expectError("platform:\n  mode: hydrodynamic\n  mass: 2.0e7\n  displaced_volume: 19000\n",
              "s.yaml:3:9: platform.mass: expected weight and buoyancy in balance at rest with the rig");
  const Scenario s = loadScenarioString("platform:\n  displaced_volume: 19000\n", "s.yaml");
  EXPECT_EQ(vesselBody(s.rig.hydrodynamic, loadVesselDatabase(s.rig.hydrodynamic)).displaced_volume, 19000.0);
}

// Issue 16: extreme values refused at their key before anything runs (exit 2), not as a solver
// failure, bad_alloc or a message about another key.
TEST(Scenario, ExtremeValuesAreRefusedAtTheirKey) {
  auto has = [](const std::string& yaml, const std::string& expected) {
    const std::string e = errorOf(yaml);
    EXPECT_NE(e.find(expected), std::string::npos) << yaml << " -> " << e;
  };
  has("integrator: {method: cvode-bdf, max_order: 12}\n",
      "s.yaml:1:44: integrator.max_order: expected an integer in [0, 5]");
  EXPECT_EQ(errorOf("integrator: {method: cvode-adams, max_order: 12}\n"), "(no error)");
  has("ahc: {bandwidth: 1e300}\n", "ahc.bandwidth: expected a number in [0, 1000]");
  has("dsc: {piston_area: 4.9e-324}\n", "dsc.piston_area: expected an area > 0 m^2");
  has("waves: {period: 4.9e-324}\n", "waves.period: expected a period > 0 s");
  // the size of the request: rows, memory and disk against simulation.max_output_rows
  has("simulation: {output_step: 1e-9}\n",
      "s.yaml:1:27: simulation.output_step: duration 600 s / output_step 1e-09 s gives 600000000000 output rows (19200000 MB "
      "of memory, 150000000 MB of timeseries.csv), more than simulation.max_output_rows = 5000000");
  has("simulation: {duration: 1e300, output_step: 1}\n", "more than simulation.max_output_rows = 5000000");
  has("simulation: {output_step: 1e-300}\n", "more than simulation.max_output_rows");
  has("simulation: {duration: 600, output_step: 1e-5}\noutputs: {timeseries: false}\n",
      "gives 60000000 output rows (1920 MB of memory), more than");
  EXPECT_EQ(errorOf("simulation: {duration: 600, output_step: 1e-4, max_output_rows: 7000000}\n"), "(no error)");
  // a tiny APV factor is reported at dsc with both volumes, not blamed on the piston area
  has("dsc: {apv_factor: 1e-12}\n", "s.yaml:1:6: dsc: expected a gas volume that stays > 0 m^3 down to the lower end "
                                    "stop: apv_factor 1e-12 x vessels");
}
