// Validation checks of Andrews' seven-body mechanism (models/seven_body) for `heavesim validate`
// and validation_seven_body (checks.hpp).
#pragma once

#include "models/seven_body/seven_body.hpp"
#include "validation/check_row.hpp"

namespace heavesim::validation {

/// The runs behind sevenBodyIntegration, for tests that assert more of them.
struct SevenBodyRuns {
  seven_body::RunResult ida;  ///< IDA (GGL index-2 DAE), rtol = atol = 1e-10
  seven_body::RunResult bdf;  ///< CVODE BDF (ODE with multipliers + Baumgarte), rtol = atol = 1e-10
};

/// IDA's max |g| over [0, 0.03] s (< 1e-10 m) and q(0.03) of IDA against CVODE BDF (< 1e-7 rad).
CheckRows sevenBodyIntegration(SevenBodyRuns* runs = nullptr);

/// The kernel's consistent accelerations beta''(0), Theta''(0) against the published values
/// (seven_body_closed_form.hpp: qdd0), 1e-10 relative.
CheckRows sevenBodyInitialAccelerations();

}  // namespace heavesim::validation
