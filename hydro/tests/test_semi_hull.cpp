// The parametric semi-submersible builder: watertight (conforming) meshes, volume and waterplane
// converging at second order to the closed forms of the primitives, symmetry, the lid, the closed
// hull for the nonlinear hydrostatics, and the geometry errors.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "hydro/hydrostatics.hpp"
#include "hydro/lid.hpp"
#include "hydro/panel_check.hpp"
#include "hydro/semi_hull.hpp"
#include "hydro/tests/test_support.hpp"

using namespace heavesim;
using heavesim::test::expectError;

namespace {

constexpr double kRho = 1025.0, kG = 9.80665, kPi = std::numbers::pi;

// VolturnUS-S-like: central column r = 5, three outer r = 6.25 on 51.75 m, pontoons 8 x 7 m.
SemiHull volturnusLike() {
  SemiHull h;
  h.draft = 20.0;
  h.pontoon_height = 7.0;
  SemiColumn c;
  c.radius = 5.0;
  c.z_top = 15.0;
  h.columns.push_back(c);
  for (int k = 0; k < 3; ++k) {
    const double a = kPi + k * 2.0 * kPi / 3.0;
    c.radius = 6.25;
    c.x = 51.75 * std::cos(a);
    c.y = 51.75 * std::sin(a);
    h.columns.push_back(c);
    h.pontoons.push_back({0, k + 1, 8.0});  // narrower than the central column (VolturnUS: 12.5 m)
  }
  return h;
}

// A drilling-rig-like ring: four rounded-square columns, four pontoons around the ring.
SemiHull ringSemi() {
  SemiHull h;
  h.draft = 17.0;
  h.pontoon_height = 6.0;
  for (int k = 0; k < 4; ++k) {
    SemiColumn c;
    c.shape = SemiColumn::Shape::rounded_square;
    c.width = 12.0;
    c.corner_radius = 3.0;
    c.x = (k == 0 || k == 3) ? -30.0 : 30.0;
    c.y = k < 2 ? -25.0 : 25.0;
    c.z_top = 12.0;
    h.columns.push_back(c);
  }
  h.pontoons = {{0, 1, 10.0}, {1, 2, 9.0}, {2, 3, 10.0}, {3, 0, 9.0}};
  return h;
}

struct Built {
  bem::PanelMesh mesh;
  MeshHydrostatics hs;
  MeshCheckReport check;
};
Built build(const SemiHull& h, double size) {
  Built b;
  b.mesh = buildSemiHull(h, size);
  b.check = checkPanelMesh(b.mesh, "semi");
  b.hs = meshHydrostatics(toTriMesh(b.mesh), kRho, kG);
  return b;
}

}  // namespace

TEST(SemiHull, WatertightAndConvergingToTheClosedForms) {
  for (const SemiHull& h : {volturnusLike(), ringSemi()}) {
    const double V = semiHullVolume(h), A = semiHullWaterplaneArea(h);
    double err_v[2], err_a[2];
    int k = 0;
    for (double size : {2.0, 1.0}) {
      const Built b = build(h, size);
      // conforming: every edge shared by two panels except the waterline
      EXPECT_EQ(b.check.nonconforming_edges, 0);
      EXPECT_EQ(b.check.symmetry_edges, 0);
      EXPECT_LT(b.check.max_nonplanarity, 1e-12);
      // closed: int n dS = -A_wp e_z exactly; the three volume estimates agree
      EXPECT_NEAR(b.hs.integrals.vol.x() / b.hs.integrals.vol.z(), 1.0, 1e-12);
      EXPECT_NEAR(b.hs.integrals.vol.y() / b.hs.integrals.vol.z(), 1.0, 1e-12);
      err_v[k] = b.hs.volume / V - 1.0;
      err_a[k] = b.hs.integrals.wp_area / A - 1.0;
      EXPECT_LT(err_v[k], 0.0);  // inscribed polygons
      EXPECT_LT(std::abs(err_v[k]), 0.05) << size;
      // the lid covers the waterplane exactly
      double lid = 0.0;
      for (const bem::Panel& p : buildLid(b.mesh)) lid += p.area;
      EXPECT_NEAR(lid / b.hs.integrals.wp_area, 1.0, 1e-12);
      ++k;
    }
    // second order in the panel size: halving it divides the error by about 4
    EXPECT_GT(err_v[0] / err_v[1], 3.0) << err_v[0] << " " << err_v[1] << " " << err_a[0] << " " << err_a[1];
    EXPECT_LT(err_v[0] / err_v[1], 5.5);
    EXPECT_GT(err_a[0] / err_a[1], 3.0);
    EXPECT_LT(err_a[0] / err_a[1], 5.5);
  }
}

