// Adapter overhead on DART: the same step and the same inverse dynamics
// through the raw DART API and through crossdyn's adapter (the dart plugin,
// loaded by the registry as the harness loads it), side by side in one
// binary so that the overhead is a ratio from one run (bench/run_all.sh):
//
//   raw/step/dart:euler       World::step on the adapter's own world of the
//                             default arm (make_world, dart_skeleton.cpp),
//                             dt 1e-4 s
//   adapter/step/dart:euler   Engine::step(tau) of dart:euler
//   raw/inverse/dart          Skeleton::computeInverseDynamics on a second
//                             skeleton without damping (make_skeleton, as the
//                             adapter's query skeleton), then getForces
//   adapter/inverse/dart      Engine::inverse_dynamics(q, qd, qdd)
//
// Same arm, state and (zero) torque in both; main checks that 1000 steps
// and one inverse agree to the last bit before timing. DART headers stay in
// adapters/dart/ (this file).
#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

#include "dart_skeleton.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"
#include "raw_pair.hpp"

namespace {

using Eigen::VectorXd;
using namespace crossdyn;
using namespace crossdyn::dart_adapter;

constexpr double kDt = 1e-4;  // [s], bench_engines' step
const VectorXd kQ0 = Eigen::Vector3d(0.3, -0.2, 0.1), kZero = Eigen::Vector3d::Zero();
const VectorXd kQd = Eigen::Vector3d(0.5, -0.7, 0.9), kQdd = Eigen::Vector3d(1.0, 2.0, 3.0);
using bench::kRestart;

struct Raw {
  dart::simulation::WorldPtr world = make_world(default_arm(), kDt);
  dart::dynamics::SkeletonPtr skeleton = world->getSkeleton(0);
  Raw() { reset(); }
  void reset() {
    skeleton->setPositions(kQ0);
    skeleton->setVelocities(kZero);
    skeleton->resetCommands();
  }
};

std::unique_ptr<Engine> adapter() {
  EngineConfig config;
  config.dt = kDt;
  auto e = Registry::instance().create(EngineId::parse("dart:euler"), default_arm(), config);
  e->set_state(kQ0, kZero);
  return e;
}

void BM_RawStep(benchmark::State& st) {
  Raw raw;
  long k = 0;
  for (auto _ : st) {
    raw.world->step();
    if (++k % kRestart == 0) raw.reset();
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_AdapterStep(benchmark::State& st) { bench::time_adapter_steps(st, *adapter(), kQ0); }

// The adapter's query skeleton: the arm without DART's (implicit) damping;
// the default arm is undamped, so the adapter's + D qd adds zeros.
VectorXd raw_inverse(dart::dynamics::Skeleton& s) {
  s.setPositions(kQ0);
  s.setVelocities(kQd);
  s.setAccelerations(kQdd);
  s.computeInverseDynamics(/*withExternalForces=*/false, /*withDampingForces=*/false,
                           /*withSpringForces=*/false);
  return s.getForces();
}

void BM_RawInverse(benchmark::State& st) {
  auto s = make_skeleton(default_arm(), JointDamping::none);
  for (auto _ : st) benchmark::DoNotOptimize(raw_inverse(*s));
}

void BM_AdapterInverse(benchmark::State& st) { bench::time_adapter_inverse(st, *adapter(), kQ0, kQd, kQdd); }

BENCHMARK(BM_RawStep)->Name("raw/step/dart:euler");
BENCHMARK(BM_AdapterStep)->Name("adapter/step/dart:euler");
BENCHMARK(BM_RawInverse)->Name("raw/inverse/dart");
BENCHMARK(BM_AdapterInverse)->Name("adapter/inverse/dart");

// The two must be the same computation: 1000 steps from the same state, and
// one inverse dynamics.
bool same_results() {
  Raw raw;
  auto e = adapter();
  for (int k = 0; k < 1000; ++k) {
    raw.world->step();
    e->step(kZero);
  }
  const double step_diff = (e->q() - raw.skeleton->getPositions()).cwiseAbs().maxCoeff();
  std::printf("dart:euler, 1000 steps of dt 1e-4 s: |adapter q - raw q| = %.3g rad\n", step_diff);
  auto s = make_skeleton(default_arm(), JointDamping::none);
  const double inverse_diff = (e->inverse_dynamics(kQ0, kQd, kQdd) - raw_inverse(*s)).cwiseAbs().maxCoeff();
  std::printf("dart inverse dynamics: |adapter tau - raw tau| = %.3g N·m\n", inverse_diff);
  return step_diff == 0.0 && inverse_diff == 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  return crossdyn::bench::run_if_same(argc, argv, "bench_raw_step_dart", "raw DART", same_results);
}
