#include "models/vessel/vessel.hpp"

#include <utility>

#include "hydro/hydrostatics.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/mesh.hpp"
#include "hydro/waves.hpp"
#include "models/vessel/volturnus.hpp"

namespace heavesim {

namespace {

/// The vessel's hydrodynamic force element: everything of PlatformHydrodynamics on one body.
class VesselHydroForce : public AppliedForces {
 public:
  VesselHydroForce(int body, const PlatformHydrodynamics& h, const VesselHydroInputs& in)
      : body_(body), h_(h), in_(in) {}
  void apply(double t, const Model&, const Data& data, const ConstVecRef&, const ConstVecRef&, VecRef,
             Force* f_ext) const override {
    f_ext[body_] += h_.bodyForce(t, data.X_world_body[body_], data.v[body_], in_.x_rad, in_.xdot_rad);
  }

 private:
  int body_;
  const PlatformHydrodynamics& h_;
  const VesselHydroInputs& in_;
};

}  // namespace

Vessel::Vessel(const VesselParams& params)
    : params_(params),
      db_(loadWamitDatabase(params.database.empty() ? bundledHydroDatabase() : params.database)),
      body_(params.body ? *params.body : volturnusDrillingPlatform(db_)),
      inputs_(std::make_shared<VesselHydroInputs>()) {
  PlatformOptions o;
  o.radiation = params_.radiation;
  o.hydrostatics = params_.hydrostatics;
  if (params_.radiation != RadiationModel::None) fit_ = fitRadiation(db_);
  displaced_volume_ = body_.displaced_volume;
  if (params_.hydrostatics == HydrostaticsModel::Nonlinear) {
    o.hull = closeAboveWaterline(readGdf(params_.hull_mesh.empty() ? bundledHullMesh() : params_.hull_mesh),
                                 params_.hull_freeboard);
    // the hull mesh's own buoyancy at rest (VolturnUS-S: V_mesh = 20133 m^3)
    displaced_volume_ = nonlinearHydrostatics(o.hull, SE3::Identity(), db_.rho, db_.g).force.z() / (db_.rho * db_.g);
  }
  const VesselWave& w = params_.wave;
  if (w.amplitude > 0.0)
    o.waves = regularWave(w.amplitude, w.period, params_.wave_heading, w.phase, db_.depth, w.ramp_time, db_.g);
  // the element uses the displaced volume (linear hydrostatics), the damping and the station keeping
  element_params_ = body_;
  element_params_.displaced_volume = displaced_volume_;
  hydro_ = std::make_unique<PlatformHydrodynamics>(db_, element_params_, fit_, std::move(o));
  zeros_.assign(hydro_->radiationStates() + 1, 0.0);
  scratch_.assign(hydro_->radiationStates() + 1, 0.0);
  unbind();
}

int Vessel::addBody(Model& m) const { return addBody(m, {body_.mass, body_.com, body_.inertia_com}); }

int Vessel::addBody(Model& m, const MassProperties& hull) const {
  const int b = m.addBody(0, Joint::free(), rigidInertia(hull.mass, hull.com, hull.inertia_com), "platform");
  m.addAddedInertia(b, hydro_->addedInertia());
  return b;
}

std::shared_ptr<const AppliedForces> Vessel::forceElement(int body) const {
  return std::make_shared<VesselHydroForce>(body, *hydro_, *inputs_);
}

void Vessel::bind(const double* x_rad, double* xdot_rad) {
  inputs_->x_rad = x_rad;
  inputs_->xdot_rad = xdot_rad;
}

void Vessel::unbind() { bind(zeros_.data(), scratch_.data()); }

Vec6 Vessel::displacement(const double* q) { return platformDisplacement(freeJointPose(q)); }

Vec6 Vessel::velocity(const double* q, const double* v) {
  return platformVelocity(freeJointPose(q), Eigen::Map<const Vec6>(v));
}

double Vessel::heaveAcceleration(const double* q, const double* v, const double* vd) {
  const SE3 X = freeJointPose(q);
  const Eigen::Map<const Vec6> vb(v), ab(vd);
  return X.R.row(2).dot(ab.tail<3>() + vb.head<3>().cross(vb.tail<3>()));
}

}  // namespace heavesim
