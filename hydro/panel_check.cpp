#include "hydro/panel_check.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <map>

#include "hydro/errors.hpp"
#include "hydro/lid.hpp"

namespace heavesim {

namespace {

std::string vec(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

MeshCheckReport checkPanelMesh(const bem::PanelMesh& mesh, const std::string& source, const std::vector<int>& numbering,
                               const std::vector<int>& lines, const MeshCheckOptions& o) {
  MeshCheckReport rep;
  const int n = mesh.size();
  auto number = [&](int k) { return numbering.empty() ? k + 1 : numbering.at(k); };
  auto fail = [&](int k, const std::string& msg) -> void {
    throw HydroInputError(source, lines.empty() ? 0 : lines.at(k), "panel " + std::to_string(number(k)), msg);
  };
  if (n == 0) throw HydroInputError(source, 0, "NPAN", "the mesh has no panels");
  double extent = 0.0, mean_area = 0.0;
  for (const bem::Panel& p : mesh.panels) {
    for (int v = 0; v < p.nvert; ++v) extent = std::max(extent, p.v[v].cwiseAbs().maxCoeff());
    if (!p.lid) {
      mean_area += p.area;
      ++rep.body_panels;
    } else {
      ++rep.lid_panels;
    }
  }
  if (rep.body_panels == 0) throw HydroInputError(source, 0, "NPAN", "the mesh has no body panels (only lid panels in z = 0)");
  mean_area /= rep.body_panels;
  const double tol = o.vertex_tol * std::max(extent, 1e-300);
  int side_x = 0, side_y = 0;  // which half the panels are on (+1 / -1), 0 until known
  for (int k = 0; k < n; ++k) {
    const bem::Panel& p = mesh.panels[k];
    if (!(p.area > o.area_tol * mean_area))
      fail(k, "degenerate panel: area " + std::to_string(p.area) + " m^2 (zero or below " + std::to_string(o.area_tol) +
                  " of the mean panel area)");
    if (p.nvert == 4) {
      const double diag = std::max((p.v[2] - p.v[0]).norm(), (p.v[3] - p.v[1]).norm());
      double off = 0.0;
      int worst = 0;
      for (int v = 0; v < 4; ++v) {
        const double d = std::abs((p.v[v] - p.centroid).dot(p.normal));
        if (d > off) off = d, worst = v;
      }
      rep.max_nonplanarity = std::max(rep.max_nonplanarity, off / diag);
      if (off > o.planarity_tol * diag)
        fail(k, "non-planar panel: vertex " + std::to_string(worst + 1) + " is " + std::to_string(off) +
                    " m off the panel's mean plane (" + std::to_string(off / diag) + " of its diagonal, tolerance " +
                    std::to_string(o.planarity_tol) + ")");
    }
    for (int v = 0; v < p.nvert; ++v)
      if (p.v[v].z() > tol)
        fail(k, "panel above the waterline: vertex " + std::to_string(v + 1) + " at z = " + std::to_string(p.v[v].z()) +
                    " m > 0 (the mesh must be the wetted surface, cut at z = 0)");
    auto sideCheck = [&](int axis, bool active, int& side, const char* plane) {
      if (!active) return;
      int s = 0;
      for (int v = 0; v < p.nvert; ++v) {
        const double c = p.v[v](axis);
        const int sv = c > tol ? 1 : (c < -tol ? -1 : 0);
        if (sv != 0 && s != 0 && sv != s)
          fail(k, std::string("panel crosses the symmetry plane ") + plane + " (ISX/ISY: give one half only)");
        if (sv != 0) s = sv;
      }
      if (s == 0) fail(k, std::string("panel lies in the symmetry plane ") + plane);
      if (side == 0) side = s;
      if (s != side)
        fail(k, std::string("panel is on the other side of the symmetry plane ") + plane +
                    " than the panels before it (ISX/ISY: give one half only)");
    };
    sideCheck(0, mesh.isx, side_x, "x = 0");
    sideCheck(1, mesh.isy, side_y, "y = 0");
    if (p.lid) {
      for (int v = 0; v < p.nvert; ++v)
        if (std::abs(p.v[v].z()) > tol) fail(k, "lid panel not in the plane z = 0");
      if (p.normal.z() < 0.0) fail(k, "lid panel facing down (lid normals point up, +z)");
    }
  }

  // edges of the body panels: vertices within tol of an earlier vertex are that vertex (hashed on
  // a grid of cell tol, the 27 neighbouring cells searched)
  using Key = std::array<long long, 3>;
  std::map<Key, std::vector<int>> grid;
  std::vector<Vec3> pos;
  auto cell = [&](const Vec3& v) { return Key{std::llround(v.x() / tol), std::llround(v.y() / tol), std::llround(v.z() / tol)}; };
  auto id = [&](const Vec3& v) {
    const Key c = cell(v);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(Key{c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int k : it->second)
            if ((pos[k] - v).norm() <= tol) return k;
        }
    grid[c].push_back(static_cast<int>(pos.size()));
    pos.push_back(v);
    return static_cast<int>(pos.size()) - 1;
  };
  std::map<std::pair<int, int>, int> edge_panel;  // directed edge -> panel index
  for (int k = 0; k < n; ++k) {
    const bem::Panel& p = mesh.panels[k];
    if (p.lid) continue;
    std::array<int, 4> vid{};
    for (int v = 0; v < p.nvert; ++v) vid[v] = id(p.v[v]);
    for (int v = 0; v < p.nvert; ++v) {
      const std::pair<int, int> e{vid[v], vid[(v + 1) % p.nvert]};
      if (e.first == e.second) continue;
      auto [it, inserted] = edge_panel.try_emplace(e, k);
      if (!inserted)
        fail(k, "inconsistent orientation: panel " + std::to_string(number(it->second)) +
                    " runs along the same edge " + vec(pos[e.first]) + " - " + vec(pos[e.second]) +
                    " in the same direction (one of the two normals is inverted)");
    }
  }
  // free edges: no reverse partner. Non-conforming meshes (T-junctions) leave collinear free edges
  // that cover each other in opposite directions: allowed when the reverse free edges on the same
  // line cover the edge.
  std::vector<std::pair<int, int>> free;
  for (const auto& [e, k] : edge_panel)
    if (!edge_panel.count({e.second, e.first})) free.push_back(e);
  auto inPlane = [&](const Vec3& a, const Vec3& b, int axis) { return std::abs(a(axis)) <= tol && std::abs(b(axis)) <= tol; };
  std::vector<std::pair<int, int>> open_edges;
  for (const auto& e : free) {
    const Vec3 a = pos[e.first], b = pos[e.second];
    if (inPlane(a, b, 2)) {
      ++rep.waterline_edges;
      continue;
    }
    if ((mesh.isx && inPlane(a, b, 0)) || (mesh.isy && inPlane(a, b, 1))) {
      ++rep.symmetry_edges;
      continue;
    }
    // coverage of [0, L] along a->b by reverse-directed collinear free edges
    const Vec3 d = b - a;
    const double L = d.norm();
    const Vec3 u = d / L;
    std::vector<std::pair<double, double>> cover;
    for (const auto& f : free) {
      const Vec3 fa = pos[f.first], fb = pos[f.second];
      if ((fb - fa).dot(u) >= 0.0) continue;
      auto offLine = [&](const Vec3& q) { return ((q - a) - (q - a).dot(u) * u).norm(); };
      if (offLine(fa) > tol || offLine(fb) > tol) continue;
      const double s0 = (fb - a).dot(u), s1 = (fa - a).dot(u);
      if (s1 > tol && s0 < L - tol) cover.push_back({s0, s1});
    }
    std::sort(cover.begin(), cover.end());
    double reach = 0.0;
    for (const auto& [s0, s1] : cover)
      if (s0 <= reach + tol) reach = std::max(reach, s1);
    if (reach < L - tol) open_edges.push_back(e);
  }
  if (!open_edges.empty()) {
    // Free edges that are not T-junctions: a hole, or a non-conforming junction whose panels
    // overlap instead of sharing edges. Tell them apart by the vector area: a closed surface has
    // int n dS = 0, so the body plus its waterplane (the polygons of the waterline loops, +z) must
    // close to within the area of the gaps.
    Vec3 S = Vec3::Zero();
    for (const bem::Panel& p : mesh.panels)
      if (!p.lid) S += p.area * p.normal;
    const double mult = (mesh.isx ? 2.0 : 1.0) * (mesh.isy ? 2.0 : 1.0);
    S *= mult;
    if (mesh.isx) S.x() = 0.0;  // the symmetry plane's section is open legitimately
    if (mesh.isy) S.y() = 0.0;
    double wp = 0.0;
    try {
      for (const auto& loop : waterlineLoops(mesh, o.vertex_tol))
        for (std::size_t k = 0; k < loop.size(); ++k)
          wp += 0.5 * (loop[k].x() * loop[(k + 1) % loop.size()].y() - loop[(k + 1) % loop.size()].x() * loop[k].y());
    } catch (const HydroInputError&) {
      wp = 0.0;  // no closed waterline: the closure below fails unless the body is closed without it
    }
    rep.closure_error = (S + Vec3(0.0, 0.0, wp)).norm();
    rep.nonconforming_edges = static_cast<int>(open_edges.size());
    if (rep.closure_error > o.closure_tol * mean_area) {
      const auto& e = open_edges.front();
      fail(edge_panel.at(e), "open mesh: free edge " + vec(pos[e.first]) + " - " + vec(pos[e.second]) +
                                 " belongs to no other panel and is neither on the waterline z = 0 nor in a symmetry"
                                 " plane; the surface does not close (|int n dS| with the waterplane = " +
                                 std::to_string(rep.closure_error) + " m^2, " +
                                 std::to_string(rep.closure_error / mean_area) + " mean panel areas)");
    }
  }
  // global orientation: the divergence-theorem volume int z n_z dS must be positive
  double volume = 0.0;
  for (const bem::Panel& p : mesh.panels)
    if (!p.lid) volume += p.centroid.z() * p.normal.z() * p.area;
  if (!(volume > 0.0)) {
    int first = 0;
    while (mesh.panels[first].lid) ++first;
    fail(first, "inverted normals: the divergence-theorem volume of the body is " + std::to_string(volume) +
                    " m^3 <= 0 (the panel normals point into the body; WAMIT's vertices run anticlockwise seen from the fluid)");
  }
  return rep;
}

}  // namespace heavesim
