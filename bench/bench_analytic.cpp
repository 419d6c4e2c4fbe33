// ns per call of the analytic model's dynamics, side by side in one run:
//
//   inverse/...  tau from (q, qd, qdd): the fast model's Newton–Euler pass
//                (src/analytic/fast_dynamics), the Newton–Euler of
//                newton_euler.hpp, the Lagrangian, the 3-link closed form;
//   forward/...  qdd from (q, qd, tau): fast (composite rigid bodies +
//                Newton–Euler bias + Cholesky), Newton–Euler (n + 1 passes +
//                LDLT), Lagrangian (Christoffel symbols + LDLT).
//
// Each is timed on chains of N = 1, 2, 4, ..., 64 copies of the default
// arm's links, for the cost exponents (bench/fit_exponents.py), and 3 links
// is the headline arm. Every model is built once, outside the timed loop.
//
//   BM_Reference/...  the reference's cost per simulated second of arm3
//                (analytic/reference_integrator.hpp, RKF78 on the fast
//                dynamics) in each precision at the tolerance a suite would
//                give it: a free swing (intervals = 10 ms samples) and a
//                driven run (a torque change every 1e-4 s); the counter
//                sim_s is simulated seconds per wall second.
// Run (docs/performance.md):
//   ./build/bench_analytic --benchmark_repetitions=5 --benchmark_min_time=0.2
//                          --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "analytic/closed_form.hpp"
#include "analytic/fast_dynamics.hpp"
#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "analytic/reference_integrator.hpp"
#include "model/model_file.hpp"

