// Panel solver timings (issue 13), a plain program printing markdown tables (bench/README.md):
//   bench_bem volturnus [--jobs N] [--omega W1,W2,...] [--depth H] [--formulation F] [--lid none]
//   bench_bem mesh FILE.gdf... [--depth H] [--formulation F] [--lid none]
//   bench_bem scaling [--depth H] [--formulation F]
// Default: the default formulation (Green's theorem for the potential) with the interior lid (the mesh's
// lid panels, else hydro/lid.hpp's), as `heavesim hydro bem`. One frequency = six radiation problems +
// diffraction for one heading (heading 0), plus the Haskind integrals.
// volturnus: the shipped mesh (ISY = 1: two systems of body + lid panels), the frequencies (default
// 0.2, 0.6, 1.0, 1.4, 1.8 rad/s, after a warm-up at 1 rad/s that builds the Green function's table)
// solved by solveFrequencies with N threads; per frequency the assembly and solve CPU time of its
// thread and the GMRES products, then the process CPU time (user + sys) and wall time per frequency.
// mesh: each .gdf (e.g. `heavesim hydro hull ... --symmetry none` at several panel sizes) at 1 rad/s,
// GMRES (automatic choice) and dense LU alternated: thread CPU of assembly and solve.
// scaling: whole hemispheres (no symmetry, with the lid) of 512 .. 4050 body panels, K a = 1.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "hydro/bem/shapes.hpp"
#include "hydro/bem/solver.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/lid.hpp"

using namespace heavesim;
using namespace heavesim::bem;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}
double processCpu() {  // user + sys of the whole process, s
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}
double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
struct Args {
  int jobs = 1;
  std::vector<double> omegas{0.2, 0.6, 1.0, 1.4, 1.8};
  std::vector<std::string> meshes;
  BemOptions o;
  bool lid = true;
};
PanelMesh prepared(const PanelMesh& m, const Args& a) {
  if (!a.lid || m.bodyCount() < m.size()) return m;
  return withLid(m);
}
int systemSize(const PanelMesh& m, const Args& a) { return a.lid ? m.size() : m.bodyCount(); }
}  // namespace

int main(int argc, char** argv) {
  Args a;
  std::string mode;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--depth" && i + 1 < argc) a.o.depth = std::atof(argv[++i]);
    else if (s == "--jobs" && i + 1 < argc) a.jobs = std::atoi(argv[++i]);
    else if (s == "--lid" && i + 1 < argc) a.lid = std::string(argv[++i]) != "none";
    else if (s == "--formulation" && i + 1 < argc) {
      const auto f = parseFormulation(argv[++i]);
      if (!f) {
        std::fprintf(stderr, "bench_bem: --formulation source|potential\n");
        return 2;
      }
      a.o.formulation = *f;
    } else if (s == "--omega" && i + 1 < argc) {
      a.omegas.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) a.omegas.push_back(std::atof(t.c_str()));
    } else if (mode.empty()) mode = s;
    else a.meshes.push_back(s);
  }
  a.o.use_lid = a.lid;
  a.o.jobs = a.jobs;
  if (mode.empty()) mode = "volturnus";
  std::printf("formulation %s, lid %s, water depth %g m\n", formulationName(a.o.formulation), a.lid ? "yes" : "no", a.o.depth);
  if (mode == "volturnus") {
    const GdfMesh g = readGdfPanels(std::string(HEAVESIM_SOURCE_ROOT) + "/hydro/data/volturnus_s/IEA-15-240-RWT.gdf");
    const PanelMesh m = prepared(g.mesh, a);
    (void)solveFrequency(m, 1.0, {0.0}, a.o);  // warm-up: the Green function table
    const double c0 = processCpu(), t0 = wallNow();
    const auto res = solveFrequencies(m, a.omegas, {0.0}, a.o);
    const double cpu = processCpu() - c0, wall = wallNow() - t0;
    std::printf("VolturnUS-S: %d body + %d lid panels, ISY %d: %d systems of %d; %d threads\n\n", m.bodyCount(),
                a.lid ? m.size() - m.bodyCount() : 0, m.isy, m.isy ? 2 : 1, systemSize(m, a), a.jobs);
    std::printf("| omega rad/s | assembly CPU s | solve CPU s | GMRES products |\n|---|---|---|---|\n");
    std::vector<double> ca, cs;
    for (const BemFrequencyResult& r : res) {
      std::printf("| %.2f | %.2f | %.2f | %d |\n", r.omega, r.cpu_seconds_assembly, r.cpu_seconds_solve, r.gmres_products);
      ca.push_back(r.cpu_seconds_assembly);
      cs.push_back(r.cpu_seconds_solve);
    }
    const double n = static_cast<double>(res.size());
    std::printf("\nmedian per frequency: assembly CPU %.2f s, solve CPU %.2f s; process CPU (user + sys) %.2f s per "
                "frequency, wall %.2f s per frequency (%zu frequencies, %d threads)\n",
                median(ca), median(cs), cpu / n, wall / n, res.size(), a.jobs);
  } else if (mode == "mesh") {
    std::printf("| mesh | system size N | assembly CPU s | GMRES solve CPU s | GMRES products | LU solve CPU s |\n"
                "|---|---|---|---|---|---|\n");
    for (const std::string& path : a.meshes) {
      const PanelMesh m = prepared(readGdfPanels(path).mesh, a);
      BemOptions o = a.o;
      o.jobs = 1;
      o.linear_solver = BemOptions::LinearSolver::Auto;
      (void)solveFrequency(m, 1.0, {0.0}, o);  // warm-up (table)
      const BemFrequencyResult it = solveFrequency(m, 1.0, {0.0}, o);
      o.linear_solver = BemOptions::LinearSolver::LU;
      const BemFrequencyResult lu = solveFrequency(m, 1.0, {0.0}, o);
      std::printf("| %s | %d | %.2f | %.2f | %d | %.2f |\n", path.c_str(), systemSize(m, a),
                  0.5 * (it.cpu_seconds_assembly + lu.cpu_seconds_assembly), it.cpu_seconds_solve, it.gmres_products,
                  lu.cpu_seconds_solve);
      std::fflush(stdout);
    }
  } else if (mode == "scaling") {
    std::printf("| hemisphere body panels (no symmetry) | system size N | assembly CPU s | GMRES solve CPU s | GMRES products | LU solve CPU s |\n"
                "|---|---|---|---|---|---|\n");
    for (int n : {16, 23, 32, 45}) {  // 2 n^2 body panels: 512, 1058, 2048, 4050
      const PanelMesh m = hemisphereMesh(1.0, n, 2 * n, false, a.lid);
      const double w = std::sqrt(1.0 * 9.80665);
      BemOptions o = a.o;
      o.linear_solver = BemOptions::LinearSolver::Auto;
      const BemFrequencyResult it = solveFrequency(m, w, {0.0}, o);
      o.linear_solver = BemOptions::LinearSolver::LU;
      const BemFrequencyResult lu = solveFrequency(m, w, {0.0}, o);
      std::printf("| %d | %d | %.2f | %.2f | %d | %.2f |\n", m.bodyCount(), systemSize(m, a),
                  0.5 * (it.cpu_seconds_assembly + lu.cpu_seconds_assembly), it.cpu_seconds_solve, it.gmres_products,
                  lu.cpu_seconds_solve);
      std::fflush(stdout);
    }
  } else {
    std::fprintf(stderr, "bench_bem: volturnus | mesh FILE.gdf... | scaling\n");
    return 2;
  }
  return 0;
}
