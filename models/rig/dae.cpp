#include "models/rig/dae.hpp"

#include "models/rig/extras.hpp"

namespace heavesim {

RigDae::RigDae(Rig& rig) : ConstrainedDae(rig.system(), &rig.extras()), rig_(rig) {}

void RigDae::initialValues(Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  const Model& m = rig_.system().model();
  const Eigen::VectorXd x = rig_.initialState();
  ConstrainedDae::initialValues(0.0, x.head(m.nq), x.segment(m.nq, m.nv), x.tail(rig_.extraLayout().size), y,
                                 yp);
}

}  // namespace heavesim
