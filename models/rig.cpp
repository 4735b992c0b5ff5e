#include "models/rig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "hydro/io/wamit.hpp"
#include "solver/algorithms.hpp"

namespace heavesim {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void requirePositive(const std::string& field, double v, const char* what) {
  // subnormal values (4.9e-324) count as zero: their reciprocals overflow
  if (!(v >= std::numeric_limits<double>::min()) || !std::isfinite(v))
    throw RigParameterError(field, std::string("expected ") + what + ", got " + num(v));
}
void requireNonNegative(const std::string& field, double v, const char* what) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw RigParameterError(field, std::string("expected ") + what + ", got " + num(v));
}

/// Elastic drill string part of the parameter checks (drill_string.model: elastic).
void validateElasticString(const RigParams& p) {
  const ElasticStringParams& e = p.elastic_string;
  const DrillStringParams& d = p.drill_string;
  const std::string b = "drill_string.elastic.";
  int nonempty = 0;
  for (const DrillStringSection* s : {&d.drill_pipe, &d.heavy_weight_pipe, &d.drill_collars})
    nonempty += s->length > 0.0 ? 1 : 0;
  if (nonempty == 0)
    throw RigParameterError("drill_string.drill_pipe", "expected a string of length > 0 m with drill_string.model "
                                                       "elastic, got all three sections of length 0");
  if (e.segments < nonempty || e.segments > kMaxStringSegments)
    throw RigParameterError(b + "segments", "expected an integer number of segments in [" + std::to_string(nonempty) +
                                                ", " + std::to_string(kMaxStringSegments) +
                                                "] (at least one per non-empty section), got " +
                                                std::to_string(e.segments));
  requirePositive(b + "youngs_modulus", e.youngs_modulus, "a modulus > 0 Pa");
  requirePositive(b + "drill_line_stiffness", e.drill_line_stiffness, "a stiffness > 0 N/m");
  requireNonNegative(b + "drill_line_damping", e.drill_line_damping, "a damping >= 0 N s/m");
  requireNonNegative(b + "linear_drag", e.linear_drag, "a drag coefficient >= 0 N s/m per m of string");
  requireNonNegative(b + "quadratic_drag", e.quadratic_drag, "a drag coefficient >= 0 N s^2/m^2 per m of string");
  requireNonNegative(b + "rayleigh_alpha", e.rayleigh_alpha, "a mass-proportional damping >= 0 1/s");
  requireNonNegative(b + "rayleigh_beta", e.rayleigh_beta, "a stiffness-proportional damping >= 0 s");
  requireNonNegative(b + "bottom_mass", e.bottom_mass, "a mass >= 0 kg");
  requirePositive(b + "contact_stiffness", e.contact_stiffness, "a stiffness > 0 N/m");
  requireNonNegative(b + "contact_damping", e.contact_damping, "a damping >= 0 N s/m");
  requireNonNegative(b + "weight_on_bit", e.weight_on_bit, "a force >= 0 N");
  if (!(d.top_drive_mass + d.travelling_block_mass > 0.0))
    throw RigParameterError("masses.top_drive", "expected a top drive + travelling block mass > 0 kg (node 0 of the "
                                                "elastic string hangs from the drill line), got " +
                                                    num(d.top_drive_mass + d.travelling_block_mass));
  if (e.bottom == StringBottom::OnBottom) {
    const DrillStringLoad load = drillStringLoad(d);
    const double buoyed = load.buoyed_weight + load.buoyancy_factor * e.bottom_mass * d.gravity;
    if (!(e.weight_on_bit < buoyed))
      throw RigParameterError(b + "weight_on_bit", "expected a weight on bit below the buoyed string weight " +
                                                       num(buoyed) + " N (the hook would push), got " +
                                                       num(e.weight_on_bit));
  }
}

Mat3 rotY(double a) { return axisAngle(Vec3::UnitY(), a); }
Mat3 rotX(double a) { return axisAngle(Vec3::UnitX(), a); }

/// Slender body along its local z: centre of mass at (0, 0, c), length l.
Mat6 slender(double m, double c, double l) {
  const double r = 0.1;  // radius for the (small) axial inertia, m
  const Mat3 I = Vec3(m * l * l / 12.0, m * l * l / 12.0, 0.5 * m * r * r).asDiagonal();
  return rigidInertia(m, Vec3(0, 0, c), I);
}

/// Compact block (1 m radius of gyration) with centre of mass at c.
Mat6 block(double m, const Vec3& c) { return rigidInertia(m, c, (m * Mat3::Identity()).eval()); }

/// Elbow of a two-link arm from pivot a to end b (x-z plane), elbow on the upper side.
Vec3 elbow(const Vec3& a, const Vec3& b, double l1, double l2) {
  const Vec3 e = b - a;
  const double D = e.norm();
  const Vec3 u = e / D;
  const double along = (l1 * l1 - l2 * l2 + D * D) / (2.0 * D);
  const double h = std::sqrt(std::max(0.0, l1 * l1 - along * along));
  Vec3 n(-u.z(), 0.0, u.x());
  if (n.z() < 0.0 || (n.z() == 0.0 && n.x() * a.x() < 0.0)) n = -n;
  return a + along * u + h * n;
}

constexpr double kTravellingBlockDrop = 20.0;  // m below the crown block (no influence: the crown block only translates)
constexpr double kTopDriveDrop = 25.0;         // m
constexpr double kStringTopDrop = 50.0;        // m

/// Buoyancy of the (earth-fixed) mud on the drill string, N upward.
double stringBuoyancy(const DrillStringLoad& load) { return (1.0 - load.buoyancy_factor) * load.air_weight; }

}  // namespace

PlatformState platformHeave(const PlatformMotion& m, double t) {
  PlatformState s;
  if (!m.waves) return s;
  double r = 1.0, rd = 0.0, rdd = 0.0;
  if (m.ramp_duration > 0.0 && t < m.ramp_duration) {
    const double T = m.ramp_duration, tau = std::max(0.0, t / T);
    r = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    rd = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / T;
    rdd = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (T * T);
  }
  const double a = m.heave_rao * m.amplitude, w = 2.0 * kPi / m.period, th = w * t + m.phase;
  const double sn = std::sin(th), cs = std::cos(th);
  s.z = a * r * sn;
  s.zd = a * (rd * sn + r * w * cs);
  s.zdd = a * (rdd * sn + 2.0 * rd * w * cs - r * w * w * sn);
  return s;
}

