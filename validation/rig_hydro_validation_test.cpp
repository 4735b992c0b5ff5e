// Physics validation of the rig on the hydrodynamic platform (models/rig_platform.hpp, scenario
// platform.mode: hydrodynamic): static balance in calm water, and the coupled platform's heave
// in a regular wave against the frequency-domain RAO (solveRao) of the same platform with the
// rig's bodies rigidly attached. Table in validation/README.md ("Rig on the hydrodynamic platform").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "hydro/platform.hpp"
#include "models/rig/attached_rao.hpp"
#include "models/rig/run.hpp"
#include "solver/algorithms.hpp"
#include "validation/check_assertions.hpp"
#include "validation/rig_checks.hpp"

using namespace heavesim;
using namespace heavesim::validation;

namespace {

RigParams hydroRig() {
  RigParams p;
  p.hydrodynamic.enabled = true;
  return p;
}

IntegratorOptions scenarioIntegrator() {  // the default scenario's: CVODE BDF, rtol 1e-8, atol 1e-9
  IntegratorOptions o;
  o.method = Method::CvodeBdf;
  o.rtol = 1e-8;
  o.atol = 1e-9;
  return o;
}

}  // namespace

// (a) Calm water: the platform floats at its reference draft and the crown block holds
// mid-stroke (drift < 1 mm over 600 s), with radiation states, station keeping and the full rig:
// the `heavesim validate` rows (CVODE Adams: BDF's difference-quotient Jacobian is noise at this
// exact rest state, f ~ 0 gives round-off-sized increments, and costs 2,500 Jacobians (8 s); in
// waves BDF is fine, bench/README.md).
TEST(RigHydroValidation, StaticBalanceInCalmWaterFor600s) {
  RigHydroCalmWaterRun d;
  const CheckRows rows = rigHydroCalmWater(&d);
  expectAllPass(rows);
  EXPECT_EQ(d.run.t_end, 600.0);
  std::printf("[ static balance, hydrodynamic: max |crown heave| %.3g m, max |platform x, y, z| %.3g m, max |angle| %.3g rad, "
              "%ld steps ]\n",
              rows[0].measured, rows[1].measured, d.max_angle, d.run.stats.steps);
  EXPECT_LT(d.max_angle, 1e-5);
}

// (a') Calm water with the elastic drill string: the string, blocks and top drive hang from the
// crown block through the drill line (no bodies of the tree), so the mass budget counts their
// static hook load (4 MN here) and the line tension must load the hull through the mechanism; an
// error in either shows as the platform sinking or rising (4 MN on 20,600 t: metres).
TEST(RigHydroValidation, ElasticStringStaticBalanceInCalmWater) {
  RigParams p = hydroRig();
  p.platform.waves = false;
  p.string_model = DrillStringModel::Elastic;
  p.elastic_string.segments = 6;
  Rig rig(p);
  const double hook_static = rig.elasticString()->staticHookLoad();
  ASSERT_GT(hook_static, 1e6);  // N
  double crown = 0.0, platform = 0.0, hook = 0.0;
  IntegratorOptions io = scenarioIntegrator();
  io.method = Method::CvodeAdams;  // exact rest: see (a)
  const RigRunSummary s = runRig(rig, io, 120.0, 1.0, 0.0, [&](double, const RigOutputs& o) {
    crown = std::max(crown, std::abs(o.crown_heave));
    platform = std::max(platform, o.platform_displacement.head<3>().cwiseAbs().maxCoeff());
    hook = std::max(hook, std::abs(o.hook_load - hook_static));
  });
  ASSERT_TRUE(s.error.empty()) << s.error;
  std::printf("[ elastic string on the hydrodynamic platform, calm water: max |crown heave| %.3g m, "
              "max |platform x, y, z| %.3g m, max |hook load - static| %.3g N ]\n",
              crown, platform, hook);
  EXPECT_LT(crown, 1e-6);
  EXPECT_LT(platform, 1e-6);
  EXPECT_LT(hook, 1e-3 * hook_static * 1e-3);  // 4 N of 4 MN
}

