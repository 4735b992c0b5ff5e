#include "pneumatics/checks.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace heavesim::pneumatics_detail {

namespace {
std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
std::string withUnit(const char* unit) { return (unit && *unit) ? std::string(" ") + unit : std::string(); }
}  // namespace

void fail(const char* model, const std::string& what) { throw std::invalid_argument(std::string(model) + ": " + what); }

void requirePositive(const char* model, const char* field, double value, const char* unit) {
  if (!(value > 0.0) || !std::isfinite(value))
    fail(model, std::string(field) + " must be > 0" + withUnit(unit) + " (got " + number(value) + ")");
}

void requireNonNegative(const char* model, const char* field, double value, const char* unit) {
  if (!(value >= 0.0) || !std::isfinite(value))
    fail(model, std::string(field) + " must be >= 0" + withUnit(unit) + " (got " + number(value) + ")");
}

void requireInRange(const char* model, const char* field, double value, double lo, double hi, const char* unit) {
  if (!(value >= lo && value <= hi))
    fail(model, std::string(field) + " must be in [" + number(lo) + ", " + number(hi) + "]" + withUnit(unit) +
                    " (got " + number(value) + ")");
}

}  // namespace heavesim::pneumatics_detail
