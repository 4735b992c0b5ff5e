#include "validation/check_row.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace heavesim::validation {

double CheckRow::error() const {
  return relative ? std::abs(measured / reference - 1.0) : std::abs(measured - reference);
}

bool CheckRow::pass() const { return std::isfinite(measured) && error() <= tolerance; }

std::string describe(const CheckRow& r) {
  std::ostringstream s;
  s.precision(10);
  s << r.case_name << ": " << r.quantity << " (" << r.unit << "): measured " << r.measured << ", reference "
    << r.reference << ", error " << r.error() << ", tolerance " << r.tolerance << " ("
    << (r.relative ? "relative" : "absolute") << "); source: " << r.source;
  return s.str();
}

std::string sourceRoot() {
  const char* s = std::getenv("HEAVESIM_SOURCE_DIR");
  return s ? s : HEAVESIM_SOURCE_ROOT;
}

}  // namespace heavesim::validation
