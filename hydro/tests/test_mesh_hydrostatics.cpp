// Panel meshes and hydrostatics: primitive volumes, box-barge closed forms, and the
// VolturnUS-S hull (closed above the waterline) against WAMIT's .hst with gravity terms.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "hydro/errors.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/tests/test_support.hpp"

using namespace heavesim;

namespace {

constexpr double kRho = 1025.0, kG = 9.80665, kPi = std::numbers::pi;

SE3 pose(const Vec6& eta) {  // WAMIT displacement (x y z roll pitch yaw) -> pose, ZYX angles
  const Mat3 R = axisAngle(Vec3::UnitZ(), eta(5)) * axisAngle(Vec3::UnitY(), eta(4)) * axisAngle(Vec3::UnitX(), eta(3));
  return SE3(R, eta.head<3>());
}

// Total hydrostatic + gravity wrench (WAMIT order, about the displaced reference point).
Vec6 restoring(const TriMesh& mesh, const Vec6& eta, double mass, const Vec3& r_G) {
  const SE3 X = pose(eta);
  const HydrostaticLoad h = nonlinearHydrostatics(mesh, X, kRho, kG);
  Vec6 f;
  f.head<3>() = h.force + Vec3(0, 0, -mass * kG);
  f.tail<3>() = h.moment + (X.R * r_G).cross(Vec3(0, 0, -mass * kG));
  return f;
}

// Central-difference stiffness -dF/deta.
Mat6 stiffness(const TriMesh& mesh, double mass, const Vec3& r_G, double h) {
  Mat6 C;
  for (int j = 0; j < 6; ++j) {
    Vec6 e = Vec6::Zero();
    e(j) = h;
    C.col(j) = -(restoring(mesh, e, mass, r_G) - restoring(mesh, -e, mass, r_G)) / (2 * h);
  }
  return C;
}

}  // namespace

