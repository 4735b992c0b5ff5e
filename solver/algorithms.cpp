#include "solver/algorithms.hpp"

#include <Eigen/Cholesky>

#include "solver/sincos.hpp"

namespace heavesim {

namespace {

inline Quat readQuat(const double* q) { return Quat(q[0], q[1], q[2], q[3]).normalized(); }

/// X_parent_body = X_parent_joint * X_J(q).
inline void jointTransform(const Model& m, int i, const double* q, SE3& X) {
  const Joint& j = m.joint[i];
  const SE3& P = j.X_parent_joint;
  switch (j.type) {
    case JointType::Fixed:
      X = P;
      break;
    case JointType::Revolute: {
      // Rodrigues folded into the placement: P.R * R_J(q) = P.R + sin q (P.R K) + (1 - cos q) (P.R K^2)
      double s, c;
      sinCos(q[0], s, c);
      X.R = P.R + s * m.rev_B[i] + (1.0 - c) * m.rev_C[i];
      X.p = P.p;
      break;
    }
    case JointType::Prismatic:
      X.R = P.R;
      X.p = P.p + P.R * (j.axis * q[0]);
      break;
    case JointType::Spherical:
      X.R.noalias() = P.R * readQuat(q).toRotationMatrix();
      X.p = P.p;
      break;
    case JointType::Free:
      X.R.noalias() = P.R * readQuat(q + 3).toRotationMatrix();
      X.p = P.p + P.R * Vec3(q[0], q[1], q[2]);
      break;
  }
}

/// Joint velocity S v_J in the body frame.
inline Motion jointVelocity(const Model& m, int i, const double* v) {
  switch (m.joint[i].type) {
    case JointType::Fixed: return Motion::Zero();
    case JointType::Revolute:
    case JointType::Prismatic: return m.S[i] * v[0];
    case JointType::Spherical: return motion(Vec3(v[0], v[1], v[2]), Vec3::Zero());
    case JointType::Free: return Eigen::Map<const Vec6>(v);
  }
  return Motion::Zero();
}

/// out[0..nv) = S^T f
inline void projectS(const Model& m, int i, const Force& f, double* out) {
  switch (m.joint[i].type) {
    case JointType::Fixed: break;
    case JointType::Revolute: out[0] = m.joint[i].axis.dot(f.head<3>()); break;
    case JointType::Prismatic: out[0] = m.joint[i].axis.dot(f.tail<3>()); break;
    case JointType::Spherical: Eigen::Map<Vec3>{out} = f.head<3>(); break;
    case JointType::Free: Eigen::Map<Vec6>{out} = f; break;
  }
}

/// Gravity acceleration trick a_0 = a_base - g as a spatial motion in world coordinates.
inline Motion rootAcceleration(const Model& m, const Data& d) {
  return motion(Vec3::Zero(), d.base_acceleration - m.gravity);
}

/// Body-frame correction for non-gravitating (added) inertia: the a_0 = -g trick applies
/// gravity to the whole inertia; adding A [0; R^T g] to the body's force balance (RNEA f,
/// ABA pA) removes it from the added part A. Needs data.X_world_body.
inline Force addedInertiaGravityCorrection(const Model& m, const Data& d, int i, const Mat6& added_inertia) {
  const Vec3 g_body = d.X_world_body[i].R.transpose() * m.gravity;
  return added_inertia * motion(Vec3::Zero(), g_body);
}
inline Force addedInertiaGravityCorrection(const Model& m, const Data& d, int i) {
  return addedInertiaGravityCorrection(m, d, i, m.added_inertia[i]);
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const ConstVecRef& q) {
  for (int i = 1; i < model.nbodies(); ++i) {
    jointTransform(model, i, q.data() + model.idx_q[i], data.X_parent_body[i]);
    const int p = model.parent[i];
    data.X_world_body[i] = p == 0 ? data.X_parent_body[i] : data.X_world_body[p] * data.X_parent_body[i];
  }
}

void forwardKinematics(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v) {
  for (int i = 1; i < model.nbodies(); ++i) {
    jointTransform(model, i, q.data() + model.idx_q[i], data.X_parent_body[i]);
    const int p = model.parent[i];
    data.X_world_body[i] = p == 0 ? data.X_parent_body[i] : data.X_world_body[p] * data.X_parent_body[i];
    const Motion vJ = jointVelocity(model, i, v.data() + model.idx_v[i]);
    data.v[i] = (p == 0 ? vJ : data.X_parent_body[i].actInvMotion(data.v[p]) + vJ);
    data.c[i] = crossMotion(data.v[i], vJ);
  }
}

void forwardKinematics(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v,
                       const ConstVecRef& qdd) {
  forwardKinematics(model, data, q, v);
  for (int i = 1; i < model.nbodies(); ++i) {
    const int p = model.parent[i];
    const Motion aJ = jointVelocity(model, i, qdd.data() + model.idx_v[i]);
    data.a[i] = (p == 0 ? Motion::Zero() : data.X_parent_body[i].actInvMotion(data.a[p])) + aJ + data.c[i];
  }
}

const Eigen::VectorXd& rnea(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v,
                            const ConstVecRef& qdd, const Force* f_ext) {
  const Motion a0 = rootAcceleration(model, data);
  const int nb = model.nbodies();
  // raw arrays: Eigen's packet stores may alias anything, so vector members would be reloaded
  const int* parent = model.parent.data();
  const int* idx_v = model.idx_v.data();
  const Joint* joint = model.joint.data();
  const Mat6* inertia = model.inertia.data();
  SE3* X_parent_body = data.X_parent_body.data();
  Motion* vel = data.v.data();
  Motion* acc = data.a.data();
  Force* f = data.f.data();
  for (int i = 1; i < nb; ++i) {
    SE3& X = X_parent_body[i];
    jointTransform(model, i, q.data() + model.idx_q[i], X);
    const int p = parent[i];
    Motion& vb = vel[i];
    Motion& ab = acc[i];
    if (p == 0) {
      vb.setZero();
      ab = X.actInvMotion(a0);
    } else {
      vb = X.actInvMotion(vel[p]);
      ab = X.actInvMotion(acc[p]);
    }
    // v_i = X v_p + S qd, a_i = X a_p + S qdd + (X v_p) x (S qd)
    const double* vi = v.data() + idx_v[i];
    const double* ai = qdd.data() + idx_v[i];
    if (joint[i].type == JointType::Revolute) {  // S = [axis; 0]: the cross product in 3D
      const Vec3& axis = joint[i].axis;
      const Vec3 w_axis = vb.head<3>().cross(axis), v_axis = vb.tail<3>().cross(axis);
      ab.head<3>() += ai[0] * axis + vi[0] * w_axis;
      ab.tail<3>() += vi[0] * v_axis;
      vb.head<3>() += vi[0] * axis;
    } else {
      const Motion vJ = jointVelocity(model, i, vi);
      ab += jointVelocity(model, i, ai) + crossMotion(vb, vJ);
      vb += vJ;
    }
    const Mat6& I = inertia[i];
    f[i].noalias() = I * ab;
    f[i] += crossForce(vb, I * vb);
    if (f_ext) f[i] -= f_ext[i];
  }
  if (model.has_added_inertia) {
    forwardKinematics(model, data, q);
    for (int i = 1; i < nb; ++i) f[i] += addedInertiaGravityCorrection(model, data, i);
  }
  double* tau = data.tau.data();
  for (int i = nb - 1; i >= 1; --i) {
    if (joint[i].type == JointType::Revolute)
      tau[idx_v[i]] = joint[i].axis.dot(f[i].head<3>());
    else
      projectS(model, i, f[i], tau + idx_v[i]);
    const int p = parent[i];
    if (p > 0) f[p] += X_parent_body[i].actForce(f[i]);
  }
  return data.tau;
}

namespace {
/// data.X_world_body[i] from the parent's pose and data.X_parent_body[i].
inline void worldPose(const Model& m, Data& d, int i) {
  const int p = m.parent[i];
  const SE3& X = d.X_parent_body[i];
  SE3& oM = d.X_world_body[i];
  if (p == 0) {
    oM = X;
    return;
  }
  const SE3& oMp = d.X_world_body[p];
  oM.R.noalias() = oMp.R * X.R;
  oM.p.noalias() = oMp.R * X.p;
  oM.p += oMp.p;
}

/// The joint's motion subspace in world coordinates (about the world origin): data.oS[i] for
/// 1-DOF joints, the first nv columns of data.oSm[i] (world images of the body-frame unit
/// twists) otherwise. Needs data.X_world_body[i].
inline void worldSubspace(const Model& m, Data& d, int i) {
  const Joint& j = m.joint[i];
  const SE3& oM = d.X_world_body[i];
  switch (j.type) {
    case JointType::Fixed: break;
    case JointType::Revolute: {
      Motion& s = d.oS[i];
      s.head<3>().noalias() = oM.R * j.axis;
      s.tail<3>() = oM.p.cross(s.head<3>());
      break;
    }
    case JointType::Prismatic: {
      Motion& s = d.oS[i];
      s.head<3>().setZero();
      s.tail<3>().noalias() = oM.R * j.axis;
      break;
    }
    case JointType::Spherical:
    case JointType::Free: {
      Mat6& S = d.oSm[i];
      S.topLeftCorner<3, 3>() = oM.R;
      S.bottomLeftCorner<3, 3>().noalias() = skew(oM.p) * oM.R;
      if (j.type == JointType::Free) {
        S.topRightCorner<3, 3>().setZero();
        S.bottomRightCorner<3, 3>() = oM.R;
      }
      break;
    }
  }
}

/// out[0..nv) = S^T f with S and f in world coordinates (worldSubspace).
inline void projectWorldS(const Model& m, const Data& d, int i, const Force& f, double* out) {
  const int nv = m.joint[i].nv();
  if (nv == 1)
    out[0] = d.oS[i].dot(f);
  else
    for (int r = 0; r < nv; ++r) out[r] = d.oSm[i].col(r).dot(f);
}

/// Spatial inertia in world coordinates (about the world origin) of a body of inertia `inertia`
/// (body frame) with rigid parameters (mass, com, Ic) where `rigid`.
inline void worldInertia(bool rigid, const Mat6& inertia, double mass, const Vec3& com, const Mat3& Ic,
                         const SE3& X_world_body, Mat6& I) {
  if (!rigid) {
    I = inertiaToParent(X_world_body, inertia);
    return;
  }
  // A = R Ic R^T + m (|c|^2 1 - c c^T), H = m [c]x, M = m 1; scalar code on the symmetric
  // upper triangle (Eigen's 3x3 products are not competitive here).
  const Mat3& R = X_world_body.R;
  const Vec3 c = R * com + X_world_body.p;
  double T[3][3];  // T = R Ic
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) T[r][k] = R(r, 0) * Ic(0, k) + R(r, 1) * Ic(1, k) + R(r, 2) * Ic(2, k);
  const double c2 = c.squaredNorm();
  for (int r = 0; r < 3; ++r)
    for (int k = r; k < 3; ++k) {
      const double a = T[r][0] * R(k, 0) + T[r][1] * R(k, 1) + T[r][2] * R(k, 2) +
                       mass * ((r == k ? c2 : 0.0) - c[r] * c[k]);
      I(r, k) = a;
      I(k, r) = a;
    }
  const double mx = mass * c.x(), my = mass * c.y(), mz = mass * c.z();
  I(0, 3) = 0.0, I(0, 4) = -mz, I(0, 5) = my;
  I(1, 3) = mz, I(1, 4) = 0.0, I(1, 5) = -mx;
  I(2, 3) = -my, I(2, 4) = mx, I(2, 5) = 0.0;
  I(3, 0) = 0.0, I(4, 0) = -mz, I(5, 0) = my;
  I(3, 1) = mz, I(4, 1) = 0.0, I(5, 1) = -mx;
  I(3, 2) = -my, I(4, 2) = mx, I(5, 2) = 0.0;
  I.bottomRightCorner<3, 3>() = mass * Mat3::Identity();
}

/// Spatial inertia of body i in world coordinates (about the world origin).
inline void worldInertia(const Model& m, int i, const SE3& X_world_body, Mat6& I) {
  worldInertia(m.rigid[i] != 0, m.inertia[i], m.mass[i], m.com[i], m.I_com[i], X_world_body, I);
}

/// M(j, i) = S_j^T (Ic_i S_i) for every body i with a moving joint and its ancestors j (fixed
/// joints have no columns), from the composite inertias data.IA and the world-frame subspaces.
inline void fillMassMatrix(const Model& model, Data& data) {
  const int nb = model.nbodies();
  const int* parent = model.parent.data();
  const int* idx_v = model.idx_v.data();
  const Joint* joint = model.joint.data();
  const Mat6* Ic = data.IA.data();
  const Motion* oS = data.oS.data();
  Eigen::MatrixXd& M = data.M;
  if (M.rows() != model.nv) M.setZero(model.nv, model.nv);  // a Data built without the mass matrix
  double* Mp = M.data();
  const Eigen::Index n = M.rows();
  double col[6];
  for (int i = 1; i < nb; ++i) {
    const int nvi = joint[i].nv();
    const int vi = idx_v[i];
    for (int k = 0; k < nvi; ++k) {
      Force F;  // Ic_i S_i[:, k]
      if (nvi == 1)
        F.noalias() = Ic[i] * oS[i];
      else
        F.noalias() = Ic[i] * data.oSm[i].col(k);
      projectWorldS(model, data, i, F, col);
      for (int r = 0; r < nvi; ++r) Mp[(vi + r) + n * (vi + k)] = col[r];
      for (int jb = parent[i]; jb > 0; jb = parent[jb]) {
        const int nvj = joint[jb].nv();
        const int vj = idx_v[jb];
        if (nvj == 1)
          col[0] = oS[jb].dot(F);
        else
          projectWorldS(model, data, jb, F, col);
        for (int r = 0; r < nvj; ++r) {
          Mp[(vj + r) + n * (vi + k)] = col[r];
          Mp[(vi + k) + n * (vj + r)] = col[r];
        }
      }
    }
  }
}

}  // namespace

// The articulated-body algorithm in world coordinates: articulated inertias of children are
// added to their parents without any per-body inertia transform (each body's rigid inertia is
// moved to the world once, from its 10 parameters), which saves about half the flops of the
// body-frame formulation.
const Eigen::VectorXd& aba(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v,
                           const ConstVecRef& tau, const Force* f_ext) {
  const int nb = model.nbodies();
  // raw arrays: Eigen's packet stores may alias anything, so vector members would be reloaded
  const int* parent = model.parent.data();
  const Joint* joint = model.joint.data();
  Mat6* IAv = data.IA.data();
  Force* pAv = data.pA.data();
  const Motion* oS = data.oS.data();
  Motion* ov = data.ov.data();
  Motion* oc = data.oc.data();
  Motion* oa = data.oa.data();
  Vec6* Uv = data.U.data();
  double* Dinvv = data.Dinv.data();
  double* uv = data.u.data();
  // pass 1: poses, world-frame joint axes, velocities, rigid inertias, bias forces
  for (int i = 1; i < nb; ++i) {
    jointTransform(model, i, q.data() + model.idx_q[i], data.X_parent_body[i]);
    worldPose(model, data, i);
    worldSubspace(model, data, i);
    const int p = parent[i];
    const SE3& oM = data.X_world_body[i];
    const double* vi = v.data() + model.idx_v[i];
    Motion vJ;
    switch (joint[i].type) {
      case JointType::Fixed: vJ.setZero(); break;
      case JointType::Revolute:
      case JointType::Prismatic: vJ = oS[i] * vi[0]; break;
      case JointType::Spherical: vJ.noalias() = data.oSm[i].leftCols<3>() * Eigen::Map<const Vec3>(vi); break;
      case JointType::Free: vJ = oM.actMotion(Eigen::Map<const Vec6>(vi)); break;
    }
    if (p == 0) {
      ov[i] = vJ;
      oc[i].setZero();
    } else {
      ov[i] = ov[p] + vJ;
      oc[i] = crossMotion(ov[i], vJ);
    }
    Mat6& IA = IAv[i];
    worldInertia(model, i, oM, IA);
    pAv[i] = crossForce(ov[i], IA * ov[i]);
    if (f_ext) pAv[i] -= oM.actForce(f_ext[i]);
    if (model.has_added_inertia && model.added_inertia[i].any())
      pAv[i] += oM.actForce(addedInertiaGravityCorrection(model, data, i));
  }
  // pass 2: articulated inertias and bias forces, leaves to root (all in world coordinates)
  for (int i = nb - 1; i >= 1; --i) {
    const Joint& j = joint[i];
    const int p = parent[i];
    const Mat6& IA = IAv[i];
    const Force& pA = pAv[i];
    const double* tau_i = tau.data() + model.idx_v[i];
    switch (j.type) {
      case JointType::Fixed:
        if (p > 0) {
          IAv[p] += IA;
          pAv[p] += pA;  // c = 0 across a fixed joint
        }
        break;
      case JointType::Revolute:
      case JointType::Prismatic: {
        const Motion& s = oS[i];
        Vec6& U = Uv[i];
        U.noalias() = IA * s;
        const double Dinv = 1.0 / s.dot(U);
        Dinvv[i] = Dinv;
        uv[i] = tau_i[0] - s.dot(pA);
        if (p == 0) break;
        // parent += IA - U U^T / D  and  pA + IA c + U (u - U.c) / D, without forming Ia
        const Motion& c = oc[i];
        const double k = Dinv * (uv[i] - U.dot(c));
        Mat6& IAp = IAv[p];
        const Vec6 UD = Dinv * U;
        for (int col = 0; col < 6; ++col) IAp.col(col) += IA.col(col) - U(col) * UD;
        Force& pAp = pAv[p];
        pAp += pA + k * U;
        pAp.noalias() += IA * c;
        break;
      }
      case JointType::Spherical: {
        const auto S = data.oSm[i].leftCols<3>();
        auto U = data.Umulti[i].leftCols<3>();
        U.noalias() = IA * S;
        const Mat3 D = S.transpose() * U;
        const Mat3 Dinv = D.llt().solve(Mat3::Identity());
        data.Dmulti[i].topLeftCorner<3, 3>() = Dinv;
        const Vec3 u = Eigen::Map<const Vec3>(tau_i) - S.transpose() * pA;
        data.umulti[i].head<3>() = u;
        if (p == 0) break;
        const Eigen::Matrix<double, 6, 3> UD = U * Dinv;
        const Motion& c = oc[i];
        IAv[p] += IA;
        IAv[p].noalias() -= UD * U.transpose();
        pAv[p] += pA;
        pAv[p].noalias() += IA * c;
        pAv[p].noalias() += UD * (u - U.transpose() * c);
        break;
      }
      case JointType::Free: {
        // S (the Pluecker matrix of oM) spans all motions, so the joint transmits exactly the
        // wrench S^-T tau: the body's acceleration is IA^-1 (S^-T tau - pA) whatever its
        // parent does, nothing of its inertia passes on, and the parent feels S^-T tau.
        const Force f_joint = data.X_world_body[i].actForce(Eigen::Map<const Vec6>(tau_i));
        data.Dmulti[i] = IA.llt().solve(Mat6::Identity());
        data.umulti[i] = f_joint - pA;
        if (p > 0) pAv[p] += f_joint;
        break;
      }
    }
  }
  // pass 3: accelerations, root to leaves
  const Motion a0 = rootAcceleration(model, data);
  for (int i = 1; i < nb; ++i) {
    const int p = parent[i];
    const Joint& j = joint[i];
    Motion a = (p == 0 ? a0 : oa[p]) + oc[i];
    double* qdd_i = data.qdd.data() + model.idx_v[i];
    switch (j.type) {
      case JointType::Fixed: break;
      case JointType::Revolute:
      case JointType::Prismatic:
        qdd_i[0] = Dinvv[i] * (uv[i] - Uv[i].dot(a));
        a += oS[i] * qdd_i[0];
        break;
      case JointType::Spherical: {
        const Vec3 w = data.Dmulti[i].topLeftCorner<3, 3>() *
                       (data.umulti[i].head<3>() - data.Umulti[i].leftCols<3>().transpose() * a);
        Eigen::Map<Vec3>{qdd_i} = w;
        a.noalias() += data.oSm[i].leftCols<3>() * w;
        break;
      }
      case JointType::Free: {
        const Motion a_body = data.Dmulti[i] * data.umulti[i];
        Eigen::Map<Vec6>{qdd_i} = data.X_world_body[i].actInvMotion(a_body - a);  // S^-1 (a_i - a')
        a = a_body;
        break;
      }
    }
    oa[i] = a;
  }
  return data.qdd;
}

// The composite-rigid-body algorithm in world coordinates (as ABA): composite inertias are sums
// of the bodies' world inertias, so no per-body inertia transform; M(j, i) = S_j^T (Ic_i S_i)
// with the joint subspaces in world coordinates, so no force is carried towards the root.
// Also leaves the body poses in data.X_world_body; data.IA holds the composite inertias and
// data.oS the 1-DOF joint axes, both in world coordinates.
const Eigen::MatrixXd& crba(const Model& model, Data& data, const ConstVecRef& q) {
  const int nb = model.nbodies();
  for (int i = 1; i < nb; ++i) {
    jointTransform(model, i, q.data() + model.idx_q[i], data.X_parent_body[i]);
    worldPose(model, data, i);
    worldSubspace(model, data, i);
    worldInertia(model, i, data.X_world_body[i], data.IA[i]);
  }
  // raw arrays: Eigen's packet stores may alias anything, so vector members would be reloaded
  const int* parent = model.parent.data();
  Mat6* Ic = data.IA.data();
  for (int i = nb - 1; i >= 1; --i) {
    const int p = parent[i];
    if (p > 0) Ic[p] += Ic[i];
  }
  fillMassMatrix(model, data);
  return data.M;
}

FixedJointMerge::FixedJointMerge(const Model& model) {
  const int nb = model.nbodies();
  mover.assign(static_cast<size_t>(nb), 0);
  X_mover_body.assign(static_cast<size_t>(nb), SE3::Identity());
  needs_acceleration.assign(static_cast<size_t>(nb), 0);
  inertia.assign(static_cast<size_t>(nb), Mat6::Zero());
  added_inertia.assign(static_cast<size_t>(nb), Mat6::Zero());
  rigid.assign(static_cast<size_t>(nb), 1);
  has_added.assign(static_cast<size_t>(nb), 0);
  mass.assign(static_cast<size_t>(nb), 0.0);
  com.assign(static_cast<size_t>(nb), Vec3::Zero());
  I_com.assign(static_cast<size_t>(nb), Mat3::Zero());
  std::vector<char> merged(static_cast<size_t>(nb), 0), parts_rigid(static_cast<size_t>(nb), 1);
  for (int i = 1; i < nb; ++i) {
    const size_t k = static_cast<size_t>(i);
    const int p = model.parent[k];
    if (model.joint[k].type != JointType::Fixed) {
      mover[k] = i;
      inertia[k] = model.inertia[k];
      added_inertia[k] = model.added_inertia[k];
      parts_rigid[k] = model.rigid[k];
      needs_acceleration[k] = 1;  // and its ancestors: the backward pass below
      continue;
    }
    const int m = p == 0 ? 0 : mover[static_cast<size_t>(p)];
    mover[k] = m;
    X_mover_body[k] = p == 0 ? model.joint[k].X_parent_joint
                             : X_mover_body[static_cast<size_t>(p)] * model.joint[k].X_parent_joint;
    if (m == 0) continue;
    const size_t mk = static_cast<size_t>(m);
    inertia[mk] += inertiaToParent(X_mover_body[k], model.inertia[k]);
    added_inertia[mk] += inertiaToParent(X_mover_body[k], model.added_inertia[k]);
    parts_rigid[mk] = parts_rigid[mk] && model.rigid[k];
    merged[mk] = 1;
  }
  // a moving body's ancestors need their accelerations too (parents precede their children)
  for (int i = nb - 1; i >= 1; --i) {
    const int p = model.parent[static_cast<size_t>(i)];
    if (needs_acceleration[static_cast<size_t>(i)] && p > 0) needs_acceleration[static_cast<size_t>(p)] = 1;
  }
  for (int i = 1; i < nb; ++i) {
    const size_t k = static_cast<size_t>(i);
    if (mover[k] != i) continue;
    has_added[k] = added_inertia[k].any() ? 1 : 0;
    if (!merged[k]) {  // nothing welded to it: the model's own parameters, bit for bit
      rigid[k] = model.rigid[k], mass[k] = model.mass[k], com[k] = model.com[k], I_com[k] = model.I_com[k];
      continue;
    }
    rigid[k] = parts_rigid[k] && rigidParts(inertia[k], mass[k], com[k], I_com[k]) ? 1 : 0;
  }
}

void biasForcesAndMass(const Model& model, const FixedJointMerge& merge, Data& data, const Force* f_ext) {
  const int nb = model.nbodies();
  // raw arrays: Eigen's packet stores may alias anything, so vector members would be reloaded
  const int* parent = model.parent.data();
  const int* idx_v = model.idx_v.data();
  const Joint* joint = model.joint.data();
  const int* mover = merge.mover.data();
  const char* needs_acc = merge.needs_acceleration.data();
  const SE3* X_parent_body = data.X_parent_body.data();
  const SE3* X_mover_body = merge.X_mover_body.data();
  const Motion* vel = data.v.data();
  const Motion* cv = data.c.data();
  Motion* acc = data.oa.data();  // body-frame accelerations with the -g root trick (qdd = 0)
  Force* f = data.f.data();
  const Motion a0 = rootAcceleration(model, data);
  // forward: accelerations where a moving body needs them; forces of the moving bodies (with
  // their welded descendants' inertia); external forces of welded bodies moved to their mover
  for (int i = 1; i < nb; ++i) {
    const int m = mover[i], p = parent[i];
    if (m != i) {
      if (f_ext && m > 0 && (f_ext[i].array() != 0.0).any()) f[m] -= X_mover_body[i].actForce(f_ext[i]);
      if (needs_acc[i]) acc[i] = X_parent_body[i].actInvMotion(p == 0 ? a0 : acc[p]);
      continue;
    }
    Motion& ab = acc[i];
    if (p == 0) {
      ab = X_parent_body[i].actInvMotion(a0);
    } else {
      ab = X_parent_body[i].actInvMotion(acc[p]);
      ab += cv[i];
    }
    const Mat6& I = merge.inertia[static_cast<size_t>(i)];
    const Motion& vb = vel[i];
    f[i].noalias() = I * ab;
    f[i] += crossForce(vb, I * vb);
    if (f_ext) f[i] -= f_ext[i];
    if (merge.has_added[static_cast<size_t>(i)])
      f[i] += addedInertiaGravityCorrection(model, data, i, merge.added_inertia[static_cast<size_t>(i)]);
  }
  // backward: joint forces, the rest to the parent's mover
  double* nle = data.nle.data();
  for (int i = nb - 1; i >= 1; --i) {
    if (mover[i] != i) continue;
    if (joint[i].type == JointType::Revolute)
      nle[idx_v[i]] = joint[i].axis.dot(f[i].head<3>());
    else
      projectS(model, i, f[i], nle + idx_v[i]);
    const int p = parent[i];
    const int m = mover[p];
    if (m == 0) continue;
    if (m == p)
      f[p] += X_parent_body[i].actForce(f[i]);
    else
      f[m] += X_mover_body[p].actForce(X_parent_body[i].actForce(f[i]));
  }
  // mass matrix: composite inertias of the moving bodies in world coordinates (as crba)
  Mat6* Ic = data.IA.data();
  for (int i = 1; i < nb; ++i) {
    if (mover[i] != i) continue;
    const size_t k = static_cast<size_t>(i);
    worldSubspace(model, data, i);
    worldInertia(merge.rigid[k] != 0, merge.inertia[k], merge.mass[k], merge.com[k], merge.I_com[k],
                 data.X_world_body[k], Ic[i]);
  }
  for (int i = nb - 1; i >= 1; --i) {
    if (mover[i] != i) continue;
    const int p = parent[i];
    const int m = mover[p];
    if (m > 0) Ic[m] += Ic[i];
  }
  fillMassMatrix(model, data);  // fixed joints: no columns, and no rows above
}

const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data, const ConstVecRef& q,
                                        const ConstVecRef& v, const Force* f_ext) {
  // qdd = 0 without allocating: reuse data.qdd as a zero vector, then restore nothing (it is
  // an output buffer of aba only).
  data.qdd.setZero();
  rnea(model, data, q, v, data.qdd, f_ext);
  data.nle = data.tau;
  return data.nle;
}

