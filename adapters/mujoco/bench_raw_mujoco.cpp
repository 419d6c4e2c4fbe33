// Raw MuJoCo against the analytic model, side by side in one binary so the
// ratios come from one run on one (shared, noisy) machine:
//
//   mujoco/inverse   mj_inverse on models/arm3.xml            (qfrc_inverse)
//   mujoco/forward   mj_forward on models/arm3.xml            (qacc)
//   analytic/...     the same arm (models/arm3.yaml) and state through
//                    crossdyn's analytic model: the fast dynamics
//                    (src/analytic/fast_dynamics), the Newton–Euler
//                    (newton_euler.hpp) and the Lagrangian.
//
// Every call computes from scratch: MuJoCo from qpos/qvel (and qacc or
// qfrc_applied), the analytic model from (q, qd, qdd or tau). Before timing,
// main checks that both give the same numbers (the same arm and state), and
// prints the differences. Run (docs/performance.md):
//
//   ./build/bench_raw_mujoco --benchmark_repetitions=5 --benchmark_min_time=0.2
//                            --benchmark_report_aggregates_only=true
//
// MuJoCo headers stay in adapters/mujoco/ (this file); the analytic model is
// reached through its own headers.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "analytic/fast_dynamics.hpp"
#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "model/model_file.hpp"

namespace {

using Eigen::VectorXd;

const std::string kModels = std::string(CROSSDYN_SOURCE_DIR) + "/models/";

// The state every benchmark uses (3 links) [rad, rad/s, rad/s², N·m].
const VectorXd kQ = Eigen::Vector3d(0.1, 0.2, 0.3), kQd = Eigen::Vector3d(0.5, -0.7, 0.9),
               kQdd = Eigen::Vector3d(1.0, 2.0, 3.0), kTau = Eigen::Vector3d(4.0, -1.0, 0.5);

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

struct Mujoco {
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;
  Mujoco() {
    char error[1000] = "";
    model.reset(mj_loadXML((kModels + "arm3.xml").c_str(), nullptr, error, sizeof error));
    if (!model) throw std::runtime_error("models/arm3.xml: " + std::string(error));
    data.reset(mj_makeData(model.get()));
    for (int i = 0; i < 3; ++i) {
      data->qpos[i] = kQ[i];
      data->qvel[i] = kQd[i];
      data->qacc[i] = kQdd[i];
      data->qfrc_applied[i] = kTau[i];
    }
  }
};

const crossdyn::Arm& arm3() {
  static const crossdyn::Arm arm = crossdyn::load_arm_file(kModels + "arm3.yaml");
  return arm;
}

void BM_MujocoInverse(benchmark::State& st) {
  Mujoco mj;
  for (auto _ : st) {
    mj_inverse(mj.model.get(), mj.data.get());
    benchmark::DoNotOptimize(mj.data->qfrc_inverse[0]);
  }
}
void BM_MujocoForward(benchmark::State& st) {
  Mujoco mj;
  // models/arm3.xml enables energy (the adapter reads d->energy); range 0
  // times mj_forward without it too, which the analytic forward never computes.
  if (st.range(0) == 0) mj.model->opt.enableflags &= ~mjENBL_ENERGY;
  for (auto _ : st) {
    mj_forward(mj.model.get(), mj.data.get());
    benchmark::DoNotOptimize(mj.data->qacc[0]);
  }
}

void BM_FastInverse(benchmark::State& st) {
  crossdyn::analytic::FastDynamics fast(arm3());
  VectorXd tau(3);
  for (auto _ : st) {
    fast.inverse(kQ, kQd, kQdd, tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}
void BM_FastForward(benchmark::State& st) {
  crossdyn::analytic::FastDynamics fast(arm3());
  VectorXd qdd(3);
  for (auto _ : st) {
    fast.forward(kQ, kQd, kTau, qdd);
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
}
void BM_NewtonEulerInverse(benchmark::State& st) {
  const crossdyn::analytic::NewtonEulerT<double> model(arm3());
  for (auto _ : st) benchmark::DoNotOptimize(model.inverse(kQ, kQd, kQdd));
}
void BM_NewtonEulerForward(benchmark::State& st) {
  const crossdyn::analytic::NewtonEulerT<double> model(arm3());
  for (auto _ : st) benchmark::DoNotOptimize(model.forward(kQ, kQd, kTau));
}
void BM_LagrangianInverse(benchmark::State& st) {
  const crossdyn::analytic::Lagrangian model(arm3());
  for (auto _ : st) benchmark::DoNotOptimize(model.inverse_dynamics(kQ, kQd, kQdd));
}
void BM_LagrangianForward(benchmark::State& st) {
  const crossdyn::analytic::Lagrangian model(arm3());
  for (auto _ : st) benchmark::DoNotOptimize(model.forward_dynamics(kQ, kQd, kTau));
}

BENCHMARK(BM_MujocoInverse)->Name("mujoco/inverse/mj_inverse");
BENCHMARK(BM_FastInverse)->Name("analytic/inverse/fast");
BENCHMARK(BM_NewtonEulerInverse)->Name("analytic/inverse/newton_euler");
BENCHMARK(BM_LagrangianInverse)->Name("analytic/inverse/lagrangian");
BENCHMARK(BM_MujocoForward)->Name("mujoco/forward/mj_forward")->ArgName("energy")->Arg(1)->Arg(0);
BENCHMARK(BM_FastForward)->Name("analytic/forward/fast");
BENCHMARK(BM_NewtonEulerForward)->Name("analytic/forward/newton_euler");
BENCHMARK(BM_LagrangianForward)->Name("analytic/forward/lagrangian");

// Same arm, same state: the answers must agree before their times mean
// anything (round-off: measured 3.6e-15 N·m and 3.1e-14 rad/s² on arm3).
bool same_answers() {
  Mujoco mj;
  mj_inverse(mj.model.get(), mj.data.get());
  crossdyn::analytic::FastDynamics fast(arm3());
  const VectorXd tau = fast.inverse(kQ, kQd, kQdd);
  double dtau = 0, dqdd = 0;
  for (int i = 0; i < 3; ++i) dtau = std::max(dtau, std::abs(mj.data->qfrc_inverse[i] - tau[i]));
  mj_forward(mj.model.get(), mj.data.get());
  const VectorXd qdd = fast.forward(kQ, kQd, kTau);
  for (int i = 0; i < 3; ++i) dqdd = std::max(dqdd, std::abs(mj.data->qacc[i] - qdd[i]));
  std::printf(
      "arm3, q = (0.1, 0.2, 0.3), qd = (0.5, -0.7, 0.9): |mj_inverse - fast inverse| = %.2g N·m, "
      "|mj_forward - fast forward| = %.2g rad/s^2\n",
      dtau, dqdd);
  return dtau < 1e-12 && dqdd < 1e-12;
}

}  // namespace

int main(int argc, char** argv) {
  if (!same_answers()) {
    std::fprintf(stderr, "bench_raw_mujoco: MuJoCo and the analytic model disagree on arm3; not timing\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