TEST(SemiHull, PanelSizeIsTheTarget) {
  for (const SemiHull& h : {volturnusLike(), ringSemi()}) {
    const Built b = build(h, 2.0);
    double max_edge = 0.0;
    for (const bem::Panel& p : b.mesh.panels)
      for (int v = 0; v < p.nvert; ++v) max_edge = std::max(max_edge, (p.v[(v + 1) % p.nvert] - p.v[v]).norm());
    EXPECT_LE(max_edge, 2.0 * (1.0 + 1e-9));
    EXPECT_GT(b.mesh.size(), 1000);
  }
}

TEST(SemiHull, SymmetricDescriptionGivesASymmetricMesh) {
  const Built b = build(ringSemi(), 2.0);
  // every panel centroid has mirror images about x = 0 and y = 0 among the centroids
  std::map<std::array<long long, 3>, int> c;
  auto key = [](const Vec3& v) {
    return std::array<long long, 3>{std::llround(v.x() * 1e6), std::llround(v.y() * 1e6), std::llround(v.z() * 1e6)};
  };
  for (const bem::Panel& p : b.mesh.panels) ++c[key(p.centroid)];
  int missing = 0;
  for (const bem::Panel& p : b.mesh.panels) {
    missing += !c.count(key(Vec3(-p.centroid.x(), p.centroid.y(), p.centroid.z())));
    missing += !c.count(key(Vec3(p.centroid.x(), -p.centroid.y(), p.centroid.z())));
  }
  EXPECT_EQ(missing, 0);
  const Mat6& C = b.hs.C;
  for (auto [i, j] : {std::pair{2, 3}, {2, 4}, {3, 4}, {3, 5}, {4, 5}}) EXPECT_NEAR(C(i, j) / C(2, 2), 0.0, 1e-9);
  EXPECT_NEAR(b.hs.centre_of_buoyancy.head<2>().norm(), 0.0, 1e-9);
}

TEST(SemiHull, ClosedHullServesTheNonlinearHydrostatics) {
  const SemiHull h = volturnusLike();
  const TriMesh closed = semiHullClosedMesh(h, 2.0);
  const Built b = build(h, 2.0);
  // buoyancy at rest: rho g V of the wetted mesh; heave stiffness: rho g A_wp (wall-sided columns)
  const HydrostaticLoad f0 = nonlinearHydrostatics(closed, SE3::Identity(), kRho, kG);
  EXPECT_NEAR(f0.force.z() / (kRho * kG * b.hs.volume), 1.0, 1e-12);
  const double dz = 0.1;
  const HydrostaticLoad f1 = nonlinearHydrostatics(closed, SE3(Mat3::Identity(), Vec3(0, 0, dz)), kRho, kG);
  EXPECT_NEAR((f0.force.z() - f1.force.z()) / dz / b.hs.C(2, 2), 1.0, 1e-9);
  SemiHull uneven = h;
  uneven.columns[2].z_top = 10.0;
  expectError([&] { semiHullClosedMesh(uneven, 2.0); }, {"hull: columns[2].z_top: the closed hull needs one common column top"});
}

