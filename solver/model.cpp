#include "solver/model.hpp"

#include <stdexcept>

namespace heavesim {

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::Spherical: return "spherical";
    case JointType::Free: return "free";
  }
  return "?";
}

namespace {
Joint make(JointType type, const Vec3& axis, const SE3& placement) {
  Joint j;
  j.type = type;
  j.axis = axis;
  j.X_parent_joint = placement;
  return j;
}
Vec3 unitAxis(const Vec3& axis) {
  const double n = axis.norm();
  if (!(n > 1e-12)) throw std::invalid_argument("joint axis must be a non-zero vector");
  return axis / n;
}
}  // namespace

Joint Joint::fixed(const SE3& placement) { return make(JointType::Fixed, Vec3::UnitZ(), placement); }
Joint Joint::revolute(const Vec3& axis, const SE3& placement) {
  return make(JointType::Revolute, unitAxis(axis), placement);
}
Joint Joint::prismatic(const Vec3& axis, const SE3& placement) {
  return make(JointType::Prismatic, unitAxis(axis), placement);
}
Joint Joint::spherical(const SE3& placement) { return make(JointType::Spherical, Vec3::UnitZ(), placement); }
Joint Joint::free(const SE3& placement) { return make(JointType::Free, Vec3::UnitZ(), placement); }

int Joint::nq() const {
  switch (type) {
    case JointType::Fixed: return 0;
    case JointType::Revolute:
    case JointType::Prismatic: return 1;
    case JointType::Spherical: return 4;
    case JointType::Free: return 7;
  }
  return 0;
}
int Joint::nv() const {
  switch (type) {
    case JointType::Fixed: return 0;
    case JointType::Revolute:
    case JointType::Prismatic: return 1;
    case JointType::Spherical: return 3;
    case JointType::Free: return 6;
  }
  return 0;
}

Model::Model() {
  parent.push_back(-1);
  joint.push_back(Joint{});
  inertia.push_back(Mat6::Zero());
  added_inertia.push_back(Mat6::Zero());
  name.push_back("world");
  index_of_name_.emplace("world", 0);
  idx_q.push_back(0);
  idx_v.push_back(0);
  S.push_back(Motion::Zero());
  rev_B.push_back(Mat3::Zero());
  rev_C.push_back(Mat3::Zero());
  rigid.push_back(1);
  mass.push_back(0.0);
  com.push_back(Vec3::Zero());
  I_com.push_back(Mat3::Zero());
}

bool rigidParts(const Mat6& I, double& m, Vec3& c, Mat3& Ic) {
  m = I(3, 3);
  const double scale = 1e-12 * (1.0 + I.cwiseAbs().maxCoeff());
  if (!((I.bottomRightCorner<3, 3>() - m * Mat3::Identity()).cwiseAbs().maxCoeff() <= scale)) return false;
  const Mat3 H = I.topRightCorner<3, 3>();
  if (!((H + H.transpose()).cwiseAbs().maxCoeff() <= scale)) return false;
  if (!((H.transpose() - I.bottomLeftCorner<3, 3>()).cwiseAbs().maxCoeff() <= scale)) return false;
  if (m <= 0.0) {
    if (H.cwiseAbs().maxCoeff() > scale) return false;
    c.setZero();
  } else {
    c = Vec3(H(2, 1), H(0, 2), H(1, 0)) / m;
  }
  const Mat3 cx = skew(c);
  Ic = I.topLeftCorner<3, 3>() + m * cx * cx;
  return true;
}