void validate(const RigParams& p) {
  const RigGeometry& g = p.geometry;
  requireNonNegative("geometry.cylinder_crown_pin_x", g.cylinder_crown_pin_x, "a distance >= 0 m");
  requireNonNegative("geometry.cylinder_offset", g.cylinder_offset, "a horizontal offset >= 0 m");
  requirePositive("geometry.cylinder_height", g.cylinder_height, "a height > 0 m");
  requirePositive("geometry.rocker_lower_length", g.rocker_lower_length, "a length > 0 m");
  requirePositive("geometry.rocker_upper_length", g.rocker_upper_length, "a length > 0 m");
  for (double v : {g.rocker_derrick_pin_x, g.rocker_derrick_pin_z, g.rocker_crown_pin_x, g.rocker_crown_pin_z})
    if (!std::isfinite(v)) throw RigParameterError("geometry", "expected finite pin coordinates in m, got " + num(v));
  const RigMasses& m = p.masses;
  requirePositive("masses.crown_block", m.crown_block, "a mass > 0 kg");
  requirePositive("masses.ahc_rod", m.ahc_rod, "a mass > 0 kg");
  requirePositive("masses.cylinder_tube", m.cylinder_tube, "a mass > 0 kg");
  requirePositive("masses.cylinder_rod", m.cylinder_rod, "a mass > 0 kg");
  requirePositive("masses.rocker_link", m.rocker_link, "a mass > 0 kg");
  const RigGas& gas = p.gas;
  requirePositive("dsc.piston_area", gas.piston_area, "an area > 0 m^2");
  requireNonNegative("dsc.cylinder_gas_volume", gas.cylinder_gas_volume, "a volume >= 0 m^3");
  if (gas.vessel_volumes.empty() || gas.vessel_volumes.size() > static_cast<size_t>(kMaxGasVessels))
    throw RigParameterError("dsc.vessel_volumes", "expected 1 to " + std::to_string(kMaxGasVessels) +
                                                      " vessel volumes, got " + std::to_string(gas.vessel_volumes.size()));
  for (double v : gas.vessel_volumes) requirePositive("dsc.vessel_volumes", v, "volumes > 0 m^3");
  requirePositive("dsc.apv_factor", gas.apv_factor, "a factor > 0");
  if (!(gas.polytropic_exponent >= 1.0 && gas.polytropic_exponent <= 1.4))
    throw RigParameterError("dsc.polytropic_exponent",
                            "expected an exponent in [1, 1.4], got " + num(gas.polytropic_exponent));
  requireNonNegative("dsc.reference_pressure", gas.reference_pressure,
                     "an absolute pressure > 0 Pa (or 0: computed for static balance)");
  const SealFrictionSpec& f = p.friction;
  requireNonNegative("friction.coulomb_fraction", f.coulomb_fraction, "a fraction >= 0");
  if (!(f.static_ratio >= 1.0))
    throw RigParameterError("friction.static_ratio", "expected a ratio >= 1, got " + num(f.static_ratio));
  requirePositive("friction.stribeck_velocity", f.stribeck_velocity, "a velocity > 0 m/s");
  requireNonNegative("friction.viscous_coefficient", f.viscous_coefficient, "a coefficient >= 0 N s/m");
  requirePositive("friction.smoothing_velocity", f.smoothing_velocity, "a velocity > 0 m/s");
  const EndStopParams& es = p.end_stops;
  if (!(es.upper_limit > es.lower_limit))
    throw RigParameterError("end_stops.upper_limit", "expected an upper limit above the lower limit " +
                                                         num(es.lower_limit) + " m, got " + num(es.upper_limit));
  requirePositive("end_stops.stiffness", es.stiffness, "a stiffness > 0 N/m");
  requireNonNegative("end_stops.damping", es.damping, "a damping >= 0 N s/m");
  requireNonNegative("end_stops.damping_depth", es.damping_depth, "a depth >= 0 m");
  if (!(p.initial_stroke >= es.lower_limit && p.initial_stroke <= es.upper_limit))
    throw RigParameterError("dsc.initial_stroke", "expected a stroke inside the end stops [" + num(es.lower_limit) + ", " +
                                                  num(es.upper_limit) + "] m, got " + num(p.initial_stroke));
  const AhcParams& a = p.ahc.params;
  requirePositive("ahc.force_limit", a.force_limit, "a force > 0 N");
  requirePositive("ahc.actuator_time_constant", a.actuator_time_constant, "a time > 0 s");
  requireNonNegative("ahc.proportional_gain", a.proportional_gain, "a gain >= 0 N/m");
  requireNonNegative("ahc.integral_gain", a.integral_gain, "a gain >= 0 N/(m s)");
  requireNonNegative("ahc.derivative_gain", a.derivative_gain, "a gain >= 0 N s/m");
  requireNonNegative("ahc.bandwidth", p.ahc.bandwidth_hz, "a frequency >= 0 Hz");
  requirePositive("ahc.damping_ratio", p.ahc.damping_ratio, "a damping ratio > 0");
  requireNonNegative("ahc.friction_compensation", a.friction_compensation, "a gain >= 0");
  if (a.friction_compensation > 0.0 && !p.friction_enabled)
    throw RigParameterError("ahc.friction_compensation",
                            "expected 0 with friction.enabled false (it cancels the seal friction model), got " +
                                num(a.friction_compensation));
  const DrillStringParams& d = p.drill_string;
  const std::pair<const char*, const DrillStringSection*> sections[] = {
      {"drill_pipe", &d.drill_pipe}, {"heavy_weight_pipe", &d.heavy_weight_pipe}, {"drill_collars", &d.drill_collars}};
  for (const auto& [name, s] : sections) {
    const std::string b = std::string("drill_string.") + name;
    requireNonNegative(b + ".length", s->length, "a length >= 0 m");
    requirePositive(b + ".linear_mass", s->linear_mass, "a linear mass > 0 kg/m");
    requirePositive(b + ".steel_area", s->steel_area, "an area > 0 m^2");
  }
  requirePositive("drill_string.steel_density", d.steel_density, "a density > 0 kg/m^3");
  requireNonNegative("drill_string.mud_density", d.mud_density, "a density >= 0 kg/m^3");
  if (!(d.mud_density < d.steel_density))
    throw RigParameterError("drill_string.mud_density", "expected a density below the steel density " +
                                                            num(d.steel_density) + " kg/m^3, got " + num(d.mud_density));
  requireNonNegative("masses.top_drive", d.top_drive_mass, "a mass >= 0 kg");
  requireNonNegative("masses.travelling_block", d.travelling_block_mass, "a mass >= 0 kg");
  requirePositive("gravity", d.gravity, "an acceleration > 0 m/s^2");
  const PlatformMotion& w = p.platform;
  requireNonNegative("waves.amplitude", w.amplitude, "an amplitude >= 0 m");
  requirePositive("waves.period", w.period, "a period > 0 s");
  requireNonNegative("platform.heave_rao", w.heave_rao, "a RAO >= 0 m/m");
  requireNonNegative("platform.ramp_duration", w.ramp_duration, "a duration >= 0 s");
  if (!std::isfinite(w.phase)) throw RigParameterError("platform.phase", "expected a finite phase in rad, got " + num(w.phase));
  const HydroPlatformSpec& h = p.hydrodynamic;
  if (h.enabled) {
    requirePositive("platform.crown_height", h.crown_height, "a height above the still-water plane > 0 m");
    if (!(h.crown_height + es.lower_limit - kTopDriveDrop > 0.0) || !std::isfinite(h.crown_height))
      throw RigParameterError("platform.crown_height",
                              "expected the top drive above the still-water plane at the lower end stop (a height > " +
                                  num(kTopDriveDrop - es.lower_limit) + " m), got " + num(h.crown_height));
    if (!std::isfinite(h.wave_heading))
      throw RigParameterError("waves.heading", "expected a finite heading in rad, got " + num(h.wave_heading));
  }
  requireNonNegative("integrator.baumgarte_alpha", p.baumgarte_alpha, "a rate >= 0 1/s");
  requireNonNegative("integrator.baumgarte_beta", p.baumgarte_beta, "a rate >= 0 1/s");
  if (p.string_model == DrillStringModel::Elastic) validateElasticString(p);

  // The mechanism must assemble over the whole stroke.
  if (!(g.cylinder_height + es.lower_limit > 0.0))
    throw RigParameterError("geometry.cylinder_height",
                            "expected the derrick pin below the crown-block pin over the whole stroke (a height > " +
                                num(-es.lower_limit) + " m, the lower end stop), got " + num(g.cylinder_height));
  const double l1 = g.rocker_lower_length, l2 = g.rocker_upper_length;
  const double dx = g.rocker_crown_pin_x - g.rocker_derrick_pin_x, dz = g.rocker_crown_pin_z - g.rocker_derrick_pin_z;
  double dmin = 1e300, dmax = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double s = es.lower_limit + (es.upper_limit - es.lower_limit) * k / 200.0;
    const double D = std::hypot(dx, dz + s);
    dmin = std::min(dmin, D), dmax = std::max(dmax, D);
  }
  const double margin = 1e-3 * (l1 + l2);
  if (!(dmax < l1 + l2 - margin) || !(dmin > std::abs(l1 - l2) + margin))
    throw RigParameterError("geometry.rocker_lower_length",
                            "expected rocker links that reach the crown-block pin over the whole stroke (|l1 - l2| < "
                            "pin distance < l1 + l2, pin distances " +
                                num(dmin) + " .. " + num(dmax) + " m), got l1 = " + num(l1) + " m, l2 = " + num(l2) +
                                " m");
  const double d0 = g.cylinder_offset, y0 = g.cylinder_height;
  const double lref = std::hypot(d0, y0), lmin = std::hypot(d0, y0 + es.lower_limit);
  double vg0 = gas.cylinder_gas_volume * 2.0;
  for (double v : gas.vessel_volumes) vg0 += gas.apv_factor * v;
  if (!(vg0 + 2.0 * gas.piston_area * (lmin - lref) > 0.0))
    throw RigParameterError("dsc", "expected a gas volume that stays > 0 m^3 down to the lower end stop: apv_factor " +
                                       num(gas.apv_factor) + " x vessels + cylinder gas = " + num(vg0) +
                                       " m^3 at mid-stroke, 2 x piston_area x stroke = " +
                                       num(2.0 * gas.piston_area * (lref - lmin)) + " m^3 swept, got " +
                                       num(vg0 + 2.0 * gas.piston_area * (lmin - lref)) + " m^3");
}

