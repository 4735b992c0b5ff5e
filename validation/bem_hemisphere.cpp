// The panel solver on a floating hemisphere against Hulme (1982): a table program.
//   bem_hemisphere [NT NPHI] [--no-lid] [--jobs N]
// NT panels from the waterline to the pole and NPHI over the quarter (ISX = ISY = 1), radius 1 m.
// Prints, for each of Hulme's K a, the nondimensional A and B of heave and surge, ours and his,
// and the relative differences. Table in validation/README.md.
//   bem_hemisphere --limits [--depth H] [--base B] N1 N2 ...
// mesh convergence of the limits with closed forms (N x N panels per quarter; with --base, the
// B x B mesh's panels each split into N x N: the same polyhedron refined): A33 at infinite
// frequency and A11 at zero frequency are those of a whole sphere translating, 0.5 (in units of
// rho 2/3 pi a^3); in water of depth H (m, a = 1 m) the sphere between two walls 2H apart, to
// leading order 0.5 + (9/32) zeta(3) (a/H)^3 and 0.5 + (3/16) zeta(3) (a/H)^3 (point-dipole images).
// Prints the values, the errors, the observed order and the Richardson extrapolation of the finest
// three meshes. Table in hydro/bem/README.md.
//   bem_hemisphere --convergence KA N1 N2 N3 [--jobs J]
// the same at one K a of Hulme's tables (K a < 2.5, no lid): heave and surge A and B.
// Any mode: --formulation source|potential (BemOptions::formulation; both with the lid unless --no-lid).
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hydro/bem/shapes.hpp"
#include "hydro/bem/solver.hpp"
#include "validation/hulme1982.hpp"

using namespace heavesim;
using namespace heavesim::bem;
using namespace heavesim::validation;

