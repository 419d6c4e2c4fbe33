// Adapter overhead on MuJoCo: the same step and the same inverse dynamics
// through the raw MuJoCo API and through crossdyn's adapter (the mujoco
// plugin, loaded by the registry as the harness loads it), side by side in
// one binary so that the overhead is a ratio from one run:
//
//   raw/step/mujoco:euler       mj_step on the adapter's own MJCF of the
//                               default arm (make_mjcf, Euler, dt 1e-4 s)
//   adapter/step/mujoco:euler   Engine::step(tau) of mujoco:euler
//   raw/inverse/mujoco          mj_inverse on a second mjData (as the adapter)
//   adapter/inverse/mujoco      Engine::inverse_dynamics(q, qd, qdd)
//
// Same arm, state and torque in both; main checks that 1000 steps agree to
// the last bit before timing. bench/run_all.sh prints the table
// (docs/performance.md). MuJoCo headers stay in adapters/mujoco/ (this file).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>

#include "engine/registry.hpp"
#include "mjcf.hpp"
#include "model/model_file.hpp"
#include "mujoco_support.hpp"
#include "raw_pair.hpp"

namespace {

using Eigen::VectorXd;
using namespace crossdyn;

constexpr double kDt = 1e-4;  // [s], bench_engines' step
const VectorXd kQ0 = Eigen::Vector3d(0.3, -0.2, 0.1), kZero = Eigen::Vector3d::Zero();
const VectorXd kQd = Eigen::Vector3d(0.5, -0.7, 0.9), kQdd = Eigen::Vector3d(1.0, 2.0, 3.0);
using bench::kRestart;

struct Raw {
  mujoco::ModelPtr model;
  mujoco::DataPtr data;
  Raw() {
    mujoco::MjcfOptions o;
    o.timestep = kDt;
    o.integrator = "Euler";
    o.tip_site = true;  // as the adapter compiles it
    model = mujoco::load_mjcf(mujoco::make_mjcf(default_arm(), o));
    data = mujoco::make_data(model.get());
    reset();
  }
  void reset() {
    for (int i = 0; i < 3; ++i) data->qpos[i] = kQ0[i], data->qvel[i] = 0.0, data->qfrc_applied[i] = 0.0;
    mj_forward(model.get(), data.get());
  }
};

std::unique_ptr<Engine> adapter() {
  EngineConfig config;
  config.dt = kDt;
  auto e = Registry::instance().create(EngineId::parse("mujoco:euler"), default_arm(), config);
  e->set_state(kQ0, kZero);
  return e;
}

void BM_RawStep(benchmark::State& st) {
  Raw raw;
  long k = 0;
  for (auto _ : st) {
    mj_step(raw.model.get(), raw.data.get());
    if (++k % kRestart == 0) raw.reset();
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_AdapterStep(benchmark::State& st) { bench::time_adapter_steps(st, *adapter(), kQ0); }

void BM_RawInverse(benchmark::State& st) {
  Raw raw;
  mjData* d = raw.data.get();
  for (auto _ : st) {
    for (int i = 0; i < 3; ++i) d->qpos[i] = kQ0[i], d->qvel[i] = kQd[i], d->qacc[i] = kQdd[i];
    mj_inverse(raw.model.get(), d);
    benchmark::DoNotOptimize(d->qfrc_inverse[0]);
  }
}

void BM_AdapterInverse(benchmark::State& st) { bench::time_adapter_inverse(st, *adapter(), kQ0, kQd, kQdd); }

BENCHMARK(BM_RawStep)->Name("raw/step/mujoco:euler");
BENCHMARK(BM_AdapterStep)->Name("adapter/step/mujoco:euler");
BENCHMARK(BM_RawInverse)->Name("raw/inverse/mujoco");
BENCHMARK(BM_AdapterInverse)->Name("adapter/inverse/mujoco");

// The two must be the same computation: 1000 steps from the same state.
bool same_steps() {
  Raw raw;
  auto e = adapter();
  for (int k = 0; k < 1000; ++k) {
    mj_step(raw.model.get(), raw.data.get());
    e->step(kZero);
  }
  const VectorXd q = e->q();
  double diff = 0;
  for (int i = 0; i < 3; ++i) diff = std::max(diff, std::abs(q[i] - raw.data->qpos[i]));
  std::printf("mujoco:euler, 1000 steps of dt 1e-4 s: |adapter q - raw q| = %.3g rad\n", diff);
  return diff == 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  return crossdyn::bench::run_if_same(argc, argv, "bench_raw_step_mujoco", "raw mj_step", same_steps);
}