/// The rig's force element; the AHC force and switches are set by the owner before each use.
struct RigForceInputs {
  double ahc_force = 0.0;
  bool gas = true;
  bool elastic_string = false;  ///< the crown block carries string_load (elastic string)
  double string_load = 0.0;     ///< drill-line tension on the crown block, N (down)
};

class RigForces : public AppliedForces {
 public:
  RigForces(const RigLayout& l, const GasSpringParams& gas, const SealFrictionParams& fr, bool friction,
            const EndStopParams& stops, double buoyancy, const Vec3& string_com, const RigForceInputs& in)
      : l_(l), gas_(gas), fr_(fr), friction_(friction), stops_(stops), buoyancy_(buoyancy), com_(string_com), in_(in) {}

  void apply(double, const Model&, const Data& data, const ConstVecRef& q, const ConstVecRef& v, VecRef tau,
             Force* f_ext) const override {
    const int r0 = l_.v_rod[0], r1 = l_.v_rod[1], s = l_.v_stroke;
    if (in_.gas) {
      const double F = gasSpring(gas_, q[l_.q_rod[0]] + q[l_.q_rod[1]]).force;
      tau[r0] += F;
      tau[r1] += F;
    }
    if (friction_) {
      tau[r0] += sealFriction(fr_, v[r0]);
      tau[r1] += sealFriction(fr_, v[r1]);
    }
    tau[s] += endStop(stops_, q[l_.q_stroke], v[s]).force + in_.ahc_force;
    // elastic string: the drill line pulls the crown block down (earth vertical, an external force:
    // with the hydrodynamic platform the string's weight loads the hull through the mechanism)
    if (in_.elastic_string)
      f_ext[l_.crown] += pointForceToBody(data, l_.crown, Vec3::Zero(), Vec3(0.0, 0.0, -in_.string_load));
    if (buoyancy_ != 0.0) f_ext[l_.string] += pointForceToBody(data, l_.string, com_, Vec3(0.0, 0.0, buoyancy_));
  }

 private:
  const RigLayout& l_;
  const GasSpringParams& gas_;
  const SealFrictionParams& fr_;
  bool friction_;
  const EndStopParams& stops_;
  double buoyancy_;
  Vec3 com_;
  const RigForceInputs& in_;
};

