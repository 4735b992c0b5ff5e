#include "solver/format.hpp"

#include <charconv>
#include <cmath>

namespace heavesim {

std::string shortest(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  // whole numbers as written (200000, not 2e+05) up to 1e15; everything else the shortest form
  const bool whole = std::abs(v) < 1e15 && v == std::trunc(v);
  const std::to_chars_result r = whole ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                                       : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace heavesim
