// Panel meshes for the panel solver: the .gdf reader into bem::PanelMesh, the mesh checks (one
// test per message), the mesh hydrostatics against closed forms and the shipped WAMIT .hst/.out,
// the interior free-surface lid, and the WAMIT writers (round trips through the readers).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "hydro/errors.hpp"
#include "hydro/hydrostatics.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/lid.hpp"
#include "hydro/panel_check.hpp"
#include "hydro/tests/test_support.hpp"

using namespace heavesim;
using heavesim::test::expectError;
using heavesim::test::writeTemp;

namespace {

constexpr double kRho = 1025.0, kG = 9.80665, kPi = std::numbers::pi;

using Quad = std::array<Vec3, 4>;

std::string gdfText(const std::vector<Quad>& q, int isx = 0, int isy = 0) {
  std::ostringstream s;
  s << "test mesh\n1.0 9.80665 ULEN GRAV\n" << isx << " " << isy << " ISX ISY\n" << q.size() << "\n";
  for (const Quad& p : q)
    for (const Vec3& v : p) s << v.x() << " " << v.y() << " " << v.z() << "\n";
  return s.str();
}

// Open-top box [x0 - L/2, x0 + L/2] x [y0, y0 + B] x [-T, 0], n x n x n panels per face,
// outward normals (vertices anticlockwise seen from outside).
std::vector<Quad> boxPanels(double L, double B, double T, double x0, double ylo, int n) {
  std::vector<Quad> q;
  const Vec3 o(x0 - L / 2, ylo, -T);
  const Vec3 ex(L / n, 0, 0), ey(0, B / n, 0), ez(0, 0, T / n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // bottom z = -T (normal -z): run x then y reversed
      const Vec3 b = o + i * ex + j * ey;
      q.push_back({b, b + ey, b + ex + ey, b + ex});
      // y = ylo side (normal -y)
      const Vec3 s0 = o + i * ex + j * ez;
      q.push_back({s0, s0 + ex, s0 + ex + ez, s0 + ez});
      // y = ylo + B side (normal +y)
      const Vec3 s1 = o + B * Vec3::UnitY() + i * ex + j * ez;
      q.push_back({s1, s1 + ez, s1 + ex + ez, s1 + ex});
      // x = x0 - L/2 side (normal -x)
      const Vec3 s2 = o + i * ey + j * ez;
      q.push_back({s2, s2 + ez, s2 + ey + ez, s2 + ey});
      // x = x0 + L/2 side (normal +x)
      const Vec3 s3 = o + L * Vec3::UnitX() + i * ey + j * ez;
      q.push_back({s3, s3 + ey, s3 + ey + ez, s3 + ez});
    }
  return q;
}

// Drops the panels lying in the plane x_axis = 0 (the cut of a symmetric half).
std::vector<Quad> dropPlane(const std::vector<Quad>& q, int axis) {
  std::vector<Quad> out;
  for (const Quad& p : q) {
    bool in = true;
    for (const Vec3& v : p) in = in && std::abs(v(axis)) < 1e-12;
    if (!in) out.push_back(p);
  }
  return out;
}

GdfMesh readText(const std::string& name, const std::string& text) { return readGdfPanels(writeTemp(name, text)); }

void check(const GdfMesh& g, const std::string& src) { checkPanelMesh(g.mesh, src, g.file_panel, g.file_line); }

}  // namespace

