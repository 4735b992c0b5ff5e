#include "models/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <iterator>
#include <filesystem>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "hydro/errors.hpp"
#include "hydro/io/rao_file.hpp"
#include "models/vessel/vessel.hpp"
#include "solver/format.hpp"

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

/// A file path from the scenario (resolvePath: relative to base_dir, made absolute); the file must exist.
std::string existingPath(const InputNode& n, const std::string& base_dir) {
  const std::string full = resolvePath(n.asString(), base_dir);
  if (!std::filesystem::is_regular_file(full)) n.failMessage("expected an existing file, got '" + full + "' (not found)");
  return full;
}

/// A WAMIT .1 database with its .3 and .hst beside it.
std::string wamitDatabase(const InputNode& n, const std::string& base_dir) {
  const std::string path_1 = existingPath(n, base_dir);
  const std::string stem = path_1.size() > 2 && path_1.compare(path_1.size() - 2, 2, ".1") == 0
                               ? path_1.substr(0, path_1.size() - 2)
                               : std::string();
  if (stem.empty()) n.failMessage("expected a WAMIT .1 file, got '" + path_1 + "'");
  for (const char* ext : {".3", ".hst"})
    if (!std::filesystem::is_regular_file(stem + ext))
      n.failMessage("expected " + stem + ext + " beside the WAMIT database " + path_1 + " (not found)");
  return path_1;
}

/// 6 numbers (a diagonal) or 36 (a full matrix, row by row) in WAMIT order.
Mat6 matrix6(const InputNode& n) {
  if (!n.isSequence() || (n.size() != 6 && n.size() != 36)) n.fail("a list of 6 (diagonal) or 36 (row by row) numbers");
  const std::vector<double> v = n.asDoubles();
  Mat6 m = Mat6::Zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (v.size() == 36) m(i, j) = v[6 * i + j];
  if (v.size() == 6) m.diagonal() = Eigen::Map<const Vec6>(v.data());
  return m;
}

/// Additional damping: positive semi-definite (it must not feed energy in).
Mat6 damping6(const InputNode& n) {
  const Mat6 B = matrix6(n);
  const Mat6 Bs = 0.5 * (B + B.transpose());
  if (Eigen::SelfAdjointEigenSolver<Mat6>(Bs).eigenvalues().minCoeff() < -1e-9 * (1.0 + Bs.norm()))
    n.failMessage("expected a positive semi-definite damping matrix (it would feed energy in)");
  return B;
}

/// Rotational inertia [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the centre of mass: positive definite.
Mat3 inertia3(const InputNode& n) {
  if (!n.isSequence() || n.size() != 6) n.fail("a list of 6 numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]");
  const std::vector<double> v = n.asDoubles();
  Mat3 I;
  I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  if (!I.allFinite() || Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues().minCoeff() <= 0.0)
    n.failMessage("expected a positive-definite inertia matrix (kg m^2)");
  return I;
}

std::string fmt(double v) { return shortest(v); }

/// platform.rao_file (none: heave_rao): the table, read and checked against the sea's period and
/// heading; its path made absolute (the effective scenario is written elsewhere).
void loadRaoFile(const InputNode& root, const InputNode& n, const std::string& base_dir, RigParams& r) {
  if (n.isScalar() && n.asString() == "none") return;
  const std::string path = existingPath(n, base_dir);
  std::shared_ptr<RaoFile> table;
  try {
    table = std::make_shared<RaoFile>(readRaoFile(path));
  } catch (const HydroInputError& e) {
    n.failMessage(std::string("expected a readable RAO table (the CSV of heavesim hydro rao), got ") + e.what());
  }
  const PlatformMotion& w = r.platform;
  if (w.waves && w.amplitude > 0.0 && std::isfinite(w.period) && w.period > 0.0) {
    const std::string gap = table->coverage(w.period, r.hydrodynamic.wave_heading);
    if (!gap.empty()) {
      const auto waves = root.optional("waves");
      const bool at_period = gap.rfind("period", 0) == 0 && waves && waves->has("period");
      const bool at_heading = gap.rfind("heading", 0) == 0 && waves && waves->has("heading");
      const InputNode at = at_period ? (*waves)["period"] : at_heading ? (*waves)["heading"] : n;
      at.failMessage("expected a sea inside the RAO table " + path + " (platform.rao_file), got " + gap);
    }
  }
  r.platform.rao_file = path;
  r.platform.rao_table = std::move(table);
}

