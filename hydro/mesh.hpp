// Triangle panel meshes of hulls (body frame, outward normals by the right-hand rule a->b->c).
#pragma once

#include <vector>

#include "hydro/bem/panel_mesh.hpp"
#include "solver/spatial.hpp"

namespace heavesim {

struct Triangle {
  Vec3 a, b, c;
  Vec3 areaNormal() const { return 0.5 * (b - a).cross(c - a); }  ///< n * area, outward
};

struct TriMesh {
  std::vector<Triangle> tri;
  int size() const { return static_cast<int>(tri.size()); }
};

struct MeshProperties {
  double area = 0.0;                 ///< total panel area, m^2
  double volume = 0.0;               ///< enclosed volume (divergence theorem, z n_z), m^3
  Vec3 centroid = Vec3::Zero();      ///< centroid of the enclosed volume, m
};

/// Surface integrals of a wetted-surface mesh (outward normals) closed only by the waterplane
/// z = 0 (and nothing else: expand symmetry first), all exact for flat triangles (edge-midpoint
/// rule, exact for quadratics). By the divergence theorem:
///   vol = (int x n_x, int y n_y, int z n_z) dS   (WAMIT's VOLX, VOLY, VOLZ; equal for a closed mesh)
///   moment = int (x_k^2 / 2) n_k dS = int x_k dV (first moments of the displaced volume)
/// and, since int f(x, y) n_z dS over the closed surface vanishes, the waterplane integrals
///   int_WP f dA = -int_body f n_z dS for f = 1, x, y, x^2, y^2, x y.
struct SurfaceIntegrals {
  double area = 0.0;                ///< wetted area, m^2
  Vec3 vol = Vec3::Zero();          ///< VOLX, VOLY, VOLZ, m^3
  Vec3 moment = Vec3::Zero();       ///< int x dV, int y dV, int z dV, m^4
  double wp_area = 0.0;             ///< waterplane area, m^2
  double wp_x = 0.0, wp_y = 0.0;    ///< first moments int x dA, int y dA, m^3
  double wp_xx = 0.0, wp_yy = 0.0, wp_xy = 0.0;  ///< second moments, m^4
};
SurfaceIntegrals surfaceIntegrals(const TriMesh& mesh);

/// Area, volume and volume centroid by the divergence theorem. For a hull open only in the
/// plane z = 0 (a wetted surface) these are the displaced volume and centre of buoyancy.
MeshProperties meshProperties(const TriMesh& mesh);

/// The triangles of a panel mesh: expanded over its symmetry planes (isx, isy; mirrored panels
/// re-oriented so normals stay outward), quads split into (0,1,2) and (0,2,3), zero-area
/// triangles dropped; lid panels only when with_lid. Body panels' normals point out of the body,
/// which is the TriMesh convention too: this is the mesh the nonlinear hydrostatics integrate.
TriMesh toTriMesh(const bem::PanelMesh& mesh, bool with_lid = false);

/// Splits every triangle into four (edge midpoints), n times.
TriMesh refine(const TriMesh& mesh, int times);

/// Closes a wetted-surface mesh that is open along waterline loops in the plane z = 0: the
/// boundary edges lying in z = 0 are extruded vertically up to z = freeboard (m) and each
/// resulting loop is capped by a triangle fan around its vertex mean (the columns of a
/// semi-submersible are convex, so the fan is valid). Throws std::invalid_argument if
/// freeboard <= 0 or no waterline edge is found.
TriMesh closeAboveWaterline(const TriMesh& wetted, double freeboard, double tol = 1e-6);

/// Closed hull primitives (body frame, z up). Dimensions in m.
struct ColumnShape {
  double x = 0.0, y = 0.0;      ///< axis position
  double radius = 0.0;
  double z_bottom = 0.0, z_top = 0.0;
};
struct PontoonShape {  ///< rectangular box, long axis horizontal
  Vec3 centre = Vec3::Zero();
  double length = 0.0, width = 0.0, height = 0.0;
  double yaw = 0.0;  ///< rotation of the long axis from x about z, rad
};
struct HullShape {
  std::vector<ColumnShape> columns;
  std::vector<PontoonShape> pontoons;
  int segments = 48;  ///< facets around a column
  int layers = 8;     ///< vertical panel layers per column side
};

/// Builds the closed mesh of every primitive (each closed; primitives must not overlap, their
/// volumes add). Throws HydroInputError(source "hull", field e.g. "columns[1].radius") for
/// non-positive sizes or z_top <= z_bottom.
TriMesh buildHull(const HullShape& hull);

/// The VolturnUS-S hull from primitives (public design figures): central column r = 5 m, three
/// outer columns r = 6.25 m on a 51.75 m radius (the first at -x, as in the .gdf), draft 20 m,
/// freeboard 15 m, three pontoons 12.5 m wide and 7 m high on the keel running between the
/// column surfaces. Struts and the pontoon/column junctions are simplified, so it displaces
/// 19565 m^3 (WAMIT 20132) with C33 +0.8 % and C44/C55 +6 % against the .hst: an approximate hull
/// for scenarios without a panel file (hydro/README.md).
HullShape volturnusPrimitiveHull();

}  // namespace heavesim
