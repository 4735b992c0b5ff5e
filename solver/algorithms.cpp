#include "solver/algorithms.hpp"

#include <Eigen/Cholesky>

namespace heavesim {

namespace {

inline Quat readQuat(const double* q) { return Quat(q[0], q[1], q[2], q[3]).normalized(); }

/// X_parent_body = X_parent_joint * X_J(q).
inline void jointTransform(const Joint& j, const double* q, SE3& X) {
  const SE3& P = j.X_parent_joint;
  switch (j.type) {
    case JointType::Fixed:
      X = P;
      break;
    case JointType::Revolute: {
      // Rodrigues with one sincos; the axis is a unit vector
      const double s = std::sin(q[0]), c = std::cos(q[0]), t = 1.0 - c;
      const Vec3& k = j.axis;
      Mat3 RJ;
      RJ << t * k.x() * k.x() + c, t * k.x() * k.y() - s * k.z(), t * k.x() * k.z() + s * k.y(),
          t * k.x() * k.y() + s * k.z(), t * k.y() * k.y() + c, t * k.y() * k.z() - s * k.x(),
          t * k.x() * k.z() - s * k.y(), t * k.y() * k.z() + s * k.x(), t * k.z() * k.z() + c;
      X.R.noalias() = P.R * RJ;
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

/// Gravity acceleration trick a_0 = -g as a spatial motion in world coordinates.
inline Motion rootAcceleration(const Model& m) { return motion(Vec3::Zero(), -m.gravity); }

/// Body-frame correction for non-gravitating (added) inertia: the a_0 = -g trick applies
/// gravity to the whole inertia; adding A [0; R^T g] to the body's force balance (RNEA f,
/// ABA pA) removes it from the added part A. Needs data.X_world_body.
inline Force addedInertiaGravityCorrection(const Model& m, const Data& d, int i) {
  const Vec3 g_body = d.X_world_body[i].R.transpose() * m.gravity;
  return m.added_inertia[i] * motion(Vec3::Zero(), g_body);
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const ConstVecRef& q) {
  for (int i = 1; i < model.nbodies(); ++i) {
    jointTransform(model.joint[i], q.data() + model.idx_q[i], data.X_parent_body[i]);
    const int p = model.parent[i];
    data.X_world_body[i] = p == 0 ? data.X_parent_body[i] : data.X_world_body[p] * data.X_parent_body[i];
  }
}

void forwardKinematics(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v) {
  for (int i = 1; i < model.nbodies(); ++i) {
    jointTransform(model.joint[i], q.data() + model.idx_q[i], data.X_parent_body[i]);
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
  const Motion a0 = rootAcceleration(model);
  const int nb = model.nbodies();
  for (int i = 1; i < nb; ++i) {
    SE3& X = data.X_parent_body[i];
    jointTransform(model.joint[i], q.data() + model.idx_q[i], X);
    const int p = model.parent[i];
    const Motion vJ = jointVelocity(model, i, v.data() + model.idx_v[i]);
    const Motion aJ = jointVelocity(model, i, qdd.data() + model.idx_v[i]);
    if (p == 0) {
      data.v[i] = vJ;
      data.a[i] = X.actInvMotion(a0) + aJ;  // v x vJ = 0 here
    } else {
      data.v[i] = X.actInvMotion(data.v[p]) + vJ;
      data.a[i] = X.actInvMotion(data.a[p]) + aJ + crossMotion(data.v[i], vJ);
    }
    const Mat6& I = model.inertia[i];
    data.f[i].noalias() = I * data.a[i];
    data.f[i] += crossForce(data.v[i], I * data.v[i]);
    if (f_ext) data.f[i] -= f_ext[i];
  }
  if (model.has_added_inertia) {
    forwardKinematics(model, data, q);
    for (int i = 1; i < nb; ++i) data.f[i] += addedInertiaGravityCorrection(model, data, i);
  }
  for (int i = nb - 1; i >= 1; --i) {
    projectS(model, i, data.f[i], data.tau.data() + model.idx_v[i]);
    const int p = model.parent[i];
    if (p > 0) data.f[p] += data.X_parent_body[i].actForce(data.f[i]);
  }
  return data.tau;
}

const Eigen::VectorXd& aba(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& v,
                           const ConstVecRef& tau, const Force* f_ext) {
  const int nb = model.nbodies();
  // pass 1: kinematics, rigid-body inertias and bias forces
  for (int i = 1; i < nb; ++i) {
    SE3& X = data.X_parent_body[i];
    jointTransform(model.joint[i], q.data() + model.idx_q[i], X);
    const int p = model.parent[i];
    const Motion vJ = jointVelocity(model, i, v.data() + model.idx_v[i]);
    if (p == 0) {
      data.v[i] = vJ;
      data.c[i].setZero();
    } else {
      data.v[i] = X.actInvMotion(data.v[p]) + vJ;
      data.c[i] = crossMotion(data.v[i], vJ);
    }
    const Mat6& I = model.inertia[i];
    data.IA[i] = I;
    data.pA[i] = crossForce(data.v[i], I * data.v[i]);
    if (f_ext) data.pA[i] -= f_ext[i];
  }
  if (model.has_added_inertia) {
    forwardKinematics(model, data, q);
    for (int i = 1; i < nb; ++i) data.pA[i] += addedInertiaGravityCorrection(model, data, i);
  }
  // pass 2: articulated inertias, leaves to root
  for (int i = nb - 1; i >= 1; --i) {
    const Joint& j = model.joint[i];
    const int p = model.parent[i];
    const Mat6& IA = data.IA[i];
    const Force& pA = data.pA[i];
    const double* tau_i = tau.data() + model.idx_v[i];
    Mat6 Ia;
    Force pa;
    switch (j.type) {
      case JointType::Fixed:
        Ia = IA;
        pa = pA + IA * data.c[i];
        break;
      case JointType::Revolute:
      case JointType::Prismatic: {
        Vec6& U = data.U[i];
        if (j.type == JointType::Revolute)
          U.noalias() = IA.leftCols<3>() * j.axis;
        else
          U.noalias() = IA.rightCols<3>() * j.axis;
        const double D = model.S[i].dot(U);
        const double Dinv = 1.0 / D;
        data.Dinv[i] = Dinv;
        data.u[i] = tau_i[0] - model.S[i].dot(pA);
        if (p == 0) continue;
        Ia = IA;
        Ia.noalias() -= (U * Dinv) * U.transpose();
        pa = pA;
        pa.noalias() += Ia * data.c[i];
        pa += U * (Dinv * data.u[i]);
        break;
      }
      case JointType::Spherical: {
        auto U = data.Umulti[i].leftCols<3>();
        U = IA.leftCols<3>();
        const Mat3 Dinv = IA.topLeftCorner<3, 3>().llt().solve(Mat3::Identity());
        data.Dmulti[i].topLeftCorner<3, 3>() = Dinv;
        const Vec3 u = Eigen::Map<const Vec3>(tau_i) - pA.head<3>();
        data.umulti[i].head<3>() = u;
        if (p == 0) continue;
        const Eigen::Matrix<double, 6, 3> UD = U * Dinv;
        Ia = IA;
        Ia.noalias() -= UD * U.transpose();
        pa = pA;
        pa.noalias() += Ia * data.c[i];
        pa.noalias() += UD * u;
        break;
      }
      case JointType::Free: {
        data.Umulti[i] = IA;
        data.Dmulti[i] = IA.llt().solve(Mat6::Identity());
        data.umulti[i] = Eigen::Map<const Vec6>(tau_i) - pA;
        if (p == 0) continue;
        // S = 1: nothing of the inertia passes on; the parent feels the joint force only
        Ia.setZero();
        pa = Eigen::Map<const Vec6>(tau_i);
        break;
      }
    }
    data.IA[p] += inertiaToParent(data.X_parent_body[i], Ia);
    data.pA[p] += data.X_parent_body[i].actForce(pa);
  }
  // pass 3: accelerations, root to leaves
  const Motion a0 = rootAcceleration(model);
  for (int i = 1; i < nb; ++i) {
    const int p = model.parent[i];
    const Joint& j = model.joint[i];
    Motion a = data.X_parent_body[i].actInvMotion(p == 0 ? a0 : data.a[p]);
    a += data.c[i];
    double* qdd_i = data.qdd.data() + model.idx_v[i];
    switch (j.type) {
      case JointType::Fixed: break;
      case JointType::Revolute:
      case JointType::Prismatic:
        qdd_i[0] = data.Dinv[i] * (data.u[i] - data.U[i].dot(a));
        a += model.S[i] * qdd_i[0];
        break;
      case JointType::Spherical: {
        const Vec3 w = data.Dmulti[i].topLeftCorner<3, 3>() *
                       (data.umulti[i].head<3>() - data.Umulti[i].leftCols<3>().transpose() * a);
        Eigen::Map<Vec3>{qdd_i} = w;
        a.head<3>() += w;
        break;
      }
      case JointType::Free: {
        const Vec6 w = data.Dmulti[i] * (data.umulti[i] - data.Umulti[i].transpose() * a);
        Eigen::Map<Vec6>{qdd_i} = w;
        a += w;
        break;
      }
    }
    data.a[i] = a;
  }
  return data.qdd;
}

const Eigen::MatrixXd& crba(const Model& model, Data& data, const ConstVecRef& q) {
  const int nb = model.nbodies();
  for (int i = 1; i < nb; ++i) {
    jointTransform(model.joint[i], q.data() + model.idx_q[i], data.X_parent_body[i]);
    data.IA[i] = model.inertia[i];
  }
  for (int i = nb - 1; i >= 1; --i) {
    const int p = model.parent[i];
    if (p > 0) data.IA[p] += inertiaToParent(data.X_parent_body[i], data.IA[i]);
  }
  Eigen::MatrixXd& M = data.M;
  double col[6];
  for (int i = 1; i < nb; ++i) {
    const int nvi = model.joint[i].nv();
    const int vi = model.idx_v[i];
    for (int k = 0; k < nvi; ++k) {
      // F = Ic_i S_i[:, k], then carried towards the root
      Motion s;
      if (nvi == 1)
        s = model.S[i];
      else {
        s.setZero();
        s[k] = 1.0;  // spherical: angular unit columns; free: all six
      }
      Force F = data.IA[i] * s;
      projectS(model, i, F, col);
      for (int r = 0; r < nvi; ++r) M(vi + r, vi + k) = col[r];
      int jb = i;
      while (model.parent[jb] > 0) {
        F = data.X_parent_body[jb].actForce(F);
        jb = model.parent[jb];
        const int nvj = model.joint[jb].nv();
        const int vj = model.idx_v[jb];
        projectS(model, jb, F, col);
        for (int r = 0; r < nvj; ++r) {
          M(vj + r, vi + k) = col[r];
          M(vi + k, vj + r) = col[r];
        }
      }
    }
  }
  return M;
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