TEST(PanelMesh, ShippedGdfReadsAndPassesTheChecks) {
  const std::string path = test::volturnus("IEA-15-240-RWT.gdf");
  const GdfMesh g = readGdfPanels(path);
  EXPECT_EQ(g.mesh.size(), 2766);
  EXPECT_EQ(g.mesh.size() - g.mesh.bodyCount(), 228);  // WAMIT .out: 456 free-surface panels, full body
  EXPECT_FALSE(g.mesh.isx);
  EXPECT_TRUE(g.mesh.isy);
  EXPECT_DOUBLE_EQ(g.grav, 9.80665);
  for (const bem::Panel& p : g.mesh.panels)
    if (p.lid) {
      EXPECT_GT(p.normal.z(), 0.999);
    }
  const MeshCheckReport r = checkPanelMesh(g.mesh, path, g.file_panel, g.file_line);
  EXPECT_EQ(r.body_panels, 2538);
  EXPECT_GT(r.waterline_edges, 0);
  EXPECT_GT(r.symmetry_edges, 0);
  EXPECT_LT(r.max_nonplanarity, 1e-12);  // planar to rounding
  // non-conforming pontoon-column junctions: free edges, but the surface closes to 0.005 m^2
  EXPECT_GT(r.nonconforming_edges, 0);
  EXPECT_LT(r.closure_error, 0.01);
}

TEST(PanelMesh, TrianglesAsDegenerateQuads) {
  auto q = boxPanels(4, 2, 1, 0, -1, 1);
  // split the bottom into two triangles written with a repeated last vertex
  const Quad b = q[0];
  q[0] = {b[0], b[1], b[2], b[2]};
  q.push_back({b[0], b[2], b[3], b[3]});
  const std::string p = writeTemp("tri.gdf", gdfText(q));
  const GdfMesh g = readGdfPanels(p);
  EXPECT_EQ(g.mesh.panels[0].nvert, 3);
  EXPECT_EQ(g.mesh.panels.back().nvert, 3);
  EXPECT_NO_THROW(check(g, p));
  EXPECT_NEAR(meshHydrostatics(toTriMesh(g.mesh), kRho, kG).volume, 8.0, 1e-12);
}

TEST(PanelMesh, DegeneratePanelIsRefused) {
  auto q = boxPanels(4, 2, 1, 0, -1, 1);
  q.push_back({Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(2, 0, -1), Vec3(3, 0, -1)});  // collinear: zero area
  const std::string p = writeTemp("degenerate.gdf", gdfText(q));
  expectError([&] { check(readGdfPanels(p), p); }, {p + ":25: panel 6: degenerate panel: area 0"});
}

TEST(PanelMesh, NonPlanarPanelIsRefused) {
  auto q = boxPanels(4, 2, 1, 0, -1, 1);
  q[1][2].y() -= 2.0;  // side y = -1: one vertex 2 m out of the plane
  const std::string p = writeTemp("warped.gdf", gdfText(q));
  expectError([&] { check(readGdfPanels(p), p); }, {p + ":9: panel 2: non-planar panel"});
}

TEST(PanelMesh, PanelAboveTheWaterlineIsRefused) {
  auto q = boxPanels(4, 2, 1, 0, -1, 1);
  q[2][1].z() = 0.5;  // side y = +1 reaches above z = 0 (planar: both top vertices)
  q[2][2].z() = 0.5;
  const std::string p = writeTemp("above.gdf", gdfText(q));
  expectError([&] { check(readGdfPanels(p), p); }, {p + ":13: panel 3: panel above the waterline: vertex 2 at z = 0.5"});
}

TEST(PanelMesh, OpenMeshIsRefused) {
  auto q = boxPanels(4, 2, 1, 0, -1, 1);
  q.erase(q.begin() + 3);  // no x = -2 side
  const std::string p = writeTemp("open.gdf", gdfText(q));
  expectError([&] { check(readGdfPanels(p), p); }, {p, "open mesh: free edge", "neither on the waterline"});
}

TEST(PanelMesh, InconsistentOrientationIsRefused) {
  auto q = boxPanels(4, 2, 1, 0, -1, 1);
  std::swap(q[4][1], q[4][3]);  // x = +2 side reversed
  const std::string p = writeTemp("flipped.gdf", gdfText(q));
  expectError([&] { check(readGdfPanels(p), p); }, {p + ":21: panel 5: inconsistent orientation: panel"});
}

TEST(PanelMesh, InvertedNormalsAreRefused) {
  auto q = boxPanels(4, 2, 1, 0, -1, 1);
  for (Quad& p : q) std::swap(p[1], p[3]);
  const std::string p = writeTemp("inverted.gdf", gdfText(q));
  expectError([&] { check(readGdfPanels(p), p); }, {p + ":5: panel 1: inverted normals", "-8.000000 m^3"});
}

