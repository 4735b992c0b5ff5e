// Kinematic-tree model (constant) and its preallocated workspace (Data).
//
// Bodies are numbered 1..nb in a topological order (parent index < body index); index 0 is the
// fixed world. Each body owns the joint that connects it to its parent. The body frame IS the
// joint's child frame: X_parent_body = X_parent_joint * X_J(q), where X_parent_joint is the
// constant joint placement in the parent body frame and X_J the joint motion.
//
// Joint coordinates:
//   fixed      nq = 0, nv = 0
//   revolute   nq = 1, nv = 1   rotation q about `axis` (unit, joint frame); v = q-dot
//   prismatic  nq = 1, nv = 1   translation q along `axis` (unit, joint frame); v = q-dot
//   spherical  nq = 4, nv = 3   unit quaternion (w, x, y, z) of X_J; v = omega in the body frame
//   free       nq = 7, nv = 6   (position of the body origin in the parent joint frame (3),
//                               quaternion (w, x, y, z) (4)); v = [omega; v_origin] in the body
//                               frame, so q-dot != v (see integrateConfigurationRate).
// Quaternions are normalised where they are read, so a drifting norm never changes the
// dynamics; the exact flow keeps the norm, and outputs are normalised (normalizeConfiguration).
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "solver/spatial.hpp"

namespace heavesim {

enum class JointType : int { Fixed, Revolute, Prismatic, Spherical, Free };

const char* jointTypeName(JointType t);

struct Joint {
  JointType type = JointType::Fixed;
  Vec3 axis = Vec3::UnitZ();  ///< unit axis in the joint frame (revolute, prismatic)
  SE3 X_parent_joint;         ///< placement of the joint frame in the parent body frame
  double damping = 0.0;       ///< linear joint damping, N m s/rad or N s/m (1-DOF joints)
  double stiffness = 0.0;     ///< linear joint spring, N m/rad or N/m (1-DOF joints)
  double q_rest = 0.0;        ///< spring rest position, rad or m

  static Joint fixed(const SE3& placement = SE3::Identity());
  static Joint revolute(const Vec3& axis, const SE3& placement = SE3::Identity());
  static Joint prismatic(const Vec3& axis, const SE3& placement = SE3::Identity());
  static Joint spherical(const SE3& placement = SE3::Identity());
  static Joint free(const SE3& placement = SE3::Identity());

  int nq() const;
  int nv() const;
};

class Model {
 public:
  Model();

  /// Adds a body below `parent` (0 = world, or a body already added) and returns its index.
  /// `inertia` is the 6x6 spatial inertia about the body frame origin in body coordinates
  /// (use rigidInertia(); any symmetric positive semi-definite 6x6 is accepted).
  int addBody(int parent, const Joint& joint, const Mat6& inertia, std::string name = {});

  /// Adds a hydrodynamic added-mass (or any non-gravitating) 6x6 inertia to body i (body frame,
  /// about the body origin). It takes part in the dynamics but not in gravity.
  void addAddedInertia(int i, const Mat6& added);

  /// Looks a body up by name (hashed: model files of 10,000 bodies load in linear time); returns -1
  /// if absent (set-up only, not for hot paths).
  int bodyIndex(const std::string& name) const;

  int nbodies() const { return static_cast<int>(parent.size()); }  ///< including world (0)
  int nq = 0;
  int nv = 0;
  Vec3 gravity{0.0, 0.0, -9.80665};  ///< world frame, m/s^2

  // per body (index 0 = world, unused entries)
  std::vector<int> parent;
  std::vector<Joint> joint;
  std::vector<Mat6> inertia;        ///< total spatial inertia used by the dynamics
  std::vector<Mat6> added_inertia;  ///< part of `inertia` that does not gravitate (added mass)
  bool has_added_inertia = false;
  std::vector<std::string> name;
  std::vector<int> idx_q;  ///< first configuration coordinate of the body's joint
  std::vector<int> idx_v;  ///< first velocity coordinate of the body's joint
  std::vector<Motion> S;   ///< motion subspace column for 1-DOF joints (body frame)

