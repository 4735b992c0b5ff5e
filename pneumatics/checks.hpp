// Parameter checks shared by the pneumatic and hydraulic force models (set-up time only).
// Each failure throws std::invalid_argument naming the model and the field.
#pragma once

#include <string>

namespace heavesim::pneumatics_detail {

/// Throws "<model>: <field> must be > 0 <unit> (got <value>)" unless value > 0 and finite.
void requirePositive(const char* model, const char* field, double value, const char* unit);
/// Throws unless value >= 0 and finite.
void requireNonNegative(const char* model, const char* field, double value, const char* unit);
/// Throws unless lo <= value <= hi.
void requireInRange(const char* model, const char* field, double value, double lo, double hi, const char* unit);
/// Throws std::invalid_argument with "<model>: <what>".
[[noreturn]] void fail(const char* model, const std::string& what);

}  // namespace heavesim::pneumatics_detail
