// Validation checks of the panel solver (hydro/bem, issue 13) for `heavesim validate` (case "bem")
// and validation_bem (checks.hpp): the potential formulation with its lid, as `heavesim hydro bem`
// runs it by default.
#pragma once

#include "validation/check_row.hpp"

namespace heavesim::validation {

/// A floating hemisphere (a = 1 m, 16 x 16 panels per quarter, ISX = ISY = 1, with the interior
/// free-surface lid, infinite depth) at K a = 0.5 and 1: heave and surge added mass and damping
/// against Hulme (1982), 2 % (issue 13's criterion; measured within 0.6 %, hydro/bem/README.md).
CheckRows bemHemisphereHulme();

/// The shipped VolturnUS-S mesh (hydro/data/volturnus_s/IEA-15-240-RWT.gdf, 2538 panels, ISY = 1) in
/// the zero- and infinite-frequency limits in deep water: A11, A33, A55 against the shipped WAMIT
/// .1 file's PER = -1 and PER = 0 rows (a WAMIT low-order run at 200 m; the bed changes these by
/// less than 0.07 %), 1 % (measured within 0.31 %; the source formulation differs by 0.6-1.4 %).
CheckRows bemVolturnusLimits();

}  // namespace heavesim::validation
