#include "models/rig/vessel_coupling.hpp"

#include <sstream>
#include <stdexcept>

#include "models/vessel/volturnus.hpp"

namespace heavesim {

namespace {

/// The vessel of the rig's hydrodynamic mode: the spec's vessel in the rig's regular wave.
VesselParams rigVessel(const HydroPlatformSpec& spec, double amplitude, double period, double phase, double ramp_time) {
  if (spec.radiation == RadiationModel::Convolution)
    throw std::invalid_argument("expected state-space or none radiation in the rig, got convolution");
  VesselParams v = spec;
  v.wave = {amplitude, period, phase, ramp_time};
  return v;
}

}  // namespace

RigPlatform::RigPlatform(const HydroPlatformSpec& spec, double amplitude, double period, double phase,
                         double ramp_time, double rig_mass, double string_buoyancy, double gravity)
    : spec_(spec), vessel_(rigVessel(spec, amplitude, period, phase, ramp_time)) {
  budget_ = massBudget(vessel_.database(), vessel_.body(), vessel_.displacedVolume(), rig_mass, string_buoyancy, gravity);
}

PlatformMassBudget RigPlatform::massBudget(const HydroDatabase& db, const PlatformParams& drilling, double V,
                                           double rig_mass, double string_buoyancy, double gravity) {
  // the drilling variant minus the rig (and the mud-buoyed string) at the equipment height
  PlatformMassBudget b;
  b.displaced_volume = V;
  b.buoyancy_mass = db.rho * V;
  b.rig_mass = rig_mass;
  b.string_buoyancy = string_buoyancy;
  b.platform_mass = (db.rho * db.g * V + string_buoyancy) / gravity - rig_mass;
  const double M = drilling.mass, removed = M - b.platform_mass;
  const double equipment = M - kVolturnusHullMass;  // the drilling variant's equipment
  if (!(removed < equipment)) {
    std::ostringstream s;
    s << "expected rig bodies lighter than the platform's drilling equipment (" << equipment << " kg), got " << removed
      << " kg (rig " << rig_mass << " kg less the string buoyancy " << string_buoyancy / gravity << " kg)";
    throw std::invalid_argument(s.str());
  }
  const double zc = drilling.com.z();
  const double ze = kVolturnusEquipmentHeight;
  b.platform_com = Vec3(0.0, 0.0, (M * zc - removed * ze) / b.platform_mass);
  b.platform_inertia = drilling.inertia_com;
  for (int k = 0; k < 2; ++k)  // about the origin, less the point mass, back to the new centre of mass
    b.platform_inertia(k, k) += M * zc * zc - removed * ze * ze - b.platform_mass * b.platform_com.z() * b.platform_com.z();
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
    I += rigidInertia(m.mass[i], X.p + R * m.com[i], (R * m.I_com[i] * R.transpose()).eval());
  }
  return wamitToSpatial(I);
}

}  // namespace heavesim