namespace {
struct Built {
  Model model;
  std::vector<LoopClosure> closures;
  RigLayout layout;
  Vec3 string_com;
};

/// The rig's tree; with `platform`, body 1 is the floating platform and the derrick is fixed to it.
Built buildModel(const RigParams& p, const DrillStringLoad& load, const RigPlatform* platform) {
  Built b;
  Model& m = b.model;
  RigLayout& L = b.layout;
  m.gravity = Vec3(0.0, 0.0, -p.drill_string.gravity);
  const RigGeometry& g = p.geometry;
  const RigMasses& ms = p.masses;
  if (platform) L.platform = platform->addBody(m);
  const int derrick = m.addBody(L.platform, Joint::fixed(platform ? platform->derrickPlacement() : SE3::Identity()),
                                block(1000.0, Vec3::Zero()), "derrick");
  const int ahc_tube = m.addBody(derrick, Joint::fixed(), block(1000.0, Vec3(0, 0, -2.0)), "ahc_tube");
  L.ahc_rod = m.addBody(ahc_tube, Joint::prismatic(Vec3::UnitZ()), block(ms.ahc_rod, Vec3(0, 0, -2.0)), "ahc_rod");
  L.crown = m.addBody(L.ahc_rod, Joint::fixed(), block(ms.crown_block, Vec3::Zero()), "crown_block");
  L.string = -1;
  if (p.string_model == DrillStringModel::Rigid) {  // elastic: blocks and string are the ElasticString
    m.addBody(L.crown, Joint::fixed(), block(p.drill_string.travelling_block_mass, Vec3(0, 0, -kTravellingBlockDrop)),
              "travelling_block");
    m.addBody(L.crown, Joint::fixed(), block(p.drill_string.top_drive_mass, Vec3(0, 0, -kTopDriveDrop)), "top_drive");
    // hydrodynamic platform: the string's mass at the hook (rig.hpp)
    b.string_com = Vec3(0, 0, -kStringTopDrop - (platform ? 0.0 : 0.5 * load.string_length));
    L.string = m.addBody(L.crown, Joint::fixed(),
                         rigidInertia(load.string_mass, b.string_com, (load.string_mass * Mat3::Identity()).eval()),
                         "drill_string");
  }
  L.v_stroke = m.idx_v[L.ahc_rod];
  L.q_stroke = m.idx_q[L.ahc_rod];

  const Mat3 to_y = rotX(-0.5 * kPi);  // closure frames: z along the world y axis (revolute axis)
  for (int k = 0; k < 2; ++k) {
    const double sx = k == 0 ? -1.0 : 1.0;
    const char* side = k == 0 ? "_l" : "_r";
    // cylinder: tube pinned to the derrick, rod sliding along the tube axis, rod end pinned to the crown block
    const Vec3 pd(sx * (g.cylinder_crown_pin_x + g.cylinder_offset), 0.0, -g.cylinder_height);
    const Vec3 pc(sx * g.cylinder_crown_pin_x, 0.0, 0.0);
    const double lref = (pc - pd).norm();
    const double th = std::atan2(pc.x() - pd.x(), pc.z() - pd.z());
    L.tube[k] = m.addBody(derrick, Joint::revolute(Vec3::UnitY(), SE3(rotY(th), pd)),
                          slender(ms.cylinder_tube, 0.25 * lref, 0.5 * lref), std::string("cylinder_tube") + side);
    L.rod[k] = m.addBody(L.tube[k], Joint::prismatic(Vec3::UnitZ()), slender(ms.cylinder_rod, 0.75 * lref, 0.5 * lref),
                         std::string("cylinder_rod") + side);
    L.v_rod[k] = m.idx_v[L.rod[k]];
    L.q_rod[k] = m.idx_q[L.rod[k]];
    b.closures.push_back({std::string("cylinder") + side + "_crown", ClosureType::Revolute, L.rod[k],
                          SE3(to_y, Vec3(0, 0, lref)), L.crown, SE3(to_y, pc)});
    // rocker arm: lower link pinned to the derrick, upper link to the lower link and to the crown block
    const Vec3 pa(sx * g.rocker_derrick_pin_x, 0.0, g.rocker_derrick_pin_z);
    const Vec3 pb(sx * g.rocker_crown_pin_x, 0.0, g.rocker_crown_pin_z);
    const double l1 = g.rocker_lower_length, l2 = g.rocker_upper_length;
    const Vec3 e = elbow(pa, pb, l1, l2);
    const double th1 = std::atan2(e.x() - pa.x(), e.z() - pa.z());
    const double th2 = std::atan2(pb.x() - e.x(), pb.z() - e.z());
    L.lower[k] = m.addBody(derrick, Joint::revolute(Vec3::UnitY(), SE3(rotY(th1), pa)),
                           slender(ms.rocker_link, 0.5 * l1, l1), std::string("rocker_lower") + side);
    L.upper[k] = m.addBody(L.lower[k], Joint::revolute(Vec3::UnitY(), SE3(rotY(th2 - th1), Vec3(0, 0, l1))),
                           slender(ms.rocker_link, 0.5 * l2, l2), std::string("rocker_upper") + side);
    b.closures.push_back({std::string("rocker") + side + "_crown", ClosureType::Revolute, L.upper[k],
                          SE3(to_y, Vec3(0, 0, l2)), L.crown, SE3(to_y, pb)});
  }
  return b;
}
}  // namespace

Rig::~Rig() = default;