int Model::addBody(int parent_index, const Joint& j, const Mat6& I, std::string body_name) {
  const int i = nbodies();
  if (parent_index < 0 || parent_index >= i)
    throw std::invalid_argument("body '" + body_name + "': parent index " + std::to_string(parent_index) +
                                " does not name the world (0) or an existing body");
  if (!I.isApprox(I.transpose(), 1e-12 * (1.0 + I.norm())))
    throw std::invalid_argument("body '" + body_name + "': spatial inertia is not symmetric");
  if (j.type == JointType::Revolute || j.type == JointType::Prismatic) {
    if (std::abs(j.axis.norm() - 1.0) > 1e-9)
      throw std::invalid_argument("body '" + body_name + "': joint axis is not a unit vector");
  }
  if (!body_name.empty() && bodyIndex(body_name) >= 0)
    throw std::invalid_argument("body '" + body_name + "' is defined twice");
  parent.push_back(parent_index);
  joint.push_back(j);
  inertia.push_back(I);
  added_inertia.push_back(Mat6::Zero());
  name.push_back(body_name.empty() ? "body" + std::to_string(i) : std::move(body_name));
  index_of_name_.emplace(name.back(), i);
  idx_q.push_back(nq);
  idx_v.push_back(nv);
  Motion s = Motion::Zero();
  if (j.type == JointType::Revolute) s.head<3>() = j.axis;
  if (j.type == JointType::Prismatic) s.tail<3>() = j.axis;
  S.push_back(s);
  Mat3 B = Mat3::Zero(), C = Mat3::Zero();
  if (j.type == JointType::Revolute) {
    const Mat3 K = skew(j.axis);
    B = j.X_parent_joint.R * K;
    C = B * K;
  }
  rev_B.push_back(B);
  rev_C.push_back(C);
  double m = 0.0;
  Vec3 c = Vec3::Zero();
  Mat3 Ic = Mat3::Zero();
  rigid.push_back(rigidParts(I, m, c, Ic) ? 1 : 0);
  mass.push_back(m);
  com.push_back(c);
  I_com.push_back(Ic);
  nq += j.nq();
  nv += j.nv();
  return i;
}

void Model::addAddedInertia(int i, const Mat6& added) {
  if (i < 1 || i >= nbodies()) throw std::invalid_argument("addAddedInertia: no body " + std::to_string(i));
  if (!added.isApprox(added.transpose(), 1e-12 * (1.0 + added.norm())))
    throw std::invalid_argument("body '" + name[i] + "': added inertia is not symmetric");
  inertia[i] += added;
  added_inertia[i] += added;
  rigid[i] = 0;
  has_added_inertia = true;
}

int Model::bodyIndex(const std::string& n) const {
  const auto it = index_of_name_.find(n);
  return it == index_of_name_.end() ? -1 : it->second;
}

Eigen::VectorXd Model::neutralConfiguration() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  for (int i = 1; i < nbodies(); ++i) {
    if (joint[i].type == JointType::Spherical) q[idx_q[i]] = 1.0;
    if (joint[i].type == JointType::Free) q[idx_q[i] + 3] = 1.0;
  }
  return q;
}

Data::Data(const Model& model, bool mass_matrix) {
  const int n = model.nbodies();
  X_parent_body.assign(n, SE3::Identity());
  X_world_body.assign(n, SE3::Identity());
  v.assign(n, Motion::Zero());
  a.assign(n, Motion::Zero());
  c.assign(n, Motion::Zero());
  ov.assign(n, Motion::Zero());
  oa.assign(n, Motion::Zero());
  oc.assign(n, Motion::Zero());
  oS.assign(n, Motion::Zero());
  oSm.assign(n, Mat6::Zero());
  f.assign(n, Force::Zero());
  IA.assign(n, Mat6::Zero());
  pA.assign(n, Force::Zero());
  U.assign(n, Vec6::Zero());
  Dinv.assign(n, 0.0);
  u.assign(n, 0.0);
  Umulti.assign(n, Mat6::Zero());
  Dmulti.assign(n, Mat6::Zero());
  umulti.assign(n, Vec6::Zero());
  tau = Eigen::VectorXd::Zero(model.nv);
  qdd = Eigen::VectorXd::Zero(model.nv);
  if (mass_matrix) M = Eigen::MatrixXd::Zero(model.nv, model.nv);
  nle = Eigen::VectorXd::Zero(model.nv);
}

}  // namespace heavesim
