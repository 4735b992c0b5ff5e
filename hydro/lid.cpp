#include "hydro/lid.hpp"

#include <array>
#include <cmath>
#include <map>
#include <string>

#include "hydro/errors.hpp"

namespace heavesim {

namespace {

struct Segment {
  Vec3 a, b;  // anticlockwise seen from above
};

double meshExtent(const bem::PanelMesh& mesh) {
  double e = 0.0;
  for (const bem::Panel& p : mesh.panels)
    for (int v = 0; v < p.nvert; ++v) e = std::max(e, p.v[v].cwiseAbs().maxCoeff());
  return e;
}

// Waterline segments of the stored panels and their mirror images, anticlockwise from above.
std::vector<Segment> waterlineSegments(const bem::PanelMesh& mesh, double tol) {
  using Key = std::array<long long, 3>;
  std::map<Key, int> ids;
  std::vector<Vec3> pos;
  auto id = [&](const Vec3& v) {
    const Key key{std::llround(v.x() / tol), std::llround(v.y() / tol), std::llround(v.z() / tol)};
    auto [it, inserted] = ids.try_emplace(key, static_cast<int>(pos.size()));
    if (inserted) pos.push_back(v);
    return it->second;
  };
  std::map<std::pair<int, int>, int> edges;
  for (const bem::Panel& p : mesh.panels) {
    if (p.lid) continue;
    for (int v = 0; v < p.nvert; ++v) {
      const int a = id(p.v[v]), b = id(p.v[(v + 1) % p.nvert]);
      if (a != b) ++edges[{a, b}];
    }
  }
  std::vector<Segment> seg;
  for (const auto& [e, count] : edges) {
    if (edges.count({e.second, e.first})) continue;
    Vec3 a = pos[e.first], b = pos[e.second];
    if (std::abs(a.z()) > tol || std::abs(b.z()) > tol) continue;
    a.z() = b.z() = 0.0;
    // the body runs a -> b along its waterline; the waterplane (normal +z) runs b -> a
    seg.push_back({b, a});
  }
  auto mirror = [](const std::vector<Segment>& in, int axis) {
    std::vector<Segment> out = in;
    for (Segment s : in) {
      s.a(axis) = -s.a(axis);
      s.b(axis) = -s.b(axis);
      std::swap(s.a, s.b);  // a mirror image reverses the orientation
      out.push_back(s);
    }
    return out;
  };
  if (mesh.isx) seg = mirror(seg, 0);
  if (mesh.isy) seg = mirror(seg, 1);
  return seg;
}

// Chains segments into closed loops; each loop as its segments in order.
std::vector<std::vector<Segment>> chain(const std::vector<Segment>& seg, double tol) {
  using Key = std::array<long long, 2>;
  auto key = [&](const Vec3& v) { return Key{std::llround(v.x() / tol), std::llround(v.y() / tol)}; };
  std::multimap<Key, int> from;
  for (int k = 0; k < static_cast<int>(seg.size()); ++k) from.insert({key(seg[k].a), k});
  std::vector<char> used(seg.size(), 0);
  std::vector<std::vector<Segment>> loops;
  for (int k0 = 0; k0 < static_cast<int>(seg.size()); ++k0) {
    if (used[k0]) continue;
    std::vector<Segment> loop;
    int k = k0;
    while (true) {
      used[k] = 1;
      loop.push_back(seg[k]);
      const Key end = key(seg[k].b);
      if (end == key(seg[k0].a)) break;
      int next = -1;
      auto [lo, hi] = from.equal_range(end);
      for (auto it = lo; it != hi; ++it)
        if (!used[it->second]) next = it->second;
      if (next < 0) {
        const Vec3& b = seg[k].b;
        throw HydroInputError("mesh", 0, "waterline",
                              "the waterline is not closed: it ends at (" + std::to_string(b.x()) + ", " +
                                  std::to_string(b.y()) + ", 0)");
      }
      k = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<Vec3> loopPoints(const std::vector<Segment>& loop) {
  std::vector<Vec3> pts;
  for (const Segment& s : loop) pts.push_back(s.a);
  return pts;
}

Vec3 areaCentroid(const std::vector<Segment>& loop, double& area) {
  area = 0.0;
  Vec3 c = Vec3::Zero();
  for (const Segment& s : loop) {
    const double cr = s.a.x() * s.b.y() - s.b.x() * s.a.y();
    area += 0.5 * cr;
    c += (s.a + s.b) * cr / 6.0;
  }
  return c / area;
}

}  // namespace

std::vector<std::vector<Vec3>> waterlineLoops(const bem::PanelMesh& mesh, double vertex_tol) {
  const double tol = vertex_tol * meshExtent(mesh);
  std::vector<std::vector<Vec3>> out;
  for (const auto& loop : chain(waterlineSegments(mesh, tol), tol)) {
    out.push_back(loopPoints(loop));
  }
  return out;
}

std::vector<bem::Panel> buildLid(const bem::PanelMesh& mesh, double panel_size, double vertex_tol) {
  const double tol = vertex_tol * meshExtent(mesh);
  std::vector<bem::Panel> lid;
  const auto loops = chain(waterlineSegments(mesh, tol), tol);
  if (loops.empty()) throw HydroInputError("mesh", 0, "lid", "the body has no waterline (no free edges in z = 0)");
  Vec3 side(1.0, 1.0, 1.0);  // the stored half: signs of the first body panel's centroid
  for (const bem::Panel& b : mesh.panels)
    if (!b.lid) {
      side = Vec3(b.centroid.x() >= 0.0 ? 1.0 : -1.0, b.centroid.y() >= 0.0 ? 1.0 : -1.0, 1.0);
      break;
    }
  for (const auto& loop : loops) {
    double area = 0.0;
    const Vec3 c = areaCentroid(loop, area);
    if (!(area > 0.0)) throw HydroInputError("mesh", 0, "lid", "a waterline loop runs clockwise seen from above: a hole in the waterplane (a moonpool) or inverted normals; the ring lid covers simple waterplanes only");
    double radius = 0.0, edge = 0.0;
    for (const Segment& s : loop) {
      radius += (s.a - c).norm();
      edge += (s.b - s.a).norm();
      const double cr = (s.a - c).x() * (s.b - c).y() - (s.a - c).y() * (s.b - c).x();
      if (!(cr > 0.0))
        throw HydroInputError("mesh", 0, "lid",
                              "waterline loop around (" + std::to_string(c.x()) + ", " + std::to_string(c.y()) +
                                  ", 0) is not star-shaped about its centroid: the ring lid cannot cover it");
    }
    radius /= loop.size();
    edge /= loop.size();
    const double h = panel_size > 0.0 ? panel_size : edge;
    const int nr = std::max(1, static_cast<int>(std::ceil(radius / h - 1e-9)));
    for (bem::Panel& p : ringPanels(loopPoints(loop), c, nr)) {
      // keep the panels on the stored side of the symmetry planes (spokes through the loop's
      // points in a plane lie in the plane, so no panel straddles it)
      if (mesh.isx && side.x() * p.centroid.x() <= 0.0) continue;
      if (mesh.isy && side.y() * p.centroid.y() <= 0.0) continue;
      p.lid = true;
      lid.push_back(p);
    }
  }
  return lid;
}

std::vector<bem::Panel> ringPanels(const std::vector<Vec3>& loop, const Vec3& c, int nr) {
  std::vector<bem::Panel> out;
  const int n = static_cast<int>(loop.size());
  for (int k = 0; k < n; ++k) {
    const Vec3& a = loop[k];
    const Vec3& b = loop[(k + 1) % n];
    for (int r = 0; r < nr; ++r) {
      const double so = 1.0 - static_cast<double>(r) / nr, si = 1.0 - static_cast<double>(r + 1) / nr;
      bem::Panel p;
      p.v[0] = r == 0 ? a : Vec3(c + so * (a - c));
      p.v[1] = r == 0 ? b : Vec3(c + so * (b - c));
      if (r + 1 < nr) {
        p.v[2] = c + si * (b - c);
        p.v[3] = c + si * (a - c);
        p.nvert = 4;
      } else {
        p.v[2] = c;
        p.nvert = 3;
      }
      bem::finishPanel(p);
      out.push_back(p);
    }
  }
  return out;
}

bem::PanelMesh withLid(const bem::PanelMesh& mesh, double panel_size) {
  bem::PanelMesh out;
  out.isx = mesh.isx;
  out.isy = mesh.isy;
  for (const bem::Panel& p : mesh.panels)
    if (!p.lid) out.panels.push_back(p);
  const std::vector<bem::Panel> lid = buildLid(mesh, panel_size);
  out.panels.insert(out.panels.end(), lid.begin(), lid.end());
  return out;
}

}  // namespace heavesim