TEST(PanelMesh, PanelAcrossTheSymmetryPlaneIsRefused) {
  const auto q = boxPanels(4, 2, 1, 0, -1, 1);  // the full box, but ISY = 1
  const std::string p = writeTemp("sym.gdf", gdfText(q, 0, 1));
  expectError([&] { check(readGdfPanels(p), p); }, {p + ":5: panel 1: panel crosses the symmetry plane y = 0"});
}

TEST(PanelMesh, TruncatedFileNamesThePanel) {
  std::string t = gdfText(boxPanels(4, 2, 1, 0, -1, 1));
  t = t.substr(0, t.rfind("\n", t.size() - 2));
  const std::string p = writeTemp("short.gdf", t);
  expectError([&] { readGdfPanels(p); }, {p, "file ends in panel 5 of NPAN = 5"});
}

// Box L x B x T, centre of the waterplane at (x0, 0): closed forms, one half (ISY) and full.
TEST(PanelHydrostatics, BoxClosedFormsWithSymmetryAndOffset) {
  const double L = 6, B = 2, T = 1.5, x0 = 1.25;
  const GdfMesh full = readText("boxfull.gdf", gdfText(boxPanels(L, B, T, x0, -B / 2, 3)));
  const GdfMesh half = readText("boxhalf.gdf", gdfText(dropPlane(boxPanels(L, B / 2, T, x0, 0.0, 3), 1), 0, 1));
  EXPECT_NO_THROW(check(full, "boxfull"));
  EXPECT_NO_THROW(check(half, "boxhalf"));
  const double m = 7000.0;
  const Vec3 r_G(0.3, 0.0, -0.2);
  for (const GdfMesh* g : {&full, &half}) {
    const MeshHydrostatics h = meshHydrostatics(toTriMesh(g->mesh), kRho, kG, m, r_G);
    const double V = L * B * T, rg = kRho * kG;
    const double tol = 1e-12 * rg * V * L * L;  // rounding only: the forms are exact for flat panels
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(h.integrals.vol(k), V, 1e-12 * V);
    EXPECT_NEAR((h.centre_of_buoyancy - Vec3(x0, 0, -T / 2)).norm(), 0.0, 1e-12 * L);
    EXPECT_NEAR(h.integrals.wp_area, L * B, 1e-12 * L * B);
    EXPECT_NEAR(h.C(2, 2), rg * L * B, tol);
    EXPECT_NEAR(h.C(2, 4), -rg * L * B * x0, tol);
    EXPECT_NEAR(h.C(2, 3), 0.0, tol);
    EXPECT_NEAR(h.C(3, 3), rg * (L * B * B * B / 12 - V * T / 2) - m * kG * r_G.z(), tol);
    EXPECT_NEAR(h.C(4, 4), rg * (B * (L * L * L / 12 + L * x0 * x0) - V * T / 2) - m * kG * r_G.z(), tol);
    EXPECT_NEAR(h.C(3, 5), -rg * V * x0 + m * kG * r_G.x(), tol);
    EXPECT_NEAR(h.C(4, 5), 0.0, tol);
    EXPECT_NEAR(h.C(3, 4), 0.0, tol);
    EXPECT_EQ(h.C(5, 3), 0.0);
  }
}

