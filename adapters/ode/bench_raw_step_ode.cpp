// Adapter overhead on ODE: the same dWorldStep through the raw ODE API and
// through crossdyn's adapter (the ode plugin, loaded by the registry as the
// harness loads it), side by side in one binary (bench/run_all.sh):
//
//   raw/step/ode:step       dWorldStep on the adapter's own world of the
//                           default arm (OdeArm, crossdyn's settings), dt 1e-4 s
//   adapter/step/ode:step   Engine::step(tau) of ode:step
//
// Same arm, state and (zero) torque; main checks that 1000 steps agree to the
// last bit before timing. ODE offers no inverse dynamics of its own (the
// adapter derives none), so there is no inverse pair. ODE headers stay in
// adapters/ode/ (this file).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/registry.hpp"
#include "frames.hpp"
#include "model/model_file.hpp"
#include "ode_arm.hpp"
#include "ode_support.hpp"
#include "raw_pair.hpp"

namespace {

using Eigen::VectorXd;
using namespace crossdyn;

constexpr double kDt = 1e-4;  // [s], bench_engines' step
const VectorXd kQ0 = Eigen::Vector3d(0.3, -0.2, 0.1), kZero = Eigen::Vector3d::Zero();
using bench::kRestart;

struct Raw {
  ode::OdeArm sim;
  Raw() : sim((ode::init_ode_once(), default_arm()), ode::WorldSettings{}) { reset(); }
  void reset() { sim.pose(ode::link_frames(default_arm(), kQ0, kZero)); }
};

std::unique_ptr<Engine> adapter() {
  EngineConfig config;
  config.dt = kDt;
  auto e = Registry::instance().create(EngineId::parse("ode:step"), default_arm(), config);
  e->set_state(kQ0, kZero);
  return e;
}

void BM_RawStep(benchmark::State& st) {
  Raw raw;
  long k = 0;
  for (auto _ : st) {
    dWorldStep(raw.sim.world(), kDt);
    if (++k % kRestart == 0) raw.reset();
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_AdapterStep(benchmark::State& st) { bench::time_adapter_steps(st, *adapter(), kQ0); }

BENCHMARK(BM_RawStep)->Name("raw/step/ode:step");
BENCHMARK(BM_AdapterStep)->Name("adapter/step/ode:step");

// The two must be the same computation: 1000 steps from the same state.
bool same_steps() {
  Raw raw;
  auto e = adapter();
  for (int k = 0; k < 1000; ++k) {
    dWorldStep(raw.sim.world(), kDt);
    e->step(kZero);
  }
  const VectorXd q = e->q();
  double diff = 0;
  for (int i = 0; i < 3; ++i)
    diff = std::max(diff, std::abs(std::remainder(q[i] - raw.sim.hinge_angle(i), 2 * std::numbers::pi)));
  std::printf("ode:step, 1000 steps of dt 1e-4 s: |adapter q - raw q| = %.3g rad\n", diff);
  return diff == 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  return crossdyn::bench::run_if_same(argc, argv, "bench_raw_step_ode", "raw dWorldStep", same_steps);
}