Rig::Rig(const RigParams& params) : params_(params) {
  validate(params_);
  load_ = drillStringLoad(params_.drill_string);
  const bool elastic = params_.string_model == DrillStringModel::Elastic;
  buoyancy_ = elastic ? 0.0 : stringBuoyancy(load_);
  if (elastic) string_ = makeElasticString(params_);
  const RigGas& rg = params_.gas;
  gas_.piston_area = rg.piston_area;
  gas_.cylinders = 2;
  gas_.cylinder_gas_volume = rg.cylinder_gas_volume;
  gas_.vessels = static_cast<int>(rg.vessel_volumes.size());
  for (size_t i = 0; i < rg.vessel_volumes.size(); ++i) gas_.vessel_volume[i] = rg.vessel_volumes[i];
  gas_.apv_factor = rg.apv_factor;
  gas_.polytropic_exponent = rg.polytropic_exponent;
  gas_.reference_pressure = rg.reference_pressure > 0.0 ? rg.reference_pressure : 1e7;
  validate(gas_);

  if (params_.hydrodynamic.enabled) platform_ = makePlatform();
  Built b = buildModel(params_, load_, platform_.get());
  layout_ = b.layout;
  string_com_ = b.string_com;
  inputs_ = std::make_shared<RigForceInputs>();
  RigForceInputs* inputs = inputs_.get();
  inputs->elastic_string = elastic;
  forces_ = std::make_shared<RigForces>(layout_, gas_, friction_, params_.friction_enabled, params_.end_stops, buoyancy_,
                                        b.string_com, *inputs);
  std::vector<std::shared_ptr<const AppliedForces>> elements{forces_};
  if (platform_) elements.push_back(platform_->forceElement(layout_.platform));
  sys_ = std::make_unique<ConstrainedMultibody>(std::move(b.model), std::move(b.closures), std::move(elements));
  extra_layout_.radiation = extra_layout_.ahc + kAhcStates;
  extra_layout_.radiation_states = platform_ ? platform_->radiationStates() : 0;
  extra_layout_.string = extra_layout_.radiation + extra_layout_.radiation_states;
  extra_layout_.string_states = string_ ? string_->stateSize() : 0;
  extra_layout_.size = extra_layout_.string + extra_layout_.string_states;
  extras_ = std::make_unique<RigExtras>(*this);
  const Model& m = sys_->model();
  held_ = {layout_.v_stroke};
  if (platform_)
    for (int k = 0; k < 6; ++k) held_.push_back(m.idx_v[layout_.platform] + k);
  AssemblyOptions opt;
  opt.held = held_;
  Eigen::VectorXd v1 = Eigen::VectorXd::Zero(m.nv);
  v1[layout_.v_stroke] = 1.0;
  AssemblyResult r;
  try {
    r = sys_->assemble(m.neutralConfiguration(), v1, opt);
  } catch (const std::runtime_error& e) {
    throw RigParameterError("geometry", std::string("expected an assemblable mechanism, got ") + e.what());
  }
  redundancy_ = r.redundancy;
  q_ref_ = r.q;

  // p_G0 for static balance at mid-stroke: the gas force is linear in p_G0 there (X = 0).
  inputs->gas = false;
  const double q_other = computeForceAtRest(r.q, r.v);
  inputs->gas = true;
  const double per_pa = gas_.piston_area * (r.v[layout_.v_rod[0]] + r.v[layout_.v_rod[1]]);
  if (rg.reference_pressure > 0.0) {
    gas_.reference_pressure = rg.reference_pressure;
  } else {
    if (!(per_pa > 0.0) || !(-q_other > 0.0))
      throw RigParameterError("geometry", "expected cylinders that lift the crown block when extending, got a "
                                          "mechanism whose gas force cannot balance the load");
    gas_.reference_pressure = -q_other / per_pa;
  }
  sys_->dynamicsTerms(0.0, r.q, Eigen::VectorXd::Zero(m.nv));
  moving_mass_ = r.v.dot(sys_->massMatrix() * r.v);
  if (string_) moving_mass_ += string_->nodeMass().sum();  // the string and blocks follow at the AHC bandwidth

  friction_ = makeSealFriction(params_.friction, gas_.piston_area * gas_.reference_pressure);
  for (int k = 0; k < 2; ++k) friction_tangent_[k] = r.v[layout_.v_rod[k]];
  ahc_ = params_.ahc.params;
  if (params_.ahc.bandwidth_hz > 0.0)
    ahc_ = withPdTuning(ahc_, moving_mass_, params_.ahc.bandwidth_hz, params_.ahc.damping_ratio);
  validate(ahc_);
}

namespace {
/// Mass the platform carries (everything but the platform), kg: the rig's bodies, and with the
/// elastic string its static hook load / g (blocks, top drive and the mud-buoyed string hang from the
/// crown block through the drill line; no body of the tree).
double rigBodiesMass(const RigParams& p, const DrillStringLoad& load) {
  const Built pre = buildModel(p, load, nullptr);
  double m = 0.0;
  for (int i = 1; i < pre.model.nbodies(); ++i) m += pre.model.mass[i];
  if (p.string_model == DrillStringModel::Elastic) m += makeElasticString(p)->staticHookLoad() / p.drill_string.gravity;
  return m;
}
/// Upward buoyancy on the string that the budget credits (N): the rigid string's; the elastic
/// string's is already in its static hook load.
double budgetStringBuoyancy(const RigParams& p, const DrillStringLoad& load) {
  return p.string_model == DrillStringModel::Elastic ? 0.0 : stringBuoyancy(load);
}
[[noreturn]] void platformError(const std::exception& e) {
  throw RigParameterError("platform.mode", std::string("expected a usable hydrodynamic platform, got: ") + e.what());
}
}  // namespace

void validateHydrodynamicPlatform(const RigParams& p) {
  const DrillStringLoad load = drillStringLoad(p.drill_string);
  try {
    const HydroDatabase db = loadWamitDatabase(bundledHydroDatabase());
    const PlatformParams drilling = volturnusDrillingPlatform(db);
    RigPlatform::massBudget(db, drilling, drilling.displaced_volume, rigBodiesMass(p, load),
                            budgetStringBuoyancy(p, load), p.drill_string.gravity);
  } catch (const std::exception& e) {
    platformError(e);
  }
}

std::unique_ptr<RigPlatform> Rig::makePlatform() const {
  const PlatformMotion& w = params_.platform;
  try {
    return std::make_unique<RigPlatform>(params_.hydrodynamic, w.waves ? w.amplitude : 0.0, w.period, w.phase,
                                         w.ramp_duration, rigBodiesMass(params_, load_), budgetStringBuoyancy(params_, load_),
                                         params_.drill_string.gravity);
  } catch (const std::exception& e) {
    platformError(e);
  }
}

double Rig::frictionEstimate(double stroke_rate) const {
  double f = 0.0;
  for (double t : friction_tangent_) f += t * sealFriction(friction_, t * stroke_rate);
  return f;
}

double Rig::computeForceAtRest(const Eigen::VectorXd& q, const Eigen::VectorXd& tangent) {
  inputs_->ahc_force = 0.0;
  if (string_) inputs_->string_load = string_->staticHookLoad();  // the string at its static equilibrium
  sys_->data().base_acceleration.setZero();
  sys_->dynamicsTerms(0.0, q, Eigen::VectorXd::Zero(sys_->model().nv));
  return tangent.dot(sys_->forces());
}

Rig::Statics Rig::statics(double s) {
  const Model& m = sys_->model();
  AssemblyOptions opt;
  opt.held = held_;
  Eigen::VectorXd q = q_ref_, v1 = Eigen::VectorXd::Zero(m.nv);
  q[layout_.q_stroke] = s;
  v1[layout_.v_stroke] = 1.0;
  const AssemblyResult r = sys_->assemble(q, v1, opt);
  Statics st;
  st.q = r.q;
  st.tangent = r.v;
  st.force = computeForceAtRest(r.q, r.v);
  st.effective_mass = r.v.dot(sys_->massMatrix() * r.v);
  const GasSpringState gs = gasSpring(gas_, r.q[layout_.q_rod[0]] + r.q[layout_.q_rod[1]]);
  st.gas_pressure = gs.pressure;
  st.gas_volume = gs.volume;
  st.extension = r.q[layout_.q_rod[0]];
  sys_->data().base_acceleration = Vec3(0.0, 0.0, 1.0);
  sys_->dynamicsTerms(0.0, r.q, Eigen::VectorXd::Zero(m.nv));
  st.forcing_mass = st.force - r.v.dot(sys_->forces());
  sys_->data().base_acceleration.setZero();
  return st;
}

