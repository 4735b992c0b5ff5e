// Panel mesh of the boundary-element solver (hydro/bem): constant-strength flat panels, 3 or 4 vertices.
// Shared between the solver (hydro/bem/*.cpp) and the mesh readers, checks, lid and hull builders.
// Keep this header stable: other modules construct PanelMesh directly.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "solver/spatial.hpp"

namespace heavesim::bem {

/// One flat panel. Vertices in the body frame (m, z up, z = 0 the still-water plane), ordered so that
/// the right-hand rule gives the normal pointing OUT OF THE BODY, INTO THE FLUID (the WAMIT .gdf
/// convention: anticlockwise seen from the fluid). A triangle has nvert = 3 and v[3] == v[2].
/// For a lid panel (interior free surface z = 0, irregular-frequency removal) the normal points UP (+z).
struct Panel {
  std::array<Vec3, 4> v{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  int nvert = 4;
  Vec3 centroid = Vec3::Zero();  ///< area centroid, m
  Vec3 normal = Vec3::UnitZ();   ///< unit normal, out of the body into the fluid (lid: +z)
  double area = 0.0;             ///< m^2
  double radius = 0.0;           ///< max distance centroid-vertex, m (for near/far-field switching)
  bool lid = false;              ///< interior free-surface panel (z = 0 inside the waterline)
};

/// The panels of the body as stored in the file (WAMIT ISX/ISY): with isx the body is symmetric about
/// the plane x = 0 and the panels are one half of it (either side), with isy likewise about y = 0, with
/// both one quarter. The solver builds the mirror images itself: panels here are NOT mirrored.
/// Panels lying in a symmetry plane are not allowed.
struct PanelMesh {
  std::vector<Panel> panels;  ///< body panels first, then lid panels (lid = true)
  bool isx = false;           ///< mirror symmetry about the plane x = 0
  bool isy = false;           ///< mirror symmetry about the plane y = 0
  int size() const { return static_cast<int>(panels.size()); }
  int bodyCount() const {
    int n = 0;
    for (const Panel& p : panels) n += p.lid ? 0 : 1;
    return n;
  }
};

/// Fills centroid, normal, area and radius of p from p.v and p.nvert (quads: normal from the
/// diagonals' cross product, area of the projected quad; centroid of the two triangles). Inline so
/// that mesh code needs no library.
inline void finishPanel(Panel& p) {
  if (p.nvert == 3) p.v[3] = p.v[2];
  const Vec3 d1 = p.v[2] - p.v[0];
  const Vec3 d2 = p.v[3] - p.v[1];
  Vec3 n = (p.nvert == 4) ? Vec3(d1.cross(d2)) : Vec3((p.v[1] - p.v[0]).cross(p.v[2] - p.v[0]));
  const double nn = n.norm();
  p.area = 0.5 * nn;
  p.normal = nn > 0.0 ? Vec3(n / nn) : Vec3::UnitZ();
  // centroid: area-weighted triangles (0,1,2) and (0,2,3)
  const Vec3 c1 = (p.v[0] + p.v[1] + p.v[2]) / 3.0;
  const double a1 = 0.5 * (p.v[1] - p.v[0]).cross(p.v[2] - p.v[0]).norm();
  if (p.nvert == 4) {
    const Vec3 c2 = (p.v[0] + p.v[2] + p.v[3]) / 3.0;
    const double a2 = 0.5 * (p.v[2] - p.v[0]).cross(p.v[3] - p.v[0]).norm();
    p.centroid = (a1 + a2) > 0.0 ? Vec3((a1 * c1 + a2 * c2) / (a1 + a2)) : c1;
  } else {
    p.centroid = c1;
  }
  p.radius = 0.0;
  for (int k = 0; k < p.nvert; ++k) p.radius = std::max(p.radius, (p.v[k] - p.centroid).norm());
}

}  // namespace heavesim::bem
