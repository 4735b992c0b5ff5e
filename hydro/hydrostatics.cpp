#include "hydro/hydrostatics.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "hydro/database.hpp"

namespace heavesim {

Vec6 linearHydrostatics(const Mat6& C_buoyancy, double displaced_volume, double rho, double g, const Vec6& eta) {
  Vec6 f = -C_buoyancy * eta;
  f(2) += rho * g * displaced_volume;
  return f;
}

namespace {

struct Vert {
  Vec3 r;    // world position relative to the body origin (world axes)
  double d;  // depth below the surface zeta - z (m)
};

inline void accumulate(const Vert& p0, const Vert& p1, const Vert& p2, double rho_g, HydrostaticLoad& out) {
  const Vec3 an = 0.5 * (p1.r - p0.r).cross(p2.r - p0.r);
  const double pc = rho_g * (p0.d + p1.d + p2.d) / 3.0;
  out.force -= pc * an;
  // int p r dA, exact (p and r linear) by the edge-midpoint rule
  const Vec3 pr = (rho_g / 3.0) * (0.25 * (p0.d + p1.d) * (p0.r + p1.r) + 0.25 * (p1.d + p2.d) * (p1.r + p2.r) +
                                   0.25 * (p2.d + p0.d) * (p2.r + p0.r));
  out.moment -= pr.cross(an);
  out.wetted_area += an.norm();
}

}  // namespace

HydrostaticLoad nonlinearHydrostatics(const TriMesh& mesh_body, const SE3& X_world_body, double rho, double g,
                                      const WaveField* waves, double t) {
  HydrostaticLoad out;
  const double rho_g = rho * g;
  const Mat3& R = X_world_body.R;
  const Vec3& o = X_world_body.p;
  for (const Triangle& tri : mesh_body.tri) {
    Vert v[3];
    const Vec3* pb[3] = {&tri.a, &tri.b, &tri.c};
    int wet = 0;
    for (int k = 0; k < 3; ++k) {
      v[k].r.noalias() = R * (*pb[k]);
      const Vec3 pw = v[k].r + o;
      const double zeta = waves ? waves->elevation(t, pw.x(), pw.y()) : 0.0;
      v[k].d = zeta - pw.z();
      wet += v[k].d > 0.0 ? 1 : 0;
    }
    if (wet == 0) continue;
    if (wet == 3) {
      accumulate(v[0], v[1], v[2], rho_g, out);
      continue;
    }
    // Sutherland-Hodgman against d > 0, orientation preserved; at most 4 vertices
    Vert poly[4];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const Vert& a = v[k];
      const Vert& b = v[(k + 1) % 3];
      const bool ina = a.d > 0.0, inb = b.d > 0.0;
      if (ina) poly[n++] = a;
      if (ina != inb) {
        const double s = a.d / (a.d - b.d);
        poly[n++] = Vert{a.r + s * (b.r - a.r), 0.0};
      }
    }
    for (int k = 1; k + 1 < n; ++k) accumulate(poly[0], poly[k], poly[k + 1], rho_g, out);
  }
  return out;
}

MeshHydrostatics meshHydrostatics(const TriMesh& wetted, double rho, double g, double mass, const Vec3& r_G) {
  MeshHydrostatics h;
  const SurfaceIntegrals& s = h.integrals = surfaceIntegrals(wetted);
  h.volume = s.vol.z();
  if (h.volume != 0.0) h.centre_of_buoyancy = s.moment / h.volume;
  const Vec3& b = h.centre_of_buoyancy;
  const double rg = rho * g, V = h.volume;
  Mat6& C = h.C;
  C(2, 2) = rg * s.wp_area;
  C(2, 3) = C(3, 2) = rg * s.wp_y;
  C(2, 4) = C(4, 2) = -rg * s.wp_x;
  C(3, 3) = rg * (s.wp_yy + V * b.z());
  C(4, 4) = rg * (s.wp_xx + V * b.z());
  C(3, 4) = C(4, 3) = -rg * s.wp_xy;
  C(3, 5) = -rg * V * b.x();
  C(4, 5) = -rg * V * b.y();
  C += gravityRestoring(mass, r_G, g);
  return h;
}

}  // namespace heavesim