double Rig::stiffness(double s, double h) { return -(statics(s + h).force - statics(s - h).force) / (2.0 * h); }

Eigen::VectorXd Rig::initialState() {
  const Model& m = sys_->model();
  const Statics st = statics(params_.initial_stroke);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.nq + m.nv + extra_layout_.size);
  x.head(m.nq) = st.q;
  return x;
}

RigLinearResponse linearResponse(const RigParams& p, double wave_period) {
  RigParams q = p;
  q.initial_stroke = 0.0;
  q.hydrodynamic.enabled = false;  // the mechanism's response to the derrick's heave
  q.string_model = DrillStringModel::Rigid;  // elastic string: its quasi-static (rigid) limit
  Rig rig(q);
  const Rig::Statics st = rig.statics(0.0);
  RigLinearResponse r;
  r.stiffness = rig.stiffness(0.0);
  r.effective_mass = st.effective_mass;
  r.forcing_mass = st.forcing_mass;
  r.natural_period = r.stiffness > 0.0 ? 2.0 * kPi * std::sqrt(r.effective_mass / r.stiffness) : INFINITY;
  const double w2 = std::pow(2.0 * kPi / wave_period, 2);
  r.ratio = std::abs(r.stiffness - (r.effective_mass - r.forcing_mass) * w2) / std::abs(r.stiffness - r.effective_mass * w2);
  r.efficiency = 1.0 - r.ratio;
  return r;
}

RigCalibration calibrateGeometry(const RigParams& base, double efficiency, double wave_period, double factor_efficiency,
                                 double factor_neutral) {
  // residuals: (efficiency error, neutral stiffness / reference stiffness)
  auto residual = [&](double area, double offset) {
    RigParams p = base;
    p.gas.piston_area = area;
    p.geometry.cylinder_offset = offset;
    p.gas.reference_pressure = 0.0;
    p.gas.apv_factor = factor_efficiency;
    const RigLinearResponse r1 = linearResponse(p, wave_period);
    p.gas.apv_factor = factor_neutral;
    const RigLinearResponse r2 = linearResponse(p, wave_period);
    const double w2 = std::pow(2.0 * kPi / wave_period, 2);
    return Eigen::Vector3d(r1.efficiency - efficiency, r2.stiffness / (r1.effective_mass * w2), r2.stiffness);
  };
  RigCalibration c;
  double a = base.gas.piston_area, d = base.geometry.cylinder_offset;
  for (c.iterations = 1; c.iterations <= 50; ++c.iterations) {
    const Eigen::Vector3d r = residual(a, d);
    if (std::abs(r[0]) < 1e-6 && std::abs(r[1]) < 1e-6) break;
    const double ha = 1e-3 * a, hd = 1e-3 * std::max(d, 0.1);
    const Eigen::Vector3d ra = residual(a + ha, d), rd = residual(a, d + hd);
    Eigen::Matrix2d J;
    J << (ra[0] - r[0]) / ha, (rd[0] - r[0]) / hd, (ra[1] - r[1]) / ha, (rd[1] - r[1]) / hd;
    const Eigen::Vector2d step = J.fullPivLu().solve(-r.head<2>());
    double lam = 1.0;
    while (lam > 1e-3 && (a + lam * step[0] <= 0.0 || d + lam * step[1] < 0.0)) lam *= 0.5;
    a = std::max(0.5 * a, a + lam * step[0]);
    d = std::max(0.0, d + lam * step[1]);
  }
  if (c.iterations > 50) throw std::runtime_error("rig calibration did not converge");
  const Eigen::Vector3d r = residual(a, d);
  c.piston_area = a;
  c.cylinder_offset = d;
  c.efficiency = r[0] + efficiency;
  c.stiffness_neutral = r[2];
  return c;
}

int RigExtras::size() const { return rig_.extra_layout_.size; }

void RigExtras::evaluate(double t, const ConstVecRef& q, const ConstVecRef& v, const double* e, double* e_rate) {
  const RigLayout& L = rig_.layout_;
  const RigExtraLayout& X = rig_.extra_layout_;
  AhcInput in;
  if (rig_.platform_) {
    // hydrodynamic platform: no pseudo-gravity; the platform's force element writes the radiation
    // state rates during the evaluation that follows (bound here, released in finish())
    rig_.sys_->data().base_acceleration.setZero();
    rig_.platform_->bind(e + X.radiation, e_rate + X.radiation);
    in = hydroAhcInput(q, v);  // feed-forward acceleration: in finish()
  } else {
    // platform input: the prescribed heave acts as pseudo-gravity on the platform frame
    const PlatformState ps = platformHeave(rig_.params_.platform, t);
    rig_.sys_->data().base_acceleration = Vec3(0.0, 0.0, ps.zdd);
    in.crown_heave = ps.z + q[L.q_stroke];
    in.crown_heave_rate = ps.zd + v[L.v_stroke];
    in.platform_heave = ps.z;
    in.platform_heave_rate = ps.zd;
    in.platform_heave_acceleration = ps.zdd;
  }
  in.friction_estimate = ahcFrictionEstimate(v);
  // AHC controller: e[ahc, ahc + kAhcStates), force on the stroke. The force is its state F
  // (independent of the measurements), so the hydrodynamic mode's feed-forward acceleration
  // enters only the state rates, which finish() re-evaluates with the solved acceleration.
  const AhcOutput ahc = activeHeaveCompensator(rig_.ahc_, in, e + X.ahc);
  rig_.inputs_->ahc_force = ahc.force;
  for (int k = 0; k < kAhcStates; ++k) e_rate[X.ahc + k] = ahc.state_rate[static_cast<size_t>(k)];
  stringPart(t, q, v, e, e_rate);  // elastic drill string: its rates and the drill-line load
  // further extra states: their rates into e_rate at their RigExtraLayout offset, the force
  // inputs they drive into *rig_.inputs_ (read by RigForces::apply)
}

