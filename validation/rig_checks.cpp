#include "validation/rig_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/rig/attached_rao.hpp"
#include "models/rig/statics.hpp"
#include "models/scenario.hpp"

namespace heavesim::validation {

namespace {

constexpr double kPi = std::numbers::pi;

RigRunSummary runScenario(const Scenario& sc, Rig& rig) {
  return runRig(rig, sc.integrator, sc.duration, sc.output_step, sc.analysis_start);
}

}  // namespace

CheckRows rigStaticBalance(RigStaticBalanceRun* details) {
  Scenario sc;
  sc.rig.platform.waves = false;
  Rig rig(sc.rig);
  const RigRunSummary r = runScenario(sc, rig);
  if (details) *details = {r, rig.referencePressure()};
  return {{"rig", "static balance: max |stroke drift| over 600 s, waves off", "m", 0.0,
           std::max(std::abs(r.stroke_min), std::abs(r.stroke_max)), 1e-3, false,
           "the note's check 1: the crown block holds mid-stroke"}};
}

CheckRows rigNoteAmplitudes() {
  CheckRows rows;
  double eff1 = NAN, eff8 = NAN;
  for (double a : {1.0, 8.0}) {
    Scenario sc;
    sc.rig.platform.amplitude = a;
    Rig rig(sc.rig);
    const RigRunSummary r = runScenario(sc, rig);
    (a == 1.0 ? eff1 : eff8) = r.efficiency;
    if (a == 8.0) {
      rows.push_back({"rig", "platform heave amplitude at 8 m waves (note: 1.1931 m)", "m", kNotePlatformHeave8m,
                      r.platform.amplitude, 1e-3, true, kNoteSource});
      rows.push_back({"rig", "crown-block heave amplitude at 8 m waves (note: 0.0389 m)", "m", kNoteCrownHeave8m,
                      r.crown.amplitude, 0.03, true, kNoteSource});
    }
  }
  rows.push_back({"rig", "efficiency at APV factor 1.0, 1 m waves (note: 96.7 %)", "-", kNoteEfficiency, eff1, 0.002,
                  false, kNoteSource});
  rows.push_back({"rig", "efficiency independent of amplitude: 8 m vs 1 m", "-", eff1, eff8, 0.001, true,
                  "the note: the efficiency does not depend on the amplitude"});
  return rows;
}

CheckRows rigNeutralAtApv18() {
  RigParams p = Scenario{}.rig;
  p.gas.apv_factor = 1.8;
  const double k18 = linearResponse(p, 10.0).stiffness;
  p.gas.apv_factor = 1.0;
  const double k10 = linearResponse(p, 10.0).stiffness;
  return {{"rig", "mid-stroke stiffness at APV factor 1.8 / at 1.0 (note: neutral at 1.8)", "-", 0.0, k18 / k10, 1e-3,
           false, kNoteSource}};
}

CheckRows rigHydroCalmWater(RigHydroCalmWaterRun* details) {
  Scenario sc;
  sc.rig.hydrodynamic.enabled = true;
  sc.rig.platform.waves = false;
  sc.integrator.method = Method::CvodeAdams;  // BDF's difference-quotient Jacobian is noise at exact rest
  Rig rig(sc.rig);
  double crown = 0.0, platform = 0.0, angle = 0.0;
  const RigRunSummary r = runRig(rig, sc.integrator, sc.duration, 1.0, 0.0, [&](double, const RigOutputs& o) {
    crown = std::max(crown, std::abs(o.crown_heave));
    platform = std::max(platform, o.platform_displacement.head<3>().cwiseAbs().maxCoeff());
    angle = std::max(angle, o.platform_displacement.tail<3>().cwiseAbs().maxCoeff());
  });
  if (!r.error.empty()) throw std::runtime_error(r.error);
  if (details) *details = {r, angle};
  const char* source = "static balance of the mass budget (hull + rig = rho V)";
  return {{"rig-hydro", "calm water: max |crown-block heave| over 600 s (mass budget, no drift)", "m", 0.0, crown,
           1e-3, false, source},
          {"rig-hydro", "calm water: max |platform x, y, z| over 600 s", "m", 0.0, platform, 1e-3, false, source}};
}

CheckRows rigHydroCoupledHeave(RigHydroCoupledHeaveRun* details) {
  const double T = 10.0, a = 1.0;
  Scenario sc;
  sc.rig.hydrodynamic.enabled = true;
  sc.rig.platform.amplitude = a;
  sc.rig.platform.period = T;
  Rig rig(sc.rig);
  const Vec6c xi = a * attachedRigRao(rig, 2 * kPi / T, 0.0);
  if (details && details->inspect) details->inspect(rig);
  std::vector<double> ts, pitch;
  const RigRunSummary r = runRig(rig, sc.integrator, 240.0, sc.output_step, 120.0, [&](double t, const RigOutputs& o) {
    ts.push_back(t), pitch.push_back(o.platform_displacement(4));
  });
  if (!r.error.empty()) throw std::runtime_error(r.error);
  if (details) {
    details->frequency_domain = xi;
    details->pitch = firstHarmonic(ts, pitch, T, 120.0);
    details->run = r;
  }
  return {{"rig-hydro", "coupled heave at 1 m / 10 s vs frequency-domain RAO with the rig attached", "m/m",
           std::abs(xi(2)) / a, r.platform.amplitude / a, 0.01, true,
           "solveRao with the rig's bodies rigidly attached (attachedRigRao)"}};
}

CheckRows rigSemiNoteStudy(std::vector<RigSemiStudyRun>* details) {
  const std::string path = sourceRoot() + "/examples/rig_semi.yaml";
  const char* note = "technical note, study 4 (reference/heave_rig.md)";
  CheckRows rows;
  std::vector<RigSemiStudyRun> runs;
  for (double a : {1.0, 2.0, 4.0, 8.0}) {
    Scenario sc = loadScenarioFile(path);
    sc.rig.platform.amplitude = a;
    Rig rig(sc.rig);
    const RigRunSummary r = runScenario(sc, rig);
    if (!r.error.empty()) throw std::runtime_error(path + ": " + r.error);
    runs.push_back({a, r});
  }
  const double offset1 = runs.front().run.stroke.mean;  // m, at 1 m
  // the rows the model is known to miss on this hull (measured; validation/README.md, rig-semi)
  const std::string pitch_deviation =
      "the semi pitches about 0.01 rad/m at 10 s (fore and aft columns about half a wavelength apart); the derrick "
      "top's centripetal acceleration and tilt on the masses that ride in the derrick (crown block, travelling block, "
      "top drive; the hanging string moves along the earth vertical) pull the soft compensator off mid-stroke, the "
      "mean offset grows with a^2, so crown heave and efficiency miss the note and the stroke reaches the end stops "
      "at 8 m: the note's platform pitched less (validation/README.md, rig-semi)";
  for (const RigSemiStudyRun& s : runs) {
    const double a = s.amplitude;
    const RigRunSummary& r = s.run;
    char q[200];
    // the note: 0.1491 m at 1 m and 1.1931 m at 8 m, linear in the amplitude (0.1491 m/m)
    const double platform_ref = a == 8.0 ? kNotePlatformHeave8m : kNotePlatformHeave1m * a;
    std::snprintf(q, sizeof q, "semi: platform heave amplitude at %g m / 10 s (note: %.4g m)", a, platform_ref);
    rows.push_back({"rig-semi", q, "m", platform_ref, r.platform.amplitude, 0.03, true, note});
    if (a == 1.0 || a == 8.0) {
      const double crown_ref = a == 8.0 ? kNoteCrownHeave8m : kNoteCrownHeave1m;
      std::snprintf(q, sizeof q, "semi: crown-block heave amplitude at %g m / 10 s (note: %.4g m)", a, crown_ref);
      rows.push_back({"rig-semi", q, "m", crown_ref, r.crown.amplitude, 0.03, true, note});
      rows.back().deviation = pitch_deviation;
    }
    std::snprintf(q, sizeof q, "semi: efficiency at %g m / 10 s (note: about 96.7 %%)", a);
    rows.push_back({"rig-semi", q, "-", kNoteEfficiency, r.efficiency, 0.002, false, note});
    if (a > 1.0) rows.back().deviation = pitch_deviation;  // at 1 m the model meets the note
    // the hull's pitch offsets the stroke's mean (the derrick top's centripetal acceleration on the
    // soft mechanism): second order, a^2 times the 1 m run's offset while the stroke stays clear of
    // the stops
    if (a > 1.0) {
      std::snprintf(q, sizeof q, "semi: mean stroke offset from the pitch at %g m (a^2 x 1 m: %.4g m)", a,
                    offset1);
      rows.push_back({"rig-semi", q, "m", offset1 * a * a, r.stroke.mean, 0.10, true,
                      "second order in the wave amplitude (the 1 m run's mean stroke x a^2)"});
      if (a > 2.0)
        rows.back().deviation =
            "beyond 2 m the stroke leaves the range where the mechanism's stiffness is about constant (2,000 to "
            "3,080 N/m over +-1.2 m) and at 8 m it reaches the end stops: the a^2 law of the offset holds at small "
            "amplitude only (validation/README.md, rig-semi)";
    }
  }
  rows.push_back({"rig-semi", "semi: end-stop hits at 8 m / 10 s", "-", 0.0,
                  static_cast<double>(runs.back().run.end_stop_hits.size()), 0.0, false, note});
  rows.back().deviation = pitch_deviation;
  if (details) *details = std::move(runs);
  return rows;
}

}  // namespace heavesim::validation