namespace {

BemOptions::Formulation gFormulation = BemOptions::Formulation::Source;

int limits(const std::vector<int>& ns, double depth, int base) {
  BemOptions o;
  o.formulation = gFormulation;
  o.rho = 1000.0;
  o.g = 9.81;
  o.depth = depth;
  const double unit = o.rho * 2.0 / 3.0 * 3.14159265358979323846, z3 = 1.2020569031595943;
  const double e3 = std::isfinite(depth) ? 9.0 / 32.0 * z3 / (depth * depth * depth) : 0.0;
  const double e1 = std::isfinite(depth) ? 3.0 / 16.0 * z3 / (depth * depth * depth) : 0.0;
  std::printf("hemisphere a = 1 m, depth %g m: closed forms A33(inf) %.6f, A11(0) %.6f\n", depth, 0.5 + e3, 0.5 + e1);
  std::printf("| N x N per quarter | body panels | A33(inf) | error | A11(0) | error |\n|---|---|---|---|---|---|\n");
  std::vector<double> a3, a1, hs;
  for (int n : ns) {
    const PanelMesh m = base > 0 ? refinedMesh(hemisphereMesh(1.0, base, base, true, false), n)
                                 : hemisphereMesh(1.0, n, n, true, false);
    a3.push_back(limitAddedMass(m, true, o)(2, 2) / unit);
    a1.push_back(limitAddedMass(m, false, o)(0, 0) / unit);
    hs.push_back(1.0 / n);
    std::printf("| %d x %d | %d | %.6f | %+.3f %% | %.6f | %+.3f %% |\n", n, n, 4 * m.bodyCount(), a3.back(),
                100 * (a3.back() / (0.5 + e3) - 1), a1.back(), 100 * (a1.back() / (0.5 + e1) - 1));
    std::fflush(stdout);
  }
  const size_t k = a3.size();
  if (k >= 3) {  // observed order and Richardson extrapolation from the finest three (ratio-2 meshes assumed)
    for (int d = 0; d < 2; ++d) {
      const std::vector<double>& f = d == 0 ? a3 : a1;
      const double r = hs[k - 3] / hs[k - 2];
      const double p = std::log((f[k - 3] - f[k - 2]) / (f[k - 2] - f[k - 1])) / std::log(r);
      const double ext = f[k - 1] + (f[k - 1] - f[k - 2]) / (std::pow(r, p) - 1.0);
      const double ref = d == 0 ? 0.5 + e3 : 0.5 + e1;
      std::printf("%s: observed order %.2f, Richardson extrapolation %.6f (%+.3f %% of the closed form)\n",
                  d == 0 ? "A33(inf)" : "A11(0)", p, ext, 100 * (ext / ref - 1));
    }
  }
  return 0;
}

/// Mesh convergence at one K a of Hulme's tables (no lid: K a < 2.5, below the first irregular
/// frequency): A and B of heave and surge on the N x N meshes, observed order and Richardson
/// extrapolation of the finest three against Hulme.
int convergence(double ka, const std::vector<int>& ns, int jobs) {
  BemOptions o;
  o.formulation = gFormulation;
  o.rho = 1000.0;
  o.g = 9.81;
  o.jobs = jobs;
  const double unit = o.rho * 2.0 / 3.0 * 3.14159265358979323846, w = std::sqrt(ka * o.g);
  const HulmeRow *h = nullptr, *s = nullptr;
  for (const HulmeRow& r : kHulmeHeave)
    if (std::abs(r.Ka - ka) < 1e-9) h = &r;
  for (const HulmeRow& r : kHulmeSurge)
    if (std::abs(r.Ka - ka) < 1e-9) s = &r;
  if (!h || !s) {
    std::fprintf(stderr, "K a = %g is not in both of Hulme's tables\n", ka);
    return 2;
  }
  const double ref[4] = {h->A, h->B, s->A, s->B};
  const char* names[4] = {"A33", "B33", "A11", "B11"};
  std::printf("hemisphere a = 1 m, K a = %g, no lid; Hulme A33 %.4f B33 %.4f A11 %.4f B11 %.4f\n", ka, ref[0], ref[1], ref[2], ref[3]);
  std::printf("| N x N per quarter | A33 | diff | B33 | diff | A11 | diff | B11 | diff |\n|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::array<double, 4>> f;
  for (int n : ns) {
    const BemFrequencyResult r = solveFrequency(hemisphereMesh(1.0, n, n, true, false), w, {}, o);
    f.push_back({r.A(2, 2) / unit, r.B(2, 2) / unit / w, r.A(0, 0) / unit, r.B(0, 0) / unit / w});
    std::printf("| %d x %d |", n, n);
    for (int d = 0; d < 4; ++d) std::printf(" %.5f | %+.3f %% |", f.back()[d], 100 * (f.back()[d] / ref[d] - 1));
    std::printf("\n");
    std::fflush(stdout);
  }
  const size_t k = f.size();
  if (k >= 3)
    for (int d = 0; d < 4; ++d) {
      const double r = double(ns[k - 2]) / ns[k - 3];
      const double p = std::log((f[k - 3][d] - f[k - 2][d]) / (f[k - 2][d] - f[k - 1][d])) / std::log(r);
      const double ext = f[k - 1][d] + (f[k - 1][d] - f[k - 2][d]) / (std::pow(r, p) - 1.0);
      std::printf("%s: observed order %.2f, Richardson extrapolation %.5f (%+.3f %% of Hulme)\n", names[d], p, ext,
                  100 * (ext / ref[d] - 1));
    }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i)  // --formulation F anywhere: taken out of argv
    if (std::string(argv[i]) == "--formulation") {
      const auto f = parseFormulation(argv[i + 1]);
      if (!f) {
        std::fprintf(stderr, "--formulation: expected source or potential, got '%s'\n", argv[i + 1]);
        return 2;
      }
      gFormulation = *f;
      for (int k = i; k + 2 < argc + 1; ++k) argv[k] = argv[k + 2];
      argc -= 2;
      break;
    }
  if (argc > 2 && std::string(argv[1]) == "--convergence") {
    std::vector<int> ns;
    int jobs = 1;
    for (int i = 3; i < argc; ++i) {
      if (std::string(argv[i]) == "--jobs" && i + 1 < argc) jobs = std::atoi(argv[++i]);
      else ns.push_back(std::atoi(argv[i]));
    }
    return convergence(std::atof(argv[2]), ns, jobs);
  }
  if (argc > 1 && std::string(argv[1]) == "--limits") {
    std::vector<int> ns;
    double depth = INFINITY;
    int base = 0;
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--depth" && i + 1 < argc) depth = std::atof(argv[++i]);
      else if (a == "--base" && i + 1 < argc) base = std::atoi(argv[++i]);
      else ns.push_back(std::atoi(argv[i]));
    }
    return limits(ns, depth, base);
  }
  int nt = 32, nphi = 32, jobs = 1, pos = 0;
  bool lid = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-lid") lid = false;
    else if (a == "--jobs" && i + 1 < argc) jobs = std::atoi(argv[++i]);
    else (pos++ == 0 ? nt : nphi) = std::atoi(argv[i]);
  }
  const PanelMesh m = hemisphereMesh(1.0, nt, nphi, true, lid);
  BemOptions o;
  o.formulation = gFormulation;
  o.rho = 1000.0;
  o.g = 9.81;
  o.jobs = jobs;
  const double unit = o.rho * 2.0 / 3.0 * 3.14159265358979323846;
  std::vector<double> ka, om;
  for (const HulmeRow& r : kHulmeHeave) ka.push_back(r.Ka);
  for (double k : ka) om.push_back(std::sqrt(k * o.g));
  std::printf("hemisphere a = 1 m, %d x %d panels per quarter (%d body, %d lid)\n", nt, nphi, m.bodyCount(),
              m.size() - m.bodyCount());
  const auto t0 = std::chrono::steady_clock::now();
  const auto res = solveFrequencies(m, om, {}, o);
  std::printf("wall %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::printf("| K a | A33 | Hulme | diff | B33 | Hulme | diff | A11 | Hulme | diff | B11 | Hulme | diff |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  double worst[4] = {0, 0, 0, 0};
  for (size_t k = 0; k < ka.size(); ++k) {
    const auto& r = res[k];
    const double w = om[k];
    const double a33 = r.A(2, 2) / unit, b33 = r.B(2, 2) / unit / w, a11 = r.A(0, 0) / unit, b11 = r.B(0, 0) / unit / w;
    const HulmeRow& h = kHulmeHeave[k];
    const HulmeRow* s = nullptr;
    for (const HulmeRow& q : kHulmeSurge)
      if (std::abs(q.Ka - h.Ka) < 1e-9) s = &q;
    std::printf("| %.2f | %.4f | %.4f | %+.2f %% | %.4f | %.4f | %+.2f %% |", h.Ka, a33, h.A, 100 * (a33 / h.A - 1), b33,
                h.B, 100 * (b33 / h.B - 1));
    worst[0] = std::max(worst[0], std::abs(a33 / h.A - 1));
    worst[1] = std::max(worst[1], std::abs(b33 / h.B - 1));
    if (s) {
      std::printf(" %.4f | %.4f | %+.2f %% |", a11, s->A, 100 * (a11 / s->A - 1));
      worst[2] = std::max(worst[2], std::abs(a11 / s->A - 1));
      if (s->B > 0) {
        std::printf(" %.4f | %.4f | %+.2f %% |\n", b11, s->B, 100 * (b11 / s->B - 1));
        if (h.Ka >= 0.3) worst[3] = std::max(worst[3], std::abs(b11 / s->B - 1));
      } else {
        std::printf(" %.4f | - | - |\n", b11);
      }
    } else {
      std::printf(" %.4f | - | - | %.4f | - | - |\n", a11, b11);
    }
  }
  std::printf("worst |relative difference|: A33 %.1f %%, B33 %.1f %%, A11 %.1f %%, B11 (K a >= 0.3) %.1f %%\n",
              100 * worst[0], 100 * worst[1], 100 * worst[2], 100 * worst[3]);
  return 0;
}
