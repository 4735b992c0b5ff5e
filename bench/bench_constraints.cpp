// Closed-loop timings on the seven-body mechanism: one ODE right-hand side (KKT solve with
// Baumgarte), one GGL DAE residual, the constraint evaluation alone (g, G, Gdot v), and a whole
// IDA / CVODE BDF run over [0, 0.03] s at rtol = atol = 1e-10.
//   build/bench/bench_constraints --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "models/seven_body/seven_body.hpp"

using namespace heavesim;

static void BM_SevenBodyOdeRhs(benchmark::State& state) {
  auto sys = seven_body::build();
  ConstrainedOde ode(*sys, 1000.0, 1000.0);
  Eigen::VectorXd x = ode.state(seven_body::fromLiterature(seven_body::initialAngles()), Eigen::VectorXd::Zero(7));
  x.tail(7).setConstant(10.0);
  Eigen::VectorXd xdot(x.size());
  for (auto _ : state) {
    ode.rhs(0.0, x.data(), xdot.data());
    benchmark::DoNotOptimize(xdot.data());
  }
}
BENCHMARK(BM_SevenBodyOdeRhs);

static void BM_SevenBodyDaeResidual(benchmark::State& state) {
  auto sys = seven_body::build();
  ConstrainedDae dae(*sys);
  Eigen::VectorXd y, yp;
  dae.initialValues(0.0, seven_body::fromLiterature(seven_body::initialAngles()), Eigen::VectorXd::Zero(7), y, yp);
  Eigen::VectorXd r(y.size());
  for (auto _ : state) {
    dae.residual(0.0, y.data(), yp.data(), r.data());
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_SevenBodyDaeResidual);

static void BM_SevenBodyConstraintsOnly(benchmark::State& state) {
  auto sys = seven_body::build();
  const Eigen::VectorXd q = seven_body::fromLiterature(seven_body::initialAngles());
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(7, 10.0), zero = Eigen::VectorXd::Zero(7);
  for (auto _ : state) {
    forwardKinematics(sys->model(), sys->data(), q, v, zero);
    sys->evaluate(true, true);
    benchmark::DoNotOptimize(sys->gdotv().data());
  }
}
BENCHMARK(BM_SevenBodyConstraintsOnly);

static void BM_SevenBodyRun(benchmark::State& state) {
  seven_body::RunOptions o;
  o.integrator = static_cast<seven_body::Integrator>(state.range(0));
  o.rtol = o.atol = 1e-10;
  long steps = 0;
  for (auto _ : state) steps = seven_body::run(o).stats.steps;
  state.counters["steps"] = static_cast<double>(steps);
  state.SetLabel(seven_body::integratorName(o.integrator));
}
BENCHMARK(BM_SevenBodyRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
