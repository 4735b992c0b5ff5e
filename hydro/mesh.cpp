#include "hydro/mesh.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "hydro/errors.hpp"

namespace heavesim {

SurfaceIntegrals surfaceIntegrals(const TriMesh& mesh) {
  SurfaceIntegrals s;
  for (const Triangle& t : mesh.tri) {
    const Vec3 an = t.areaNormal();
    s.area += an.norm();
    // edge-midpoint rule: exact for quadratics over a triangle
    const Vec3 m[3] = {0.5 * (t.a + t.b), 0.5 * (t.b + t.c), 0.5 * (t.c + t.a)};
    const Vec3 c = (t.a + t.b + t.c) / 3.0;
    double xx = 0, yy = 0, xy = 0;
    Vec3 sq = Vec3::Zero();
    for (const Vec3& q : m) {
      sq += q.cwiseProduct(q) / 3.0;
      xx += q.x() * q.x() / 3.0;
      yy += q.y() * q.y() / 3.0;
      xy += q.x() * q.y() / 3.0;
    }
    s.vol += c.cwiseProduct(an);
    s.moment += 0.5 * sq.cwiseProduct(an);
    s.wp_area -= an.z();
    s.wp_x -= c.x() * an.z();
    s.wp_y -= c.y() * an.z();
    s.wp_xx -= xx * an.z();
    s.wp_yy -= yy * an.z();
    s.wp_xy -= xy * an.z();
  }
  return s;
}

MeshProperties meshProperties(const TriMesh& mesh) {
  const SurfaceIntegrals s = surfaceIntegrals(mesh);
  MeshProperties p;
  p.area = s.area;
  p.volume = s.vol.z();
  if (p.volume != 0.0) p.centroid = s.moment / p.volume;
  return p;
}

TriMesh toTriMesh(const bem::PanelMesh& mesh, bool with_lid) {
  TriMesh out;
  auto add = [&](const bem::Panel& p, const Vec3& s, bool flip) {
    const auto v = [&](int k) { return Vec3(p.v[k].cwiseProduct(s)); };
    const int ntri = p.nvert == 4 ? 2 : 1;
    for (int t = 0; t < ntri; ++t) {
      const Triangle tri = flip ? Triangle{v(0), v(t + 2), v(t + 1)} : Triangle{v(0), v(t + 1), v(t + 2)};
      if (tri.areaNormal().norm() > 0.0) out.tri.push_back(tri);
    }
  };
  for (const bem::Panel& p : mesh.panels) {
    if (p.lid && !with_lid) continue;
    add(p, Vec3(1, 1, 1), false);
    if (mesh.isx) add(p, Vec3(-1, 1, 1), true);
    if (mesh.isy) add(p, Vec3(1, -1, 1), true);
    if (mesh.isx && mesh.isy) add(p, Vec3(-1, -1, 1), false);
  }
  return out;
}

TriMesh refine(const TriMesh& mesh, int times) {
  TriMesh cur = mesh;
  for (int n = 0; n < times; ++n) {
    TriMesh next;
    next.tri.reserve(cur.tri.size() * 4);
    for (const Triangle& t : cur.tri) {
      const Vec3 ab = 0.5 * (t.a + t.b), bc = 0.5 * (t.b + t.c), ca = 0.5 * (t.c + t.a);
      next.tri.push_back({t.a, ab, ca});
      next.tri.push_back({ab, t.b, bc});
      next.tri.push_back({ca, bc, t.c});
      next.tri.push_back({ab, bc, ca});
    }
    cur = std::move(next);
  }
  return cur;
}

TriMesh closeAboveWaterline(const TriMesh& wetted, double freeboard, double tol) {
  if (!(freeboard > 0.0)) throw std::invalid_argument("closeAboveWaterline: freeboard must be positive");
  // Vertices are merged by position quantised to tol.
  using Key = std::array<long long, 3>;
  auto key = [tol](const Vec3& v) {
    return Key{std::llround(v.x() / tol), std::llround(v.y() / tol), std::llround(v.z() / tol)};
  };
  std::map<Key, int> ids;
  std::vector<Vec3> pos;
  auto id = [&](const Vec3& v) {
    auto [it, inserted] = ids.try_emplace(key(v), static_cast<int>(pos.size()));
    if (inserted) pos.push_back(v);
    return it->second;
  };
  // directed edge counts: a boundary edge appears once, with no reverse
  std::map<std::pair<int, int>, int> edges;
  for (const Triangle& t : wetted.tri) {
    const int i[3] = {id(t.a), id(t.b), id(t.c)};
    for (int k = 0; k < 3; ++k) ++edges[{i[k], i[(k + 1) % 3]}];
  }
  std::vector<std::pair<int, int>> boundary;
  for (const auto& [e, n] : edges)
    if (!edges.count({e.second, e.first}) && std::abs(pos[e.first].z()) <= tol && std::abs(pos[e.second].z()) <= tol)
      boundary.push_back(e);
  if (boundary.empty()) throw std::invalid_argument("closeAboveWaterline: no open edge in the plane z = 0");
  // loops: union-find over boundary vertices
  std::map<int, int> parent;
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& [a, b] : boundary) {
    parent.try_emplace(a, a);
    parent.try_emplace(b, b);
  }
  for (const auto& [a, b] : boundary) parent[find(a)] = find(b);
  std::map<int, std::pair<Vec3, int>> loop_mean;
  for (const auto& [v, p] : parent) {
    auto& m = loop_mean.try_emplace(find(v), Vec3::Zero(), 0).first->second;
    m.first += pos[v];
    ++m.second;
  }
  TriMesh out = wetted;
  const Vec3 up(0.0, 0.0, freeboard);
  for (const auto& [a, b] : boundary) {
    const Vec3 pa = pos[a], pb = pos[b];
    // the wetted triangle runs a->b, so the wall runs b->a (consistent outward orientation)
    out.tri.push_back({pb, pa, pa + up});
    out.tri.push_back({pb, pa + up, pb + up});
    const auto& m = loop_mean.at(find(a));
    const Vec3 centre = m.first / m.second + up;
    out.tri.push_back({pb + up, pa + up, centre});
  }
  return out;
}

