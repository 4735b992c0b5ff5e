// Integrals of the Rankine source 1/|x - xi| over a flat panel and their gradients in x.
#pragma once

#include "hydro/bem/panel_mesh.hpp"

namespace heavesim::bem {

struct RankineIntegral {
  double phi = 0.0;            ///< int_panel 1/|x - xi| dS(xi), m
  Vec3 grad = Vec3::Zero();    ///< its gradient with respect to x, dimensionless
};

/// Exact closed form for a flat polygon (Hess & Smith 1964; Newman 1986, J. Eng. Math. 20):
///   phi = sum_k d_k Q_k + h Omega,   grad = -sum_k m_k Q_k + n Omega,
/// with, per edge k, m_k the outward in-plane edge normal, d_k = m_k . (v_k - x),
/// Q_k = ln((r_k + r_k+1 + s_k) / (r_k + r_k+1 - s_k)), h = n . (x - v_0) and Omega the signed solid
/// angle int n . (xi - x) / |xi - x|^3 dS (Van Oosterom & Strackee 1983, per triangle). On the panel
/// itself (h = 0) the normal part of grad is the principal value 0 (the jump is the caller's).
RankineIntegral rankineExact(const Panel& p, const Vec3& x);

/// One-point (centroid) approximation: area / r, for far field points.
RankineIntegral rankineFar(const Panel& p, const Vec3& x);

/// rankineExact within `near` panel radii of the centroid, rankineFar beyond.
RankineIntegral rankine(const Panel& p, const Vec3& x, double near = 6.0);

}  // namespace heavesim::bem
