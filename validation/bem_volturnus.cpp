// The panel solver on the shipped VolturnUS-S mesh against the shipped WAMIT database (issue 13):
//   bem_volturnus [OMEGA_START OMEGA_STOP OMEGA_STEP] [JOBS] [--no-lid] [--depth H|inf]
// (depth default 200 m, the WAMIT run's), or bem_volturnus --from OURS.1 [OMEGA_START OMEGA_STOP]: the same
// comparison of a database written by `heavesim hydro bem` (its .3 beside it), nothing solved.
// prints per frequency the time (assembly, solve) and at the end, for the diagonal surge, heave,
// pitch added mass and damping and the heading-0 excitation, the worst difference over the
// frequencies as % of the WAMIT curve's maximum. Table in validation/README.md.
// --refine N splits every panel of the shipped mesh into N x N (the same panelled geometry, 1/N of the
// panel size: mesh-convergence study, hydro/bem/README.md); --limits solves only the zero- and
// infinite-frequency added mass and compares them with WAMIT's PER = -1 and 0 rows; --mesh PATH solves
// another .gdf instead (e.g. a `heavesim hydro hull` family at several panel sizes; with --limits only).
// --formulation source|potential: the solver's formulation (BemOptions::formulation; both with the lid
// unless --no-lid).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hydro/bem/shapes.hpp"
#include "hydro/bem/solver.hpp"
#include "hydro/io/wamit.hpp"

using namespace heavesim;
using namespace heavesim::bem;