/// The analysis grid (models/rig_run.hpp) and the RK4 steps must stay within their limits: a
/// wave period far below the contact period, a huge duration or a tiny RK4 step is refused here,
/// with the figures, before anything runs.
void checkRunSize(const InputNode& root, const Scenario& s, double moving_mass) {
  const double dt_a = analysisStep(s.rig, moving_mass), samples = s.duration / dt_a;
  auto at = [&](const char* section, const char* key) {
    auto n = root.optional(section);
    return n && n->has(key) ? (*n)[key] : n ? *n : root;
  };
  if (!(samples <= kMaxAnalysisSamples)) {
    const bool period = root.optional("waves") && root["waves"].has("period");
    at(period ? "waves" : "simulation", period ? "period" : "duration")
        .failMessage("expected a run of at most " + fmt(kMaxAnalysisSamples) + " analysis samples, got " +
                     fmt(std::ceil(samples)) + " (one every " + fmt(dt_a) + " s, 1/64 of the wave period " +
                     fmt(s.rig.platform.period) + " s or 1/4 of the end-stop contact period, over " + fmt(s.duration) +
                     " s)");
  }
  if (s.integrator.method == Method::RK4 && !(s.duration / s.integrator.dt <= kMaxRk4Steps))
    at("integrator", "rk4_step")
        .failMessage("expected an RK4 step giving at most " + fmt(kMaxRk4Steps) + " steps over " + fmt(s.duration) +
                     " s, got " + fmt(s.integrator.dt) + " s (" + fmt(std::ceil(s.duration / s.integrator.dt)) +
                     " steps)");
}

std::string list(const double* v, int n) {
  std::string o = "[";
  for (int i = 0; i < n; ++i) o += (i ? ", " : "") + fmt(v[i]);
  return o + "]";
}

/// 6 numbers if diagonal, else 36 row by row.
std::string matrixYaml(const Mat6& m) {
  if ((m - Mat6(m.diagonal().asDiagonal())).isZero(0.0)) {
    const Vec6 d = m.diagonal();
    return list(d.data(), 6);
  }
  const Eigen::Matrix<double, 6, 6, Eigen::RowMajor> r = m;
  return list(r.data(), 36);
}

std::string dofsYaml(const DofMask& dofs) {
  std::string o = "[";
  for (int d = 0; d < 6; ++d)
    if (dofs[d]) o += std::string(o.size() > 1 ? ", " : "") + kDofNames[d];
  return o + "]";
}

/// The hydrodynamic platform's body keys with the numbers in use (the drilling variant's unless
/// overridden). The database is loaded to derive them; if it cannot be, the keys are left out.
std::string platformBodyYaml(const VesselParams& v) {
  PlatformParams p;
  try {
    p = vesselBody(v, loadVesselDatabase(v));
  } catch (const std::exception& e) {
    return std::string("  # mass properties, damping and stiffness: the database could not be loaded (") + e.what() + ")\n";
  }
  Mat6 B = p.B_linear, K = p.K_linear;
  B(0, 0) += p.c_surge, B(1, 1) += p.c_sway, B(5, 5) += p.c_yaw;
  K(0, 0) += p.k_surge, K(1, 1) += p.k_sway, K(5, 5) += p.k_yaw;
  const double I[6] = {p.inertia_com(0, 0), p.inertia_com(1, 1), p.inertia_com(2, 2),
                       p.inertia_com(0, 1), p.inertia_com(0, 2), p.inertia_com(1, 2)};
  std::ostringstream o;
  o << "  mass: " << fmt(p.mass) << "        # hydrodynamic: total mass carried by the hull, kg\n"
       "  displaced_volume: " << fmt(p.displaced_volume) << "  # hydrodynamic: at the reference draft, m^3 (buoyancy rho g V)\n"
       "  centre_of_mass: " << list(p.com.data(), 3) << "  # body frame (origin: WAMIT reference point), m\n"
       "  inertia: " << list(I, 6) << "  # [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the centre of mass, kg m^2\n"
       "  linear_damping: " << matrixYaml(B) << "  # 6 (diagonal) or 36, WAMIT order: N s/m, N s, N m s/m, N m s/rad\n"
       "  quadratic_damping: " << list(p.B_quadratic.data(), 6) << "  # diagonal: N s^2/m^2, N m s^2/rad^2\n"
       "  stiffness: " << matrixYaml(K) << "  # station keeping, 6 or 36: N/m, N/rad, N m/m, N m/rad\n"
       "  pretension: " << (v.pretension_auto ? std::string("auto") : fmt(v.pretension))
    << "  # heavesim platform: constant vertical force, N | auto (balances weight and buoyancy)\n"
       "  initial_displacement: " << list(v.initial_displacement.data(), 6) << "  # heavesim platform: m, rad\n";
  return o.str();
}