// The shipped mesh against WAMIT's .out (VOLX VOLY VOLZ 20148.4 20148.4 20132.0, z_B -13.627908,
// x_B 0.000451) and its .hst (Cbar33 443.0486, Cbar35 -0.4012, Cbar44 218240.5, Cbar55 218216.6,
// Cbar46 -9.083).
TEST(PanelHydrostatics, ShippedMeshMatchesWamit) {
  const GdfMesh g = readGdfPanels(test::volturnus("IEA-15-240-RWT.gdf"));
  const MeshHydrostatics h = meshHydrostatics(toTriMesh(g.mesh), kRho, kG);
  const Mat6 hst = readWamitHst(test::volturnus("IEA-15-240-RWT-UMaineSemi.hst"));
  EXPECT_NEAR(h.integrals.vol.x() / 20148.4, 1.0, 1e-4);
  EXPECT_NEAR(h.integrals.vol.y() / 20148.4, 1.0, 1e-4);
  EXPECT_NEAR(h.integrals.vol.z() / 20132.0, 1.0, 1e-4);
  // z_B = int z dV / VOLZ = -13.639; WAMIT's -13.627908 is int z dV / VOLX (reproduced to 1e-6)
  EXPECT_NEAR(h.centre_of_buoyancy.z(), -13.627908, 0.015);
  EXPECT_NEAR(h.integrals.moment.z() / h.integrals.vol.x(), -13.627908, 1e-5);
  EXPECT_NEAR(h.centre_of_buoyancy.y(), 0.0, 1e-12);
  const double rg = kRho * kG;
  EXPECT_NEAR(h.C(2, 2) / (rg * 443.05), 1.0, 1e-4);
  for (auto [i, j, tol] : {std::tuple{2, 2, 1e-4}, {3, 3, 1e-3}, {4, 4, 1e-3}})
    EXPECT_NEAR(h.C(i, j) / hst(i, j), 1.0, tol) << "C" << i + 1 << j + 1;
  // small couplings: within 2 % of their own (tiny) size is too strict for 3-decimal vertices;
  // compare to the diagonal scale instead
  EXPECT_NEAR((h.C(2, 4) - hst(2, 4)) / hst(2, 2), 0.0, 1e-4);
  EXPECT_NEAR((h.C(3, 5) - hst(3, 5)) / hst(3, 3), 0.0, 2e-5);  // x_B 0.36 mm here, WAMIT 0.45 mm
  EXPECT_NEAR(h.C(3, 4), 0.0, 1e-9 * hst(3, 3));  // symmetric about y = 0: exact zeros
  EXPECT_NEAR(h.C(2, 3), 0.0, 1e-9 * hst(2, 2));
}

TEST(Lid, ShippedMeshLidCoversTheWaterplane) {
  const GdfMesh g = readGdfPanels(test::volturnus("IEA-15-240-RWT.gdf"));
  const auto loops = waterlineLoops(g.mesh);
  EXPECT_EQ(loops.size(), 4u);  // three outer columns and the central one
  const bem::PanelMesh m = withLid(g.mesh);
  double lid_area = 0.0, shipped_lid = 0.0;
  for (const bem::Panel& p : m.panels)
    if (p.lid) {
      lid_area += 2.0 * p.area;  // ISY: the stored half
      EXPECT_GT(p.normal.z(), 0.999);
      EXPECT_GT(p.centroid.y(), 0.0);
    }
  for (const bem::Panel& p : g.mesh.panels)
    if (p.lid) shipped_lid += 2.0 * p.area;
  const double wp = meshHydrostatics(toTriMesh(g.mesh), kRho, kG).integrals.wp_area;
  // the waterline polygons' area exactly; the divergence-theorem waterplane differs by the
  // mesh's own non-closure (mm gaps of its 3-decimal vertices): 1.2e-5
  double polygon = 0.0;
  for (const auto& loop : loops)
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const Vec3& a = loop[k];
      const Vec3& b = loop[(k + 1) % loop.size()];
      polygon += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
  EXPECT_NEAR(lid_area / polygon, 1.0, 1e-12);
  EXPECT_NEAR(lid_area / wp, 1.0, 2e-5);
  EXPECT_NEAR(shipped_lid / wp, 1.0, 1e-3);  // WAMIT's own lid, for comparison
  // the body with its lid still passes the checks; the lid alone closes the body
  EXPECT_NO_THROW(checkPanelMesh(m, "with lid"));
  // panel size follows the waterline panels: comparable counts to WAMIT's 228
  const int nlid = m.size() - m.bodyCount();
  EXPECT_GT(nlid, 100);
  EXPECT_LT(nlid, 1000);
}