namespace {

void requirePositive(double v, const std::string& field) {
  if (!(v > 0.0) || !std::isfinite(v)) throw HydroInputError("hull", 0, field, "must be positive, got " + std::to_string(v));
}

void addQuad(TriMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  m.tri.push_back({a, b, c});
  m.tri.push_back({a, c, d});
}

}  // namespace

TriMesh buildHull(const HullShape& hull) {
  if (hull.segments < 3) throw HydroInputError("hull", 0, "segments", "need at least 3 facets");
  if (hull.layers < 1) throw HydroInputError("hull", 0, "layers", "need at least 1 layer");
  TriMesh m;
  const double dphi = 2.0 * std::numbers::pi / hull.segments;
  for (std::size_t c = 0; c < hull.columns.size(); ++c) {
    const ColumnShape& col = hull.columns[c];
    const std::string f = "columns[" + std::to_string(c) + "]";
    requirePositive(col.radius, f + ".radius");
    if (!(col.z_top > col.z_bottom)) throw HydroInputError("hull", 0, f + ".z_top", "must be above z_bottom");
    // a polygon with the same area as the circle: r_poly = r sqrt(2 pi / (n sin(2 pi / n)))
    const double r = col.radius * std::sqrt(2.0 * std::numbers::pi / (hull.segments * std::sin(dphi)));
    const Vec3 base(col.x, col.y, col.z_bottom);
    const double h = (col.z_top - col.z_bottom) / hull.layers;
    for (int s = 0; s < hull.segments; ++s) {
      const Vec3 e0(r * std::cos(s * dphi), r * std::sin(s * dphi), 0.0);
      const Vec3 e1(r * std::cos((s + 1) * dphi), r * std::sin((s + 1) * dphi), 0.0);
      for (int l = 0; l < hull.layers; ++l) {
        const Vec3 z0(0, 0, l * h), z1(0, 0, (l + 1) * h);
        addQuad(m, base + e0 + z0, base + e1 + z0, base + e1 + z1, base + e0 + z1);
      }
      const Vec3 top = base + Vec3(0, 0, col.z_top - col.z_bottom);
      m.tri.push_back({base, base + e1, base + e0});  // bottom, normal -z
      m.tri.push_back({top, top + e0, top + e1});     // top, normal +z
    }
  }
  for (std::size_t p = 0; p < hull.pontoons.size(); ++p) {
    const PontoonShape& pt = hull.pontoons[p];
    const std::string f = "pontoons[" + std::to_string(p) + "]";
    requirePositive(pt.length, f + ".length");
    requirePositive(pt.width, f + ".width");
    requirePositive(pt.height, f + ".height");
    const Mat3 R = axisAngle(Vec3::UnitZ(), pt.yaw);
    const int nl = hull.layers;  // subdivisions along the length
    auto P = [&](double sx, double sy, double sz) {
      return Vec3(pt.centre + R * Vec3(sx * 0.5 * pt.length, sy * 0.5 * pt.width, sz * 0.5 * pt.height));
    };
    for (int l = 0; l < nl; ++l) {
      const double x0 = -1.0 + 2.0 * l / nl, x1 = -1.0 + 2.0 * (l + 1) / nl;
      addQuad(m, P(x0, -1, -1), P(x0, 1, -1), P(x1, 1, -1), P(x1, -1, -1));  // bottom (-z)
      addQuad(m, P(x0, -1, 1), P(x1, -1, 1), P(x1, 1, 1), P(x0, 1, 1));      // top (+z)
      addQuad(m, P(x0, -1, -1), P(x1, -1, -1), P(x1, -1, 1), P(x0, -1, 1));  // side -y
      addQuad(m, P(x0, 1, -1), P(x0, 1, 1), P(x1, 1, 1), P(x1, 1, -1));      // side +y
    }
    addQuad(m, P(-1, -1, -1), P(-1, -1, 1), P(-1, 1, 1), P(-1, 1, -1));  // end -x
    addQuad(m, P(1, -1, -1), P(1, 1, -1), P(1, 1, 1), P(1, -1, 1));      // end +x
  }
  return m;
}

HullShape volturnusPrimitiveHull() {
  HullShape h;
  const double draft = 20.0, freeboard = 15.0, R = 51.75, r_out = 6.25, r_c = 5.0;
  h.columns.push_back({0.0, 0.0, r_c, -draft, freeboard});
  for (int k = 0; k < 3; ++k) {
    const double a = std::numbers::pi + k * 2.0 * std::numbers::pi / 3.0;
    h.columns.push_back({R * std::cos(a), R * std::sin(a), r_out, -draft, freeboard});
    const double r0 = r_c, r1 = R - r_out, rc = 0.5 * (r0 + r1);
    h.pontoons.push_back({Vec3(rc * std::cos(a), rc * std::sin(a), -draft + 3.5), r1 - r0, 12.5, 7.0, a});
  }
  return h;
}

}  // namespace heavesim
