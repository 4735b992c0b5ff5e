#include "models/rig_platform.hpp"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "hydro/hydrostatics.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/retardation.hpp"
#include "models/rig.hpp"

namespace heavesim {

namespace {

constexpr double kEquipmentHeight = 25.0;  // m: the drilling variant's equipment point mass (hydro/README.md)
constexpr double kFreeboard = 15.0;        // m: closes the .gdf hull for nonlinear hydrostatics

std::string dataDir() {
  const char* s = std::getenv("HEAVESIM_SOURCE_DIR");
  return std::string(s ? s : HEAVESIM_SOURCE_ROOT) + "/hydro/data/volturnus_s/";
}

/// The platform's hydrodynamic force element: everything of PlatformHydrodynamics on one body.
class PlatformHydroForce : public AppliedForces {
 public:
  PlatformHydroForce(int body, const PlatformHydrodynamics& h, const PlatformHydroInputs& in)
      : body_(body), h_(h), in_(in) {}
  void apply(double t, const Model&, const Data& data, const ConstVecRef&, const ConstVecRef&, VecRef,
             Force* f_ext) const override {
    f_ext[body_] += h_.bodyForce(t, data.X_world_body[body_], data.v[body_], in_.x_rad, in_.xdot_rad);
  }

 private:
  int body_;
  const PlatformHydrodynamics& h_;
  const PlatformHydroInputs& in_;
};

SE3 freePose(const double* q) {
  const Quat quat(q[3], q[4], q[5], q[6]);
  return SE3(quat.normalized().toRotationMatrix(), Vec3(q[0], q[1], q[2]));
}

}  // namespace

std::string bundledHydroDatabase() { return dataDir() + "IEA-15-240-RWT-UMaineSemi.1"; }

RigPlatform::RigPlatform(const HydroPlatformSpec& spec, double amplitude, double period, double phase,
                         double ramp_time, double rig_mass, double string_buoyancy, double gravity)
    : spec_(spec), db_(loadWamitDatabase(bundledHydroDatabase())), params_(volturnusDrillingPlatform(db_)),
      inputs_(std::make_shared<PlatformHydroInputs>()) {
  PlatformOptions o;
  o.radiation = spec.radiation;
  o.hydrostatics = spec.hydrostatics;
  RadiationFit fit;
  if (spec.radiation == RadiationModel::StateSpace) fit = fitRadiation(db_);
  if (spec.radiation == RadiationModel::Convolution)
    throw std::invalid_argument("expected state-space or none radiation in the rig, got convolution");
  budget_.displaced_volume = params_.displaced_volume;
  if (spec.hydrostatics == HydrostaticsModel::Nonlinear) {
    o.hull = closeAboveWaterline(readGdf(dataDir() + "IEA-15-240-RWT.gdf"), kFreeboard);
    // the mass budget balances the hull mesh's own buoyancy at rest (V_mesh = 20133 m^3)
    budget_.displaced_volume = nonlinearHydrostatics(o.hull, SE3::Identity(), db_.rho, db_.g).force.z() / (db_.rho * db_.g);
  }
  if (amplitude > 0.0) o.waves = regularWave(amplitude, period, spec.wave_heading, phase, db_.depth, ramp_time, db_.g);

  budget_ = massBudget(db_, params_, budget_.displaced_volume, rig_mass, string_buoyancy, gravity);
  // the element uses the displaced volume (linear hydrostatics), the damping and the station keeping
  PlatformParams pe = params_;
  pe.displaced_volume = budget_.displaced_volume;
  hydro_ = std::make_unique<PlatformHydrodynamics>(db_, pe, fit, std::move(o));
  zeros_.assign(hydro_->radiationStates() + 1, 0.0);
  scratch_.assign(hydro_->radiationStates() + 1, 0.0);
  unbind();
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
  const double equipment = M - 1.7838e7;  // the drilling variant's equipment (hull and ballast 1.7838e7 kg)
  if (!(removed < equipment)) {
    std::ostringstream s;
    s << "expected rig bodies lighter than the platform's drilling equipment (" << equipment << " kg), got " << removed
      << " kg (rig " << rig_mass << " kg less the string buoyancy " << string_buoyancy / gravity << " kg)";
    throw std::invalid_argument(s.str());
  }
  const double zc = drilling.com.z();
  b.platform_com = Vec3(0.0, 0.0, (M * zc - removed * kEquipmentHeight) / b.platform_mass);
  b.platform_inertia = drilling.inertia_com;
  for (int k = 0; k < 2; ++k)  // about the origin, less the point mass, back to the new centre of mass
    b.platform_inertia(k, k) += M * zc * zc - removed * kEquipmentHeight * kEquipmentHeight -
                                b.platform_mass * b.platform_com.z() * b.platform_com.z();
  return b;
}

int RigPlatform::addBody(Model& m) const {
  const int b = m.addBody(0, Joint::free(), rigidInertia(budget_.platform_mass, budget_.platform_com, budget_.platform_inertia),
                          "platform");
  m.addAddedInertia(b, hydro_->addedInertia());
  return b;
}

std::shared_ptr<const AppliedForces> RigPlatform::forceElement(int body) const {
  return std::make_shared<PlatformHydroForce>(body, *hydro_, *inputs_);
}

void RigPlatform::bind(const double* x_rad, double* xdot_rad) {
  inputs_->x_rad = x_rad;
  inputs_->xdot_rad = xdot_rad;
}

void RigPlatform::unbind() { bind(zeros_.data(), scratch_.data()); }

PlatformKinematics RigPlatform::kinematics(const double* q, const double* v, double s, double sd) const {
  const SE3 X = freePose(q);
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

double RigPlatform::heaveAcceleration(const double* q, const double* v, const double* vd) {
  const SE3 X = freePose(q);
  const Eigen::Map<const Vec6> vb(v), ab(vd);
  return X.R.row(2).dot(ab.tail<3>() + vb.head<3>().cross(vb.tail<3>()));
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

Vec6c attachedRigRao(Rig& rig, double omega, double heading) {
  const RigPlatform& pl = *rig.platform();
  const Model& m = rig.system().model();
  Data& d = rig.system().data();
  const Eigen::VectorXd x0 = rig.initialState();
  forwardKinematics(m, d, x0.head(m.nq));
  PlatformParams total = pl.params();
  total.mass = 0.0;
  Vec3 mc = Vec3::Zero();
  for (int i = 1; i < m.nbodies(); ++i) {
    total.mass += m.mass[i];
    mc += m.mass[i] * (d.X_world_body[i].p + d.X_world_body[i].R * m.com[i]);
  }
  total.com = mc / total.mass;
  const double g = rig.params().drill_string.gravity;
  const int s = rig.layout().string;
  const Vec3 hook = d.X_world_body[s].p + d.X_world_body[s].R * m.com[s];
  const Mat6 C = totalRestoring(pl.database(), total) + gravityRestoring(-rig.buoyancy() / g, hook, g);
  return solveRao(pl.database(), RigPlatform::attachedMassMatrix(m, d), C, additionalDamping(pl.params()), omega,
                  heading);
}

}  // namespace heavesim
