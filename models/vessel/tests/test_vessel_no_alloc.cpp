// The vessel's right-hand-side path allocates nothing: its one-body ODE (FloatingPlatform) with
// every radiation and hydrostatics model in irregular waves, under a counting global operator new.
#include <gtest/gtest.h>

#include "hydro/platform.hpp"
#include "hydro/tests/no_alloc_case.hpp"
#include "models/vessel/vessel.hpp"
#include "models/vessel/vessel_ode.hpp"
#include "models/vessel/volturnus.hpp"
#include "solver/tests/alloc_counter.hpp"

using namespace heavesim;

namespace {
using Counting = heavesim::testutil::AllocationWindow;
}  // namespace

TEST(VesselNoAllocation, FloatingPlatformRhs) {
  const test::NoAllocCase k;
  const PlatformParams params = volturnusDrillingPlatform(k.db);
  Vec6 eta = Vec6::Zero();
  eta(2) = 0.3;
  eta(4) = 0.02;
  const Vec6 u = Vec6::Constant(0.05);
  for (RadiationModel rad : {RadiationModel::StateSpace, RadiationModel::Convolution}) {
    for (HydrostaticsModel hs : {HydrostaticsModel::Linear, HydrostaticsModel::Nonlinear}) {
      PlatformOptions o;
      o.radiation = rad;
      o.hydrostatics = hs;
      o.hull = k.hull;
      o.hydrostatics_in_waves = hs == HydrostaticsModel::Nonlinear;
      o.waves = k.waves;
      FloatingPlatform sys(k.db, params, k.fit, o);
      Eigen::VectorXd x = sys.initialState(eta, u), xd(sys.size());
      Counting c;
      sys.rhs(3.0, x.data(), xd.data());
      EXPECT_EQ(c.count(), 0) << "radiation " << static_cast<int>(rad) << " hydrostatics " << static_cast<int>(hs);
      EXPECT_TRUE(xd.allFinite());
    }
  }
  // the vessel assembled from its parameters (state-space radiation, regular wave)
  VesselParams vp;
  vp.wave = {2.0, 10.0, 0.0, 5.0};
  FloatingPlatform sys(Vessel{vp});
  Eigen::VectorXd x = sys.initialState(eta, u), xd(sys.size());
  Counting c;
  sys.rhs(3.0, x.data(), xd.data());
  EXPECT_EQ(c.count(), 0);
}
