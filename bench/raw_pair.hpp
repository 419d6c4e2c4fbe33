// The adapter half of every raw-against-adapter benchmark
// (adapters/<engine>/bench_raw_step_<engine>.cpp, bench/run_all.sh): the
// timing loops through crossdyn's Engine and the gate that refuses to time
// a pair that does not compute the same thing. No engine header here: the
// raw half, which needs them, stays in each adapter's folder.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstdio>
#include <exception>
#include <functional>

#include "crossdyn/engine.hpp"

namespace crossdyn::bench {

// Steps between restarts from q0 at rest: 2 s of simulated time at dt 1e-4 s,
// as bench_engines, so no run swings far from the timed state.
constexpr long kRestart = 20000;

// Engine::step(0) per iteration, restarted from (q0, 0) every kRestart steps.
inline void time_adapter_steps(benchmark::State& st, Engine& e, const Eigen::VectorXd& q0) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q0.size());
  long k = 0;
  for (auto _ : st) {
    e.step(zero);
    if (++k % kRestart == 0) e.set_state(q0, zero);
  }
  st.SetItemsProcessed(st.iterations());
}

// Engine::inverse_dynamics(q, qd, qdd) per iteration [N m].
inline void time_adapter_inverse(benchmark::State& st, Engine& e, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  for (auto _ : st) benchmark::DoNotOptimize(e.inverse_dynamics(q, qd, qdd));
}

// main() of a raw pair: times only when `same()` says raw and adapter
// computed the same thing (it prints the difference); exit 1 otherwise, or
// when it throws, naming `who` and what differs.
inline int run_if_same(int argc, char** argv, const char* who, const char* what,
                       const std::function<bool()>& same) {
  try {
    if (!same()) {
      std::fprintf(stderr, "%s: the adapter and %s differ; not timing\n", who, what);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace crossdyn::bench
