// Kernel timings: ABA, RNEA, CRBA per call on serial revolute chains with arbitrary
// (not axis-aligned) axes, a random tree of 1000 bodies and an 18-DOF floating-base tree.
//   build/bench/bench_kernel --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "solver/algorithms.hpp"
#include "solver/tests/random_models.hpp"

using namespace heavesim;

namespace {

Model floatingBase18() {
  // free base + 4 legs of 3 revolute joints (hip ab/ad, hip flex, knee): 6 + 12 = 18 DOF
  std::mt19937 rng(18);
  Model m;
  const int base = m.addBody(0, Joint::free(), testmodels::randomInertia(rng), "base");
  for (int leg = 0; leg < 4; ++leg) {
    const Vec3 hip((leg < 2 ? 0.3 : -0.3), (leg % 2 ? 0.15 : -0.15), 0.0);
    int p = m.addBody(base, Joint::revolute(Vec3::UnitX(), SE3(Mat3::Identity(), hip)), testmodels::randomInertia(rng));
    p = m.addBody(p, Joint::revolute(Vec3::UnitY(), SE3(Mat3::Identity(), Vec3(0, 0.05, 0))), testmodels::randomInertia(rng));
    m.addBody(p, Joint::revolute(Vec3::UnitY(), SE3(Mat3::Identity(), Vec3(0, 0, -0.3))), testmodels::randomInertia(rng));
  }
  return m;
}

struct Fixture {
  Model model;
  Eigen::VectorXd q, v, tau;
  explicit Fixture(Model m) : model(std::move(m)) {
    std::mt19937 rng(7);
    q = testmodels::randomConfiguration(rng, model);
    v = testmodels::randomVector(rng, model.nv, 1.0);
    tau = testmodels::randomVector(rng, model.nv, 1.0);
  }
};

Fixture makeFixture(int kind, int n) {
  std::mt19937 rng(static_cast<unsigned>(n));
  if (kind == 0) return Fixture(testmodels::randomRevoluteChain(rng, n));
  if (kind == 1) {
    testmodels::RandomTreeOptions opt;
    opt.nbodies = n;
    opt.all_joint_types = false;  // revolute, random parents
    return Fixture(testmodels::randomTree(rng, opt));
  }
  return Fixture(floatingBase18());
}

template <int Algo>
void run(benchmark::State& state, int kind) {
  Fixture f = makeFixture(kind, static_cast<int>(state.range(0)));
  Data d(f.model);
  for (auto _ : state) {
    if constexpr (Algo == 0) benchmark::DoNotOptimize(aba(f.model, d, f.q, f.v, f.tau).data());
    if constexpr (Algo == 1) benchmark::DoNotOptimize(rnea(f.model, d, f.q, f.v, f.tau).data());
    if constexpr (Algo == 2) benchmark::DoNotOptimize(crba(f.model, d, f.q).data());
    benchmark::ClobberMemory();
  }
  const double bodies = f.model.nbodies() - 1;
  state.counters["bodies"] = bodies;
  state.counters["per_body"] = benchmark::Counter(bodies, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void ChainABA(benchmark::State& s) { run<0>(s, 0); }
void ChainRNEA(benchmark::State& s) { run<1>(s, 0); }
void ChainCRBA(benchmark::State& s) { run<2>(s, 0); }
void TreeABA(benchmark::State& s) { run<0>(s, 1); }
void TreeRNEA(benchmark::State& s) { run<1>(s, 1); }
void TreeCRBA(benchmark::State& s) { run<2>(s, 1); }
void Floating18ABA(benchmark::State& s) { run<0>(s, 2); }
void Floating18RNEA(benchmark::State& s) { run<1>(s, 2); }
void Floating18CRBA(benchmark::State& s) { run<2>(s, 2); }

}  // namespace

BENCHMARK(ChainABA)->Arg(7)->Arg(13)->Arg(50)->Arg(200)->Arg(1000);
BENCHMARK(ChainRNEA)->Arg(7)->Arg(13)->Arg(50)->Arg(200)->Arg(1000);
BENCHMARK(ChainCRBA)->Arg(7)->Arg(13)->Arg(50)->Arg(200);
BENCHMARK(TreeABA)->Arg(1000);
BENCHMARK(TreeRNEA)->Arg(1000);
BENCHMARK(TreeCRBA)->Arg(1000);
BENCHMARK(Floating18ABA)->Arg(13);
BENCHMARK(Floating18RNEA)->Arg(13);
BENCHMARK(Floating18CRBA)->Arg(13);

BENCHMARK_MAIN();