int main(int argc, char** argv) {
  const std::string dir = std::string(HEAVESIM_SOURCE_ROOT) + "/hydro/data/volturnus_s/";
  double w0 = 0.2, w1 = 2.0, dw = 0.1;
  int jobs = 1;
  bool lid = true;
  double depth = 200.0;
  int pos = 0;
  std::string from;
  int refine = 1;
  bool only_limits = false;
  BemOptions::Formulation formulation = BemOptions::Formulation::Source;
  std::string mesh_path = dir + "IEA-15-240-RWT.gdf";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-lid") { lid = false; continue; }
    if (a == "--limits") { only_limits = true; continue; }
    if (a == "--mesh" && i + 1 < argc) {
      mesh_path = argv[++i];
      continue;
    }
    if (a == "--formulation" && i + 1 < argc) {
      const auto f = parseFormulation(argv[++i]);
      if (!f) {
        std::fprintf(stderr, "--formulation: expected source or potential, got '%s'\n", argv[i]);
        return 2;
      }
      formulation = *f;
      continue;
    }
    if (a == "--refine" && i + 1 < argc) {
      refine = std::max(1, std::atoi(argv[++i]));
      continue;
    }
    if (a == "--from" && i + 1 < argc) {
      from = argv[++i];
      continue;
    }
    if (a == "--depth" && i + 1 < argc) {
      const std::string d = argv[++i];
      depth = d == "inf" ? INFINITY : std::atof(d.c_str());
      continue;
    }
    const double v = std::atof(argv[i]);
    if (pos == 0) w0 = v; else if (pos == 1) w1 = v; else if (pos == 2) dw = v; else jobs = static_cast<int>(v);
    ++pos;
  }
  PanelMesh mesh = readGdfPanels(mesh_path).mesh;
  const bool shipped = mesh_path == dir + "IEA-15-240-RWT.gdf";
  if (!shipped && !only_limits) {
    std::fprintf(stderr, "--mesh: only with --limits (the WAMIT comparison is the shipped hull's)\n");
    return 2;
  }
  if (refine > 1) mesh = refinedMesh(mesh, refine);
  std::printf("mesh: %d panels (%d body, %d lid), ISX %d ISY %d, water depth %g m, %s formulation%s\n", mesh.size(),
              mesh.bodyCount(), mesh.size() - mesh.bodyCount(), mesh.isx, mesh.isy, depth,
              formulationName(formulation), lid ? "" : ", no lid");
  BemOptions o;
  o.formulation = formulation;
  o.use_lid = lid;
  o.depth = depth;
  o.jobs = jobs;
  if (only_limits) {
    const WamitRadiation w = readWamit1(dir + "IEA-15-240-RWT-UMaineSemi.1");
    const auto t0 = std::chrono::steady_clock::now();
    const Mat6 a0 = limitAddedMass(mesh, false, o), ainf = limitAddedMass(mesh, true, o);
    std::printf("limits in %.1f s wall\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    const int ij[5][2] = {{0, 0}, {2, 2}, {4, 4}, {0, 4}, {5, 5}};
    std::printf("| term | A(0) ours | WAMIT | diff | A(inf) ours | WAMIT | diff |\n|---|---|---|---|---|---|---|\n");
    for (const auto& p : ij)
      if (!shipped)
        std::printf("| A%d%d | %.6g | - | - | %.6g | - | - |\n", p[0] + 1, p[1] + 1, a0(p[0], p[1]), ainf(p[0], p[1]));
      else
      std::printf("| A%d%d | %.6g | %.6g | %+.3f %% | %.6g | %.6g | %+.3f %% |\n", p[0] + 1, p[1] + 1, a0(p[0], p[1]),
                  w.A0(p[0], p[1]), 100 * (a0(p[0], p[1]) / w.A0(p[0], p[1]) - 1), ainf(p[0], p[1]), w.A_inf(p[0], p[1]),
                  100 * (ainf(p[0], p[1]) / w.A_inf(p[0], p[1]) - 1));
    return 0;
  }
  std::vector<double> om;
  for (double w = w0; w <= w1 + 1e-9; w += dw) om.push_back(w);
  std::vector<BemFrequencyResult> res;
  if (!from.empty()) {  // a database written by heavesim hydro bem: its frequencies in [w0, w1], heading 0
    const WamitRadiation r1 = readWamit1(from);
    const WamitExcitation r3 = readWamit3(from.substr(0, from.size() - 2) + ".3");
    int b0 = 0;
    for (size_t b = 0; b < r3.heading.size(); ++b)
      if (std::abs(r3.heading[b]) < std::abs(r3.heading[b0])) b0 = static_cast<int>(b);
    for (size_t k = 0; k < r1.omega.size(); ++k)
      if (r1.omega[k] >= w0 - 1e-4 && r1.omega[k] <= w1 + 1e-4) {  // omega from a 7-digit period
        BemFrequencyResult r;
        r.omega = r1.omega[k];
        r.A = r1.A[k];
        r.B = r1.B[k];
        r.X = {r3.X[k * r3.heading.size() + b0]};
        r.X_haskind = r.X;  // not in the files
        res.push_back(r);
      }
    std::printf("%zu frequencies of %s (Haskind column not available)\n", res.size(), from.c_str());
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (from.empty()) res = solveFrequencies(mesh, om, {0.0}, o, [](int, const BemFrequencyResult& r) {
    std::printf("omega %.3f rad/s: assembly %.2f s, solve %.2f s wall; CPU %.2f s + %.2f s\n", r.omega, r.seconds_assembly,
                r.seconds_solve, r.cpu_seconds_assembly, r.cpu_seconds_solve);
    std::fflush(stdout);
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("wall %.1f s for %zu frequencies, %d jobs\n", wall, om.size(), jobs);

  const WamitRadiation w1f = readWamit1(dir + "IEA-15-240-RWT-UMaineSemi.1");
  const WamitExcitation w3f = readWamit3(dir + "IEA-15-240-RWT-UMaineSemi.3");
  auto idx = [](const std::vector<double>& g, double w) {
    int best = 0;
    for (size_t k = 0; k < g.size(); ++k)
      if (std::abs(g[k] - w) < std::abs(g[best] - w)) best = static_cast<int>(k);
    return best;
  };
  int h0 = idx(w3f.heading, 0.0);
  const int nh = static_cast<int>(w3f.heading.size());
  std::printf("\n omega |   A11 ours/WAMIT    |   A33 ours/WAMIT    |   A55 ours/WAMIT    |   B11 ours/WAMIT    |"
              "   B33 ours/WAMIT    |   B55 ours/WAMIT    | |X1| ours/WAMIT | |X3| ours/WAMIT | |X5| ours/WAMIT | Haskind/diffr-1 (X1 X3 X5)\n");
  const int dofs[3] = {0, 2, 4};
  double worstA[3] = {0}, worstB[3] = {0}, worstX[3] = {0}, maxA[3] = {0}, maxB[3] = {0}, maxX[3] = {0};
  double atA[3] = {0}, atB[3] = {0}, atX[3] = {0};  // rad/s of the worst
  for (int d = 0; d < 3; ++d)
    for (size_t k = 0; k < w1f.omega.size(); ++k)
      if (w1f.omega[k] >= w0 - 1e-9 && w1f.omega[k] <= w1 + 1e-9) {
        maxA[d] = std::max(maxA[d], std::abs(w1f.A[k](dofs[d], dofs[d])));
        maxB[d] = std::max(maxB[d], std::abs(w1f.B[k](dofs[d], dofs[d])));
        maxX[d] = std::max(maxX[d], std::abs(w3f.X[k * nh + h0](dofs[d])));
      }
  for (const auto& r : res) {
    const int k = idx(w1f.omega, r.omega);
    std::printf("%6.3f", r.omega);
    for (int d = 0; d < 3; ++d) std::printf(" | %9.4g %9.4g", r.A(dofs[d], dofs[d]), w1f.A[k](dofs[d], dofs[d]));
    for (int d = 0; d < 3; ++d) std::printf(" | %9.4g %9.4g", r.B(dofs[d], dofs[d]), w1f.B[k](dofs[d], dofs[d]));
    for (int d = 0; d < 3; ++d)
      std::printf(" | %7.3g %7.3g", std::abs(r.X[0](dofs[d])), std::abs(w3f.X[k * nh + h0](dofs[d])));
    std::printf(" |");
    for (int d = 0; d < 3; ++d) std::printf(" %+.4f", std::abs(r.X_haskind[0](dofs[d])) / std::abs(r.X[0](dofs[d])) - 1);
    std::printf("\n");
    for (int d = 0; d < 3; ++d) {
      const double ea = std::abs(r.A(dofs[d], dofs[d]) - w1f.A[k](dofs[d], dofs[d])) / maxA[d];
      const double eb = std::abs(r.B(dofs[d], dofs[d]) - w1f.B[k](dofs[d], dofs[d])) / maxB[d];
      const double ex = std::abs(r.X[0](dofs[d]) - w3f.X[k * nh + h0](dofs[d])) / maxX[d];
      if (ea > worstA[d]) worstA[d] = ea, atA[d] = r.omega;
      if (eb > worstB[d]) worstB[d] = eb, atB[d] = r.omega;
      if (ex > worstX[d]) worstX[d] = ex, atX[d] = r.omega;
    }
  }
  const char* names[3] = {"surge", "heave", "pitch"};
  std::printf("\nworst difference, %% of the WAMIT curve's maximum over %.2f-%.2f rad/s (complex difference for X):\n", w0, w1);
  for (int d = 0; d < 3; ++d)
    std::printf("  %s: A %.2f %% (%.2f rad/s), B %.2f %% (%.2f), X(beta=0) %.2f %% (%.2f)\n", names[d], 100 * worstA[d], atA[d],
                100 * worstB[d], atB[d], 100 * worstX[d], atX[d]);
  return 0;
}
