// Numbers as text in the shortest form that reads back to the same double (std::to_chars):
// 1.4, 1e-09, 600, 0.967. Used for every number the product writes (CSV, JSON, messages,
// defaults in help texts), so values print as they were written.
#pragma once

#include <string>

namespace heavesim {

/// Shortest round-trip text of v (whole numbers below 1e15 without exponent: 200000) ("nan", "inf", "-inf" for non-finite values).
std::string shortest(double v);

}  // namespace heavesim
