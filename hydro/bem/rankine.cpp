#include "hydro/bem/rankine.hpp"

#include <cmath>

namespace heavesim::bem {
namespace {
double solidAngle(const Vec3& a, const Vec3& b, const Vec3& c) {  // vertices relative to x
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(num, den);
}
}  // namespace

RankineIntegral rankineExact(const Panel& p, const Vec3& x) {
  RankineIntegral out;
  const int nv = p.nvert;
  const Vec3& n = p.normal;
  double r[4];
  Vec3 rel[4];
  for (int k = 0; k < nv; ++k) {
    rel[k] = p.v[k] - x;
    r[k] = rel[k].norm();
  }
  const double h = n.dot(x - p.v[0]);
  double omega = 0.0;  // in the panel's plane: 0 outside the panel, principal value 0 on it
  if (std::abs(h) > 1e-12 * p.radius) {
    omega = solidAngle(rel[0], rel[1], rel[2]);
    if (nv == 4) omega += solidAngle(rel[0], rel[2], rel[3]);
  }
  double sumDQ = 0.0;
  Vec3 sumMQ = Vec3::Zero();
  for (int k = 0; k < nv; ++k) {
    const int k1 = (k + 1) % nv;
    const Vec3 e = p.v[k1] - p.v[k];
    const double s = e.norm();
    if (s <= 0.0) continue;
    const Vec3 m = e.cross(n) / s;  // outward in-plane edge normal (vertices anticlockwise about n)
    const double rs = r[k] + r[k1];
    const double den = rs - s;
    if (den <= 1e-14 * rs) continue;  // x on the edge: d_k = 0 there, and Q_k's singular gradient is skipped
    const double Q = std::log((rs + s) / den);
    sumDQ += m.dot(rel[k]) * Q;
    sumMQ += m * Q;
  }
  out.phi = sumDQ + h * omega;
  out.grad = -sumMQ + n * omega;
  return out;
}

RankineIntegral rankineFar(const Panel& p, const Vec3& x) {
  const Vec3 d = x - p.centroid;
  const double r = d.norm();
  RankineIntegral out;
  out.phi = p.area / r;
  out.grad = -p.area / (r * r * r) * d;
  return out;
}

RankineIntegral rankine(const Panel& p, const Vec3& x, double near) {
  if ((x - p.centroid).squaredNorm() < near * near * p.radius * p.radius) return rankineExact(p, x);
  return rankineFar(p, x);
}

}  // namespace heavesim::bem
