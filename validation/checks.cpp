#include "validation/checks.hpp"

#include "validation/bem_checks.hpp"
#include "validation/platform_checks.hpp"
#include "validation/rao_file_checks.hpp"
#include "validation/rig_checks.hpp"
#include "validation/seven_body_checks.hpp"

namespace heavesim::validation {

const std::vector<ValidationCase>& validationCases() {
  static const std::vector<ValidationCase> cases = {
      {"seven-body", {+[] { return sevenBodyIntegration(); }, sevenBodyInitialAccelerations}},
      {"platform", {+[] { return platformHeaveFreeDecay(volturnusPlatform()); },
                    +[] { return platformRegularWaveRao(volturnusPlatform(), 10.0, {kPlatformHeave}); },
                    +[] { return platformIrregularSeaStd(volturnusPlatform()); },
                    platformAcceptanceHeave, platformNoMeanPitchAtSecondOrder}},
      {"rig", {+[] { return rigStaticBalance(); }, +[] { return rigNoteAmplitudes(); }, rigNeutralAtApv18}},
      {"rig-hydro", {+[] { return rigHydroCalmWater(); }, +[] { return rigHydroCoupledHeave(); }}},
      {"rig-semi", {+[] { return rigSemiNoteStudy(); }}},
      {"rao-file", {+[] { return rigRaoFileHeaveOnly(); }, +[] { return raoFileVsHydrodynamicPlatform(); }}},
      {"bem", {bemHemisphereHulme, bemVolturnusLimits}},
  };
  return cases;
}

}  // namespace heavesim::validation