/// waves.type and waves.ramp_duration into the rig's parameters: the ramp; for an irregular sea or
/// an elevation record the wave components (checked against the WAMIT database's frequencies in
/// hydrodynamic mode), the platform motion of the prescribed mode (heave = heave_rao x the sea's
/// elevation at the origin) and the vessel's sea (also used by heavesim platform).
void applySea(const InputNode& root, Scenario& s) {
  RigParams& r = s.rig;
  PlatformMotion& p = r.platform;
  const auto waves = root.optional("waves");
  if (s.sea.ramp_duration) {  // it replaces platform.ramp_duration (and its quintic shape in prescribed mode)
    p.ramp_duration = *s.sea.ramp_duration;
    p.raised_cosine_ramp = true;
  }
  if (s.sea.type == SeaType::Regular || !p.waves || !waves) return;
  ResponseRange range;
  if (r.hydrodynamic.enabled) {
    const HydroDatabase db = loadVesselDatabase(r.hydrodynamic);
    range.lo = db.omega.front();
    range.hi = db.omega.back();
    range.what = "the WAMIT database " + (r.hydrodynamic.database.empty() ? std::string("(bundled)") : r.hydrodynamic.database);
  }
  const WaveField w = buildSea(*waves, s.sea, r.hydrodynamic.wave_heading, 0.0, r.drill_string.gravity,
                               p.ramp_duration, s.duration, range);
  p.period = representativePeriod(s.sea, w);
  p.amplitude = std::sqrt(2.0 * seaVariance(w));  // the regular wave of the same variance
  r.hydrodynamic.sea = std::make_shared<const WaveField>(w);
  if (p.rao_table) {  // platform.rao_file: the table's RAO per component (models/rig/prescribed_base)
    for (const WaveComponent& c : w.components) {
      const std::string gap = p.rao_table->coverage(2.0 * std::numbers::pi / c.omega, c.heading);
      if (!gap.empty())
        (waves->has("type") ? (*waves)["type"] : *waves)
            .failMessage("expected a sea inside the RAO table " + p.rao_file + " (platform.rao_file), got a component " +
                         "at " + fmt(c.omega) + " rad/s: " + gap + " (narrow the sea with waves.omega_min / omega_max)");
    }
  } else if (!r.hydrodynamic.enabled) {
    const double rao = p.heave_rao;
    p.sea = std::make_shared<const ComponentMotion>(
        w, [rao](double, double) { Vec6c h = Vec6c::Zero(); h(2) = rao; return h; }, w.table_end);
  }
}

}  // namespace

Scenario::Scenario() {
  integrator.method = Method::CvodeBdf;
  integrator.rtol = 1e-8;
  integrator.atol = 1e-9;
  integrator.dt = 1e-3;
  // IDA on the rig: a tighter corrector than IDA's 0.33 halves the steps (bench/README.md)
  integrator.ida_nonlinear_convergence = 0.03;
  // KLU where the system provides a sparse pattern (the floating platform: same steps, less CPU)
  integrator.linear_solver = LinearSolver::Auto;
}

