#include "validation/checks.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "validation/platform_checks.hpp"
#include "validation/rig_checks.hpp"
#include "validation/seven_body_checks.hpp"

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

const std::vector<ValidationCase>& validationCases() {
  static const std::vector<ValidationCase> cases = {
      {"seven-body", {+[] { return sevenBodyIntegration(); }, sevenBodyInitialAccelerations}},
      {"platform", {+[] { return platformHeaveFreeDecay(volturnusPlatform()); },
                    +[] { return platformRegularWaveRao(volturnusPlatform(), 10.0, {kPlatformHeave}); }}},
      {"rig", {+[] { return rigStaticBalance(); }, +[] { return rigNoteAmplitudes(); }, rigNeutralAtApv18}},
      {"rig-hydro", {+[] { return rigHydroCalmWater(); }, +[] { return rigHydroCoupledHeave(); }}},
  };
  return cases;
}

}  // namespace heavesim::validation
