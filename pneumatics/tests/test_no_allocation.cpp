// The force models are on the right-hand-side path: none of them may allocate.
#include <cmath>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "pneumatics/active_compensator.hpp"
#include "pneumatics/end_stop.hpp"
#include "pneumatics/gas_spring.hpp"
#include "pneumatics/gas_thermal.hpp"
#include "pneumatics/inclined_cylinder.hpp"
#include "pneumatics/seal_friction.hpp"

#include "solver/tests/alloc_counter.hpp"

namespace {
long allocations() { return heavesim::testutil::allocationCount(); }
}  // namespace

using namespace heavesim;

TEST(NoAllocation, ForceModelsOnTheRightHandSidePath) {
  GasSpringParams gas;
  gas.reference_pressure = staticBalancePressure(1.3e6, gas);
  const ThermalGasParams th{1.4, 1e4, 293.15, 293.15};
  const SealFrictionParams fr = makeSealFriction(SealFrictionSpec{}, 1.3e6);
  const EndStopParams stop;
  AhcParams ahc = withPdTuning(AhcParams{}, 1.5e5, 0.5, 0.7);
  ahc.integral_gain = 1e4;
  const InclinedCylinderGeometry geo{1.0, 6.0};
  const double states[kAhcStates] = {0.01, 1e3};
  double sink = 0.0;
  const long before = allocations();
  for (int i = 0; i < 100; ++i) {
    const double s = -3.9 + 0.078 * i, v = -1.0 + 0.02 * i;
    sink += gasSpring(gas, s).force + gasSpringEnergy(gas, s) + gasSpringStiffness(gas, s);
    const ThermalGasState t = thermalGasSpring(gas, th, s, v, 290.0);
    sink += t.force + t.temperature_rate;
    sink += sealFriction(fr, v);
    sink += endStop(stop, s, v).force + endStopGap(stop, s);
    AhcInput in;
    in.crown_heave = 0.01 * s;
    in.platform_heave = s;
    const AhcOutput o = activeHeaveCompensator(ahc, in, states);
    sink += o.force + o.state_rate[1];
    sink += inclinedCylinder(gas, geo, 0.5 * s).vertical_stiffness;
  }
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // the counter is live
  int* volatile p = new int(1);
  delete p;
  EXPECT_EQ(allocations() - before, 1);
}