void passiveJointForces(const Model& model, const ConstVecRef& q, const ConstVecRef& v, VecRef tau_out) {
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint[i];
    if (j.nv() != 1) continue;
    if (j.stiffness == 0.0 && j.damping == 0.0) continue;
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    tau_out[iv] += -j.stiffness * (q[iq] - j.q_rest) - j.damping * v[iv];
  }
}

namespace {
/// d/dt of a (not necessarily unit) quaternion for body-frame angular velocity w:
/// q-dot = 1/2 q (x) (0, w). Orthogonal to q, so the exact flow keeps |q|.
inline void quaternionRate(const double* q, const double* w, double* qd) {
  const double qw = q[0], qx = q[1], qy = q[2], qz = q[3];
  qd[0] = 0.5 * (-qx * w[0] - qy * w[1] - qz * w[2]);
  qd[1] = 0.5 * (qw * w[0] + qy * w[2] - qz * w[1]);
  qd[2] = 0.5 * (qw * w[1] + qz * w[0] - qx * w[2]);
  qd[3] = 0.5 * (qw * w[2] + qx * w[1] - qy * w[0]);
}
inline Quat quatExp(const Vec3& rotvec) {
  const double th = rotvec.norm();
  if (th < 1e-12) return Quat(1.0, 0.5 * rotvec.x(), 0.5 * rotvec.y(), 0.5 * rotvec.z()).normalized();
  const Vec3 ax = rotvec / th;
  return Quat(Eigen::AngleAxisd(th, ax));
}
}  // namespace

