// The project's named validation checks: each check is a function that runs one computation and
// returns its rows (case, quantity, unit, reference, measured, tolerance, relative or absolute,
// source of the reference). `heavesim validate` prints the rows of validationCases()
// (app/validate_all.cpp: table, CSV, JSON); the CTest validation tests call the same functions
// and assert each row passes (check_assertions.hpp). A reference or a tolerance is written once,
// in the check. The row type: check_row.hpp; the checks themselves: seven_body_checks.hpp,
// platform_checks.hpp, rig_checks.hpp.
#pragma once

#include <vector>

#include "validation/check_row.hpp"

namespace heavesim::validation {

/// A case of `heavesim validate`: its checks, run in order.
struct ValidationCase {
  const char* name;
  std::vector<Check> checks;
};

/// The cases `heavesim validate` runs, in the order of its table.
const std::vector<ValidationCase>& validationCases();

}  // namespace heavesim::validation
