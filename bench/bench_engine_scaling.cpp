// Cost against the arm's size, every engine: one step and one inverse
// dynamics call through the adapters for each model file given (written by
// `crossdyn model --links N --axis planar|spatial`, bench/run_scaling.sh).
// Benchmarks are named step/<engine>/<planar|spatial>/N:<links> and
// inverse/<engine>/<planar|spatial>/N:<links>, as bench/fit_exponents.py
// reads them. An engine that refuses an arm (planar-only formulations) is
// left out of that row, named on stderr.
//
//   ./build/bench_engine_scaling MODEL.yaml... --benchmark_repetitions=3 ...
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace {

using namespace crossdyn;

constexpr double kDt = 1e-4;     // [s], as bench_engines
constexpr long kRestart = 1000;  // steps: back to the start every 0.1 s of simulated time
constexpr double kQ0 = 0.1;      // [rad] every joint: away from the hanging rest
const std::vector<std::string> kEngines = {"mujoco:euler", "bullet:euler", "bullet-f32:euler",
                                           "ode:step",     "dart:euler",   "simbody:euler"};

std::unique_ptr<Engine> make(const std::string& id, const Arm& arm) {
  EngineConfig config;
  config.dt = kDt;
  return Registry::instance().create(EngineId::parse(id), arm, config);
}

void step(benchmark::State& st, const std::string& id, const Arm& arm) {
  auto e = make(id, arm);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(arm.dof(), kQ0),
                        zero = Eigen::VectorXd::Zero(arm.dof());
  e->set_state(q0, zero);
  long k = 0;
  try {
    for (auto _ : st) {
      e->step(zero);
      if (++k % kRestart == 0) e->set_state(q0, zero);
    }
  } catch (const std::exception& ex) {
    st.SkipWithError(ex.what());
  }
}

void inverse(benchmark::State& st, const std::string& id, const Arm& arm) {
  auto e = make(id, arm);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(arm.dof(), kQ0),
                        qd = Eigen::VectorXd::Constant(arm.dof(), 0.5),
                        qdd = Eigen::VectorXd::Constant(arm.dof(), 1.0);
  for (auto _ : st) benchmark::DoNotOptimize(e->inverse_dynamics(q, qd, qdd));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static std::vector<Arm> arms;
  for (int i = 1; i < argc; ++i) arms.push_back(load_arm_file(argv[i]));
  if (arms.empty()) {
    std::fprintf(stderr, "usage: bench_engine_scaling MODEL.yaml... [benchmark options]\n");
    return 2;
  }
  for (const Arm& arm : arms)
    for (const std::string& id : kEngines) {
      const std::string kind = arm.is_planar() ? "planar" : "spatial";
      const std::string tail = id + "/" + kind + "/N:" + std::to_string(arm.dof());
      std::unique_ptr<Engine> probe;
      try {
        probe = make(id, arm);
      } catch (const std::exception& ex) {
        std::fprintf(stderr, "%s on %s: left out (%s)\n", id.c_str(), arm.name.c_str(), ex.what());
        continue;
      }
      benchmark::RegisterBenchmark(("step/" + tail).c_str(),
                                   [id, &arm](benchmark::State& st) { step(st, id, arm); });
      if (probe->capabilities().inverse_dynamics.offered())
        benchmark::RegisterBenchmark(("inverse/" + tail).c_str(),
                                     [id, &arm](benchmark::State& st) { inverse(st, id, arm); });
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
