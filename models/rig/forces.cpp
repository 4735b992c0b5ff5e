#include "models/rig/forces.hpp"

#include "solver/algorithms.hpp"

namespace heavesim {

void RigForces::apply(double, const Model&, const Data& data, const ConstVecRef& q, const ConstVecRef& v, VecRef tau,
                      Force* f_ext) const {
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

}  // namespace heavesim
