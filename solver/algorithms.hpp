// Recursive multibody algorithms as free functions on a constant Model and a Data workspace.
// None of them allocates: every buffer lives in Data (sized by its constructor).
//
// External forces `f_ext` (may be null): one spatial force per body index (size nbodies(),
// entry 0 ignored), expressed in the BODY frame about the body origin. Use
// worldForceToBody() to convert a force given in world coordinates.
//
// Generalised forces tau are the total applied joint forces; passive joint springs and
// dampers are NOT included implicitly: add passiveJointForces() where wanted.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/model.hpp"

namespace heavesim {

using ConstVecRef = Eigen::Ref<const Eigen::VectorXd>;
using VecRef = Eigen::Ref<Eigen::VectorXd>;

/// Joint transforms, body poses (X_world_body) and, if v is given, body velocities.
void forwardKinematics(const Model& model, Data& data, const ConstVecRef& q);
void forwardKinematics(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v);
/// ...and body accelerations data.a (body frame, excluding gravity) for joint accelerations qdd.
void forwardKinematics(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v,
                       const ConstVecRef& qdd);

/// Inverse dynamics: data.tau = M(q) qdd + C(q, v) - J^T f_ext. Returns data.tau.
const Eigen::VectorXd& rnea(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v,
                            const ConstVecRef& qdd, const Force* f_ext = nullptr);

/// Forward dynamics (articulated-body algorithm, run in world coordinates): data.qdd. Returns
/// data.qdd. Also leaves the body poses in data.X_world_body and world-frame velocities in
/// data.ov; body-frame velocities and accelerations (data.v, data.a) need forwardKinematics.
const Eigen::VectorXd& aba(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v,
                           const ConstVecRef& tau, const Force* f_ext = nullptr);

/// Joint-space mass matrix (composite-rigid-body algorithm), both triangles: data.M.
const Eigen::MatrixXd& crba(const Model& model, Data& data, const ConstVecRef& q);

/// Bias forces C(q, v) q-dot + g(q) - J^T f_ext (= rnea with qdd = 0): data.nle.
const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data, const ConstVecRef& q,
                                        const ConstVecRef& v, const Force* f_ext = nullptr);

/// The tree with its fixed joints merged (derived once from a Model, for biasForcesAndMass):
/// a body welded to its parent by a fixed joint carries no joint force, so its inertia and
/// external force can be moved, once, to the nearest body above it whose joint moves (its
/// "mover"). Bodies welded to the world (mover 0) take no part in the dynamics.
struct FixedJointMerge {
  explicit FixedJointMerge(const Model& model);
  std::vector<int> mover;         ///< per body: itself if its joint moves, else its parent's mover (0: the world)
  std::vector<SE3> X_mover_body;  ///< per body: constant pose of the body in its mover's frame
  std::vector<char> needs_acceleration;  ///< per body: a moving body is at or below it (its acceleration is needed)
  /// per moving body: its inertia plus its welded descendants' (body frame), the non-gravitating
  /// part of it, and rigid parameters of the sum where it is rigid (as Model::rigid, mass, ...)
  std::vector<Mat6> inertia, added_inertia;
  std::vector<char> rigid, has_added;
  std::vector<double> mass;
  std::vector<Vec3> com;
  std::vector<Mat3> I_com;
};

/// With forwardKinematics(q, v) done in data (X_parent_body, X_world_body, v, c): the bias
/// forces data.nle (= nonLinearEffects) and the mass matrix data.M (= crba) on the merged tree,
/// without recomputing the joint transforms; the same quantities to rounding. Leaves data.a
/// (body accelerations) untouched; uses data.oa, data.f, data.IA, data.oS, data.oSm as scratch.
void biasForcesAndMass(const Model& model, const FixedJointMerge& merge, Data& data, const Force* f_ext = nullptr);

/// tau_out += -stiffness (q - q_rest) - damping v for 1-DOF joints.
void passiveJointForces(const Model& model, const ConstVecRef& q, const ConstVecRef& v, VecRef tau_out);

/// q-dot from (q, v): q-dot = v for 1-DOF joints; quaternion rates and the free joint's
/// position rate R v_origin otherwise. qdot has size nq.
void configurationRate(const Model& model, const ConstVecRef& q, const ConstVecRef& v, VecRef qdot);

/// q_out = q (+) v dt on the configuration manifold (exact exponential for quaternions).
void integrateConfiguration(const Model& model, const ConstVecRef& q, const ConstVecRef& v, double dt,
                            VecRef q_out);

/// Normalises every quaternion in q in place.
void normalizeConfiguration(const Model& model, VecRef q);

/// A spatial force given in world coordinates (moment about the world origin) expressed in body
/// `i`'s frame. Needs forwardKinematics first.
Force worldForceToBody(const Data& data, int i, const Force& f_world);
/// A pure force (N) through a point (body frame), both in world coordinates -> body-frame wrench.
Force pointForceToBody(const Data& data, int i, const Vec3& point_body, const Vec3& force_world);

/// World position, velocity and acceleration of a point fixed on body i (point in body frame).
/// Velocities need forwardKinematics with v; accelerations with qdd.
Vec3 pointPosition(const Data& data, int i, const Vec3& point_body);
Vec3 pointVelocity(const Data& data, int i, const Vec3& point_body);
Vec3 pointAcceleration(const Data& data, int i, const Vec3& point_body);

/// Kinetic energy sum 1/2 v^T I v (needs velocities) and potential energy of gravity.
double kineticEnergy(const Model& model, const Data& data);
double potentialEnergy(const Model& model, const Data& data);

}  // namespace heavesim
