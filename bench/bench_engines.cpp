// One step of every engine variant this build has, side by side in one run
// (the default 3-link arm swinging from (0.3, -0.2, 0.1), dt = 1e-4, zero
// torque). Run:  ./build/bench_engines --benchmark_repetitions=5
//                  --benchmark_report_aggregates_only=true
// Compare ratios within one run only: the machine is shared.
#include <benchmark/benchmark.h>

#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace {

void step_engine(benchmark::State& st, const std::string& id) {
  crossdyn::EngineConfig config;
  config.dt = 1e-4;
  auto engine =
      crossdyn::Registry::instance().create(crossdyn::EngineId::parse(id), crossdyn::default_arm(), config);
  const Eigen::VectorXd q0 = (Eigen::VectorXd(3) << 0.3, -0.2, 0.1).finished(),
                        zero = Eigen::VectorXd::Zero(3);
  engine->set_state(q0, zero);
  long k = 0;
  for (auto _ : st) {
    engine->step(zero);
    // Restart every 2 s of simulated time so every engine steps the same motion.
    if (++k % 20000 == 0) engine->set_state(q0, zero);
  }
  st.SetItemsProcessed(st.iterations());
}

}  // namespace

int main(int argc, char** argv) {
  for (const crossdyn::LoadedEngine& e : crossdyn::Registry::instance().engines())
    for (const std::string& v : e.entry.variants) {
      if (v == "handout") continue;  // 2 links only
      const std::string id = e.entry.name + ":" + v;
      benchmark::RegisterBenchmark(("step/" + id).c_str(),
                                   [id](benchmark::State& st) { step_engine(st, id); });
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
