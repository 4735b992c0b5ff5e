// The case of the allocation-counting tests of the hydrodynamic right-hand side (hydro/tests and
// models/vessel/tests): the bundled VolturnUS-S database, its radiation fit, the closed hull and
// an irregular sea.
#pragma once

#include "hydro/io/wamit.hpp"
#include "hydro/mesh.hpp"
#include "hydro/platform.hpp"
#include "hydro/retardation.hpp"
#include "hydro/tests/test_support.hpp"
#include "hydro/waves.hpp"

namespace heavesim::test {

struct NoAllocCase {
  HydroDatabase db = loadWamitDatabase(volturnus1());
  RadiationFit fit = fitRadiation(db);
  TriMesh hull = closeAboveWaterline(readGdf(volturnus("IEA-15-240-RWT.gdf")), 15.0);
  WaveField waves = irregularWave(makeSpectrum(4.0, 10.0, 3.3), 50, 0.2, 2.0, 7, 0.3, 0.0, 20.0);
};

}  // namespace heavesim::test
