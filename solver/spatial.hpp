// Spatial (6D) algebra for the heavesim multibody kernel.
//
// Conventions (one for the whole code base):
//  * Spatial motion vectors m = [omega; v] and force vectors f = [n; f]: ANGULAR FIRST,
//    then linear (Featherstone's ordering). v is the velocity of the point of the body that
//    coincides with the origin of the frame the vector is expressed in; n is the moment about
//    that origin.
//  * A rigid transform SE3 named X_a_b is the pose of frame b in frame a:
//    p_a = X_a_b.R * p_b + X_a_b.p  (R: columns are b's axes in a; p: b's origin in a).
//    Motion/force vectors expressed in b are mapped to a by X_a_b.act*(.), and back by actInv*.
//  * Spatial inertia (6x6, symmetric) about a frame origin, angular first:
//      I = [ Ic + m cx cx^T   m cx ]
//          [ m cx^T           m 1  ]   (cx = skew(c), c = centre of mass in that frame).
//    A general symmetric 6x6 (e.g. hydrodynamic added mass) uses the same ordering.
//  * Gravity enters as a spatial acceleration of the root (RNEA/ABA trick a_0 = -g).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace heavesim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;

/// Spatial motion vector [omega; v] (angular first).
using Motion = Vec6;
/// Spatial force vector [moment; force] (angular first).
using Force = Vec6;

inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

inline Motion motion(const Vec3& omega, const Vec3& v) {
  Motion m;
  m << omega, v;
  return m;
}
inline Force force(const Vec3& moment, const Vec3& f) {
  Force r;
  r << moment, f;
  return r;
}

/// Motion cross product m x n (crm).
inline Motion crossMotion(const Motion& m, const Motion& n) {
  const Vec3 w = m.head<3>(), v = m.tail<3>();
  const Vec3 nw = n.head<3>(), nv = n.tail<3>();
  Motion r;
  r.head<3>() = w.cross(nw);
  r.tail<3>() = w.cross(nv) + v.cross(nw);
  return r;
}

/// Force cross product m x* f (crf).
inline Force crossForce(const Motion& m, const Force& f) {
  const Vec3 w = m.head<3>(), v = m.tail<3>();
  const Vec3 fn = f.head<3>(), ff = f.tail<3>();
  Force r;
  r.head<3>() = w.cross(fn) + v.cross(ff);
  r.tail<3>() = w.cross(ff);
  return r;
}

/// Rigid transform X_a_b: pose of frame b in frame a (see header comment).
struct SE3 {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static SE3 Identity() { return {}; }
  SE3() = default;
  SE3(const Mat3& R_, const Vec3& p_) : R(R_), p(p_) {}

  /// X_a_b * X_b_c = X_a_c
  SE3 operator*(const SE3& X_b_c) const { return {R * X_b_c.R, R * X_b_c.p + p}; }
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }

  Vec3 actPoint(const Vec3& p_b) const { return R * p_b + p; }
  Vec3 actInvPoint(const Vec3& p_a) const { return R.transpose() * (p_a - p); }

  /// Motion expressed in b -> expressed in a.
  Motion actMotion(const Motion& m_b) const {
    Motion r;
    r.head<3>().noalias() = R * m_b.head<3>();
    r.tail<3>().noalias() = R * m_b.tail<3>();
    r.tail<3>() += p.cross(r.head<3>());
    return r;
  }
  /// Motion expressed in a -> expressed in b.
  Motion actInvMotion(const Motion& m_a) const {
    Motion r;
    const Vec3 v = m_a.tail<3>() - p.cross(m_a.head<3>());
    r.head<3>().noalias() = R.transpose() * m_a.head<3>();
    r.tail<3>().noalias() = R.transpose() * v;
    return r;
  }
  /// Force expressed in b -> expressed in a.
  Force actForce(const Force& f_b) const {
    Force r;
    r.tail<3>().noalias() = R * f_b.tail<3>();
    r.head<3>().noalias() = R * f_b.head<3>();
    r.head<3>() += p.cross(r.tail<3>());
    return r;
  }
  /// Force expressed in a -> expressed in b.
  Force actInvForce(const Force& f_a) const {
    Force r;
    const Vec3 n = f_a.head<3>() - p.cross(f_a.tail<3>());
    r.head<3>().noalias() = R.transpose() * n;
    r.tail<3>().noalias() = R.transpose() * f_a.tail<3>();
    return r;
  }

  /// 6x6 Pluecker matrix mapping motion vectors from b to a coordinates.
  Mat6 motionMatrix() const {
    Mat6 X = Mat6::Zero();
    X.topLeftCorner<3, 3>() = R;
    X.bottomRightCorner<3, 3>() = R;
    X.bottomLeftCorner<3, 3>() = skew(p) * R;
    return X;
  }
};

/// Rotation by angle (rad) about a unit axis (Rodrigues).
inline Mat3 axisAngle(const Vec3& unit_axis, double angle) {
  return Eigen::AngleAxisd(angle, unit_axis).toRotationMatrix();
}

/// Spatial inertia (about the frame origin) of a rigid body of mass m with centre of mass c
/// and rotational inertia Ic about the centre of mass, all in that frame.
inline Mat6 rigidInertia(double m, const Vec3& c, const Mat3& Ic) {
  Mat6 I;
  const Mat3 cx = skew(c);
  I.topLeftCorner<3, 3>() = Ic - m * cx * cx;
  I.topRightCorner<3, 3>() = m * cx;
  I.bottomLeftCorner<3, 3>() = -m * cx;
  I.bottomRightCorner<3, 3>() = m * Mat3::Identity();
  return I;
}

/// Congruence I_a = X^T I_b X for X = X_a_b's inverse mapping, i.e. a spatial inertia given in
/// frame b re-expressed in frame a (I_a = X_b_a^T I_b X_b_a). Exploits the block structure:
/// about 2x cheaper than the dense triple product.
inline Mat6 inertiaToParent(const SE3& X_a_b, const Mat6& I_b) {
  const Mat3& R = X_a_b.R;
  // rotate the three blocks into a's orientation
  const Mat3 A = R * I_b.topLeftCorner<3, 3>() * R.transpose();
  const Mat3 H = R * I_b.topRightCorner<3, 3>() * R.transpose();
  const Mat3 M = R * I_b.bottomRightCorner<3, 3>() * R.transpose();
  // translate by p (b's origin in a):  H' = H + px M,  A' = A - H px + px H^T - px M px
  const Mat3 px = skew(X_a_b.p);
  const Mat3 pxM = px * M;
  const Mat3 Hn = H + pxM;
  Mat6 I;
  I.topLeftCorner<3, 3>() = A - H * px + px * H.transpose() - pxM * px;
  I.topRightCorner<3, 3>() = Hn;
  I.bottomLeftCorner<3, 3>() = Hn.transpose();
  I.bottomRightCorner<3, 3>() = M;
  return I;
}

}  // namespace heavesim
