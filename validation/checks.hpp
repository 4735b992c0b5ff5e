// The project's named validation checks: each check is a function that runs one computation and
// returns its rows (case, quantity, unit, reference, measured, tolerance, relative or absolute,
// source of the reference). `heavesim validate` prints the rows of validationCases()
// (app/validate_all.cpp: table, CSV, JSON); the CTest validation tests call the same functions
// and assert each row passes (check_assertions.hpp). A reference or a tolerance is written once,
// in the check. The checks themselves: seven_body_checks.hpp, platform_checks.hpp, rig_checks.hpp.
#pragma once

#include <string>
#include <vector>

namespace heavesim::validation {

struct CheckRow {
  std::string case_name, quantity, unit;
  double reference = 0.0, measured = 0.0, tolerance = 0.0;
  bool relative = true;  ///< tolerance on |measured / reference - 1|, else on |measured - reference|
  std::string source;    ///< where the reference comes from (closed form, publication, other formulation)
  double error() const;
  bool pass() const;  ///< measured finite and error() <= tolerance
};
using CheckRows = std::vector<CheckRow>;

/// One computation's rows.
using Check = CheckRows (*)();

/// A case of `heavesim validate`: its checks, run in order.
struct ValidationCase {
  const char* name;
  std::vector<Check> checks;
};

/// The cases `heavesim validate` runs, in the order of its table.
const std::vector<ValidationCase>& validationCases();

/// "case: quantity (unit): measured M, reference R, error E, tolerance T (relative|absolute); source S".
std::string describe(const CheckRow& row);

/// The repository root: $HEAVESIM_SOURCE_DIR, else the source tree this library was built from.
std::string sourceRoot();

}  // namespace heavesim::validation
