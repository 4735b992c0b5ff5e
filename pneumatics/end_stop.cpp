#include "pneumatics/end_stop.hpp"

#include <algorithm>
#include <cmath>

#include "pneumatics/checks.hpp"

namespace heavesim {

using namespace pneumatics_detail;

namespace {
constexpr const char* kModel = "end stop";
}

void validate(const EndStopParams& p) {
  if (!std::isfinite(p.lower_limit) || !std::isfinite(p.upper_limit) || !(p.upper_limit > p.lower_limit))
    fail(kModel, "upper_limit must be > lower_limit (finite), m");
  requirePositive(kModel, "stiffness", p.stiffness, "N/m");
  requireNonNegative(kModel, "damping", p.damping, "N s/m");
  requireNonNegative(kModel, "damping_depth", p.damping_depth, "m");
}

double endStopPenetration(const EndStopParams& p, double s) {
  if (s > p.upper_limit) return s - p.upper_limit;
  if (s < p.lower_limit) return s - p.lower_limit;
  return 0.0;
}

double endStopGap(const EndStopParams& p, double s) { return std::min(s - p.lower_limit, p.upper_limit - s); }

EndStopState endStop(const EndStopParams& p, double s, double sdot) {
  EndStopState out;
  out.penetration = endStopPenetration(p, s);
  if (out.penetration == 0.0) return out;
  const double dir = out.penetration > 0.0 ? 1.0 : -1.0;
  const double depth = dir * out.penetration;  // > 0
  const double depth_rate = dir * sdot;
  double w = 1.0;
  if (depth < p.damping_depth) {
    const double z = depth / p.damping_depth;
    w = z * z * (3.0 - 2.0 * z);
  }
  const double push = std::max(0.0, p.stiffness * depth + p.damping * w * depth_rate);
  out.force = -dir * push;
  return out;
}

}  // namespace heavesim
