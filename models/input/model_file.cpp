#include "models/input/model_file.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace heavesim {

namespace {

Mat3 rpyRotation(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Joint parseJoint(const InputNode& n) {
  n.checkKeys({"type", "axis", "position", "rpy", "stiffness", "damping", "rest"});
  const std::string type = n["type"].asChoice({"fixed", "revolute", "prismatic", "spherical", "free"});
  SE3 placement;
  if (auto p = n.optional("position")) placement.p = p->asVec3();
  if (auto r = n.optional("rpy")) placement.R = rpyRotation(r->asVec3());
  Joint j;
  if (type == "revolute" || type == "prismatic") {
    const InputNode axis_node = n["axis"];
    const Vec3 axis = axis_node.asVec3();
    if (!std::isfinite(axis.norm())) axis_node.fail("an axis vector of finite length (its norm overflows)");
    if (!(axis.norm() > 1e-12)) axis_node.fail("a non-zero axis vector");
    j = type == "revolute" ? Joint::revolute(axis, placement) : Joint::prismatic(axis, placement);
  } else {
    if (n.has("axis")) n["axis"].failMessage("a " + type + " joint has no axis");
    j = type == "fixed" ? Joint::fixed(placement) : type == "spherical" ? Joint::spherical(placement) : Joint::free(placement);
  }
  for (const char* key : {"stiffness", "damping", "rest"}) {
    if (!n.has(key)) continue;
    if (j.nv() != 1) n[key].failMessage(std::string(key) + " applies to revolute and prismatic joints only");
  }
  if (auto s = n.optional("stiffness")) j.stiffness = s->asDouble(0.0, 1e300);
  if (auto d = n.optional("damping")) j.damping = d->asDouble(0.0, 1e300);
  if (auto r = n.optional("rest")) j.q_rest = r->asDouble();
  return j;
}

Mat3 parseInertia(const InputNode& n) {
  const std::vector<double> v = n.asDoubles();
  if (v.size() != 6) n.fail("6 numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]");
  Mat3 I;
  I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues();
  const double tol = 1e-12 * (1.0 + ev.cwiseAbs().maxCoeff());
  if (ev.minCoeff() < -tol) n.fail("a positive semi-definite inertia tensor (kg m^2)");
  // principal moments of a real body satisfy the triangle inequality
  if (ev[0] + ev[1] < ev[2] - tol) n.fail("principal moments satisfying the triangle inequality (a physical body)");
  return I;
}

}  // namespace

Model parseModel(const InputNode& root) {
  root.checkKeys({"gravity", "bodies"});
  Model model;
  if (auto g = root.optional("gravity")) model.gravity = g->asVec3();
  const InputNode bodies = root["bodies"];
  if (!bodies.isSequence() || bodies.size() == 0) bodies.fail("a non-empty list of bodies");
  for (const InputNode& b : bodies.elements()) {
    b.checkKeys({"name", "parent", "joint", "mass", "com", "inertia", "added_inertia"});
    const InputNode name_node = b["name"];
    const std::string name = name_node.asString();
    if (name == "world" || model.bodyIndex(name) >= 0) name_node.fail("a unique body name other than 'world'");
    const InputNode parent_node = b["parent"];
    const std::string parent_name = parent_node.asString();
    const int parent = model.bodyIndex(parent_name);
    if (parent < 0) parent_node.fail("'world' or the name of a body defined above");
    const Joint joint = parseJoint(b["joint"]);
    const InputNode mass_node = b["mass"];
    const double mass = mass_node.asDouble();
    if (joint.type == JointType::Fixed ? mass < 0.0 : !(mass > 0.0))
      mass_node.fail(joint.type == JointType::Fixed ? "a mass >= 0 kg" : "a mass > 0 kg");
    const Vec3 com = b.optional("com") ? b["com"].asVec3() : Vec3::Zero();
    const Mat3 Ic = b.optional("inertia") ? parseInertia(b["inertia"]) : Mat3::Zero();
    if (joint.type == JointType::Free || joint.type == JointType::Spherical) {
      // a rotating joint needs rotational inertia about its origin (else the mass matrix is singular)
      const Mat3 I_joint = Ic + mass * (com.squaredNorm() * Mat3::Identity() - com * com.transpose());
      const double min_moment =
          I_joint.allFinite() ? Eigen::SelfAdjointEigenSolver<Mat3>(I_joint).eigenvalues().minCoeff() : 0.0;
      if (!(min_moment > 1e-12 * (1.0 + I_joint.norm())))
        (b.has("inertia") ? b["inertia"] : b["joint"])
            .failMessage("a " + std::string(joint.type == JointType::Free ? "free" : "spherical") +
                         " joint's body needs a positive definite rotational inertia about the joint (kg m^2)");
    }
    const int i = model.addBody(parent, joint, rigidInertia(mass, com, Ic), name);
    if (auto a = b.optional("added_inertia")) {
      const std::vector<double> v = a->asDoubles();
      if (v.size() != 36) a->fail("36 numbers (a 6x6 matrix, row-major, angular first)");
      const Mat6 A = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(v.data());
      if (!A.isApprox(A.transpose(), 1e-12 * (1.0 + A.norm()))) a->fail("a symmetric 6x6 matrix");
      if (!A.allFinite()) a->fail("36 finite numbers");
      const double min_ev = Eigen::SelfAdjointEigenSolver<Mat6>(0.5 * (A + A.transpose())).eigenvalues().minCoeff();
      if (min_ev < -1e-12 * (1.0 + A.norm())) a->fail("a positive semi-definite 6x6 matrix (added inertia adds kinetic energy)");
      model.addAddedInertia(i, A);
    }
  }
  return model;
}

Model loadModelFile(const std::string& path) { return parseModel(InputNode::loadFile(path)); }
Model loadModelString(const std::string& yaml, const std::string& name) {
  return parseModel(InputNode::loadString(yaml, name));
}

}  // namespace heavesim
