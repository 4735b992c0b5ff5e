#include "models/scenario.hpp"

#include <cmath>
#include <sstream>

namespace heavesim {

namespace {

void get(const InputNode& n, const char* key, double& v) {
  if (auto c = n.optional(key)) v = c->asDouble();
}
/// A number in [lo, hi]: bounds that keep derived quantities (the gains from a bandwidth) finite.
void get(const InputNode& n, const char* key, double& v, double lo, double hi) {
  if (auto c = n.optional(key)) v = c->asDouble(lo, hi);
}
void get(const InputNode& n, const char* key, bool& v) {
  if (auto c = n.optional(key)) v = c->asBool();
}
std::optional<InputNode> section(const InputNode& root, const char* key) {
  auto n = root.optional(key);
  if (n && !n->isMap()) n->fail("a map");
  return n;
}

void parseSection(const InputNode& n, DrillStringSection& s) {
  if (!n.isMap()) n.fail("a map");
  n.checkKeys({"length", "linear_mass", "steel_area"});
  get(n, "length", s.length);
  get(n, "linear_mass", s.linear_mass);
  get(n, "steel_area", s.steel_area);
}

/// drill_string.elastic (the elastic string's own parameters; used with drill_string.model elastic).
void parseElasticString(const InputNode& n, ElasticStringParams& e) {
  if (!n.isMap()) n.fail("a map");
  n.checkKeys({"segments", "youngs_modulus", "drill_line_stiffness", "drill_line_damping", "linear_drag",
               "quadratic_drag", "rayleigh_alpha", "rayleigh_beta", "bottom", "bottom_mass", "weight_on_bit",
               "contact_stiffness", "contact_damping"});
  if (auto c = n.optional("segments")) e.segments = static_cast<int>(c->asInt(1, kMaxStringSegments));
  get(n, "youngs_modulus", e.youngs_modulus);
  get(n, "drill_line_stiffness", e.drill_line_stiffness);
  get(n, "drill_line_damping", e.drill_line_damping);
  get(n, "linear_drag", e.linear_drag);
  get(n, "quadratic_drag", e.quadratic_drag);
  get(n, "rayleigh_alpha", e.rayleigh_alpha);
  get(n, "rayleigh_beta", e.rayleigh_beta);
  if (auto c = n.optional("bottom"))
    e.bottom = c->asChoice({"off_bottom", "on_bottom"}) == "on_bottom" ? StringBottom::OnBottom : StringBottom::OffBottom;
  get(n, "bottom_mass", e.bottom_mass);
  get(n, "weight_on_bit", e.weight_on_bit);
  get(n, "contact_stiffness", e.contact_stiffness);
  get(n, "contact_damping", e.contact_damping);
}

/// Reports a RigParameterError at the key it names (or at the closest enclosing key present).
[[noreturn]] void reportAt(const InputNode& root, const RigParameterError& e) {
  InputNode node = root;
  std::string rest = e.field;
  while (!rest.empty()) {
    const size_t dot = rest.find('.');
    const std::string key = rest.substr(0, dot);
    if (!node.isMap() || !node.has(key)) break;
    node = node[key];
    rest = dot == std::string::npos ? std::string() : rest.substr(dot + 1);
  }
  if (rest.empty()) node.failMessage(e.message);
  node.failMessage(rest + " (default or derived value): " + e.message);
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

Scenario::Scenario() {
  integrator.method = Method::CvodeBdf;
  integrator.rtol = 1e-8;
  integrator.atol = 1e-9;
  integrator.dt = 1e-3;
  // IDA on the rig: a tighter corrector than IDA's 0.33 halves the steps (bench/README.md)
  integrator.ida_nonlinear_convergence = 0.03;
}

Scenario parseScenario(const InputNode& root) {
  Scenario s;
  s.name = "";
  if (!root.isMap()) root.fail("a map of scenario sections");
  root.checkKeys({"platform", "waves", "dsc", "geometry", "end_stops", "friction", "ahc", "drill_string", "masses",
                  "gravity", "simulation", "integrator", "outputs"});
  RigParams& r = s.rig;
  if (auto n = section(root, "platform")) {
    n->checkKeys({"mode", "heave_rao", "phase", "ramp_duration", "crown_height", "radiation", "hydrostatics"});
    if (auto m = n->optional("mode")) s.platform_mode = m->asChoice({"prescribed", "hydrodynamic"});
    get(*n, "heave_rao", r.platform.heave_rao);
    get(*n, "phase", r.platform.phase);
    get(*n, "ramp_duration", r.platform.ramp_duration);
    HydroPlatformSpec& h = r.hydrodynamic;
    get(*n, "crown_height", h.crown_height);
    if (auto c = n->optional("radiation"))
      h.radiation = c->asChoice({"state-space", "none"}) == "none" ? RadiationModel::None : RadiationModel::StateSpace;
    if (auto c = n->optional("hydrostatics"))
      h.hydrostatics =
          c->asChoice({"linear", "nonlinear"}) == "linear" ? HydrostaticsModel::Linear : HydrostaticsModel::Nonlinear;
  }
  r.hydrodynamic.enabled = s.platform_mode == "hydrodynamic";
  if (auto n = section(root, "waves")) {
    n->checkKeys({"enabled", "amplitude", "period", "heading"});
    get(*n, "enabled", r.platform.waves);
    get(*n, "amplitude", r.platform.amplitude);
    get(*n, "period", r.platform.period);
    get(*n, "heading", r.hydrodynamic.wave_heading);
  }
  if (auto n = section(root, "dsc")) {
    n->checkKeys({"piston_area", "cylinder_gas_volume", "vessel_volumes", "apv_factor", "polytropic_exponent",
                  "reference_pressure", "initial_stroke"});
    get(*n, "piston_area", r.gas.piston_area);
    get(*n, "cylinder_gas_volume", r.gas.cylinder_gas_volume);
    if (auto v = n->optional("vessel_volumes")) r.gas.vessel_volumes = v->asDoubles();
    get(*n, "apv_factor", r.gas.apv_factor);
    get(*n, "polytropic_exponent", r.gas.polytropic_exponent);
    get(*n, "reference_pressure", r.gas.reference_pressure);
    get(*n, "initial_stroke", r.initial_stroke);
  }
  if (auto n = section(root, "geometry")) {
    n->checkKeys({"cylinder_crown_pin_x", "cylinder_offset", "cylinder_height", "rocker_derrick_pin_x",
                  "rocker_derrick_pin_z", "rocker_crown_pin_x", "rocker_crown_pin_z", "rocker_lower_length",
                  "rocker_upper_length"});
    RigGeometry& g = r.geometry;
    get(*n, "cylinder_crown_pin_x", g.cylinder_crown_pin_x);
    get(*n, "cylinder_offset", g.cylinder_offset);
    get(*n, "cylinder_height", g.cylinder_height);
    get(*n, "rocker_derrick_pin_x", g.rocker_derrick_pin_x);
    get(*n, "rocker_derrick_pin_z", g.rocker_derrick_pin_z);
    get(*n, "rocker_crown_pin_x", g.rocker_crown_pin_x);
    get(*n, "rocker_crown_pin_z", g.rocker_crown_pin_z);
    get(*n, "rocker_lower_length", g.rocker_lower_length);
    get(*n, "rocker_upper_length", g.rocker_upper_length);
  }
  if (auto n = section(root, "end_stops")) {
    n->checkKeys({"lower_limit", "upper_limit", "stiffness", "damping", "damping_depth"});
    get(*n, "lower_limit", r.end_stops.lower_limit);
    get(*n, "upper_limit", r.end_stops.upper_limit);
    get(*n, "stiffness", r.end_stops.stiffness);
    get(*n, "damping", r.end_stops.damping);
    get(*n, "damping_depth", r.end_stops.damping_depth);
  }
  if (auto n = section(root, "friction")) {
    n->checkKeys({"enabled", "coulomb_fraction", "static_ratio", "stribeck_velocity", "viscous_coefficient",
                  "smoothing_velocity"});
    get(*n, "enabled", r.friction_enabled);
    get(*n, "coulomb_fraction", r.friction.coulomb_fraction);
    get(*n, "static_ratio", r.friction.static_ratio);
    get(*n, "stribeck_velocity", r.friction.stribeck_velocity);
    get(*n, "viscous_coefficient", r.friction.viscous_coefficient);
    get(*n, "smoothing_velocity", r.friction.smoothing_velocity);
  }
  if (auto n = section(root, "ahc")) {
    n->checkKeys({"enabled", "force_limit", "actuator_time_constant", "bandwidth", "damping_ratio", "proportional_gain",
                  "integral_gain", "derivative_gain", "feedforward_position_gain", "feedforward_velocity_gain",
                  "feedforward_acceleration_gain", "anti_windup_time", "friction_compensation"});
    AhcParams& a = r.ahc.params;
    get(*n, "enabled", a.enabled);
    get(*n, "force_limit", a.force_limit);
    get(*n, "actuator_time_constant", a.actuator_time_constant);
    get(*n, "bandwidth", r.ahc.bandwidth_hz, 0.0, 1e3);
    get(*n, "damping_ratio", r.ahc.damping_ratio);
    get(*n, "proportional_gain", a.proportional_gain);
    get(*n, "integral_gain", a.integral_gain);
    get(*n, "derivative_gain", a.derivative_gain);
    get(*n, "feedforward_position_gain", a.feedforward_position_gain);
    get(*n, "feedforward_velocity_gain", a.feedforward_velocity_gain);
    get(*n, "feedforward_acceleration_gain", a.feedforward_acceleration_gain);
    get(*n, "anti_windup_time", a.anti_windup_time);
    get(*n, "friction_compensation", a.friction_compensation);
  }
  if (auto n = section(root, "drill_string")) {
    n->checkKeys({"model", "drill_pipe", "heavy_weight_pipe", "drill_collars", "steel_density", "mud_density", "elastic"});
    DrillStringParams& d = r.drill_string;
    if (auto c = n->optional("model"))
      r.string_model = c->asChoice({"rigid", "elastic"}) == "elastic" ? DrillStringModel::Elastic : DrillStringModel::Rigid;
    if (auto c = n->optional("elastic")) parseElasticString(*c, r.elastic_string);
    if (auto c = n->optional("drill_pipe")) parseSection(*c, d.drill_pipe);
    if (auto c = n->optional("heavy_weight_pipe")) parseSection(*c, d.heavy_weight_pipe);
    if (auto c = n->optional("drill_collars")) parseSection(*c, d.drill_collars);
    get(*n, "steel_density", d.steel_density);
    get(*n, "mud_density", d.mud_density);
  }
  if (auto n = section(root, "masses")) {
    n->checkKeys({"crown_block", "ahc_rod", "cylinder_tube", "cylinder_rod", "rocker_link", "top_drive",
                  "travelling_block"});
    get(*n, "crown_block", r.masses.crown_block);
    get(*n, "ahc_rod", r.masses.ahc_rod);
    get(*n, "cylinder_tube", r.masses.cylinder_tube);
    get(*n, "cylinder_rod", r.masses.cylinder_rod);
    get(*n, "rocker_link", r.masses.rocker_link);
    get(*n, "top_drive", r.drill_string.top_drive_mass);
    get(*n, "travelling_block", r.drill_string.travelling_block_mass);
  }
  get(root, "gravity", r.drill_string.gravity);
  if (auto n = section(root, "simulation")) {
    n->checkKeys({"duration", "output_step", "analysis_start", "max_output_rows"});
    if (auto c = n->optional("duration")) s.duration = c->asPositive();
    if (auto c = n->optional("output_step")) s.output_step = c->asPositive();
    if (auto c = n->optional("analysis_start")) s.analysis_start = c->asDouble(0.0, 1e300);
    if (auto c = n->optional("max_output_rows")) s.max_output_rows = c->asInt(1, 1000000000);
  }
  if (auto n = section(root, "integrator")) {
    n->checkKeys({"method", "rtol", "atol", "rk4_step", "max_step", "max_steps", "linear_solver",
                  "multiplier_atol", "nonlinear_convergence", "max_order", "stability_limit_detection",
                  "baumgarte_alpha", "baumgarte_beta"});
    if (auto c = n->optional("method"))
      s.integrator.method = parseMethod(c->asChoice({"rk4", "cvode-adams", "cvode-bdf", "ida"}));
    if (auto c = n->optional("rtol")) s.integrator.rtol = c->asPositive();
    if (auto c = n->optional("atol")) s.integrator.atol = c->asPositive();
    if (auto c = n->optional("rk4_step")) s.integrator.dt = c->asPositive();
    if (auto c = n->optional("max_step")) s.integrator.max_step = c->asDouble(0.0, 1e300);
    if (auto c = n->optional("max_steps")) s.integrator.max_steps = c->asInt(1, 1000000000);
    if (auto c = n->optional("linear_solver")) {
      s.integrator.linear_solver = c->asChoice({"dense", "klu"}) == "klu" ? LinearSolver::Klu : LinearSolver::Dense;
      // KLU factors the Newton matrix of CVODE BDF (the ODE form's sparse pattern) or of IDA (the DAE's)
      if (s.integrator.linear_solver == LinearSolver::Klu && s.integrator.method != Method::Ida &&
          s.integrator.method != Method::CvodeBdf)
        c->failMessage(std::string("expected dense with method ") + methodName(s.integrator.method) +
                       " (klu needs method cvode-bdf or ida), got klu");
    }
    if (auto c = n->optional("multiplier_atol")) s.integrator.multiplier_atol = c->asPositive();
    if (auto c = n->optional("nonlinear_convergence")) s.integrator.ida_nonlinear_convergence = c->asDouble(1e-6, 1.0);
    if (auto c = n->optional("max_order")) {
      // CVODE's BDF and IDA stop at order 5, Adams at 12 (CV_ILL_INPUT past that)
      const bool adams = s.integrator.method == Method::CvodeAdams || s.integrator.method == Method::RK4;
      s.integrator.max_order = static_cast<int>(c->asInt(0, adams ? 12 : 5));
    }
    get(*n, "stability_limit_detection", s.integrator.stability_limit_detection);
    if (s.integrator.stability_limit_detection && s.integrator.method != Method::CvodeBdf)
      (*n)["stability_limit_detection"].failMessage(std::string("expected false with integrator.method ") +
                                                    methodName(s.integrator.method) +
                                                    " (stability limit detection is a CVODE BDF option), got true");
    get(*n, "baumgarte_alpha", r.baumgarte_alpha);
    get(*n, "baumgarte_beta", r.baumgarte_beta);
  }
  if (auto n = section(root, "outputs")) {
    n->checkKeys({"timeseries"});
    get(*n, "timeseries", s.write_timeseries);
  }
  if (const double rows = std::floor(s.duration / s.output_step) + 1.0; !(rows <= static_cast<double>(s.max_output_rows))) {
    // the request's size before anything runs: rows, the analysis' memory, timeseries.csv on disk
    const auto n = root.optional("simulation");
    const InputNode at = !n ? root : n->has("output_step") ? (*n)["output_step"] : n->has("duration") ? (*n)["duration"] : *n;
    at.failMessage("duration " + fmt(s.duration) + " s / output_step " + fmt(s.output_step) + " s gives " + fmt(rows) +
                   " output rows (" + fmt(rows * kAnalysisBytesPerRow / 1e6) + " MB of memory" +
                   (s.write_timeseries ? ", " + fmt(rows * kTimeseriesBytesPerRow / 1e6) + " MB of timeseries.csv"
                                       : std::string()) +
                   "), more than simulation.max_output_rows = " + std::to_string(s.max_output_rows) +
                   " (raise it, or choose a larger output_step)");
  }
  if (auto n = root.optional("simulation"); n && s.analysis_start >= s.duration) {
    const InputNode at = n->has("analysis_start") ? (*n)["analysis_start"] : *n;
    at.failMessage("expected analysis_start (" + fmt(s.analysis_start) + " s) before the end of the run (duration " +
                   fmt(s.duration) + " s)");
  }
  try {
    validate(s.rig);
    RigParams mechanism = s.rig;
    mechanism.hydrodynamic.enabled = false;  // the platform's database and radiation fit are loaded by the run
    Rig rig(mechanism);                      // assembly and static balance (cheap)
    if (s.rig.hydrodynamic.enabled) validateHydrodynamicPlatform(s.rig);
  } catch (const RigParameterError& e) {
    reportAt(root, e);
  }
  return s;
}

Scenario loadScenarioFile(const std::string& path) {
  Scenario s = parseScenario(InputNode::loadFile(path));
  s.name = path;
  return s;
}

Scenario loadScenarioString(const std::string& text, const std::string& name) {
  Scenario s = parseScenario(InputNode::loadString(text, name));
  s.name = name;
  return s;
}

Scenario loadScenario(const std::string* path, const std::vector<std::string>& overrides) {
  if (overrides.empty()) {
    if (path) return loadScenarioFile(*path);
    Scenario s;
    validate(s.rig);
    return s;
  }
  // parse the base document (for its syntax errors), then graft the overrides into its tree
  const std::string name = (path ? *path : std::string("<built-in default>")) + " with --set";
  InputNode base = path ? InputNode::loadFile(*path) : InputNode::loadString(scenarioYaml(Scenario{}), name);
  YAML::Node root = YAML::Clone(base.raw());
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set " + o + ": expected key.path=value, got '" + o + "'");
    const std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    YAML::Node v;
    try {
      v = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      throw InputError("--set " + key + ": expected a YAML value, got '" + value + "' (" + e.msg + ")");
    }
    std::vector<std::string> parts;
    for (size_t b = 0;;) {
      const size_t d = key.find('.', b);
      parts.push_back(key.substr(b, d == std::string::npos ? std::string::npos : d - b));
      if (d == std::string::npos) break;
      b = d + 1;
    }
    std::vector<YAML::Node> chain{root};
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next = chain.back()[parts[i]];
      if (!next.IsDefined() || next.IsNull()) {
        chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next = chain.back()[parts[i]];
      }
      if (!next.IsMap()) throw InputError("--set " + key + ": expected a key inside a map, got '" + parts[i] + "' (not a map)");
      chain.push_back(next);
    }
    chain.back()[parts.back()] = v;
  }
  Scenario s = parseScenario(InputNode(root, "", std::make_shared<const std::string>(name)));
  s.name = name;
  return s;
}

std::string scenarioYaml(const Scenario& s) {
  const RigParams& r = s.rig;
  const RigGeometry& g = r.geometry;
  const DrillStringParams& d = r.drill_string;
  const AhcParams& a = r.ahc.params;
  const ElasticStringParams& e = r.elastic_string;
  auto b = [](bool v) { return v ? "true" : "false"; };
  auto sec = [&](const DrillStringSection& x) {
    return "{length: " + fmt(x.length) + ", linear_mass: " + fmt(x.linear_mass) + ", steel_area: " + fmt(x.steel_area) + "}";
  };
  std::ostringstream o;
  o << "# heavesim rig scenario (every key: docs/scenario.md). SI units; all keys optional.\n"
       "platform:\n"
       "  mode: " << s.platform_mode << "            # prescribed: heave = RAO x wave | hydrodynamic: floating platform body\n"
       "  heave_rao: " << fmt(r.platform.heave_rao) << "          # platform heave amplitude / wave amplitude, m/m (prescribed)\n"
       "  phase: " << fmt(r.platform.phase) << "                 # rad (prescribed: of the heave; hydrodynamic: of the wave)\n"
       "  ramp_duration: " << fmt(r.platform.ramp_duration) << "        # smooth start of the motion (hydrodynamic: of the wave), s\n"
       "  crown_height: " << fmt(r.hydrodynamic.crown_height) << "         # hydrodynamic: crown block at mid-stroke above the still-water plane, m\n"
       "  radiation: " << (r.hydrodynamic.radiation == RadiationModel::None ? "none" : "state-space")
    << "     # hydrodynamic: state-space | none\n"
       "  hydrostatics: " << (r.hydrodynamic.hydrostatics == HydrostaticsModel::Linear ? "linear" : "nonlinear")
    << "       # hydrodynamic: linear | nonlinear (hull mesh)\n"
       "waves:\n"
       "  enabled: " << b(r.platform.waves) << "             # false: platform at rest (static balance)\n"
       "  amplitude: " << fmt(r.platform.amplitude) << "              # regular wave amplitude, m\n"
       "  period: " << fmt(r.platform.period) << "                # s\n"
       "  heading: " << fmt(r.hydrodynamic.wave_heading) << "                # hydrodynamic: propagation direction from the x axis, rad\n"
       "dsc:                       # drill string compensator: two cylinders on one gas circuit\n"
       "  piston_area: " << fmt(r.gas.piston_area) << "    # A_C of each cylinder, m^2 (calibrated)\n"
       "  cylinder_gas_volume: " << fmt(r.gas.cylinder_gas_volume) << "     # gas in each cylinder at mid-stroke, m^3\n"
       "  vessel_volumes: [";
  for (size_t i = 0; i < r.gas.vessel_volumes.size(); ++i) o << (i ? ", " : "") << fmt(r.gas.vessel_volumes[i]);
  o << "]    # air pressure vessels at factor 1, m^3\n"
       "  apv_factor: " << fmt(r.gas.apv_factor) << "             # multiplies the vessel volumes, -\n"
       "  polytropic_exponent: " << fmt(r.gas.polytropic_exponent) << "  # n, 1 (isothermal) .. 1.4 (adiabatic)\n"
       "  reference_pressure: " << fmt(r.gas.reference_pressure) << "     # p_G0 at mid-stroke, Pa (0: static balance)\n"
       "  initial_stroke: " << fmt(r.initial_stroke) << "         # s(0), crown block above mid-stroke, m\n"
       "geometry:                  # platform frame, origin: crown-block pin at mid-stroke, m\n"
       "  cylinder_crown_pin_x: " << fmt(g.cylinder_crown_pin_x) << "\n"
       "  cylinder_offset: " << fmt(g.cylinder_offset) << "   # derrick pin outward of the crown pin (calibrated)\n"
       "  cylinder_height: " << fmt(g.cylinder_height) << "       # derrick pin below the crown pin at mid-stroke\n"
       "  rocker_derrick_pin_x: " << fmt(g.rocker_derrick_pin_x) << "\n"
       "  rocker_derrick_pin_z: " << fmt(g.rocker_derrick_pin_z) << "\n"
       "  rocker_crown_pin_x: " << fmt(g.rocker_crown_pin_x) << "\n"
       "  rocker_crown_pin_z: " << fmt(g.rocker_crown_pin_z) << "\n"
       "  rocker_lower_length: " << fmt(g.rocker_lower_length) << "\n"
       "  rocker_upper_length: " << fmt(g.rocker_upper_length) << "\n"
       "end_stops:                 # on the stroke (crown block relative to the derrick)\n"
       "  lower_limit: " << fmt(r.end_stops.lower_limit) << "         # m\n"
       "  upper_limit: " << fmt(r.end_stops.upper_limit) << "          # m\n"
       "  stiffness: " << fmt(r.end_stops.stiffness) << "          # N/m\n"
       "  damping: " << fmt(r.end_stops.damping) << "            # N s/m\n"
       "  damping_depth: " << fmt(r.end_stops.damping_depth) << "       # m\n"
       "friction:                  # seal friction of each cylinder (Stribeck, smoothed)\n"
       "  enabled: " << b(r.friction_enabled) << "\n"
       "  coulomb_fraction: " << fmt(r.friction.coulomb_fraction) << "     # Coulomb force / static axial load of the cylinder, -\n"
       "  static_ratio: " << fmt(r.friction.static_ratio) << "          # breakaway / Coulomb, -\n"
       "  stribeck_velocity: " << fmt(r.friction.stribeck_velocity) << "    # m/s\n"
       "  viscous_coefficient: " << fmt(r.friction.viscous_coefficient) << " # N s/m\n"
       "  smoothing_velocity: " << fmt(r.friction.smoothing_velocity) << " # m/s\n"
       "ahc:                       # active heave compensator on the earth-fixed crown-block heave\n"
       "  enabled: " << b(a.enabled) << "\n"
       "  force_limit: " << fmt(a.force_limit) << "        # N\n"
       "  actuator_time_constant: " << fmt(a.actuator_time_constant) << " # s\n"
       "  bandwidth: " << fmt(r.ahc.bandwidth_hz) << "            # PD tuning on the moving mass, Hz (0: the gains below)\n"
       "  damping_ratio: " << fmt(r.ahc.damping_ratio) << "        # -\n"
       "  proportional_gain: " << fmt(a.proportional_gain) << "      # N/m (bandwidth 0 only)\n"
       "  integral_gain: " << fmt(a.integral_gain) << "          # N/(m s)\n"
       "  derivative_gain: " << fmt(a.derivative_gain) << "        # N s/m (bandwidth 0 only)\n"
       "  feedforward_position_gain: " << fmt(a.feedforward_position_gain) << "      # N/m\n"
       "  feedforward_velocity_gain: " << fmt(a.feedforward_velocity_gain) << "      # N s/m\n"
       "  feedforward_acceleration_gain: " << fmt(a.feedforward_acceleration_gain) << "  # kg\n"
       "  anti_windup_time: " << fmt(a.anti_windup_time) << "       # s (0: off)\n"
       "  friction_compensation: " << fmt(a.friction_compensation) << "  # gain on the seal friction model, - (0: off, 1: cancelled)\n"
       "drill_string:              # string in mud below the hook\n"
       "  model: " << (r.string_model == DrillStringModel::Elastic ? "elastic" : "rigid")
    << "            # rigid: bodies fixed below the crown block | elastic: axial lumped masses on the drill line\n"
       "  drill_pipe: " << sec(d.drill_pipe) << "\n"
       "  heavy_weight_pipe: " << sec(d.heavy_weight_pipe) << "\n"
       "  drill_collars: " << sec(d.drill_collars) << "\n"
       "  steel_density: " << fmt(d.steel_density) << "      # kg/m^3\n"
       "  mud_density: " << fmt(d.mud_density) << "        # kg/m^3\n"
       "  elastic:                 # used with model: elastic\n"
       "    segments: " << e.segments << "           # N lumped segments (>= 1 per non-empty section)\n"
       "    youngs_modulus: " << fmt(e.youngs_modulus) << "   # steel E, Pa\n"
       "    drill_line_stiffness: " << fmt(e.drill_line_stiffness) << "  # crown block to travelling block, N/m\n"
       "    drill_line_damping: " << fmt(e.drill_line_damping) << "      # N s/m\n"
       "    linear_drag: " << fmt(e.linear_drag) << "            # mud drag, N s/m per m of string\n"
       "    quadratic_drag: " << fmt(e.quadratic_drag) << "       # N s^2/m^2 per m of string\n"
       "    rayleigh_alpha: " << fmt(e.rayleigh_alpha) << "         # mass-proportional damping, 1/s\n"
       "    rayleigh_beta: " << fmt(e.rayleigh_beta) << "          # Kelvin-Voigt (stiffness-proportional) damping, s\n"
       "    bottom: " << (e.bottom == StringBottom::OnBottom ? "on_bottom" : "off_bottom")
    << "        # off_bottom (free bit) | on_bottom (bit-rock contact)\n"
       "    bottom_mass: " << fmt(e.bottom_mass) << "            # tip mass at the bit, kg\n"
       "    weight_on_bit: " << fmt(e.weight_on_bit) << "          # static weight on bit (on_bottom), N\n"
       "    contact_stiffness: " << fmt(e.contact_stiffness) << "  # bit-rock contact, N/m\n"
       "    contact_damping: " << fmt(e.contact_damping) << "        # N s/m\n"
       "masses:                    # kg\n"
       "  crown_block: " << fmt(r.masses.crown_block) << "\n"
       "  ahc_rod: " << fmt(r.masses.ahc_rod) << "\n"
       "  cylinder_tube: " << fmt(r.masses.cylinder_tube) << "       # each\n"
       "  cylinder_rod: " << fmt(r.masses.cylinder_rod) << "        # each\n"
       "  rocker_link: " << fmt(r.masses.rocker_link) << "          # each of four\n"
       "  top_drive: " << fmt(d.top_drive_mass) << "\n"
       "  travelling_block: " << fmt(d.travelling_block_mass) << "\n"
       "gravity: " << fmt(d.gravity) << "           # m/s^2\n"
       "simulation:\n"
       "  duration: " << fmt(s.duration) << "              # s\n"
       "  output_step: " << fmt(s.output_step) << "           # s\n"
       "  analysis_start: " << fmt(s.analysis_start) << "        # steady-state window for the amplitudes starts here, s\n"
       "  max_output_rows: " << s.max_output_rows << "   # refuse runs with more output rows (duration / output_step)\n"
       "integrator:\n"
       "  method: " << methodName(s.integrator.method) << "          # rk4 | cvode-adams | cvode-bdf | ida\n"
       "  rtol: " << fmt(s.integrator.rtol) << "                # CVODE / IDA relative tolerance\n"
       "  atol: " << fmt(s.integrator.atol) << "                # CVODE / IDA absolute tolerance (state units)\n"
       "  rk4_step: " << fmt(s.integrator.dt) << "           # s\n"
       "  max_step: " << fmt(s.integrator.max_step) << "              # CVODE / IDA maximum step, s (0: unlimited)\n"
       "  max_steps: " << s.integrator.max_steps << "         # CVODE / IDA maximum internal steps per output interval\n"
       "  linear_solver: " << (s.integrator.linear_solver == LinearSolver::Klu ? "klu" : "dense")
    << "      # Newton-matrix solver of cvode-bdf and ida: dense | klu (sparse pattern, colored differences)\n"
       "  multiplier_atol: " << fmt(s.integrator.multiplier_atol)
    << "      # ida: absolute tolerance of the multipliers lambda (N, N m) and mu (m, rad)\n"
       "  nonlinear_convergence: " << fmt(s.integrator.ida_nonlinear_convergence)
    << "  # ida: Newton convergence coefficient, -\n"
       "  max_order: " << s.integrator.max_order << "             # CVODE maximum order (0: 5 BDF, 12 Adams)\n"
       "  stability_limit_detection: " << b(s.integrator.stability_limit_detection)
    << "  # CVODE BDF: lower the order on weakly damped oscillatory modes\n"
       "  baumgarte_alpha: " << fmt(r.baumgarte_alpha) << "       # constraint stabilisation, 1/s\n"
       "  baumgarte_beta: " << fmt(r.baumgarte_beta) << "        # 1/s\n"
       "outputs:\n"
       "  timeseries: " << b(s.write_timeseries) << "          # write timeseries.csv\n";
  return o.str();
}

}  // namespace heavesim
