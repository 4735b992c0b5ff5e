// Parametric semi-submersible hull from primitives, meshed into panels for the panel solver
// (heavesim hydro hull): vertical columns (circular or rounded-square) from the keel through the
// waterline, box pontoons on the keel running between two columns. The mesh is the wetted
// surface (cut at z = 0), watertight below the waterline: the pontoon ends meet the column walls
// on shared vertices (the columns' walls have a window where a pontoon joins, the pontoon's top,
// bottom and side panels end on the column's outline), the column bottoms are capped by rings.
#pragma once

#include <string>
#include <vector>

#include "hydro/bem/panel_mesh.hpp"
#include "hydro/mesh.hpp"

namespace heavesim {

struct SemiColumn {
  enum class Shape { circle, rounded_square };
  Shape shape = Shape::circle;
  double x = 0.0, y = 0.0;     ///< axis position, m
  double radius = 0.0;         ///< circle: radius, m
  double width = 0.0;          ///< rounded square: side, m (axis-aligned)
  double corner_radius = 0.0;  ///< rounded square: corner radius, m (0 .. width / 2)
  double z_top = 0.0;          ///< top of the column above the waterline (freeboard), m > 0
};

struct SemiPontoon {
  int from = 0, to = 0;  ///< column indices: the pontoon runs between their axes, ending on their walls
  double width = 0.0;    ///< m, less than the narrower column's width
};

struct SemiHull {
  double draft = 0.0;            ///< keel depth below the waterline, m
  double pontoon_height = 0.0;   ///< common height of the pontoons, on the keel, m (< draft)
  std::vector<SemiColumn> columns;
  std::vector<SemiPontoon> pontoons;
};

/// Throws HydroInputError("hull", 0, field, message) naming e.g. "columns[1].radius",
/// "pontoons[0].width" for impossible geometry: non-positive sizes, draft <= pontoon height,
/// overlapping columns, a pontoon wider than a column it joins, two pontoons meeting on a column
/// wall, a pontoon from a column to itself or to a column that does not exist.
void validateSemiHull(const SemiHull& hull);

/// The wetted-surface panel mesh (no lid; see buildLid in lid.hpp), outward normals, every edge
/// at most `panel_size` (m): column outlines, pontoon widths and heights divided into
/// ceil(length / panel_size) pieces (window chords refined). Vertices of the polygons lie on the
/// true curves, so volume and waterplane converge at second order. With use_symmetry, the
/// description's mirror symmetries about y = 0 and x = 0 are detected (columns with mirror images
/// of the same shape, pontoons likewise) and only the half (or quarter) with y > 0 (x > 0) is
/// returned with isy (isx) set: nodes are placed where columns and pontoons cross the planes, so no
/// panel straddles them (those nodes are placed without use_symmetry too, so the full mesh is the
/// mirrored half exactly). Otherwise the full body, isx = isy = 0.
bem::PanelMesh buildSemiHull(const SemiHull& hull, double panel_size, bool use_symmetry = false);

/// True if the description is mirror-symmetric about the plane x = 0 (axis 0) or y = 0 (axis 1).
bool mirrorSymmetric(const SemiHull& hull, int axis);

/// Closed-form displaced volume (m^3) and waterplane area (m^2) of the primitives (pontoon ends
/// cut by the true column curves): what buildSemiHull converges to.
double semiHullVolume(const SemiHull& hull);
double semiHullWaterplaneArea(const SemiHull& hull);

/// The closed hull for the nonlinear hydrostatics: buildSemiHull as triangles, closed above the
/// waterline up to the columns' common z_top (closeAboveWaterline). Throws HydroInputError if
/// the columns' tops differ.
TriMesh semiHullClosedMesh(const SemiHull& hull, double panel_size);

}  // namespace heavesim
