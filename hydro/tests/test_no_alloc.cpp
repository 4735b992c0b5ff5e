// The hydrodynamic right-hand-side path allocates nothing: radiation (state space and
// convolution), excitation and hydrostatics run under a counting global operator new (the whole
// platform RHS: models/vessel/tests/test_vessel_no_alloc.cpp).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hydro/platform.hpp"
#include "hydro/tests/no_alloc_case.hpp"

#include "solver/tests/alloc_counter.hpp"

using namespace heavesim;

namespace {
using Counting = heavesim::testutil::AllocationWindow;
}  // namespace

TEST(HydroNoAllocation, RadiationExcitationAndHydrostatics) {
  const test::NoAllocCase k;
  const HydroDatabase& db = k.db;
  const RadiationFit& fit = k.fit;
  const TriMesh& hull = k.hull;
  const WaveField& waves = k.waves;
  const Vec6 u = Vec6::Constant(0.05);

  const RadiationStateSpace ss = makeRadiationStateSpace(fit);
  std::vector<double> xr(ss.nstates, 0.01), xrd(ss.nstates);
  ConvolutionRadiation conv(kernelsFromFit(fit));
  const WaveExcitation exc = makeExcitation(db, waves);
  Vec6 F;
  {
    Counting c;
    radiationStateDerivative(ss, xr.data(), u, xrd.data(), F);
    F += conv.force(0.02, u);
    F += exc.force(3.0);
    const HydrostaticLoad h = nonlinearHydrostatics(hull, SE3(axisAngle(Vec3::UnitY(), 0.02), Vec3(0, 0, 0.3)), 1025.0,
                                                    9.80665, &waves, 3.0);
    F(0) += h.force.x();
    EXPECT_EQ(c.count(), 0);
  }
}
