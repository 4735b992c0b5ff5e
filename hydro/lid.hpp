// The interior free-surface lid of a panel mesh (irregular-frequency removal, WAMIT IRR = 1):
// panels covering the waterplane inside the waterline, at z = 0.
#pragma once

#include <vector>

#include "hydro/bem/panel_mesh.hpp"

namespace heavesim {

/// The closed waterline polygons of the body panels (the full body: loops cut by an active
/// symmetry plane are completed by their mirror images), each anticlockwise seen from above
/// (the waterplane's outward normal +z), in z = 0. Throws HydroInputError("mesh", ...) if the
/// free edges in z = 0 do not chain into closed loops.
std::vector<std::vector<Vec3>> waterlineLoops(const bem::PanelMesh& mesh, double vertex_tol = 1e-6);

/// Lid panels (lid = true, normal +z) exactly covering the waterplane inside every waterline loop,
/// in the plane z = 0 (where WAMIT puts its interior free surface; the solver's lid treatment
/// decides what to do with it). Each loop is meshed by rings: the loop scaled about its area
/// centroid c by s = 1, 1 - 1/n, ..., 1/n (quads between rings, triangles at the centre), so the
/// lid's outer edges coincide with the hull's waterline panel edges and its area equals the
/// waterplane area exactly; n = ceil(R / h) with R the mean radius of the loop and h the target
/// panel size (panel_size > 0) or the mean waterline edge length of the loop (panel_size = 0).
/// Only the panels on the stored side of active symmetry planes are returned (like the body).
/// Requires each loop to be star-shaped about its centroid (columns, rounded squares: yes) and
/// the waterplane to have no holes (a moonpool's inner, clockwise loop is refused); throws
/// HydroInputError("mesh", 0, "lid", ...) otherwise.
std::vector<bem::Panel> buildLid(const bem::PanelMesh& mesh, double panel_size = 0.0, double vertex_tol = 1e-6);

/// Ring panels covering the polygon `loop` (anticlockwise seen from above, in a horizontal plane,
/// star-shaped about c): the loop scaled about c by 1, 1 - 1/nr, ..., 1/nr, quads between rings and
/// triangles at c; normals +z; the outer edges are the loop's own edges. Used for the lid and for
/// the bottom caps of the hull builder.
std::vector<bem::Panel> ringPanels(const std::vector<Vec3>& loop, const Vec3& c, int nr);

/// The mesh with its lid panels replaced by buildLid(mesh, panel_size) (after the body panels).
bem::PanelMesh withLid(const bem::PanelMesh& mesh, double panel_size = 0.0);

}  // namespace heavesim