TEST(Lid, BoxLidWithTwoSymmetryPlanes) {
  const double L = 6, B = 2, T = 1.5;
  // one quarter: x in [0, L/2], y in [0, B/2]; build as a box at x0 = L/4 width L/2 and drop x = 0 side
  const auto kept = dropPlane(dropPlane(boxPanels(L / 2, B / 2, T, L / 4, 0.0, 2), 0), 1);
  const GdfMesh g = readText("quarter.gdf", gdfText(kept, 1, 1));
  EXPECT_NO_THROW(check(g, "quarter"));
  EXPECT_NEAR(meshHydrostatics(toTriMesh(g.mesh), kRho, kG).volume, L * B * T, 1e-12);
  const std::vector<bem::Panel> lid = buildLid(g.mesh, 0.25);
  double a = 0.0;
  for (const bem::Panel& p : lid) {
    a += 4.0 * p.area;
    EXPECT_GE(p.centroid.x(), 0.0);
    EXPECT_GE(p.centroid.y(), 0.0);
  }
  EXPECT_NEAR(a, L * B, 1e-12);
}

TEST(WamitWriters, ShippedDatabaseRoundTrip) {
  const WamitRadiation r = readWamit1(test::volturnus1());
  const WamitExcitation x = readWamit3(test::volturnus("IEA-15-240-RWT-UMaineSemi.3"));
  const Mat6 C = readWamitHst(test::volturnus("IEA-15-240-RWT-UMaineSemi.hst"));
  const std::string p1 = writeTemp("rt.1", ""), p3 = writeTemp("rt.3", ""), ph = writeTemp("rt.hst", "");
  writeWamit1(p1, r);
  writeWamit3(p3, x);
  writeWamitHst(ph, C);
  const WamitRadiation r2 = readWamit1(p1);
  const WamitExcitation x2 = readWamit3(p3);
  const Mat6 C2 = readWamitHst(ph);
  ASSERT_EQ(r2.omega.size(), r.omega.size());
  ASSERT_TRUE(r2.has_A0 && r2.has_A_inf);
  auto rel = [](const Mat6& a, const Mat6& b) { return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff(); };
  EXPECT_LT(rel(r2.A0, r.A0), 1e-6);
  EXPECT_LT(rel(r2.A_inf, r.A_inf), 1e-6);
  for (std::size_t k = 0; k < r.omega.size(); ++k) {
    EXPECT_NEAR(r2.omega[k] / r.omega[k], 1.0, 1e-6);
    // 7 significant digits per entry
    EXPECT_LT((r2.A[k] - r.A[k]).cwiseAbs().maxCoeff(), 1e-6 * r.A[k].cwiseAbs().maxCoeff());
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(r2.B[k](i, j), r.B[k](i, j), 1e-6 * std::abs(r.B[k](i, j)) + 1e-300);
  }
  ASSERT_EQ(x2.X.size(), x.X.size());
  ASSERT_EQ(x2.heading.size(), 37u);
  for (std::size_t k = 0; k < x.X.size(); ++k)
    for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(x2.X[k](i) - x.X[k](i)), 1e-6 * std::abs(x.X[k](i)));
  EXPECT_LT(rel(C2, C), 1e-7);
  // the written .1 is the shipped file line for line (same format, LF instead of CRLF)
  std::ifstream a(test::volturnus1()), b(p1);
  std::string la, lb;
  int lines = 0, differ = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    if (!la.empty() && la.back() == '\r') la.pop_back();
    differ += la != lb;
    ++lines;
  }
  EXPECT_EQ(lines, 1836);
  EXPECT_EQ(differ, 0);
}