namespace heavesim {

namespace {

Eigen::Matrix<double, 6, 4> panelMoments(const Vec3 v[3], const Vec3& an) {
  const Vec3 s = v[0] + v[1] + v[2];
  const Vec3 c = s / 3.0;
  // int r r^T dA = (A / 12) (sum v v^T + s s^T); the factor A cancels against n = an / A
  const Mat3 S_over_A = (v[0] * v[0].transpose() + v[1] * v[1].transpose() + v[2] * v[2].transpose() +
                         s * s.transpose()) / 12.0;
  Eigen::Matrix<double, 6, 4> G;
  G.topLeftCorner<3, 3>() = an * c.transpose();
  G.topRightCorner<3, 1>() = an;
  G.bottomLeftCorner<3, 3>() = -skew(an) * S_over_A;
  G.bottomRightCorner<3, 1>() = c.cross(an);
  return G;
}

}  // namespace

HullHydrostatics::HullHydrostatics(const TriMesh& mesh_body, int leaf_size) {
  if (leaf_size < 1) throw std::invalid_argument("HullHydrostatics: leaf_size must be >= 1");
  panels_.reserve(mesh_body.tri.size());
  for (const Triangle& t : mesh_body.tri) {
    const Vec3 an = t.areaNormal();
    panels_.push_back(Panel{{t.a, t.b, t.c}, an, an.norm()});
  }
  if (!panels_.empty()) build(0, panels(), leaf_size);
}

// Depth-first, pre-order: a node, then its first subtree, then its second.
void HullHydrostatics::build(int first, int count, int leaf_size) {
  const int index = nodes();
  nodes_.push_back(Node{});
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Vec3 clo = lo, chi = hi;  // bounds of the centroids
  Moments G = Moments::Zero();
  double area = 0.0;
  for (int i = first; i < first + count; ++i) {
    const Panel& p = panels_[i];
    for (const Vec3& v : p.v) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Vec3 c = (p.v[0] + p.v[1] + p.v[2]) / 3.0;
    clo = clo.cwiseMin(c);
    chi = chi.cwiseMax(c);
    G += panelMoments(p.v, p.an);
    area += p.area;
  }
  node_moments_.push_back(G);
  node_area_.push_back(area);
  Node n;
  n.centre = 0.5 * (lo + hi);
  n.half = 0.5 * (hi - lo);
  n.first = first;
  n.count = count;
  n.leaf = count <= leaf_size;
  if (!n.leaf) {
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const int half = count / 2;
    auto centroid = [axis](const Panel& p) { return p.v[0](axis) + p.v[1](axis) + p.v[2](axis); };
    std::nth_element(panels_.begin() + first, panels_.begin() + first + half, panels_.begin() + first + count,
                     [&](const Panel& x, const Panel& y) { return centroid(x) < centroid(y); });
    build(first, half, leaf_size);
    build(first + half, count - half, leaf_size);
  }
  n.skip = nodes();
  nodes_[index] = n;
}

HydrostaticLoad HullHydrostatics::load(const SE3& X_world_body, double rho, double g) const {
  return evaluate(X_world_body, rho * g, nullptr);
}

HullHydrostatics::Work HullHydrostatics::work(const SE3& X_world_body) const {
  Work w;
  evaluate(X_world_body, 1.0, &w);
  return w;
}

HydrostaticLoad HullHydrostatics::evaluate(const SE3& X_world_body, double rho_g, Work* work) const {
  // body frame throughout: height above still water z_w(r) = a . r + o_z, depth d = -z_w
  const Mat3& R = X_world_body.R;
  const Vec3 a = R.row(2).transpose();
  const double oz = X_world_body.p.z();
  const Vec3 a_abs = a.cwiseAbs();
  Moments G = Moments::Zero();  // sum over wholly submerged nodes
  Vec3 f = Vec3::Zero(), m = Vec3::Zero();  // -int d n dA and -int d r x n dA over the cut panels
  double area = 0.0;
  // integrals of the linear depth over the corner triangle (v_k, v_k + s1 e1, v_k + s2 e2), whose
  // depths are (d_k, 0, 0): added with sign +1 (wet corner) or -1 (dry corner of a wet panel)
  auto corner = [&](const Panel& p, const double d[3], int k, double sign) {
    const int j1 = (k + 1) % 3, j2 = (k + 2) % 3;
    const double s1 = d[k] / (d[k] - d[j1]), s2 = d[k] / (d[k] - d[j2]);
    const double s12 = sign * s1 * s2;
    const Vec3 an = s12 * p.an;
    const Vec3 w = 4.0 * p.v[k] + s1 * (p.v[j1] - p.v[k]) + s2 * (p.v[j2] - p.v[k]);
    f -= (d[k] / 3.0) * an;
    m -= (d[k] / 12.0) * w.cross(an);
    area += s12 * p.area;
  };
  const int n_nodes = nodes();
  int i = 0;
  while (i < n_nodes) {
    const Node& node = nodes_[i];
    if (work) ++work->nodes_visited;
    const double zc = a.dot(node.centre) + oz, ext = a_abs.dot(node.half);
    if (zc + ext < 0.0) {  // wholly submerged
      G += node_moments_[i];
      area += node_area_[i];
      i = node.skip;
      continue;
    }
    if (zc - ext > 0.0 || !node.leaf) {  // wholly dry: skip; else descend
      i = zc - ext > 0.0 ? node.skip : i + 1;
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k) {
      const Panel& p = panels_[k];
      double d[3];
      int wet = 0;
      for (int v = 0; v < 3; ++v) {
        d[v] = -(a.dot(p.v[v]) + oz);
        wet += d[v] > 0.0 ? 1 : 0;
      }
      if (work) {
        ++work->panels_tested;
        work->panels_cut += (wet == 1 || wet == 2) ? 1 : 0;
      }
      if (wet == 0) continue;
      if (wet == 1) {
        corner(p, d, d[0] > 0.0 ? 0 : (d[1] > 0.0 ? 1 : 2), 1.0);
        continue;
      }
      // the whole panel (int d r dA = (A / 12) (sum d_k v_k + (sum d)(sum v)), exact for linear d)
      const double dsum = d[0] + d[1] + d[2];
      const Vec3 w = d[0] * p.v[0] + d[1] * p.v[1] + d[2] * p.v[2] + dsum * (p.v[0] + p.v[1] + p.v[2]);
      f -= (dsum / 3.0) * p.an;
      m -= w.cross(p.an) / 12.0;
      area += p.area;
      if (wet == 2) corner(p, d, d[0] <= 0.0 ? 0 : (d[1] <= 0.0 ? 1 : 2), -1.0);
    }
    i = node.skip;
  }
  Eigen::Vector4d x;
  x << a, oz;
  const Vec6 body = G * x;
  HydrostaticLoad out;
  out.force.noalias() = R * (rho_g * (body.head<3>() + f));
  out.moment.noalias() = R * (rho_g * (body.tail<3>() + m));
  out.wetted_area = area;
  return out;
}

}  // namespace heavesim
