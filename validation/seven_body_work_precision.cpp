// Work-precision of the seven-body benchmark: significant correct digits of q(0.03) against the
// tightest run (RK4, dt = 2.5e-7 s), steps, right-hand-side / residual evaluations and wall time
// (best of 3) for IDA and CVODE BDF/Adams at rtol = atol = 1e-4 ... 1e-12 and RK4 at several
// steps. Prints the Markdown table of validation/README.md.
//   build-dir/validation/seven_body_work_precision
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "models/seven_body/seven_body.hpp"

using namespace heavesim;

namespace {

seven_body::RunResult best(seven_body::RunOptions o) {
  seven_body::RunResult r = seven_body::run(o);
  for (int k = 0; k < 2; ++k) r.wall_time_s = std::min(r.wall_time_s, seven_body::run(o).wall_time_s);
  return r;
}

double scd(const seven_body::Angles& q, const seven_body::Angles& ref) {
  return -std::log10(((q - ref).array() / ref.array()).abs().maxCoeff());
}

void row(const char* method, const char* setting, const seven_body::RunResult& r, const seven_body::Angles& ref) {
  if (!r.error.empty()) {
    std::printf("| %s | %s | failed: %.60s | %ld | %ld | %.4f | |\n", method, setting, r.error.c_str(), r.stats.steps,
                r.stats.rhs_evaluations, r.wall_time_s);
    return;
  }
  std::printf("| %s | %s | %.2f | %ld | %ld | %.4f | %.1e |\n", method, setting, scd(r.q.back(), ref), r.stats.steps,
              r.stats.rhs_evaluations, r.wall_time_s, r.max_constraint_residual);
}

}  // namespace

int main() {
  seven_body::RunOptions o;
  o.integrator = seven_body::Integrator::Rk4;
  o.dt = 2.5e-7;
  const seven_body::RunResult ref_run = seven_body::run(o);
  const seven_body::Angles ref = ref_run.q.back();
  o.dt = 5e-7;
  const seven_body::RunResult half = seven_body::run(o);
  std::printf("reference: RK4 dt = 2.5e-7 s; RK4 dt = 5e-7 s agrees to %.2f digits (RK4 error ~ dt^4: the "
              "reference is ~1.2 digits better)\n",
              scd(half.q.back(), ref));
  std::printf("q_ref(0.03) =");
  for (int i = 0; i < 7; ++i) std::printf(" %s %.16e", seven_body::kAngleNames[static_cast<size_t>(i)], ref[i]);
  std::printf("\n\n| method | setting | correct digits | steps | RHS/residual evals | wall time (s) | max abs(g) (m) |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  char buf[64];
  for (auto m : {seven_body::Integrator::Ida, seven_body::Integrator::CvodeBdf, seven_body::Integrator::CvodeAdams}) {
    for (int e = 4; e <= 12; ++e) {
      seven_body::RunOptions a;
      a.integrator = m;
      a.rtol = a.atol = std::pow(10.0, -e);
      std::snprintf(buf, sizeof buf, "rtol = atol = 1e-%d", e);
      row(seven_body::integratorName(m), buf, best(a), ref);
    }
  }
  for (double dt : {1e-4, 5e-5, 2e-5, 1e-5, 5e-6, 2e-6, 1e-6}) {
    seven_body::RunOptions a;
    a.integrator = seven_body::Integrator::Rk4;
    a.dt = dt;
    std::snprintf(buf, sizeof buf, "dt = %g s", dt);
    row("rk4", buf, best(a), ref);
  }
  return 0;
}