TEST(SemiHull, ImpossibleGeometryNamesTheField) {
  SemiHull h = volturnusLike();
  h.pontoons[1].width = 12.5;  // wider than the central column (10 m)
  expectError([&] { buildSemiHull(h, 2.0); }, {"hull: pontoons[1].width: must be less than the width of columns[0]"});
  h = volturnusLike();
  h.pontoon_height = 20.0;
  expectError([&] { buildSemiHull(h, 2.0); }, {"hull: pontoon_height: must be less than the draft"});
  h = volturnusLike();
  h.columns[2].x = h.columns[1].x + 5.0;
  h.columns[2].y = h.columns[1].y;
  expectError([&] { buildSemiHull(h, 2.0); }, {"hull: columns[2]: overlaps columns[1]"});
  h = volturnusLike();
  h.pontoons.push_back({0, 1, 4.0});  // a second pontoon on the same line
  expectError([&] { buildSemiHull(h, 2.0); }, {"hull: pontoons[", "meets columns[0] where pontoons["});
  h = volturnusLike();
  h.pontoons[0].to = 7;
  expectError([&] { buildSemiHull(h, 2.0); }, {"hull: pontoons[0].to: no column 7"});
  h = volturnusLike();
  h.columns[3].radius = -1.0;
  expectError([&] { buildSemiHull(h, 2.0); }, {"hull: columns[3].radius: must be positive"});
  expectError([&] { buildSemiHull(volturnusLike(), 0.0); }, {"hull: panel_size: must be positive"});
}

// With use_symmetry: the half (quarter) mesh with ISY (and ISX), conforming, cut cleanly at the
// planes, and the same body as the full mesh.
TEST(SemiHull, SymmetricHalvesAreTheFullBody) {
  EXPECT_TRUE(mirrorSymmetric(volturnusLike(), 1));
  EXPECT_FALSE(mirrorSymmetric(volturnusLike(), 0));
  EXPECT_TRUE(mirrorSymmetric(ringSemi(), 0) && mirrorSymmetric(ringSemi(), 1));
  SemiHull lopsided = ringSemi();
  lopsided.pontoons[1].width = 5.0;
  EXPECT_FALSE(mirrorSymmetric(lopsided, 0));
  EXPECT_TRUE(mirrorSymmetric(lopsided, 1));
  for (const SemiHull& h : {volturnusLike(), ringSemi()}) {
    const bem::PanelMesh full = buildSemiHull(h, 2.0);
    const bem::PanelMesh half = buildSemiHull(h, 2.0, true);
    EXPECT_TRUE(half.isy);
    EXPECT_EQ(half.isx, mirrorSymmetric(h, 0));
    const int copies = half.isx ? 4 : 2;
    EXPECT_NEAR(static_cast<double>(half.size()) / full.size(), 1.0 / copies, 0.02);
    const MeshCheckReport r = checkPanelMesh(half, "half");
    EXPECT_EQ(r.nonconforming_edges, 0);
    EXPECT_GT(r.symmetry_edges, 0);
    const MeshHydrostatics hf = meshHydrostatics(toTriMesh(full), kRho, kG);
    const MeshHydrostatics hh = meshHydrostatics(toTriMesh(half), kRho, kG);
    EXPECT_NEAR(hh.volume / hf.volume, 1.0, 1e-9);
    EXPECT_NEAR(hh.integrals.vol.x() / hh.volume, 1.0, 1e-12);
    EXPECT_NEAR(hh.integrals.wp_area / hf.integrals.wp_area, 1.0, 1e-9);
    EXPECT_NEAR(hh.C(4, 4) / hf.C(4, 4), 1.0, 1e-9);
    double lid = 0.0;
    for (const bem::Panel& p : buildLid(half)) lid += copies * p.area;
    EXPECT_NEAR(lid / hh.integrals.wp_area, 1.0, 1e-12);
  }
}
