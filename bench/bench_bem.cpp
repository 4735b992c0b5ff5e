// Panel solver timings (issue 13), a plain program printing markdown tables (bench/README.md):
//   bench_bem [volturnus] [scaling] [--depth H]   (H in m; default infinite)
// volturnus: one frequency (1 rad/s, radiation + 1 heading) on the shipped mesh (ISY = 1, two systems
// of 2766), dense LU against GMRES, alternated, medians of 3; scaling: whole hemispheres (no symmetry)
// of about 500 .. 4000 panels, assembly and solve apart (with --depth: infinite depth and H alternated,
// and the cost of both limits).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "hydro/bem/shapes.hpp"
#include "hydro/bem/solver.hpp"
#include "hydro/io/wamit.hpp"

using namespace heavesim;
using namespace heavesim::bem;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
struct Timing {
  double assembly, solve, wall, cpu, cpu_assembly, cpu_solve;
};
double g_depth = INFINITY;
Timing run(const PanelMesh& m, double w, BemOptions::LinearSolver s) {
  BemOptions o;
  o.formulation = BemOptions::Formulation::Source;  // the timings of bench/README.md
  o.linear_solver = s;
  o.depth = g_depth;
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  const BemFrequencyResult r = solveFrequency(m, w, {0.0}, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {r.seconds_assembly, r.seconds_solve, wall, double(std::clock() - c0) / CLOCKS_PER_SEC, r.cpu_seconds_assembly,
          r.cpu_seconds_solve};
}
}  // namespace

int main(int argc, char** argv) {
  bool vol = false, scal = false;
  for (int i = 1; i < argc; ++i) {
    vol = vol || std::string(argv[i]) == "volturnus";
    scal = scal || std::string(argv[i]) == "scaling";
    if (std::string(argv[i]) == "--depth" && i + 1 < argc) g_depth = std::atof(argv[++i]);
  }
  if (!vol && !scal) vol = scal = true;
  std::printf("water depth %g m\n", g_depth);
  if (vol) {
    const GdfMesh g = readGdfPanels(std::string(HEAVESIM_SOURCE_ROOT) + "/hydro/data/volturnus_s/IEA-15-240-RWT.gdf");
    std::vector<double> a[2], s[2], c[2], ca[2], cs[2];
    (void)run(g.mesh, 1.0, BemOptions::LinearSolver::GMRES);  // warm-up: the Green function table
    for (int rep = 0; rep < 3; ++rep)
      for (int k = 0; k < 2; ++k) {
        const Timing t = run(g.mesh, 1.0, k == 0 ? BemOptions::LinearSolver::LU : BemOptions::LinearSolver::GMRES);
        a[k].push_back(t.assembly);
        s[k].push_back(t.solve);
        c[k].push_back(t.cpu);
        ca[k].push_back(t.cpu_assembly);
        cs[k].push_back(t.cpu_solve);
      }
    std::printf("| VolturnUS-S, 1 rad/s, 1 heading, 1 thread | assembly s | solve s | process CPU s | assembly CPU s | solve CPU s |\n"
                "|---|---|---|---|---|---|\n");
    for (int k = 0; k < 2; ++k)
      std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.2f |\n", k == 0 ? "dense LU" : "GMRES", median(a[k]), median(s[k]),
                  median(c[k]), median(ca[k]), median(cs[k]));
  }
  if (scal) {
    // with --depth H: infinite depth and H alternated on each mesh (the same process and minute), and
    // the zero- plus infinite-frequency limits (with the bed's images when finite)
    const double depth = g_depth;
    std::vector<double> depths{INFINITY};
    if (std::isfinite(depth)) depths.push_back(depth);
    std::printf("\n| hemisphere panels (no symmetry) | depth | assembly CPU s | LU solve CPU s | GMRES solve CPU s | both limits CPU s |\n"
                "|---|---|---|---|---|---|\n");
    for (int n : {16, 23, 32, 45}) {  // 2 n^2 panels: 512, 1058, 2048, 4050
      const PanelMesh m = hemisphereMesh(1.0, n, 2 * n, false, false);
      const double w = std::sqrt(1.0 * 9.80665);
      for (double h : depths) {
        g_depth = h;
        const Timing lu = run(m, w, BemOptions::LinearSolver::LU), it = run(m, w, BemOptions::LinearSolver::GMRES);
        BemOptions o;
        o.formulation = BemOptions::Formulation::Source;
        o.depth = h;
        const std::clock_t c0 = std::clock();
        (void)limitAddedMass(m, false, o);
        (void)limitAddedMass(m, true, o);
        const double lim = double(std::clock() - c0) / CLOCKS_PER_SEC;
        std::printf("| %d | %s | %.2f | %.2f | %.2f | %.2f |\n", m.size(), std::isfinite(h) ? (std::to_string(h).substr(0, 4) + " m").c_str() : "inf",
                    0.5 * (lu.cpu_assembly + it.cpu_assembly), lu.cpu_solve, it.cpu_solve, lim);
        std::fflush(stdout);
      }
    }
    g_depth = depth;
  }
  return 0;
}