TEST(Mesh, PrimitiveVolumesAndCentroids) {
  HullShape hull;
  hull.pontoons.push_back({Vec3(1.0, 2.0, -3.0), 10.0, 4.0, 2.0, 0.3});
  MeshProperties p = meshProperties(buildHull(hull));
  EXPECT_NEAR(p.volume, 80.0, 1e-9);
  EXPECT_NEAR((p.centroid - Vec3(1.0, 2.0, -3.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(p.area, 2 * (40.0 + 20.0 + 8.0), 1e-9);
  hull = HullShape{};
  hull.columns.push_back({3.0, -1.0, 2.0, -5.0, 1.0});
  p = meshProperties(buildHull(hull));
  EXPECT_NEAR(p.volume, kPi * 4.0 * 6.0, 1e-9);  // area-preserving polygon
  EXPECT_NEAR((p.centroid - Vec3(3.0, -1.0, -2.0)).norm(), 0.0, 1e-9);
  // refinement keeps the volume and quadruples the panel count
  const TriMesh m = buildHull(hull);
  const TriMesh r = refine(m, 2);
  EXPECT_EQ(r.size(), 16 * m.size());
  EXPECT_NEAR(meshProperties(r).volume, p.volume, 1e-9);
}

TEST(Mesh, BadPrimitivesNameTheField) {
  HullShape hull;
  hull.columns.push_back({0, 0, 1.0, -5.0, 1.0});
  hull.columns.push_back({0, 0, -1.0, -5.0, 1.0});
  try {
    buildHull(hull);
    FAIL();
  } catch (const HydroInputError& e) {
    EXPECT_NE(std::string(e.what()).find("hull: columns[1].radius: must be positive"), std::string::npos) << e.what();
  }
  hull.columns.pop_back();
  hull.pontoons.push_back({Vec3::Zero(), 1.0, 1.0, 0.0, 0.0});
  EXPECT_THROW(buildHull(hull), HydroInputError);
}

TEST(Hydrostatics, BoxBargeBuoyancyAndClosedFormStiffness) {
  const double L = 40.0, B = 12.0, H = 10.0, T = 6.0;  // draft T, freeboard H - T
  HullShape hull;
  hull.pontoons.push_back({Vec3(0, 0, H / 2 - T), L, B, H, 0.0});
  const TriMesh mesh = buildHull(hull);
  const HydrostaticLoad h0 = nonlinearHydrostatics(mesh, SE3::Identity(), kRho, kG);
  const double V = L * B * T;
  EXPECT_NEAR(h0.force.z(), kRho * kG * V, 1e-6 * kRho * kG * V);
  EXPECT_NEAR(h0.force.head<2>().norm(), 0.0, 1e-6);
  EXPECT_NEAR(h0.moment.norm(), 0.0, 1e-3);
  EXPECT_NEAR(h0.wetted_area, L * B + 2 * (L + B) * T, 1e-6);
  // buoyancy only (mass 0): C33 = rho g L B, C44 = rho g (L B^3 / 12 + V z_b), z_b = -T/2
  const Mat6 C = stiffness(mesh, 0.0, Vec3::Zero(), 1e-5);
  EXPECT_NEAR(C(2, 2) / (kRho * kG * L * B), 1.0, 1e-6);
  EXPECT_NEAR(C(3, 3) / (kRho * kG * (L * B * B * B / 12 - V * T / 2)), 1.0, 1e-5);
  EXPECT_NEAR(C(4, 4) / (kRho * kG * (B * L * L * L / 12 - V * T / 2)), 1.0, 1e-5);
  // a large heel is not linear: at 30 deg the wall-sided formula GZ = sin(phi)(GM + BM tan^2(phi)/2)
  const double phi = kPi / 6;
  const Vec6 f = restoring(mesh, (Vec6() << 0, 0, 0, phi, 0, 0).finished(), 0.0, Vec3::Zero());
  const double BM = B * B / (12 * T);
  const double KB = T / 2;
  // moment about the waterline origin from buoyancy only: rho g V [sin(phi)(BM - T/2 + BM tan^2/2)]
  const double expected = -kRho * kG * V * std::sin(phi) * (BM - KB + 0.5 * BM * std::tan(phi) * std::tan(phi));
  EXPECT_NEAR(f(3) / expected, 1.0, 1e-6);
}

TEST(Hydrostatics, WaveElevationRaisesBuoyancyByWaterplaneTimesElevation) {
  HullShape hull;
  hull.columns.push_back({0, 0, 5.0, -10.0, 10.0});
  const TriMesh mesh = buildHull(hull);
  const double Awp = kPi * 25.0;
  const WaveField w = regularWave(1.0, 400.0, 0.0);  // 400 s: k r ~ 1e-4, elevation ~ uniform
  const HydrostaticLoad h = nonlinearHydrostatics(mesh, SE3::Identity(), kRho, kG, &w, 0.0);
  EXPECT_NEAR(h.force.z() / (kRho * kG * Awp * 11.0), 1.0, 1e-4);
}

TEST(Hydrostatics, VolturnusHullMatchesHstWithGravityTermsWithin2Percent) {
  const HydroDatabase db = loadWamitDatabase(test::volturnus1());
  const TriMesh wetted = readGdf(test::volturnus("IEA-15-240-RWT.gdf"));
  const TriMesh hull = closeAboveWaterline(wetted, 15.0);
  const MeshProperties pw = meshProperties(wetted), pc = meshProperties(hull);
  EXPECT_NEAR(pc.volume, pw.volume + 443.05 * 15.0, 2.0);  // closed: walls + caps above z = 0
  // equilibrium: buoyancy = rho g V
  const HydrostaticLoad h0 = nonlinearHydrostatics(hull, SE3::Identity(), kRho, kG);
  EXPECT_NEAR(h0.force.z() / (kRho * kG * 20132.0), 1.0, 1e-3);
  // a platform whose weight balances the buoyancy, centre of mass 9.74 m below the waterline
  const double m = kRho * pw.volume;
  const Vec3 r_G(0, 0, -9.74);
  const Mat6 C = stiffness(hull, m, r_G, 1e-4);
  const Mat6 C_ref = db.C_buoyancy + gravityRestoring(m, r_G, kG);
  for (int i : {2, 3, 4}) EXPECT_NEAR(C(i, i) / C_ref(i, i), 1.0, 0.02) << "C" << i + 1 << i + 1;
  // and the buoyancy-only parts separately (the .hst values), same 2 %
  const Mat6 Cb = stiffness(hull, 0.0, Vec3::Zero(), 1e-4);
  for (int i : {2, 3, 4}) EXPECT_NEAR(Cb(i, i) / db.C_buoyancy(i, i), 1.0, 0.02) << "Cbar" << i + 1 << i + 1;
}

TEST(Hydrostatics, LinearModelIsBuoyancyMinusC) {
  Mat6 C = Mat6::Identity() * 3.0;
  Vec6 eta = Vec6::Constant(0.5);
  const Vec6 f = linearHydrostatics(C, 100.0, kRho, kG, eta);
  EXPECT_DOUBLE_EQ(f(2), kRho * kG * 100.0 - 1.5);
  EXPECT_DOUBLE_EQ(f(3), -1.5);
}

TEST(Hydrostatics, PrimitiveVolturnusHullMatchesItsOwnClosedForms) {
  // four columns piercing the surface and three submerged pontoons: C33 = rho g A_wp and
  // C44 = rho g (sum (pi r^4 / 4 + A y^2) + V z_B) from the primitives' exact dimensions
  const HullShape shape = volturnusPrimitiveHull();
  const TriMesh mesh = buildHull(shape);
  double Awp = 0.0, S22 = 0.0, S11 = 0.0, V = 0.0, Vz = 0.0;
  for (const ColumnShape& c : shape.columns) {
    const double A = kPi * c.radius * c.radius;
    Awp += A;
    S22 += kPi * std::pow(c.radius, 4) / 4 + A * c.y * c.y;
    S11 += kPi * std::pow(c.radius, 4) / 4 + A * c.x * c.x;
    V += A * -c.z_bottom;
    Vz += A * -c.z_bottom * c.z_bottom / 2;
  }
  for (const PontoonShape& p : shape.pontoons) {
    V += p.length * p.width * p.height;
    Vz += p.length * p.width * p.height * p.centre.z();
  }
  const double zB = Vz / V;
  const HydrostaticLoad h0 = nonlinearHydrostatics(mesh, SE3::Identity(), kRho, kG);
  EXPECT_NEAR(h0.force.z() / (kRho * kG * V), 1.0, 1e-9);
  const Mat6 C = stiffness(mesh, 0.0, Vec3::Zero(), 1e-5);
  EXPECT_NEAR(C(2, 2) / (kRho * kG * Awp), 1.0, 1e-6);
  EXPECT_NEAR(C(3, 3) / (kRho * kG * (S22 + V * zB)), 1.0, 1e-4);
  EXPECT_NEAR(C(4, 4) / (kRho * kG * (S11 + V * zB)), 1.0, 1e-4);
  // the three-fold symmetric layout: C44 = C55
  EXPECT_NEAR(C(3, 3) / C(4, 4), 1.0, 1e-6);
}

namespace {

// The precomputed hull (HullHydrostatics) against every panel clipped (nonlinearHydrostatics) at
// one pose: force to `rel` of |F|, moment to `rel` of max(|M|, |F| x 1 m) (the moment about the
// body origin vanishes upright, so |F| x 1 m sets its scale there), wetted area to `rel`.
void expectSameLoad(const HullHydrostatics& fast, const TriMesh& mesh, const SE3& X, const std::string& what,
                    double rel = 1e-10) {
  const HydrostaticLoad ref = nonlinearHydrostatics(mesh, X, kRho, kG);
  const HydrostaticLoad h = fast.load(X, kRho, kG);
  const double F = ref.force.norm();
  ASSERT_GT(F, 0.0) << what;
  EXPECT_LE((h.force - ref.force).norm(), rel * F) << what << ": F " << ref.force.transpose();
  EXPECT_LE((h.moment - ref.moment).norm(), rel * std::max(ref.moment.norm(), F * 1.0))
      << what << ": M " << ref.moment.transpose() << " vs " << h.moment.transpose();
  EXPECT_LE(std::abs(h.wetted_area - ref.wetted_area), rel * ref.wetted_area) << what;
}

SE3 heeled(std::mt19937& rng, double heel_min, double heel_max, double heave) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double az = 2 * kPi * u(rng), yaw = 2 * kPi * u(rng);
  const double heel = heel_min + (heel_max - heel_min) * u(rng);
  const Mat3 R = axisAngle(Vec3(std::cos(az), std::sin(az), 0.0), heel) * axisAngle(Vec3::UnitZ(), yaw);
  return SE3(R, Vec3(20.0 * (u(rng) - 0.5), 20.0 * (u(rng) - 0.5), heave));
}

// Height of the body origin at which the lowest vertex of the mesh lies `depth` below the water.
double heaveForLowestDepth(const TriMesh& mesh, const Mat3& R, double depth) {
  double zmin = std::numeric_limits<double>::infinity();
  for (const Triangle& t : mesh.tri)
    for (const Vec3* v : {&t.a, &t.b, &t.c}) zmin = std::min(zmin, R.row(2).dot(*v));
  return -zmin - depth;
}

}  // namespace

TEST(HullHydrostatics, MatchesEveryPanelClippedAtRandomPoses) {
  const TriMesh hull = closeAboveWaterline(readGdf(test::volturnus("IEA-15-240-RWT.gdf")), 15.0);
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> heave(-6.0, 6.0);
  for (int leaf : {1, 4, 16}) {
    const HullHydrostatics fast(hull, leaf);
    ASSERT_EQ(fast.panels(), hull.size());
    expectSameLoad(fast, hull, SE3::Identity(), "upright at rest");
    for (int k = 0; k < 40; ++k) {  // small to moderate heel, heave +-6 m
      expectSameLoad(fast, hull, heeled(rng, 0.0, 0.5, heave(rng)), "small heel " + std::to_string(k));
    }
    for (int k = 0; k < 40; ++k) {  // large heel 30-60 deg
      expectSameLoad(fast, hull, heeled(rng, kPi / 6, kPi / 3, heave(rng)), "large heel " + std::to_string(k));
    }
    for (int k = 0; k < 10; ++k) {  // fully submerged (the hull is within 70 m of its origin)
      const SE3 X = heeled(rng, 0.0, kPi, -80.0);
      expectSameLoad(fast, hull, X, "submerged " + std::to_string(k));
      EXPECT_NEAR(fast.load(X, kRho, kG).wetted_area / meshProperties(hull).area, 1.0, 1e-12);
    }
    // almost dry: only the lowest corner wet. Both computations round the depths to about 1e-14 m
    // (coordinates of 50 m), so at 1 um the reference itself is good to ~1e-8 (force ~ depth^3)
    for (const auto& [depth, rel] : {std::pair{0.5, 1e-10}, {1e-3, 1e-10}, {1e-6, 1e-6}}) {
      for (int k = 0; k < 5; ++k) {
        SE3 X = heeled(rng, 0.0, kPi / 3, 0.0);
        X.p.z() = heaveForLowestDepth(hull, X.R, depth);
        expectSameLoad(fast, hull, X, "almost dry, depth " + std::to_string(depth), rel);
      }
    }
    const HydrostaticLoad dry = fast.load(SE3(Mat3::Identity(), Vec3(0, 0, 100.0)), kRho, kG);
    EXPECT_EQ(dry.force.norm() + dry.moment.norm() + dry.wetted_area, 0.0);
  }
}

TEST(HullHydrostatics, MatchesEveryPanelClippedOnPrimitiveHullsAndClosedForms) {
  // the primitive VolturnUS-S (its columns' waterline crosses whole panels) and the box barge
  // (at rest its waterline runs along panel edges): the same loads, and the barge's closed forms
  const TriMesh prim = buildHull(volturnusPrimitiveHull());
  const HullHydrostatics fast_prim(prim);
  std::mt19937 rng(16);
  for (int k = 0; k < 30; ++k)
    expectSameLoad(fast_prim, prim, heeled(rng, 0.0, kPi / 3, -3.0 + 0.2 * k), "primitive " + std::to_string(k));
  // the primitives are exactly closed: wholly submerged, rho g V in every orientation
  const MeshProperties pp = meshProperties(prim);
  for (int k = 0; k < 5; ++k) {
    const HydrostaticLoad h = fast_prim.load(heeled(rng, 0.0, kPi, -80.0), kRho, kG);
    EXPECT_NEAR(h.force.z() / (kRho * kG * pp.volume), 1.0, 1e-12);
    EXPECT_NEAR(h.force.head<2>().norm() / (kRho * kG * pp.volume), 0.0, 1e-12);
    EXPECT_NEAR(h.wetted_area / pp.area, 1.0, 1e-12);
  }
  const double L = 40.0, B = 12.0, H = 10.0, T = 6.0;
  HullShape box;
  box.pontoons.push_back({Vec3(0, 0, H / 2 - T), L, B, H, 0.0});
  const TriMesh barge = buildHull(box);
  const HullHydrostatics fast_barge(barge, 2);
  expectSameLoad(fast_barge, barge, SE3::Identity(), "barge at rest");
  EXPECT_NEAR(fast_barge.load(SE3::Identity(), kRho, kG).force.z() / (kRho * kG * L * B * T), 1.0, 1e-12);
  const double phi = kPi / 6;  // the wall-sided heel formula (as above), here from the precomputed path
  const SE3 X(axisAngle(Vec3::UnitX(), phi), Vec3::Zero());
  expectSameLoad(fast_barge, barge, X, "barge at 30 deg");
  const double V = L * B * T, BM = B * B / (12 * T);
  const double expected = -kRho * kG * V * std::sin(phi) * (BM - T / 2 + 0.5 * BM * std::tan(phi) * std::tan(phi));
  EXPECT_NEAR(fast_barge.load(X, kRho, kG).moment.x() / expected, 1.0, 1e-6);
}

TEST(HullHydrostatics, ClipsOnlyThePanelsNearTheWaterline) {
  // the point of the tree: at the benchmark pose most panels are summed by whole nodes
  const TriMesh hull = closeAboveWaterline(readGdf(test::volturnus("IEA-15-240-RWT.gdf")), 15.0);
  const HullHydrostatics fast(hull);
  const HullHydrostatics::Work w = fast.work(SE3(axisAngle(Vec3(1, 1, 0).normalized(), 0.05), Vec3(0.3, -0.2, 0.8)));
  EXPECT_GT(w.panels_cut, 0);
  EXPECT_LE(w.panels_tested, 4 * w.panels_cut);
  EXPECT_LT(w.panels_tested, hull.size() / 4);
}