namespace {

using crossdyn::Arm;
using Eigen::VectorXd;

Arm chain(int n) {
  Arm arm = crossdyn::default_arm();
  arm.links.resize(static_cast<std::size_t>(n), arm.links.back());
  return arm;
}

// The state (inputs are qdd for inverse, tau for forward) [rad, rad/s, ...].
struct State {
  VectorXd q, qd, x;
  explicit State(int n)
      : q(VectorXd::LinSpaced(n, 0.1, 0.3)),
        qd(VectorXd::LinSpaced(n, 0.5, -0.7)),
        x(VectorXd::LinSpaced(n, 1.0, 3.0)) {}
};

int links(const benchmark::State& st) { return static_cast<int>(st.range(0)); }

void BM_FastInverse(benchmark::State& st) {
  crossdyn::analytic::FastDynamics model(chain(links(st)));
  const State s(links(st));
  VectorXd tau(links(st));
  for (auto _ : st) {
    model.inverse(s.q, s.qd, s.x, tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}
void BM_FastForward(benchmark::State& st) {
  crossdyn::analytic::FastDynamics model(chain(links(st)));
  const State s(links(st));
  VectorXd qdd(links(st));
  for (auto _ : st) {
    model.forward(s.q, s.qd, s.x, qdd);
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
}
void BM_FastMassMatrix(benchmark::State& st) {
  crossdyn::analytic::FastDynamics model(chain(links(st)));
  const State s(links(st));
  for (auto _ : st) benchmark::DoNotOptimize(model.mass_matrix(s.q).data());
}
void BM_NewtonEulerInverse(benchmark::State& st) {
  const crossdyn::analytic::NewtonEulerT<double> model(chain(links(st)));
  const State s(links(st));
  for (auto _ : st) benchmark::DoNotOptimize(model.inverse(s.q, s.qd, s.x));
}
void BM_NewtonEulerForward(benchmark::State& st) {
  const crossdyn::analytic::NewtonEulerT<double> model(chain(links(st)));
  const State s(links(st));
  for (auto _ : st) benchmark::DoNotOptimize(model.forward(s.q, s.qd, s.x));
}
void BM_LagrangianInverse(benchmark::State& st) {
  const crossdyn::analytic::Lagrangian model(chain(links(st)));
  const State s(links(st));
  for (auto _ : st) benchmark::DoNotOptimize(model.inverse_dynamics(s.q, s.qd, s.x));
}
void BM_LagrangianForward(benchmark::State& st) {
  const crossdyn::analytic::Lagrangian model(chain(links(st)));
  const State s(links(st));
  for (auto _ : st) benchmark::DoNotOptimize(model.forward_dynamics(s.q, s.qd, s.x));
}
void BM_ClosedFormInverse(benchmark::State& st) {
  const Arm arm = chain(3);
  const State s(3);
  for (auto _ : st) {
    const auto e = crossdyn::analytic::closed_form(arm, s.q, s.qd);
    benchmark::DoNotOptimize(VectorXd(e.M * s.x + e.h + e.G));
  }
}

// N = 1, 2, 4, ..., 64 (3, the headline arm, in between).
void sizes(benchmark::internal::Benchmark* b) {
  b->ArgName("N");
  for (int n : {1, 2, 3, 4, 8, 16, 32, 64}) b->Arg(n);
}

// 0.2 s of ci.yaml's free swing (from rest at (0.3, -0.2, 0.1), samples
// every 10 ms) or driven run (from (0, 0.5, -0.5), torque held over each
// 1e-4 s) of arm3, in `precision` at `tolerance`.
void BM_Reference(benchmark::State& st, crossdyn::analytic::Precision precision, double tolerance,
                  bool driven) {
  crossdyn::analytic::ReferenceProblem p;
  p.arm = crossdyn::default_arm();
  p.precision = precision;
  p.tolerance = tolerance;
  p.q0 = driven ? Eigen::Vector3d(0.0, 0.5, -0.5) : Eigen::Vector3d(0.3, -0.2, 0.1);
  p.qd0 = Eigen::Vector3d::Zero();
  const double simulated = 0.2, interval = driven ? 1e-4 : 1e-2;
  const long count = std::lround(simulated / interval);
  for (long k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) * interval;
    p.interval.push_back(interval);
    p.torque.push_back(driven ? Eigen::Vector3d(20 * std::sin(2 * M_PI * 0.7 * t),
                                                8 * std::sin(2 * M_PI * 1.3 * t),
                                                3 * std::sin(2 * M_PI * 2.1 * t))
                              : Eigen::Vector3d::Zero());
    p.record.push_back(true);
  }
  long evaluations = 0;
  for (auto _ : st) evaluations = crossdyn::analytic::integrate_reference(p).evaluations;
  st.counters["sim_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["rhs_per_sim_s"] = static_cast<double>(evaluations) / simulated;
}

BENCHMARK(BM_FastInverse)->Name("inverse/fast")->Apply(sizes);
BENCHMARK(BM_NewtonEulerInverse)->Name("inverse/newton_euler")->Apply(sizes);
BENCHMARK(BM_LagrangianInverse)->Name("inverse/lagrangian")->Apply(sizes);
BENCHMARK(BM_ClosedFormInverse)->Name("inverse/closed_form/N:3");
BENCHMARK(BM_FastForward)->Name("forward/fast")->Apply(sizes);
BENCHMARK(BM_NewtonEulerForward)->Name("forward/newton_euler")->Apply(sizes);
BENCHMARK(BM_LagrangianForward)->Name("forward/lagrangian")->Apply(sizes);
BENCHMARK(BM_FastMassMatrix)->Name("mass_matrix/fast")->Apply(sizes);
BENCHMARK_CAPTURE(BM_Reference, free_double_1e13, crossdyn::analytic::Precision::double_precision, 1e-13,
                  false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Reference, free_long_double_1e18, crossdyn::analytic::Precision::long_double, 1e-18,
                  false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Reference, free_quad_1e20, crossdyn::analytic::Precision::quad, 1e-20, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Reference, driven_double_1e13, crossdyn::analytic::Precision::double_precision, 1e-13,
                  true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Reference, driven_long_double_1e18, crossdyn::analytic::Precision::long_double, 1e-18,
                  true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Reference, driven_quad_1e20, crossdyn::analytic::Precision::quad, 1e-20, true)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
