#include "validation/rig_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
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

}  // namespace heavesim::validation
