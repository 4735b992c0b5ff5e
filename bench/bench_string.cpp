// Work-precision comparison on the elastic 12,000 m drill string driven by a prescribed 10 s
// heave at the top: RK4 (at the estimated largest stable step and smaller), CVODE Adams
// (fixed point), CVODE BDF with the dense solver (CVODE's difference-quotient Jacobian), CVODE
// BDF + KLU (analytic Jacobian; colored differences at one tolerance). For N = 100, 400, 1600
// segments: error of the hook load against a tight reference, steps, RHS and Jacobian
// evaluations, linear-solver setups and solves, wall time (median of repetitions).
//
//   bench_string [--segments 100,400,1600] [--reps 5] [--t-end 30] [--beta 0] [--amplitude 2]
//                [--dense-max 1600] [--methods rk4,adams,dense,klu] [--budget 300 (CPU s per run)]
//                [--adams-tols ..] [--dense-tols ..] [--klu-tols ..] [--variant-tols ..] [--quick]
// Prints markdown tables (see bench/README.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "models/string/elastic_string.hpp"

using namespace heavesim;

namespace {

struct Run {
  std::string method, setting;
  double error = NAN;  ///< max |F - F_ref| / max |F_ref - F_static|
  IntegratorStats st;
  double wall = NAN;  ///< median, s
  double cpu = NAN;   ///< median thread CPU time, s
  int reps = 0;
  bool failed = false;
  bool over_budget = false;
};

struct OverBudget {};

struct Config {
  std::vector<int> segments{100, 400, 1600};
  int reps = 5;
  double t_end = 30.0, dt_out = 0.1, beta = 0.0, amplitude = 2.0;
  int dense_max = 1600;
  bool quick = false;
  std::string methods = "rk4,adams,dense,klu";
  double budget = 300.0;  ///< CPU seconds per run; a run over budget is reported as "> budget"
  std::vector<double> adams_tols{1e-6, 1e-7, 1e-8}, dense_tols{1e-6, 1e-7, 1e-8},
      klu_tols{1e-5, 1e-6, 1e-7, 1e-8, 1e-10}, variant_tols{1e-6, 1e-7, 1e-8};
  bool has(const char* m) const { return methods.find(m) != std::string::npos; }
};

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<double> hookLoad(ElasticStringSystem& sys, const std::vector<double>& times, const IntegratorOptions& o,
                             IntegratorStats* st, double* wall, double* cpu = nullptr, double budget = 1e30) {
  std::vector<double> F;
  F.reserve(times.size());
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(sys.size());
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpuSeconds();
  const IntegratorStats s = integrate(sys, x0, times, o, [&](double t, const Eigen::VectorXd& x) {
    F.push_back(sys.topForce(t, x.data()));
    if (cpuSeconds() - c0 > budget) throw OverBudget{};
  });
  const auto t1 = std::chrono::steady_clock::now();
  if (cpu) *cpu = cpuSeconds() - c0;
  if (st) *st = s;
  if (wall) *wall = std::chrono::duration<double>(t1 - t0).count();
  return F;
}

Run measure(ElasticStringSystem& sys, const std::vector<double>& times, const std::vector<double>& ref, double scale,
            const std::string& method, const std::string& setting, const IntegratorOptions& o, int reps,
            double budget) {
  Run r;
  r.method = method;
  r.setting = setting;
  std::vector<double> walls, cpus;
  try {
    for (int k = 0; k < reps; ++k) {
      double w = 0.0, cp = 0.0;
      const std::vector<double> F = hookLoad(sys, times, o, &r.st, &w, &cp, budget);
      walls.push_back(w);
      cpus.push_back(cp);
      if (k == 0) {
        double e = 0.0;
        for (size_t i = 0; i < F.size(); ++i) e = std::max(e, std::abs(F[i] - ref[i]));
        r.error = e / scale;
      }
      if (w > 20.0) break;  // slow configurations: fewer repetitions (reported)
    }
  } catch (const OverBudget&) {
    r.over_budget = true;
    r.cpu = budget;
    std::fprintf(stderr, "  %s %s: over the CPU budget of %.0f s\n", method.c_str(), setting.c_str(), budget);
    return r;
  } catch (const IntegrationError& e) {
    r.failed = true;
    r.st = e.stats;
    std::fprintf(stderr, "  %s %s failed: %s\n", method.c_str(), setting.c_str(), e.what());
  }
  r.reps = static_cast<int>(walls.size());
  if (!walls.empty()) r.wall = median(walls), r.cpu = median(cpus);
  return r;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::vector<double> parseList(const char* s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::atof(item.c_str()));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  Config c;
  for (int i = 1; i < argc; ++i) {
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "missing value after %s\n", argv[i]);
        std::exit(2);
      }
      return argv[++i];
    };
    if (!std::strcmp(argv[i], "--segments")) {
      c.segments.clear();
      for (double v : parseList(next())) c.segments.push_back(static_cast<int>(v));
    }
    else if (!std::strcmp(argv[i], "--budget")) c.budget = std::atof(next());
    else if (!std::strcmp(argv[i], "--adams-tols")) c.adams_tols = parseList(next());
    else if (!std::strcmp(argv[i], "--dense-tols")) c.dense_tols = parseList(next());
    else if (!std::strcmp(argv[i], "--klu-tols")) c.klu_tols = parseList(next());
    else if (!std::strcmp(argv[i], "--variant-tols")) c.variant_tols = parseList(next());
    else if (!std::strcmp(argv[i], "--reps")) c.reps = std::atoi(next());
    else if (!std::strcmp(argv[i], "--t-end")) c.t_end = std::atof(next());
    else if (!std::strcmp(argv[i], "--beta")) c.beta = std::atof(next());
    else if (!std::strcmp(argv[i], "--amplitude")) c.amplitude = std::atof(next());
    else if (!std::strcmp(argv[i], "--dense-max")) c.dense_max = std::atoi(next());
    else if (!std::strcmp(argv[i], "--quick")) c.quick = true;
    else if (!std::strcmp(argv[i], "--methods")) c.methods = next();
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  const HeaveMotion motion{c.amplitude, 10.0, 10.0};
  const std::vector<double> times = outputTimes(0.0, c.t_end, c.dt_out);
  std::printf("# elastic 12,000 m string, prescribed heave %.2f m / 10 s (quintic ramp over 10 s), t = 0..%.0f s, "
              "hook load every %.2f s; rayleigh_beta = %g s, default drag\n\n",
              c.amplitude, c.t_end, c.dt_out, c.beta);
  std::printf("error = max_t |F - F_ref| / max_t |F_ref - F_static| (hook load, N); CVODE atol = 1e-2 rtol (m, m/s); "
              "wall = median of reps\n\n");
  for (int N : c.segments) {
    ElasticStringParams p = elasticString12000(N);
    p.rayleigh_beta = c.beta;
    ElasticStringSystem sys(p, motion);
    const double F_static = sys.string().staticHookLoad();
    // reference: BDF + KLU, analytic Jacobian, tight tolerances
    IntegratorOptions ro;
    ro.linear_solver = LinearSolver::Klu;
    ro.rtol = 1e-12;
    ro.atol = 1e-14;
    IntegratorStats rst;
    double rwall = 0.0;
    const std::vector<double> ref = hookLoad(sys, times, ro, &rst, &rwall);
    double scale = 0.0;
    for (double F : ref) scale = std::max(scale, std::abs(F - F_static));
    // RK4 stable step from the power iteration
    IntegratorOptions so;
    so.method = Method::RK4;
    so.rk4_stability_iterations = 300;
    so.dt = 1e-3;
    const IntegratorStats sst =
        integrate(sys, Eigen::VectorXd::Zero(sys.size()), {0.0, 1e-3}, so, [](double, const Eigen::VectorXd&) {});
    const double h_stable = sst.rk4_stable_step;
    // check of the reference: RK4 at a quarter of the stable step
    IntegratorOptions rk;
    rk.method = Method::RK4;
    rk.dt = 0.25 * h_stable;
    const std::vector<double> Frk = hookLoad(sys, times, rk, nullptr, nullptr);
    double dref = 0.0;
    for (size_t i = 0; i < ref.size(); ++i) dref = std::max(dref, std::abs(Frk[i] - ref[i]));
    const std::vector<double> f = sys.string().naturalFrequencies(1);
    std::printf("## N = %d segments (%d states), first fixed-top mode %.4f Hz\n\n", N, sys.size(), f[0]);
    std::printf("static hook load %.6e N, dynamic amplitude max|F_ref - F_static| = %.4e N; reference %d steps in "
                "%.2f s; RK4 spectral radius %.1f 1/s -> stable step %.4e s; RK4(h_stable/4) vs reference %.2e\n\n",
                F_static, scale, static_cast<int>(rst.steps), rwall, sst.spectral_radius, h_stable, dref / scale);
    std::vector<Run> runs;
    const int reps = c.reps;
    auto cvode = [&](const std::string& name, Method m, LinearSolver ls, JacobianSource js, double tol, int nrep,
                     bool stldet = false, int maxord = 0) {
      IntegratorOptions o;
      o.stability_limit_detection = stldet;
      o.max_order = maxord;
      o.method = m;
      o.linear_solver = ls;
      o.jacobian = js;
      o.rtol = tol;
      o.atol = 1e-2 * tol;
      runs.push_back(measure(sys, times, ref, scale, name, "rtol " + fmt("%.0e", tol), o, nrep, c.budget));
    };
    using TL = std::vector<double>;
    if (c.has("rk4"))
      for (double f_h : {0.95, 0.5, 0.25}) {
        IntegratorOptions o;
        o.method = Method::RK4;
        o.dt = f_h * h_stable;
        runs.push_back(measure(sys, times, ref, scale, "rk4",
                               "h = " + fmt("%.2f", f_h) + " h_stable = " + fmt("%.3e", o.dt) + " s", o, reps,
                               c.budget));
      }
    if (c.has("adams"))
      for (double tol : c.quick ? TL{1e-6} : c.adams_tols)
        cvode("cvode-adams", Method::CvodeAdams, LinearSolver::Dense, JacobianSource::Auto, tol, reps);
    if (c.has("dense") && N <= c.dense_max)
      for (double tol : c.quick ? TL{1e-6} : c.dense_tols)
        cvode("cvode-bdf dense (DQ Jacobian)", Method::CvodeBdf, LinearSolver::Dense, JacobianSource::DenseDifferences,
              tol, N > 400 ? 1 : reps);
    if (c.has("klu")) {
      for (double tol : c.quick ? TL{1e-6} : c.klu_tols)
        cvode("cvode-bdf klu (analytic)", Method::CvodeBdf, LinearSolver::Klu, JacobianSource::Analytic, tol, reps);
      for (double tol : c.quick ? TL{1e-6} : c.variant_tols)
        cvode("cvode-bdf klu (analytic, stab. limit det.)", Method::CvodeBdf, LinearSolver::Klu,
              JacobianSource::Analytic, tol, reps, true);
      for (double tol : c.quick ? TL{1e-6} : c.variant_tols)
        cvode("cvode-bdf klu (analytic, max order 2)", Method::CvodeBdf, LinearSolver::Klu, JacobianSource::Analytic,
              tol, reps, false, 2);
      for (double tol : c.quick ? TL{1e-6} : TL{c.variant_tols.front()})
        cvode("cvode-bdf klu (colored FD)", Method::CvodeBdf, LinearSolver::Klu, JacobianSource::ColoredDifferences,
              tol, reps);
    }
    std::printf("| method | setting | error | steps | RHS | Jac | RHS for Jac | setups | lin. solves | wall (s) | CPU (s) | reps |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Run& r : runs)
      std::printf("| %s | %s | %s | %ld | %ld | %ld | %ld | %ld | %ld | %s | %s | %d |\n", r.method.c_str(),
                  r.setting.c_str(), r.failed ? "failed" : r.over_budget ? "-" : fmt("%.2e", r.error).c_str(), r.st.steps,
                  r.st.rhs_evaluations, r.st.jacobian_evaluations, r.st.jacobian_rhs_evaluations,
                  r.st.linear_solver_setups, r.st.linear_solves, fmt("%.4f", r.wall).c_str(),
                  r.over_budget ? (">" + fmt("%.0f", r.cpu)).c_str() : fmt("%.4f", r.cpu).c_str(), r.reps);
    // cheapest run of each method family with error <= 1e-6
    std::printf("\nfastest run with error <= 1e-6:");
    std::vector<const Run*> best;
    for (const Run& r : runs) {
      if (r.failed || !(r.error <= 1e-6)) continue;
      auto it = std::find_if(best.begin(), best.end(), [&](const Run* b) { return b->method == r.method; });
      if (it == best.end()) best.push_back(&r);
      else if (r.cpu < (*it)->cpu) *it = &r;
    }
    const Run* klu = nullptr;
    for (const Run* b : best)
      if (b->method == "cvode-bdf klu (analytic)") klu = b;
    for (const Run& r : runs)
      if (r.over_budget && klu)
        std::printf("\n- %s (%s): over the budget, CPU > %.0f s = > %.0fx BDF + KLU (analytic)", r.method.c_str(),
                    r.setting.c_str(), r.cpu, r.cpu / klu->cpu);
    for (const Run* b : best)
      std::printf("\n- %s (%s): CPU %.4f s, wall %.4f s = %.1fx / %.1fx BDF + KLU (analytic)", b->method.c_str(),
                  b->setting.c_str(), b->cpu, b->wall, klu ? b->cpu / klu->cpu : NAN, klu ? b->wall / klu->wall : NAN);
    std::printf("\n\n");
    std::fflush(stdout);
  }
  return 0;
}
