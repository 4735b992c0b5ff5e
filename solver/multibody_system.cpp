#include "solver/multibody_system.hpp"

namespace heavesim {

MultibodySystem::MultibodySystem(Model model)
    : model_(std::move(model)), data_(model_), tau_(model_.nv), f_ext_(model_.nbodies(), Force::Zero()) {}

Eigen::VectorXd MultibodySystem::state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(size());
  x.head(model_.nq) = q;
  x.segment(model_.nq, model_.nv) = v;
  return x;
}

void MultibodySystem::appliedForces(double, const ConstVecRef&, const ConstVecRef&, const double*, VecRef,
                                    Force*, double*) {}

void MultibodySystem::rhs(double t, const double* x, double* xdot) {
  const int nq = model_.nq, nv = model_.nv;
  const Eigen::Map<const Eigen::VectorXd> q(x, nq), v(x + nq, nv);
  Eigen::Map<Eigen::VectorXd> qdot(xdot, nq), vdot(xdot + nq, nv);
  tau_.setZero();
  passiveJointForces(model_, q, v, tau_);
  for (auto& f : f_ext_) f.setZero();
  if (needsKinematics()) forwardKinematics(model_, data_, q, v);
  appliedForces(t, q, v, x + nq + nv, tau_, f_ext_.data(), xdot + nq + nv);
  configurationRate(model_, q, v, qdot);
  vdot = aba(model_, data_, q, v, tau_, f_ext_.data());
}

std::string MultibodySystem::componentName(int k) const {
  const bool is_q = k < model_.nq;
  if (k >= model_.nq + model_.nv) return "extra state " + std::to_string(k - model_.nq - model_.nv);
  const int idx = is_q ? k : k - model_.nq;
  for (int i = 1; i < model_.nbodies(); ++i) {
    const int first = is_q ? model_.idx_q[i] : model_.idx_v[i];
    const int n = is_q ? model_.joint[i].nq() : model_.joint[i].nv();
    if (idx >= first && idx < first + n)
      return std::string(is_q ? "q" : "v") + "[" + std::to_string(idx) + "] (body '" + model_.name[i] + "', " +
             jointTypeName(model_.joint[i].type) + " joint, coordinate " + std::to_string(idx - first) + ")";
  }
  return "x[" + std::to_string(k) + "]";
}

}  // namespace heavesim
