#include "models/rig/vessel_coupling.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "models/vessel/volturnus.hpp"

namespace heavesim {

namespace {

/// The vessel of the rig's hydrodynamic mode: the spec's vessel in the rig's regular wave.
VesselParams rigVessel(const HydroPlatformSpec& spec, double amplitude, double period, double phase, double ramp_time) {
  if (spec.radiation == RadiationModel::Convolution)
    throw std::invalid_argument("expected state-space or none radiation in the rig, got convolution");
  if (spec.dofs != kAllDofs)
    throw std::invalid_argument("expected all six DOFs free in the rig (platform.dofs is for heavesim platform and hydro rao)");
  VesselParams v = spec;
  v.wave = {amplitude, period, phase, ramp_time};
  if (!spec.mass) {  // the budget balances the hull itself
    v.pretension_auto = false;
    v.pretension = 0.0;
  }
  return v;
}

}  // namespace

RigPlatform::RigPlatform(const HydroPlatformSpec& spec, double amplitude, double period, double phase,
                         double ramp_time, double rig_mass, double string_buoyancy, double gravity)
    : spec_(spec), vessel_(rigVessel(spec, amplitude, period, phase, ramp_time)) {
  budget_ = massBudget(vessel_.database(), vessel_.body(), vessel_.displacedVolume(), rig_mass, string_buoyancy, gravity,
                       spec.mass.has_value(), vessel_.elementParams().vertical_force);
}

PlatformMassBudget RigPlatform::massBudget(const HydroDatabase& db, const PlatformParams& vessel, double V,
                                           double rig_mass, double string_buoyancy, double gravity, bool user_mass,
                                           double vertical_force) {
  // the vessel minus the rig (and the mud-buoyed string) at the equipment height
  PlatformMassBudget b;
  b.displaced_volume = V;
  b.buoyancy_mass = db.rho * V;
  b.rig_mass = rig_mass;
  b.string_buoyancy = string_buoyancy;
  const double M = vessel.mass;
  if (user_mass) {
    const double net = db.rho * db.g * V + vertical_force - M * gravity;
    if (!(std::abs(net) <= 1e-6 * M * gravity)) {
      std::ostringstream s;
      s.precision(10);
      s << "expected weight and buoyancy in balance at rest with the rig (rho V = " << db.rho * V
        << " kg; or platform.pretension: auto), got a net vertical force of " << net << " N";
      throw RigParameterError("platform.mass", s.str());
    }
    b.platform_mass = M + string_buoyancy / gravity - rig_mass;
  } else {
    b.platform_mass = (db.rho * db.g * V + string_buoyancy) / gravity - rig_mass;
  }
  const double removed = M - b.platform_mass;
  const double equipment = user_mass ? M : M - kVolturnusHullMass;  // what the rig may take
  if (!(removed < equipment)) {
    std::ostringstream s;
    s << "expected rig bodies lighter than the platform's " << (user_mass ? "mass" : "drilling equipment") << " ("
      << equipment << " kg), got " << removed << " kg (rig " << rig_mass << " kg less the string buoyancy "
      << string_buoyancy / gravity << " kg)";
    throw std::invalid_argument(s.str());
  }
  // about the origin, less the point mass at the equipment height, back to the new centre of mass
  const Vec3 c = vessel.com, e(0.0, 0.0, kVolturnusEquipmentHeight);
  auto shift = [](const Vec3& r) { return Mat3(r.squaredNorm() * Mat3::Identity() - r * r.transpose()); };
  b.platform_com = (M * c - removed * e) / b.platform_mass;
  b.platform_inertia = vessel.inertia_com + M * shift(c) - removed * shift(e) - b.platform_mass * shift(b.platform_com);
  if (!(Eigen::SelfAdjointEigenSolver<Mat3>(b.platform_inertia).eigenvalues().minCoeff() > 0.0)) {
    std::ostringstream s;
    s << "expected a hull inertia that stays positive definite once the rig (" << removed << " kg at z = "
      << e.z() << " m) is taken off the platform's, got its smallest principal moment "
      << Eigen::SelfAdjointEigenSolver<Mat3>(b.platform_inertia).eigenvalues().minCoeff() << " kg m^2";
    throw std::invalid_argument(s.str());
  }
  return b;
}

int RigPlatform::addBody(Model& m) const {
  return vessel_.addBody(m, {budget_.platform_mass, budget_.platform_com, budget_.platform_inertia});
}

PlatformKinematics RigPlatform::kinematics(const double* q, const double* v, double s, double sd) const {
  const SE3 X = freeJointPose(q);
  const Eigen::Map<const Vec6> vb(v);
  PlatformKinematics k;
  k.eta = platformDisplacement(X);
  k.u = platformVelocity(X, vb);
  const Vec3 r(0.0, 0.0, spec_.crown_height + s);
  k.crown_z = X.p.z() + X.R.row(2).dot(r) - spec_.crown_height;
  const Vec3 vc = vb.tail<3>() + vb.head<3>().cross(r) + Vec3(0.0, 0.0, sd);
  k.crown_zd = X.R.row(2).dot(vc);
  return k;
}

Mat6 RigPlatform::attachedMassMatrix(const Model& m, const Data& data) {
  Mat6 I = Mat6::Zero();
  for (int i = 1; i < m.nbodies(); ++i) {
    const SE3& X = data.X_world_body[i];
    const Mat3 R = X.R;
    if (m.parent[i] == 0 && m.joint[i].type == JointType::Prismatic) {
      // a body sliding along an earth axis e from the earth, tied to the platform at its centre of
      // mass r (the hanging drill string, topology.hpp): it moves with the platform point's velocity
      // along e only, e . (v + omega x r) = c . [omega; v] with c = [r x e; e]
      const Vec3 e = R * m.S[i].tail<3>(), r = X.p + R * m.com[i];
      Vec6 c;
      c << r.cross(e), e;
      I += m.mass[i] * c * c.transpose();
      continue;
    }
    I += rigidInertia(m.mass[i], X.p + R * m.com[i], (R * m.I_com[i] * R.transpose()).eval());
  }
  return wamitToSpatial(I);
}

}  // namespace heavesim