IntegratorOptions platformOnlyIntegrator(const Scenario& s) {
  IntegratorOptions o = s.integrator;
  // a Newton-matrix solver chosen (dense or klu) or BDF's stability limit detection asks for BDF
  if (s.integrator_auto && o.linear_solver == LinearSolver::Auto && !o.stability_limit_detection)
    o.method = Method::CvodeAdams;
  return o;
}

Scenario parseScenario(const InputNode& root, const std::string& base_dir) {
  Scenario s;
  s.name = "";
  if (!root.isMap()) root.fail("a map of scenario sections");
  root.checkKeys({"platform", "waves", "dsc", "geometry", "end_stops", "friction", "ahc", "drill_string", "masses",
                  "gravity", "water_density", "water_depth", "simulation", "integrator", "outputs", "checks"});
  RigParams& r = s.rig;
  if (auto n = section(root, "platform")) {
    n->checkKeys({"mode", "heave_rao", "rao_period", "rao_file", "phase", "ramp_duration", "crown_height", "radiation",
                  "hydrostatics", "database", "mesh", "mass", "displaced_volume", "centre_of_mass", "inertia", "linear_damping",
                  "quadratic_damping", "stiffness", "pretension", "initial_displacement", "dofs"});
    if (auto m = n->optional("mode")) s.platform_mode = m->asChoice({"prescribed", "hydrodynamic"});
    get(*n, "heave_rao", r.platform.heave_rao);
    get(*n, "rao_period", r.platform.rao_period);
    get(*n, "phase", r.platform.phase);
    get(*n, "ramp_duration", r.platform.ramp_duration);
    HydroPlatformSpec& h = r.hydrodynamic;
    get(*n, "crown_height", h.crown_height);
    if (auto c = n->optional("radiation")) {
      const std::string r = c->asChoice({"state-space", "convolution", "none"});
      h.radiation = r == "none" ? RadiationModel::None : r == "convolution" ? RadiationModel::Convolution
                                                                             : RadiationModel::StateSpace;
    }
    if (auto c = n->optional("dofs")) {
      if (!c->isSequence() || c->size() == 0) c->fail("a non-empty list from surge, sway, heave, roll, pitch, yaw");
      DofMask f{};
      for (const InputNode& e : c->elements()) {
        const std::string name = e.asChoice({"surge", "sway", "heave", "roll", "pitch", "yaw"});
        const int d = static_cast<int>(std::find_if(std::begin(kDofNames), std::end(kDofNames),
                                                    [&](const char* k) { return name == k; }) -
                                       std::begin(kDofNames));
        if (f[d]) e.failMessage("expected each DOF once, got " + name + " twice");
        f[d] = true;
      }
      h.dofs = f;
    }
    if (auto c = n->optional("hydrostatics"))
      h.hydrostatics =
          c->asChoice({"linear", "nonlinear"}) == "linear" ? HydrostaticsModel::Linear : HydrostaticsModel::Nonlinear;
    // "bundled": the VolturnUS-S data shipped in hydro/data/volturnus_s
    if (auto c = n->optional("database"); c && c->asString() != "bundled") h.database = wamitDatabase(*c, base_dir);
    if (auto c = n->optional("mesh"); c && c->asString() != "bundled") h.hull_mesh = existingPath(*c, base_dir);
    if (auto c = n->optional("mass")) h.mass = c->asPositive();
    if (auto c = n->optional("displaced_volume")) h.displaced_volume = c->asPositive();
    if (auto c = n->optional("centre_of_mass")) h.centre_of_mass = c->asVec3();
    if (auto c = n->optional("inertia")) h.inertia = inertia3(*c);
    if (auto c = n->optional("linear_damping")) h.linear_damping = damping6(*c);
    if (auto c = n->optional("stiffness")) h.stiffness = matrix6(*c);
    if (auto c = n->optional("pretension")) {
      if (c->isScalar() && c->asString() == "auto")
        h.pretension_auto = true;
      else
        h.pretension = c->asDouble();
    }
    if (auto c = n->optional("initial_displacement")) {
      if (!c->isSequence() || c->size() != 6) c->fail("a list of 6 numbers [x, y, z (m), roll, pitch, yaw (rad)]");
      const std::vector<double> v = c->asDoubles();
      h.initial_displacement = Eigen::Map<const Vec6>(v.data());
      for (int d = 0; d < 6; ++d)
        if (!h.dofs[d] && h.initial_displacement(d) != 0.0)
          c->elements()[d].failMessage(std::string("expected 0 for the held DOF ") + kDofNames[d] +
                                       " (not in platform.dofs), got " + fmt(h.initial_displacement(d)));
    }
    if (auto c = n->optional("quadratic_damping")) {
      const Mat6 Bq = matrix6(*c);
      if (!(Bq - Mat6(Bq.diagonal().asDiagonal())).isZero(0.0))
        c->failMessage("expected a diagonal quadratic damping (6 numbers, or 36 with zero off-diagonal terms)");
      if (!(Bq.diagonal().array() >= 0.0).all()) c->failMessage("expected quadratic damping >= 0 on every DOF");
      h.quadratic_damping = Bq.diagonal();
    }
  }
  r.hydrodynamic.enabled = s.platform_mode == "hydrodynamic";
  if (auto n = section(root, "waves")) {
    n->checkKeys({"enabled", "type", "ramp_duration", "amplitude", "period", "heading", "spectrum", "hs", "tp", "gamma",
                  "seed", "components", "omega_min", "omega_max", "elevation_file"});
    get(*n, "enabled", r.platform.waves);
    get(*n, "amplitude", r.platform.amplitude);
    get(*n, "period", r.platform.period);
    get(*n, "heading", r.hydrodynamic.wave_heading);
    parseSeaKeys(*n, s.sea, base_dir);
  }
  if (auto c = root.optional("water_depth")) {
    if (c->isScalar() && c->asString() == "infinite")
      r.hydrodynamic.water_depth = 0.0;
    else if (c->isScalar() && c->asString() == "database")
      r.hydrodynamic.water_depth = -1.0;
    else
      r.hydrodynamic.water_depth = c->asPositive();
  }
  if (auto n = root.optional("platform"); n && n->isMap() && n->has("rao_file")) loadRaoFile(root, (*n)["rao_file"], base_dir, r);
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
  if (auto c = root.optional("water_density")) r.hydrodynamic.water_density = c->asPositive();
  r.hydrodynamic.gravity = r.drill_string.gravity;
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
    if (auto c = n->optional("method")) {
      const std::string m = c->asChoice({"auto", "rk4", "cvode-adams", "cvode-bdf", "ida"});
      s.integrator_auto = m == "auto";
      // auto: the rig's method here (platformOnlyIntegrator resolves the platform's)
      s.integrator.method = s.integrator_auto ? Scenario().integrator.method : parseMethod(m);
    }
    if (auto c = n->optional("rtol")) s.integrator.rtol = c->asPositive();
    if (auto c = n->optional("atol")) s.integrator.atol = c->asPositive();
    if (auto c = n->optional("rk4_step")) s.integrator.dt = c->asPositive();
    if (auto c = n->optional("max_step")) {
      s.integrator.max_step = c->asDouble(0.0, 1e300);
      // below ~1e-9 s a step is lost in the rounding of t (and the run would need > 1e11 steps): the
      // integrator then produced NaN states that were reported as a gas-spring failure
      if (s.integrator.max_step > 0.0 && s.integrator.max_step < 1e-9)
        c->failMessage("expected 0 (unlimited) or a maximum step >= 1e-9 s, got " + fmt(s.integrator.max_step));
    }
    if (auto c = n->optional("max_steps")) s.integrator.max_steps = c->asInt(1, 1000000000);
    if (auto c = n->optional("linear_solver")) {
      const std::string ls = c->asChoice({"auto", "dense", "klu"});
      s.integrator.linear_solver = ls == "klu" ? LinearSolver::Klu : ls == "dense" ? LinearSolver::Dense : LinearSolver::Auto;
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
  if (auto n = section(root, "checks")) {
    n->checkKeys({"gas_pressure_rating", "cylinder_force_rating", "ahc_saturation_fraction", "transient_fraction"});
    if (auto c = n->optional("gas_pressure_rating")) s.checks.gas_pressure_rating = c->asDouble(0.0, 1e300);
    if (auto c = n->optional("cylinder_force_rating")) s.checks.cylinder_force_rating = c->asDouble(0.0, 1e300);
    if (auto c = n->optional("ahc_saturation_fraction")) s.checks.ahc_saturation_fraction = c->asDouble(0.0, 1.0);
    if (auto c = n->optional("transient_fraction")) s.checks.transient_fraction = c->asDouble(0.0, 1.0);
  }
  if (auto n = section(root, "outputs")) {
    n->checkKeys({"timeseries"});
    get(*n, "timeseries", s.write_timeseries);
  }
  if (auto n = root.optional("platform"); n && s.rig.hydrodynamic.enabled) {
    const HydroPlatformSpec& h = s.rig.hydrodynamic;
    if (n->has("pretension") && !h.mass && !h.pretension_auto && h.pretension != 0.0)
      (*n)["pretension"].failMessage("expected 0 or auto with mode hydrodynamic without platform.mass (the rig then "
                                     "balances the hull's mass against buoyancy itself), got " + fmt(h.pretension));
    if (n->has("dofs") && h.dofs != kAllDofs)
      (*n)["dofs"].failMessage("expected all six DOFs with mode hydrodynamic (the rig's platform is a free body; held "
                               "DOFs are for heavesim platform and heavesim hydro rao)");
    if (h.radiation == RadiationModel::Convolution)
      (*n)["radiation"].failMessage("expected state-space or none with mode hydrodynamic (convolution is for heavesim "
                                    "platform), got convolution");
  }
  if (const double rows = std::floor(s.duration / s.output_step) + 1.0; !(rows <= static_cast<double>(s.max_output_rows))) {
    // the request's size before anything runs: rows, the analysis' memory, timeseries.csv on disk
    const auto n = root.optional("simulation");
    const InputNode at = !n ? root : n->has("output_step") ? (*n)["output_step"] : n->has("duration") ? (*n)["duration"] : *n;
    auto approx = [](double v) {  // estimates: three significant digits
      std::ostringstream o;
      o.precision(3);
      o << v;
      return fmt(std::stod(o.str()));
    };
    at.failMessage("duration " + fmt(s.duration) + " s / output_step " + fmt(s.output_step) + " s gives " + approx(rows) +
                   " output rows (" + approx(rows * kAnalysisBytesPerRow / 1e6) + " MB of memory" +
                   (s.write_timeseries ? ", " + approx(rows * kTimeseriesBytesPerRow / 1e6) + " MB of timeseries.csv"
                                       : std::string()) +
                   "), more than simulation.max_output_rows = " + std::to_string(s.max_output_rows) +
                   " (raise it, or choose a larger output_step)");
  }
  if (auto n = root.optional("simulation"); n && s.analysis_start >= s.duration) {
    const InputNode at = n->has("analysis_start") ? (*n)["analysis_start"] : *n;
    at.failMessage("expected analysis_start (" + fmt(s.analysis_start) + " s) before the end of the run (duration " +
                   fmt(s.duration) + " s)");
  }
  applySea(root, s);
  try {
    validate(s.rig);
    RigParams mechanism = s.rig;
    mechanism.hydrodynamic.enabled = false;  // the platform's database and radiation fit are loaded by the run
    Rig rig(mechanism);                      // assembly and static balance (cheap)
    if (s.rig.hydrodynamic.enabled) validateHydrodynamicPlatform(s.rig);
    checkRunSize(root, s, rig.movingMass());
  } catch (const RigParameterError& e) {
    reportAt(root, e);
  }
  return s;
}

namespace {
std::string directoryOf(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }
}  // namespace

InputNode withAbsoluteFilePaths(const InputNode& root, const std::string& base_dir, const std::string& name) {
  if (!root.isMap()) return root;
  std::vector<std::pair<std::string, std::string>> settings;
  for (const auto& [section, key, no_file] : kScenarioFileKeys) {
    const auto s = root.optional(section);
    const auto v = s && s->isMap() ? s->optional(key) : std::nullopt;
    if (!v || !v->isScalar()) continue;
    const std::string value = v->asString();
    if (value.empty() || value == no_file || std::filesystem::path(value).is_absolute()) continue;
    settings.emplace_back(std::string(section) + "." + key, yamlQuoted(resolvePath(value, base_dir)));
  }
  return settings.empty() ? root : root.withSettings(settings, name);
}

Scenario loadScenarioFile(const std::string& path) {
  Scenario s = parseScenario(InputNode::loadFile(path), directoryOf(path));
  s.name = path;
  return s;
}

Scenario loadScenarioString(const std::string& text, const std::string& name) {
  Scenario s = parseScenario(InputNode::loadString(text, name));
  s.name = name;
  return s;
}

Scenario loadScenario(const std::string* path, const std::vector<std::string>& overrides) {
  // first the form of every override: `--set KEY VALUE` would otherwise take VALUE as the scenario file
  std::vector<std::pair<std::string, std::string>> settings;
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set " + o + ": expected KEY=VALUE in one argument (e.g. --set waves.amplitude=8), got '" +
                       o + "'" + (eq == std::string::npos && path ? " followed by '" + *path + "'" : std::string()));
    settings.emplace_back(o.substr(0, eq), o.substr(eq + 1));
  }
  if (overrides.empty()) {
    if (path) return loadScenarioFile(*path);
    Scenario s;
    validate(s.rig);
    return s;
  }
  // parse the base document (for its syntax errors), then set the overrides in its tree
  const std::string name = (path ? *path : std::string("<built-in default>")) + " with --set";
  const InputNode base = path ? InputNode::loadFile(*path) : InputNode::loadString(scenarioYaml(Scenario{}), name);
  Scenario s = parseScenario(base.withSettings(settings, name), path ? directoryOf(*path) : std::string());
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
       "  rao_period: " << fmt(r.platform.rao_period) << "            # wave period heave_rao was given for, s (warning at another period)\n"
       "  rao_file: " << (r.platform.rao_file.empty() ? std::string("none") : yamlQuoted(r.platform.rao_file))
    << "           # prescribed: 6-DOF RAO table (CSV of heavesim hydro rao; path relative to this file) | none: heave_rao\n"
       "  phase: " << fmt(r.platform.phase) << "                 # rad (heave_rao: of the heave; rao_file, hydrodynamic: of the wave)\n"
       "  ramp_duration: " << fmt(r.platform.ramp_duration) << "        # smooth start of the motion (hydrodynamic: of the wave), s\n"
       "  crown_height: " << fmt(r.hydrodynamic.crown_height) << "         # hydrodynamic and rao_file: crown block at mid-stroke above the still-water plane, m\n"
       "  radiation: " << (r.hydrodynamic.radiation == RadiationModel::None          ? "none"
                           : r.hydrodynamic.radiation == RadiationModel::Convolution ? "convolution"
                                                                                     : "state-space")
    << "     # hydrodynamic: state-space | convolution (heavesim platform only) | none\n"
       "  dofs: " << dofsYaml(r.hydrodynamic.dofs)
    << "  # free DOFs, the others held (heavesim platform, hydro rao; the rig: all six)\n"
       "  hydrostatics: " << (r.hydrodynamic.hydrostatics == HydrostaticsModel::Linear ? "linear" : "nonlinear")
    << "       # hydrodynamic: linear | nonlinear (hull mesh)\n"
       "  database: " << (r.hydrodynamic.database.empty() ? std::string("bundled") : yamlQuoted(r.hydrodynamic.database))
    << "        # hydrodynamic: WAMIT .1 (.3, .hst beside it) | bundled (VolturnUS-S)\n"
       "  mesh: " << (r.hydrodynamic.hull_mesh.empty() ? std::string("bundled") : yamlQuoted(r.hydrodynamic.hull_mesh))
    << "            # hydrodynamic, nonlinear hydrostatics: hull .gdf | bundled\n"
    << platformBodyYaml(r.hydrodynamic) <<
       "waves:\n"
       "  enabled: " << b(r.platform.waves) << "             # false: platform at rest (static balance)\n"
       "  amplitude: " << fmt(r.platform.amplitude) << "              # regular wave amplitude, m\n"
       "  period: " << fmt(r.platform.period) << "                # s\n"
       "  heading: " << fmt(r.hydrodynamic.wave_heading) << "                # hydrodynamic and rao_file: propagation direction from the x axis, rad\n"
    << seaYaml(s.sea) <<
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
       "water_density: " << fmt(r.hydrodynamic.water_density) << "        # sea water, kg/m^3 (hydrodynamic platform)\n"
       "water_depth: " << (r.hydrodynamic.water_depth < 0.0 ? std::string("database") : r.hydrodynamic.water_depth == 0.0 ? std::string("infinite") : fmt(r.hydrodynamic.water_depth))
    << "         # m | infinite | database (WAMIT .out beside the .1; bundled: 200): wave numbers away from the origin\n"
       "simulation:\n"
       "  duration: " << fmt(s.duration) << "              # s\n"
       "  output_step: " << fmt(s.output_step) << "           # s\n"
       "  analysis_start: " << fmt(s.analysis_start) << "        # steady-state window for the amplitudes starts here, s\n"
       "  max_output_rows: " << s.max_output_rows << "   # refuse runs with more output rows (duration / output_step)\n"
       "integrator:\n"
       "  method: " << (s.integrator_auto ? std::string("auto") : std::string(methodName(s.integrator.method)))
    << "          # auto (cvode-bdf for the rig, cvode-adams for heavesim platform) | rk4 | cvode-adams | cvode-bdf | ida\n"
       "  rtol: " << fmt(s.integrator.rtol) << "                # CVODE / IDA relative tolerance\n"
       "  atol: " << fmt(s.integrator.atol) << "                # CVODE / IDA absolute tolerance (state units)\n"
       "  rk4_step: " << fmt(s.integrator.dt) << "           # s\n"
       "  max_step: " << fmt(s.integrator.max_step) << "              # CVODE / IDA maximum step, s (0: unlimited)\n"
       "  max_steps: " << s.integrator.max_steps << "         # CVODE / IDA maximum internal steps per output interval\n"
       "  linear_solver: " << linearSolverName(s.integrator.linear_solver)
    << "       # Newton-matrix solver of cvode-bdf and ida: auto (klu for the platform alone, dense for the rig) | dense | klu (sparse pattern, colored differences)\n"
       "  multiplier_atol: " << fmt(s.integrator.multiplier_atol)
    << "      # ida: absolute tolerance of the multipliers lambda (N, N m) and mu (m, rad)\n"
       "  nonlinear_convergence: " << fmt(s.integrator.ida_nonlinear_convergence)
    << "  # ida: Newton convergence coefficient, -\n"
       "  max_order: " << s.integrator.max_order << "             # CVODE maximum order (0: 5 BDF, 12 Adams)\n"
       "  stability_limit_detection: " << b(s.integrator.stability_limit_detection)
    << "  # CVODE BDF: lower the order on weakly damped oscillatory modes\n"
       "  baumgarte_alpha: " << fmt(r.baumgarte_alpha) << "       # constraint stabilisation, 1/s\n"
       "  baumgarte_beta: " << fmt(r.baumgarte_beta) << "        # 1/s\n"
       "checks:                    # ratings and thresholds of the run's warnings (summary.json warnings, status)\n"
       "  gas_pressure_rating: " << fmt(s.checks.gas_pressure_rating) << "   # Pa (0: 1.5 x reference pressure)\n"
       "  cylinder_force_rating: " << fmt(s.checks.cylinder_force_rating) << " # N per cylinder (0: 1.5 x static cylinder force)\n"
       "  ahc_saturation_fraction: " << fmt(s.checks.ahc_saturation_fraction) << "  # largest fraction of the window with the AHC at its limit, -\n"
       "  transient_fraction: " << fmt(s.checks.transient_fraction) << "   # largest low-frequency / whole crown-block peak to peak, -\n"
       "outputs:\n"
       "  timeseries: " << b(s.write_timeseries) << "          # write timeseries.csv\n";
  return o.str();
}

}  // namespace heavesim
