// The rig in the DAE form for IDA: y = (q, v, e, lambda, mu), ConstrainedDae (stabilised index 2,
// g = 0 and G v = 0 exactly) with the rig's extra states (RigExtras, models/rig/extras.hpp).
#pragma once

#include <Eigen/Core>

#include "models/rig/rig.hpp"
#include "solver/constrained_system.hpp"

namespace heavesim {

/// The rig in the DAE form (IDA): y = (q, v, e, lambda, mu); see ConstrainedDae.
class RigDae : public ConstrainedDae {
 public:
  explicit RigDae(Rig& rig);
  using ConstrainedDae::initialValues;  // at any consistent (t, q, v, e)
  /// Consistent (y0, y0') at the rig's initial state (at rest, assembled): lambda from the
  /// constrained accelerations, mu = 0.
  void initialValues(Eigen::VectorXd& y, Eigen::VectorXd& yp);
  /// The ODE state x = (q, v, e) of y.
  Eigen::VectorXd odeState(const Eigen::VectorXd& y) const { return y.head(multiplierOffset()); }

 private:
  Rig& rig_;
};

}  // namespace heavesim