void RigExtras::finish(double, const ConstVecRef& q, const ConstVecRef& v, const ConstVecRef& vdot, const double* e,
                       double* e_rate) {
  if (!rig_.platform_) return;
  rig_.platform_->unbind();
  const RigExtraLayout& X = rig_.extra_layout_;
  const Model& m = rig_.sys_->model();
  const int qp = m.idx_q[rig_.layout_.platform], vp = m.idx_v[rig_.layout_.platform];
  AhcInput in = hydroAhcInput(q, v);
  in.friction_estimate = ahcFrictionEstimate(v);
  in.platform_heave_acceleration = RigPlatform::heaveAcceleration(q.data() + qp, v.data() + vp, vdot.data() + vp);
  const AhcOutput ahc = activeHeaveCompensator(rig_.ahc_, in, e + X.ahc);
  for (int k = 0; k < kAhcStates; ++k) e_rate[X.ahc + k] = ahc.state_rate[static_cast<size_t>(k)];
}

AhcInput RigExtras::hydroAhcInput(const ConstVecRef& q, const ConstVecRef& v) const {
  const RigLayout& L = rig_.layout_;
  const Model& m = rig_.sys_->model();
  const int qp = m.idx_q[L.platform], vp = m.idx_v[L.platform];
  const PlatformKinematics k = rig_.platform_->kinematics(q.data() + qp, v.data() + vp, q[L.q_stroke], v[L.v_stroke]);
  AhcInput in;
  in.crown_heave = k.crown_z;
  in.crown_heave_rate = k.crown_zd;
  in.platform_heave = k.eta(2);
  in.platform_heave_rate = k.u(2);
  return in;
}

double RigExtras::ahcFrictionEstimate(const ConstVecRef& v) const {
  return rig_.ahc_.friction_compensation > 0.0 ? rig_.frictionEstimate(v[rig_.layout_.v_stroke]) : 0.0;
}

void RigExtras::jacobianPattern(int nq, int nv, int oq, int ov, int oe, std::vector<std::pair<int, int>>& p) const {
  const RigLayout& L = rig_.layout_;
  const RigExtraLayout& X = rig_.extra_layout_;
  if (rig_.platform_) {
    // hydrodynamic platform: the AHC measures earth-frame motion (platform q, v and v'), the
    // radiation states follow the platform velocity and load the platform: dense couplings of the
    // AHC and radiation states (the string's below)
    const int nd = X.radiation + X.radiation_states;  // [0, nd): AHC and radiation states
    for (int k = oe; k < oe + nd; ++k) {
      for (int j = oq; j < oq + nq; ++j) p.emplace_back(k, j);
      for (int j = ov; j < ov + nv; ++j) p.emplace_back(k, j);
      for (int j = oe; j < oe + nd; ++j) p.emplace_back(k, j);
    }
    for (int i = ov; i < ov + nv; ++i)
      for (int j = oe; j < oe + nd; ++j) p.emplace_back(i, j);
    stringJacobianPattern(nq, nv, oq, ov, oe, p);
    return;
  }
  // AHC: (z, F)' from the crown heave (q, v of the stroke) and (z, F); F acts on the stroke
  for (int k = 0; k < kAhcStates; ++k) {
    const int row = oe + X.ahc + k;
    p.emplace_back(row, oq + L.q_stroke);
    p.emplace_back(row, ov + L.v_stroke);
    for (int j = 0; j < kAhcStates; ++j) p.emplace_back(row, oe + X.ahc + j);
  }
  for (int j = 0; j < kAhcStates; ++j) p.emplace_back(ov + L.v_stroke, oe + X.ahc + j);
  stringJacobianPattern(nq, nv, oq, ov, oe, p);
}

std::string RigExtras::componentName(int k) const {
  const RigExtraLayout& X = rig_.extra_layout_;
  if (k == X.ahc) return "ahc integral state z (m s)";
  if (k == X.ahc + 1) return "ahc actuator force F (N)";
  if (k >= X.radiation && k < X.radiation + X.radiation_states)
    return "platform radiation state " + std::to_string(k - X.radiation);
  if (rig_.string_ && k >= X.string && k < X.string + X.string_states)
    return "drill string " + rig_.string_->componentName(k - X.string);
  return "e[" + std::to_string(k) + "]";
}

RigOde::RigOde(Rig& rig)
    : rig_(rig),
      nq_(rig.system().model().nq),
      nv_(rig.system().model().nv),
      ne_(rig.extraLayout().size),
      qdd_(nv_),
      lambda_(rig.system().nc()),
      qdot_(nq_),
      xdot_(nq_ + nv_ + ne_) {}

void RigOde::rhs(double t, const double* x, double* xdot) {
  const Eigen::Map<const Eigen::VectorXd> q(x, nq_), v(x + nq_, nv_);
  Eigen::Map<Eigen::VectorXd> qd(xdot, nq_), vd(xdot + nq_, nv_);
  rig_.extras().evaluate(t, q, v, x + nq_ + nv_, xdot + nq_ + nv_);
  ConstrainedMultibody& sys = rig_.system();
  sys.accelerations(t, q, v, rig_.params_.baumgarte_alpha, rig_.params_.baumgarte_beta, vd, lambda_);
  configurationRate(sys.model(), q, v, qd);
  rig_.extras().finish(t, q, v, vd, x + nq_ + nv_, xdot + nq_ + nv_);
}

double RigOde::hydroHeaveAcceleration(const double* x, const double* xdot) const {
  const Model& m = rig_.sys_->model();
  const int qp = m.idx_q[rig_.layout_.platform], vp = m.idx_v[rig_.layout_.platform];
  return RigPlatform::heaveAcceleration(x + qp, x + nq_ + vp, xdot + nq_ + vp);
}

// ---- elastic string part (string states in e, crown-block load, Jacobian patterns) ----

TopPoint RigExtras::stringTop(const ConstVecRef& q, const ConstVecRef& v, double t) const {
  // the crown block, earth frame, from its initial position
  const RigLayout& L = rig_.layout_;
  TopPoint top;
  if (rig_.platform_) {
    const AhcInput k = hydroAhcInput(q, v);
    top.z = k.crown_heave - rig_.params_.initial_stroke;
    top.v = k.crown_heave_rate;
  } else {
    const PlatformState ps = platformHeave(rig_.params_.platform, t);
    top.z = ps.z + q[L.q_stroke] - rig_.params_.initial_stroke;
    top.v = ps.zd + v[L.v_stroke];
  }
  top.a = 0.0;  // not used by the drill-line top
  return top;
}

