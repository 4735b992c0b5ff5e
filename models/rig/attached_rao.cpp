#include "models/rig/attached_rao.hpp"

#include "hydro/hydrostatics.hpp"
#include "hydro/platform.hpp"
#include "solver/algorithms.hpp"

namespace heavesim {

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