void configurationRate(const Model& model, const ConstVecRef& q, const ConstVecRef& v, VecRef qdot) {
  for (int i = 1; i < model.nbodies(); ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    switch (model.joint[i].type) {
      case JointType::Fixed: break;
      case JointType::Revolute:
      case JointType::Prismatic: qdot[iq] = v[iv]; break;
      case JointType::Spherical: quaternionRate(q.data() + iq, v.data() + iv, qdot.data() + iq); break;
      case JointType::Free: {
        // position of the body origin (joint frame) moves with R_J v_origin
        const Mat3 R = readQuat(q.data() + iq + 3).toRotationMatrix();
        qdot.segment<3>(iq) = R * Vec3(v[iv + 3], v[iv + 4], v[iv + 5]);
        quaternionRate(q.data() + iq + 3, v.data() + iv, qdot.data() + iq + 3);
        break;
      }
    }
  }
}

void integrateConfiguration(const Model& model, const ConstVecRef& q, const ConstVecRef& v, double dt,
                            VecRef q_out) {
  q_out = q;
  for (int i = 1; i < model.nbodies(); ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    switch (model.joint[i].type) {
      case JointType::Fixed: break;
      case JointType::Revolute:
      case JointType::Prismatic: q_out[iq] = q[iq] + v[iv] * dt; break;
      case JointType::Spherical:
      case JointType::Free: {
        const int qq = model.joint[i].type == JointType::Free ? iq + 3 : iq;
        const Quat q0 = readQuat(q.data() + qq);
        if (model.joint[i].type == JointType::Free) {
          // exact SE(3) exponential of the constant body twist [w; v] over dt
          const Vec3 w(v[iv], v[iv + 1], v[iv + 2]), vl(v[iv + 3], v[iv + 4], v[iv + 5]);
          const double th = w.norm() * dt;
          Mat3 V = Mat3::Identity();
          if (th > 1e-10) {
            const Mat3 W = skew(w * dt);
            V += (1.0 - std::cos(th)) / (th * th) * W + (th - std::sin(th)) / (th * th * th) * W * W;
          } else {
            V += 0.5 * skew(w * dt);
          }
          q_out.segment<3>(iq) = q.segment<3>(iq) + q0.toRotationMatrix() * (V * vl * dt);
        }
        const Quat q1 = q0 * quatExp(Vec3(v[iv], v[iv + 1], v[iv + 2]) * dt);
        q_out[qq] = q1.w();
        q_out[qq + 1] = q1.x();
        q_out[qq + 2] = q1.y();
        q_out[qq + 3] = q1.z();
        break;
      }
    }
  }
}

