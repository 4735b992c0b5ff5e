#include "validation/seven_body_checks.hpp"

#include <algorithm>
#include <cmath>

#include "validation/seven_body_closed_form.hpp"

namespace heavesim::validation {

CheckRows sevenBodyIntegration(SevenBodyRuns* runs) {
  SevenBodyRuns local;
  SevenBodyRuns& r = runs ? *runs : local;
  r.ida = seven_body::run(seven_body::RunOptions{});  // IDA, rtol = atol = 1e-10
  seven_body::RunOptions bdf;
  bdf.integrator = seven_body::Integrator::CvodeBdf;
  r.bdf = seven_body::run(bdf);
  const seven_body::RunResult &a = r.ida, &b = r.bdf;
  CheckRows rows;
  rows.push_back({"seven-body", "max constraint residual |g| with IDA", "m", 0.0, a.max_constraint_residual, 1e-10,
                  false, "exact constraint: g = 0"});
  double diff = a.q.empty() || b.q.empty() ? NAN : 0.0;
  if (!a.q.empty() && !b.q.empty())
    for (int i = 0; i < 7; ++i) diff = std::max(diff, std::abs(a.q.back()[i] - b.q.back()[i]));
  rows.push_back({"seven-body", "q(0.03): IDA (GGL DAE) vs CVODE BDF (ODE + Baumgarte), max |difference|", "rad", 0.0,
                  diff, 1e-7, false, "independent formulation (ODE with multipliers)"});
  return rows;
}

CheckRows sevenBodyInitialAccelerations() {
  auto sys = seven_body::build();
  const Eigen::VectorXd q0 = seven_body::fromLiterature(seven_body::initialAngles());
  Eigen::VectorXd qdd(sys->model().nv), lambda(sys->nc());
  sys->accelerations(0.0, q0, Eigen::VectorXd::Zero(sys->model().nv), 0.0, 0.0, qdd, lambda);
  const seven_body::Angles qdd_lit = seven_body::toLiterature(qdd);  // angle accelerations map linearly
  const andrews::Vec7 published = andrews::qdd0();
  const char* source = "published consistent initial values (reference/seven_body.md)";
  return {{"seven-body", "beta''(0), published 14222.4439199541", "rad/s^2", published[0], qdd_lit[0], 1e-10, true,
           source},
          {"seven-body", "Theta''(0), published -10666.8329399656", "rad/s^2", published[1], qdd_lit[1], 1e-10, true,
           source}};
}

}  // namespace heavesim::validation
