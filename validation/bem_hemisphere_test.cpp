// The panel solver against Hulme (1982) for a floating hemisphere, heave and surge, within 2 %
// (issue 13). 32 x 32 panels per quarter (ISX = ISY = 1, 1024 stored panels, 4096 on the body);
// on coarser meshes the discretisation error exceeds 2 % (hydro/bem/tests: 16 x 16 gives +2.6 % on
// the surge added mass). The full table over K a = 0.05 .. 5 is bem_hemisphere's (README.md).
#include <gtest/gtest.h>

#include <cmath>

#include "hydro/bem/shapes.hpp"
#include "hydro/bem/solver.hpp"
#include "validation/hulme1982.hpp"

using namespace heavesim;
using namespace heavesim::bem;
using namespace heavesim::validation;

TEST(BemHulme, HemisphereHeaveAndSurgeWithin2Percent) {
  const PanelMesh m = hemisphereMesh(1.0, 32, 32, true, false);
  BemOptions o;
  o.rho = 1000.0;
  o.g = 9.81;
  o.jobs = 2;
  const double unit = o.rho * 2.0 / 3.0 * 3.14159265358979323846;
  const HulmeRow heave[] = {kHulmeHeave[5], kHulmeHeave[10]};  // K a = 0.5, 1.0
  const HulmeRow surge[] = {kHulmeSurge[4], kHulmeSurge[9]};
  const auto res = solveFrequencies(m, {std::sqrt(0.5 * o.g), std::sqrt(1.0 * o.g)}, {}, o);
  for (int k = 0; k < 2; ++k) {
    const double w = res[k].omega;
    EXPECT_NEAR(res[k].A(2, 2) / unit, heave[k].A, 0.02 * heave[k].A) << heave[k].Ka;
    EXPECT_NEAR(res[k].B(2, 2) / unit / w, heave[k].B, 0.02 * heave[k].B) << heave[k].Ka;
    EXPECT_NEAR(res[k].A(0, 0) / unit, surge[k].A, 0.02 * surge[k].A) << surge[k].Ka;
    EXPECT_NEAR(res[k].B(0, 0) / unit / w, surge[k].B, 0.02 * surge[k].B) << surge[k].Ka;
  }
}
