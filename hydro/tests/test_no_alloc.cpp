// The hydrodynamic right-hand-side path allocates nothing: radiation (state space and
// convolution), excitation, hydrostatics and the whole platform RHS run under a counting
// global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hydro/io/wamit.hpp"
#include "hydro/platform.hpp"
#include "hydro/tests/test_support.hpp"

#include "solver/tests/alloc_counter.hpp"

using namespace heavesim;

namespace {
using Counting = heavesim::testutil::AllocationWindow;
}  // namespace

TEST(HydroNoAllocation, RadiationExcitationHydrostaticsAndPlatformRhs) {
  const HydroDatabase db = loadWamitDatabase(test::volturnus1());
  const RadiationFit fit = fitRadiation(db);
  const TriMesh hull = closeAboveWaterline(readGdf(test::volturnus("IEA-15-240-RWT.gdf")), 15.0);
  const PlatformParams params = volturnusDrillingPlatform(db);
  const WaveField waves = irregularWave(makeSpectrum(4.0, 10.0, 3.3), 50, 0.2, 2.0, 7, 0.3, 0.0, 20.0);
  Vec6 eta = Vec6::Zero();
  eta(2) = 0.3;
  eta(4) = 0.02;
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
  {
    const HullHydrostatics fast(hull);  // built outside the window (it allocates), evaluated inside
    Counting c;
    const HydrostaticLoad h = fast.load(SE3(axisAngle(Vec3::UnitY(), 0.4), Vec3(0, 0, 0.3)), 1025.0, 9.80665);
    F(0) += h.force.x();
    EXPECT_EQ(c.count(), 0);
  }
  for (RadiationModel rad : {RadiationModel::StateSpace, RadiationModel::Convolution}) {
    for (int hs_case : {0, 1, 2}) {  // linear, nonlinear in still water (precomputed), nonlinear in waves
      const HydrostaticsModel hs = hs_case == 0 ? HydrostaticsModel::Linear : HydrostaticsModel::Nonlinear;
      PlatformOptions o;
      o.radiation = rad;
      o.hydrostatics = hs;
      o.hull = hull;
      o.hydrostatics_in_waves = hs_case == 2;
      o.waves = waves;
      FloatingPlatform sys(db, params, fit, o);
      Eigen::VectorXd x = sys.initialState(eta, u), xd(sys.size());
      Counting c;
      sys.rhs(3.0, x.data(), xd.data());
      EXPECT_EQ(c.count(), 0) << "radiation " << static_cast<int>(rad) << " hydrostatics case " << hs_case;
      EXPECT_TRUE(xd.allFinite());
    }
  }
}