  // Derived at addBody for speed (not to be set by hand):
  std::vector<Mat3> rev_B, rev_C;  ///< revolute: R(q) = P + sin(q) B + (1 - cos(q)) C (P placement)
  std::vector<char> rigid;         ///< inertia has rigid-body structure (mass, com, I_com valid)
  std::vector<double> mass;        ///< kg
  std::vector<Vec3> com;           ///< centre of mass, body frame, m
  std::vector<Mat3> I_com;         ///< rotational inertia about the centre of mass, kg m^2

  /// Neutral configuration: zeros, identity quaternions.
  Eigen::VectorXd neutralConfiguration() const;

 private:
  std::unordered_map<std::string, int> index_of_name_;  ///< name -> body index, kept by addBody
};

/// Splits a spatial inertia into (mass m, centre of mass c, rotational inertia Ic about it) when it
/// has rigid-body structure (to 1e-12 of its largest entry); false otherwise.
bool rigidParts(const Mat6& I, double& m, Vec3& c, Mat3& Ic);

/// Preallocated workspace for the algorithms; sized once from the model.
struct Data {
  /// `mass_matrix` false leaves M empty (nv x nv doubles: 800 MB for a 10,000-body chain), for
  /// users that never call crba; crba then sizes it on its first call (allocating once).
  explicit Data(const Model& model, bool mass_matrix = true);

  std::vector<SE3> X_parent_body;  ///< joint transform composed with its placement
  std::vector<SE3> X_world_body;   ///< body poses
  std::vector<Motion> v;           ///< body spatial velocity, body frame
  std::vector<Motion> a;           ///< body spatial acceleration, body frame (no gravity)
  std::vector<Motion> c;           ///< velocity-product acceleration v x (S qd), body frame
  // world-frame quantities of the articulated-body algorithm (about the world origin)
  std::vector<Motion> ov, oa, oc;  ///< velocity, acceleration (with the -g root trick), bias
  std::vector<Motion> oS;          ///< 1-DOF joint axis in world coordinates
  std::vector<Mat6> oSm;           ///< multi-DOF motion subspace in world coordinates (first nv columns)
  std::vector<Force> f;            ///< RNEA body forces / ABA bias forces
  std::vector<Mat6> IA;            ///< articulated (ABA) / composite (CRBA) inertias
  std::vector<Force> pA;           ///< articulated bias forces
  std::vector<Vec6> U;             ///< ABA: IA S for 1-DOF joints
  std::vector<double> Dinv;        ///< ABA: 1 / (S^T IA S) for 1-DOF joints
  std::vector<double> u;           ///< ABA: tau - S^T pA for 1-DOF joints
  std::vector<Eigen::Matrix<double, 6, 6>> Umulti;   ///< ABA: IA S for multi-DOF joints
  std::vector<Eigen::Matrix<double, 6, 6>> Dmulti;   ///< ABA: D^-1 for multi-DOF joints
  std::vector<Vec6> umulti;                          ///< ABA: tau - S^T pA for multi-DOF joints

  /// Acceleration of the root (world) frame relative to an inertial frame, m/s^2, world axes.
  /// The root frame may translate (not rotate) with a prescribed motion, e.g. the deck of a
  /// vessel in heave: the algorithms then give the dynamics seen in that frame, i.e. every
  /// inertia feels the pseudo-gravity -base_acceleration besides gravity. Default zero.
  Vec3 base_acceleration = Vec3::Zero();

  Eigen::VectorXd tau;   ///< RNEA output
  Eigen::VectorXd qdd;   ///< ABA output
  Eigen::MatrixXd M;     ///< CRBA output (both triangles); empty until crba if built without it
  Eigen::VectorXd nle;   ///< bias forces C(q, v) + gravity
};

}  // namespace heavesim