void normalizeConfiguration(const Model& model, VecRef q) {
  for (int i = 1; i < model.nbodies(); ++i) {
    int qq = -1;
    if (model.joint[i].type == JointType::Spherical) qq = model.idx_q[i];
    if (model.joint[i].type == JointType::Free) qq = model.idx_q[i] + 3;
    if (qq >= 0) q.segment<4>(qq).normalize();
  }
}

Force worldForceToBody(const Data& data, int i, const Force& f_world) {
  return data.X_world_body[i].actInvForce(f_world);
}

Force pointForceToBody(const Data& data, int i, const Vec3& point_body, const Vec3& force_world) {
  const Vec3 f_body = data.X_world_body[i].R.transpose() * force_world;
  return force(point_body.cross(f_body), f_body);
}

Vec3 pointPosition(const Data& data, int i, const Vec3& point_body) {
  return data.X_world_body[i].actPoint(point_body);
}

Vec3 pointVelocity(const Data& data, int i, const Vec3& r) {
  const Motion& v = data.v[i];
  return data.X_world_body[i].R * (v.tail<3>() + v.head<3>().cross(r));
}

Vec3 pointAcceleration(const Data& data, int i, const Vec3& r) {
  const Motion& v = data.v[i];
  const Motion& a = data.a[i];
  const Vec3 w = v.head<3>();
  const Vec3 vp = v.tail<3>() + w.cross(r);
  return data.X_world_body[i].R * (a.tail<3>() + a.head<3>().cross(r) + w.cross(vp));
}

double kineticEnergy(const Model& model, const Data& data) {
  double T = 0.0;
  for (int i = 1; i < model.nbodies(); ++i) T += 0.5 * data.v[i].dot(model.inertia[i] * data.v[i]);
  return T;
}

double potentialEnergy(const Model& model, const Data& data) {
  double V = 0.0;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Mat6 I = model.inertia[i] - model.added_inertia[i];
    const double m = I(5, 5);
    if (m == 0.0) continue;
    const Mat3 H = I.topRightCorner<3, 3>();  // m skew(c)
    const Vec3 c(H(2, 1) / m, H(0, 2) / m, H(1, 0) / m);
    V -= m * model.gravity.dot(data.X_world_body[i].actPoint(c));
  }
  return V;
}

}  // namespace heavesim
