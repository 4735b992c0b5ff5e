// Rig scenarios (YAML): one schema for a run of the heave compensation rig. Every key is
// documented in docs/scenario.md (unit, default, range). Strict: unknown keys and wrong types
// are errors; physically impossible values are found by validate(RigParams) and reported at
// the offending key as `file:line:column: key.path: expected ..., got ...`.
//
// The built-in default (the technical note's case: regular wave 4 m, 10 s, platform heave RAO
// 0.1491 m/m, prescribed motion, calibrated geometry) is Scenario{}; scenarioYaml() writes any
// scenario back as a complete, commented YAML file (examples/rig_default.yaml is
// scenarioYaml(Scenario{})).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "models/input/waves_input.hpp"
#include "models/input/yaml_input.hpp"
#include "models/rig/rig.hpp"
#include "models/rig/run.hpp"
#include "solver/integrator.hpp"

namespace heavesim {

/// Estimated cost of one output row, for the size check of a request (scenario.cpp): the samples
/// the analysis keeps (time, platform and crown heave, stroke) and a timeseries.csv line.
inline constexpr double kAnalysisBytesPerRow = 32.0;
inline constexpr double kTimeseriesBytesPerRow = 250.0;

struct Scenario {
  std::string name = "<built-in default>";  ///< file the scenario came from
  RigParams rig;
  std::string platform_mode = "prescribed";
  double duration = 600.0;       ///< simulated time, s
  double output_step = 0.05;     ///< output interval, s
  double analysis_start = 120.0; ///< start of the steady-state window for the first-harmonic amplitudes, s
  long max_output_rows = 5000000; ///< larger requests (duration / output_step + 1) are refused before running
  IntegratorOptions integrator;  ///< method, rtol, atol, dt (RK4 step), max_step
  /// integrator.method: auto (the default): `integrator.method` holds the rig's method (CVODE
  /// BDF) and platformOnlyIntegrator() resolves the floating platform's; false: the method given.
  bool integrator_auto = true;
  bool write_timeseries = true;
  RunChecks checks;              ///< ratings and thresholds of the run's warnings (section `checks`)
  SeaSpec sea;                   ///< waves.type and the keys of irregular seas and elevation records
  Scenario();
};

/// Parses and validates (InputError with file:line:column on any problem). Relative paths in
/// the scenario (kScenarioFileKeys) are taken relative to `base_dir` (the scenario file's
/// directory; empty: the working directory).
Scenario parseScenario(const InputNode& root, const std::string& base_dir = "");
Scenario loadScenarioFile(const std::string& path);
Scenario loadScenarioString(const std::string& text, const std::string& name);

/// The scenario keys that name files, each with its word for "no file" (none: the scalar RAO or
/// sea; bundled: the VolturnUS-S data shipped in hydro/data/volturnus_s).
struct ScenarioFileKey {
  const char* section;
  const char* key;
  const char* no_file;
};
inline constexpr ScenarioFileKey kScenarioFileKeys[] = {{"platform", "rao_file", "none"},
                                                        {"platform", "database", "bundled"},
                                                        {"platform", "mesh", "bundled"},
                                                        {"waves", "elevation_file", "none"}};

/// `root` with its relative file paths (kScenarioFileKeys; not their no-file word) made absolute
/// against `base_dir` as parseScenario reads them, so that the scenario, written elsewhere (a sweep
/// case's scenario.yaml in its case directory), names the same files. `name` names the result in
/// messages (InputNode::withSettings).
InputNode withAbsoluteFilePaths(const InputNode& root, const std::string& base_dir, const std::string& name);

/// `--set key.path=value` overrides applied to the YAML text before parsing: the value (YAML
/// syntax) replaces or adds the key. Errors in the value are reported as `--set key.path: ...`.
Scenario loadScenario(const std::string* path, const std::vector<std::string>& overrides);

/// The integrator of `heavesim platform` (the floating platform alone). With integrator.method:
/// auto it is CVODE Adams: the platform's 131 states are not stiff at the scenario tolerances
/// (Adams' fixed-point corrector converges in 2 RHS per step, fewer steps than BDF and no Newton
/// matrix: less integration CPU, as accurate; bench/README.md), unless an option of CVODE BDF is
/// set (linear_solver: dense or klu, stability_limit_detection: true): then CVODE BDF. An explicit
/// method is kept.
IntegratorOptions platformOnlyIntegrator(const Scenario& s);

/// The complete scenario as commented YAML (every key, SI units).
std::string scenarioYaml(const Scenario& s);

}  // namespace heavesim