TEST(WamitWriters, NondimensionalisationWithUnits) {
  WamitRadiation r;
  r.omega = {0.5};
  Mat6 A = Mat6::Zero(), B = Mat6::Zero();
  A(2, 2) = 3.0e6;
  A(3, 3) = 7.0e9;
  B(2, 2) = 2.0e5;
  B(0, 4) = 4.0e6;
  r.A = {A};
  r.B = {B};
  r.A_inf = A;
  r.has_A_inf = true;
  const WamitUnits u{1000.0, 9.81, 2.0};
  const std::string p = writeTemp("units.1", "");
  writeWamit1(p, r, u);
  std::ifstream in(p);
  std::string line;
  double per = -2, a = 0;
  int i = 0, j = 0;
  std::getline(in, line);
  std::sscanf(line.c_str(), "%lf", &per);
  EXPECT_EQ(per, 0.0);  // infinite frequency first (no A0 here)
  while (!(i == 3 && j == 3) && std::getline(in, line)) std::sscanf(line.c_str(), "%lf %d %d %lf", &per, &i, &j, &a);
  EXPECT_EQ(per, 0.0);
  EXPECT_NEAR(a, 3.0e6 / (1000.0 * 8.0), 1e-3);  // A / (rho L^3)
  const WamitRadiation back = readWamit1(p, u);
  EXPECT_NEAR(back.B[0](0, 4) / 4.0e6, 1.0, 1e-6);  // rho omega L^4
  EXPECT_NEAR(back.A[0](3, 3) / 7.0e9, 1.0, 1e-6);  // rho L^5
  EXPECT_FALSE(back.has_A0);
  // nothing half-written: an unwritable target leaves no file
  EXPECT_THROW(writeWamit1("/nonexistent-dir/x.1", r, u), HydroInputError);
}

TEST(WamitWriters, GdfRoundTrip) {
  const GdfMesh g = readGdfPanels(test::volturnus("IEA-15-240-RWT.gdf"));
  const bem::PanelMesh m = withLid(g.mesh);
  const std::string p = writeTemp("rt.gdf", "");
  writeGdf(p, m, "round trip");
  const GdfMesh g2 = readGdfPanels(p);
  ASSERT_EQ(g2.mesh.size(), m.size());
  EXPECT_EQ(g2.mesh.bodyCount(), m.bodyCount());
  EXPECT_TRUE(g2.mesh.isy);
  double d = 0.0;
  for (int k = 0; k < m.size(); ++k)
    for (int v = 0; v < 4; ++v) d = std::max(d, (g2.mesh.panels[k].v[v] - m.panels[k].v[v]).norm());
  EXPECT_LT(d, 1e-7);
  EXPECT_NO_THROW(checkPanelMesh(g2.mesh, p));
}

// A barge with a moonpool: the mesh is fine (checks pass, the annular waterplane closes it), but
// the ring lid cannot cover a waterplane with a hole and says so.
TEST(Lid, MoonpoolIsRefused) {
  auto outer = boxPanels(4, 4, 1, 0, -2, 1);
  auto inner = boxPanels(2, 2, 1, 0, -1, 1);
  std::vector<Quad> q(outer.begin() + 1, outer.end());  // outer walls
  for (std::size_t k = 1; k < inner.size(); ++k) q.push_back({inner[k][0], inner[k][3], inner[k][2], inner[k][1]});
  auto bottom = [&](double x0, double x1, double y0, double y1) {
    q.push_back({Vec3(x0, y0, -1), Vec3(x0, y1, -1), Vec3(x1, y1, -1), Vec3(x1, y0, -1)});
  };
  bottom(-2, 2, -2, -1);
  bottom(-2, 2, 1, 2);
  bottom(-2, -1, -1, 1);
  bottom(1, 2, -1, 1);
  const GdfMesh g = readText("moonpool.gdf", gdfText(q));
  const MeshCheckReport r = checkPanelMesh(g.mesh, "moonpool");
  EXPECT_EQ(r.nonconforming_edges, 0);  // the bottom's T-junctions at the moonpool corners are covered
  EXPECT_GT(r.waterline_edges, 4);
  EXPECT_NEAR(meshHydrostatics(toTriMesh(g.mesh), kRho, kG).volume, 12.0, 1e-12);
  expectError([&] { buildLid(g.mesh); }, {"mesh: lid: a waterline loop runs clockwise", "moonpool"});
}
