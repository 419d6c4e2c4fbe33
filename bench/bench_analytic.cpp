// ns per call of the analytic model's inverse and forward dynamics on the
// default 3-link arm (and on longer chains, to show the O(N^4) cost of the
// Christoffel-symbol Lagrangian against O(N) Newton-Euler).
#include <benchmark/benchmark.h>

#include "analytic/closed_form.hpp"
#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "model/model_file.hpp"

namespace {

using crossdyn::Arm;
using Eigen::VectorXd;

Arm chain(int n) {
  Arm arm = crossdyn::default_arm();
  arm.links.resize(n, arm.links.back());
  return arm;
}

struct State {
  VectorXd q, qd, qdd;
  explicit State(int n)
      : q(VectorXd::LinSpaced(n, 0.1, 0.3)),
        qd(VectorXd::LinSpaced(n, 0.5, -0.7)),
        qdd(VectorXd::LinSpaced(n, 1.0, 3.0)) {}
};

void BM_LagrangianInverse(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const crossdyn::analytic::Lagrangian model(chain(n));
  const State s(n);
  for (auto _ : st) benchmark::DoNotOptimize(model.inverse_dynamics(s.q, s.qd, s.qdd));
}
void BM_LagrangianForward(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const crossdyn::analytic::Lagrangian model(chain(n));
  const State s(n);
  for (auto _ : st) benchmark::DoNotOptimize(model.forward_dynamics(s.q, s.qd, s.qdd));
}
void BM_NewtonEulerInverse(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Arm arm = chain(n);
  const State s(n);
  for (auto _ : st) benchmark::DoNotOptimize(crossdyn::analytic::newton_euler_inverse(arm, s.q, s.qd, s.qdd));
}
void BM_NewtonEulerForward(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const Arm arm = chain(n);
  const State s(n);
  for (auto _ : st) benchmark::DoNotOptimize(crossdyn::analytic::newton_euler_forward(arm, s.q, s.qd, s.qdd));
}
void BM_ClosedFormInverse3(benchmark::State& st) {
  const Arm arm = chain(3);
  const State s(3);
  for (auto _ : st) {
    const auto e = crossdyn::analytic::closed_form(arm, s.q, s.qd);
    benchmark::DoNotOptimize(VectorXd(e.M * s.qdd + e.h + e.G));
  }
}

BENCHMARK(BM_LagrangianInverse)->Arg(3)->Arg(8);
BENCHMARK(BM_LagrangianForward)->Arg(3)->Arg(8);
BENCHMARK(BM_NewtonEulerInverse)->Arg(3)->Arg(8);
BENCHMARK(BM_NewtonEulerForward)->Arg(3)->Arg(8);
BENCHMARK(BM_ClosedFormInverse3);

}  // namespace

BENCHMARK_MAIN();