void RigExtras::stringPart(double t, const ConstVecRef& q, const ConstVecRef& v, const double* e, double* e_rate) {
  const ElasticString* str = rig_.string_.get();
  if (!str) return;
  const RigExtraLayout& X = rig_.extra_layout_;
  const TopPoint top = stringTop(q, v, t);
  rig_.inputs_->string_load = str->topForce(top, e + X.string);
  str->rhs(top, e + X.string, e_rate + X.string);
}

void RigExtras::stringJacobianPattern(int nq, int nv, int oq, int ov, int oe,
                                      std::vector<std::pair<int, int>>& p) const {
  const ElasticString* str = rig_.string_.get();
  if (!str) return;
  const RigLayout& L = rig_.layout_;
  const int u0 = oe + rig_.extra_layout_.string, v0 = u0 + 1;
  for (int r = ov; r < ov + nv; ++r) p.emplace_back(r, u0), p.emplace_back(r, v0);  // accelerations <- line tension
  // top node <- crown-block earth-frame heave: the stroke, and the platform's pose and twist
  if (rig_.platform_) {
    for (int j = 0; j < nq; ++j) p.emplace_back(v0, oq + j);
    for (int j = 0; j < nv; ++j) p.emplace_back(v0, ov + j);
  } else {
    p.emplace_back(v0, oq + L.q_stroke), p.emplace_back(v0, ov + L.v_stroke);
  }
  JacobianPattern band;
  str->appendJacobianPattern(u0, band);
  for (size_t k = 0; k < band.size(); ++k) p.emplace_back(band.rows[k], band.cols[k]);
}

JacobianPattern RigOde::jacobianPattern() const {
  // rig block (q, v, AHC and radiation states) dense, then the string's couplings and band
  JacobianPattern p;
  const int nr = stringOffset();
  for (int c = 0; c < nr; ++c)
    for (int r = 0; r < nr; ++r) p.add(r, c);
  std::vector<std::pair<int, int>> s;
  rig_.extras_->stringJacobianPattern(nq_, nv_, 0, nq_, nq_ + nv_, s);
  for (const auto& [r, c] : s) p.add(r, c);
  return p;
}

std::unique_ptr<ElasticString> makeElasticString(const RigParams& p) {
  ElasticStringParams e = p.elastic_string;
  e.string = p.drill_string;
  e.top = StringTop::DrillLine;
  return std::make_unique<ElasticString>(e);
}

// ---- end of the elastic string part ----

std::string RigOde::componentName(int k) const {
  if (k < nq_) return rig_.sys_->coordinateName(k);
  if (k < nq_ + nv_) return "v[" + std::to_string(k - nq_) + "]";
  return rig_.extras_->componentName(k - nq_ - nv_);
}

RigOutputs RigOde::outputs(double t, const Eigen::VectorXd& x) {
  rhs(t, x.data(), xdot_.data());
  const RigLayout& L = rig_.layout_;
  const Rig& r = rig_;
  RigOutputs o;
  o.stroke = x[L.q_stroke];
  o.stroke_rate = x[nq_ + L.v_stroke];
  o.stroke_acceleration = xdot_[nq_ + L.v_stroke];
  if (r.platform_) {
    const Model& m = r.sys_->model();
    const int qp = m.idx_q[L.platform], vp = m.idx_v[L.platform];
    const PlatformKinematics k = r.platform_->kinematics(x.data() + qp, x.data() + nq_ + vp, o.stroke, o.stroke_rate);
    o.platform = {k.eta(2), k.u(2), hydroHeaveAcceleration(x.data(), xdot_.data())};
    o.platform_displacement = k.eta;
    o.crown_heave = k.crown_z;
    o.crown_heave_rate = k.crown_zd;
  } else {
    o.platform = platformHeave(r.params_.platform, t);
    o.crown_heave = o.platform.z + o.stroke;
    o.crown_heave_rate = o.platform.zd + o.stroke_rate;
  }
  double X = 0.0;
  for (int k = 0; k < 2; ++k) {
    o.extension[k] = x[L.q_rod[k]];
    X += o.extension[k];
    if (r.params_.friction_enabled) o.friction_force += sealFriction(r.friction_, x[nq_ + L.v_rod[k]]);
  }
  const GasSpringState gs = gasSpring(r.gas_, X);
  o.gas_volume = gs.volume;
  o.gas_pressure = gs.pressure;
  o.cylinder_force = gs.force;
  o.gas_energy = gasSpringEnergy(r.gas_, X);
  o.end_stop_force = endStop(r.params_.end_stops, o.stroke, o.stroke_rate).force;
  o.ahc_force = r.ahc_.enabled ? x[nq_ + nv_ + r.extra_layout_.ahc + 1] : 0.0;
  const double g = r.params_.drill_string.gravity;
  ConstrainedMultibody& sys = rig_.system();
  const Model& m = sys.model();
  if (r.string_) {  // the drill-line tension
    const TopPoint top = r.extras_->stringTop(x.head(nq_), x.segment(nq_, nv_), t);
    const double* xs = x.data() + nq_ + nv_ + r.extra_layout_.string;
    o.hook_load = r.string_->topForce(top, xs);
    const StringEnergy en = r.string_->energy(top, xs);
    o.string_kinetic_energy = en.kinetic;
    o.string_elastic_energy = en.elastic;
  } else if (r.platform_) {  // the string's earth-frame vertical acceleration from the kinematics
    forwardKinematics(m, sys.data(), x.head(nq_), x.segment(nq_, nv_), xdot_.segment(nq_, nv_));
    o.hook_load = r.load_.string_mass * (g + pointAcceleration(sys.data(), L.string, r.string_com_).z()) - r.buoyancy_;
  } else {
    o.hook_load = r.load_.string_mass * (g + o.platform.zdd + o.stroke_acceleration) - r.buoyancy_;
  }
  o.constraint_residual = sys.positionResidual(x.head(nq_));
  forwardKinematics(m, sys.data(), x.head(nq_), x.segment(nq_, nv_));
  o.kinetic_energy = kineticEnergy(m, sys.data());
  o.potential_energy = potentialEnergy(m, sys.data());
  if (L.string >= 0) o.potential_energy -= r.buoyancy_ * sys.data().X_world_body[L.string].p.z();
  return o;
}

RigDae::RigDae(Rig& rig) : ConstrainedDae(rig.system(), &rig.extras()), rig_(rig) {}

void RigDae::initialValues(Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  const Model& m = rig_.system().model();
  const Eigen::VectorXd x = rig_.initialState();
  ConstrainedDae::initialValues(0.0, x.head(m.nq), x.segment(m.nq, m.nv), x.tail(rig_.extraLayout().size), y,
                                 yp);
}

}  // namespace heavesim