// (b) Regular wave 1 m, T = 10 s, heading 0: the coupled platform's heave amplitude (first
// harmonic over whole periods after the ramp) against the frequency-domain RAO of the same hull
// carrying the rig's bodies rigidly: rigid-body mass matrix of all bodies at rest about the
// reference point, restoring C_buoyancy + the gravity terms of the total mass + the string's
// (earth-fixed) mud buoyancy at the hook + station keeping, the drilling variant's damping.
// The rig is not rigid (the compensator isolates the crown block and the hanging load, 188 t
// of 20,635 t), so a small difference remains; it is printed and bounded at 1 %.
TEST(RigHydroValidation, CoupledHeaveMatchesTheFrequencyDomainRao) {
  RigHydroCoupledHeaveRun d;
  d.inspect = [](Rig& rig) {
    // the reference's heave mass is the buoyancy plus the string's (the budget)
    const Mat6 M = RigPlatform::attachedMassMatrix(rig.system().model(), rig.system().data());
    EXPECT_NEAR(M(2, 2) - rig.buoyancy() / rig.params().drill_string.gravity, rig.platform()->budget().buoyancy_mass,
                1e-6 * M(2, 2));
  };
  const CheckRows rows = rigHydroCoupledHeave(&d);  // heave within 1 %: the `heavesim validate` row
  expectAllPass(rows);
  const RigRunSummary& s = d.run;
  const double heave_ref = std::abs(d.frequency_domain(2)), pitch_ref = std::abs(d.frequency_domain(4));
  std::printf("[ heave at T = 10 s: coupled time domain %.5f m/m, frequency domain (rig rigid) %.5f m/m, difference %.2f %%; "
              "pitch %.4g vs %.4g rad/m; crown block %.5f m, efficiency %.2f %%; %ld steps, %ld RHS ]\n",
              s.platform.amplitude, heave_ref, 100.0 * (s.platform.amplitude / heave_ref - 1.0), d.pitch.amplitude,
              pitch_ref, s.crown.amplitude, 100.0 * s.efficiency, s.stats.steps, s.stats.rhs_evaluations);
  EXPECT_NEAR(d.pitch.amplitude / pitch_ref, 1.0, 0.05);
  // the compensator isolates the crown block from the platform's heave as in prescribed mode (96.7 %)
  EXPECT_GT(s.efficiency, 0.95);
}

// (c) at small amplitude: the coupled rig isolates the crown block from the platform's heave as
// the prescribed-heave rig does at the same platform amplitude: crown/platform ratio within 1 %, at
// 0.5 m waves. The difference grows with the amplitude (second order: the pitch's mean stroke offset,
// 0.035 m at 1 m, and the surge and pitch that the prescribed heave does not have): with the hanging
// string moving along the earth vertical it is +1.2 % at 1 m (validation/README.md, "Rig on the
// hydrodynamic platform").
TEST(RigHydroValidation, SmallAmplitudeIsolationEqualsPrescribedHeaveAtTheSameAmplitude) {
  IntegratorOptions io = scenarioIntegrator();
  io.method = Method::CvodeAdams;
  RigParams p = hydroRig();
  p.platform.amplitude = 0.5;
  Rig hydro(p);
  const RigRunSummary h = runRig(hydro, io, 600.0, 0.05, 120.0);
  ASSERT_TRUE(h.error.empty()) << h.error;
  RigParams q;  // prescribed heave with the coupled platform's first-harmonic amplitude and phase
  q.platform.amplitude = p.platform.amplitude;
  q.platform.heave_rao = h.platform.amplitude / p.platform.amplitude;
  q.platform.phase = h.platform.phase;
  Rig prescribed(q);
  const RigRunSummary s = runRig(prescribed, io, 600.0, 0.05, 120.0);
  ASSERT_TRUE(s.error.empty()) << s.error;
  const double rh = h.crown.amplitude / h.platform.amplitude, rs = s.crown.amplitude / s.platform.amplitude;
  std::printf("[ %g m / 10 s: crown/platform %.4f %% coupled (platform %.5f m), %.4f %% prescribed at the same heave ]\n",
              p.platform.amplitude, 100 * rh, h.platform.amplitude, 100 * rs);
  EXPECT_NEAR(rh / rs, 1.0, 0.01);
}
