// The multibody tree as an ODE x' = f(t, x) with x = (q, v): q-dot from configurationRate,
// v-dot from the articulated-body algorithm. Force elements derive from it and override
// appliedForces(); nothing here allocates after construction.
#pragma once

#include <string>
#include <vector>

#include "solver/algorithms.hpp"
#include "solver/integrator.hpp"

namespace heavesim {

class MultibodySystem : public OdeSystem {
 public:
  explicit MultibodySystem(Model model);

  int size() const override { return model_.nq + model_.nv + extraStates(); }
  void rhs(double t, const double* x, double* xdot) override;
  std::string componentName(int k) const override;

  const Model& model() const { return model_; }
  Data& data() { return data_; }

  /// Packs (q, v, extra) into a state vector.
  Eigen::VectorXd state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;

 protected:
  /// Number of states beyond (q, v) (force-element states), appended at the end of x.
  virtual int extraStates() const { return 0; }
  /// Applied forces at (t, q, v, extra): add generalised forces to `tau` (size nv, holds the
  /// passive joint forces on entry) and body-frame wrenches to `f_ext` (one per body, zeroed
  /// on entry). Write the derivatives of the extra states to `extra_dot`. Must not allocate.
  virtual void appliedForces(double t, const ConstVecRef& q, const ConstVecRef& v, const double* extra,
                             VecRef tau, Force* f_ext, double* extra_dot);
  /// Called after kinematics are needed by appliedForces: body poses and velocities are in
  /// data() (forwardKinematics(q, v) is run before appliedForces when this returns true).
  virtual bool needsKinematics() const { return false; }

  Model model_;
  Data data_;

 private:
  Eigen::VectorXd tau_;
  std::vector<Force> f_ext_;
};

}  // namespace heavesim
