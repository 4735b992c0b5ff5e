// YAML description of a parametric semi-submersible hull (heavesim hydro hull, nonlinear
// hydrostatics): strict keys, errors naming file:line:column and the key path. The geometry is
// hydro/semi_hull.hpp; this is only its reader.
#pragma once

#include <string>

#include "hydro/semi_hull.hpp"

namespace heavesim {

struct HullFile {
  SemiHull hull;
  double panel_size = 0.0;  ///< m; 0 when the file gives none
};

/// Reads and validates a hull file (see examples/semi_hull.yaml):
///   draft: m, pontoon_height: m, panel_size: m (optional),
///   columns: [{name (optional), shape: circle | rounded_square, x, y, radius | width + corner_radius, z_top}],
///   pontoons: [{from: column name or index, to: ..., width}]
/// Throws InputError "file:line:col: key.path: message" for syntax, unknown keys, bad values and
/// impossible geometry (validateSemiHull's errors are mapped onto the offending key).
HullFile loadHullFile(const std::string& path);
HullFile loadHullString(const std::string& text, const std::string& name);

}  // namespace heavesim
