// Checks of a panel mesh before the panel solver uses it: degenerate and non-planar panels,
// panels above the waterline or across a symmetry plane, inconsistent orientation, open edges,
// inverted normals. Bad meshes are refused with an error naming the source and the panel.
#pragma once

#include <string>
#include <vector>

#include "hydro/bem/panel_mesh.hpp"

namespace heavesim {

struct MeshCheckOptions {
  /// Vertex merge, gap and plane tolerance, relative to the mesh extent (largest |coordinate|).
  /// Meshes written with few decimals are not exactly conforming: the shipped VolturnUS-S .gdf
  /// (3 decimals, extent 57 m) has 2 mm gaps between column walls and bottoms; 1e-4 (5.7 mm) closes them.
  double vertex_tol = 1e-4;
  double planarity_tol = 0.05;  ///< max vertex distance from a quad's plane, relative to its longer diagonal
  double area_tol = 1e-8;       ///< smallest panel area, relative to the mean body panel area
  /// Free edges that are not T-junctions are accepted when the surface closes anyway (overlapping
  /// non-conforming junctions, as in the shipped VolturnUS-S mesh): |int n dS| of the body and its
  /// waterplane at most closure_tol mean panel areas. A missing panel leaves about one.
  double closure_tol = 0.1;
};

struct MeshCheckReport {
  int body_panels = 0, lid_panels = 0;
  int waterline_edges = 0;        ///< free edges in z = 0 (of the panels as stored, not mirrored)
  int symmetry_edges = 0;         ///< free edges in an active symmetry plane
  double max_nonplanarity = 0.0;  ///< largest vertex distance from a quad's plane / its diagonal
  int nonconforming_edges = 0;    ///< free edges accepted because the surface closes (see closure_tol)
  double closure_error = 0.0;     ///< |int n dS| of body + waterplane (full body), m^2, when computed
};

/// Throws HydroInputError(source, line, "panel N", message) for the first bad panel, N its number
/// in `numbering` (1-based file panel numbers; the mesh index + 1 when empty) and line from
/// `lines` (0 when empty). In order: zero area; non-planar quad; a vertex above z = 0; a panel on
/// both sides of (or on the far side of) an active symmetry plane; lid panel not in z = 0 or not
/// facing up; two panels running along an edge in the same direction (inconsistent orientation);
/// a free edge (an edge of one body panel only, T-junctions of collinear edges allowed) that is
/// not in z = 0 or in an active symmetry plane, when the surface does not close either (open
/// mesh, see closure_tol); a negative divergence-theorem volume (all normals into the body).
MeshCheckReport checkPanelMesh(const bem::PanelMesh& mesh, const std::string& source,
                               const std::vector<int>& numbering = {}, const std::vector<int>& lines = {},
                               const MeshCheckOptions& options = {});

}  // namespace heavesim
