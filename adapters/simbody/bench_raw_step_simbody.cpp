// Adapter overhead on Simbody: the same step and the same inverse dynamics
// through the raw Simbody API and through crossdyn's adapter (the simbody
// plugin, loaded by the registry as the harness loads it), side by side in
// one binary so that the overhead is a ratio from one run
// (bench/run_all.sh):
//
//   raw/step/simbody:euler       Integrator::stepTo(dt) of the adapter's own
//                                system and integrator (ArmSystem,
//                                make_integrator: SemiExplicitEuler, fixed
//                                step 1e-4 s), the clock set back to 0
//                                before each step as the adapter does
//                                (reinitialize at Stage::Time)
//   adapter/step/simbody:euler   Engine::step(tau) of simbody:euler
//   raw/inverse/simbody          calcResidualForceIgnoringConstraints with
//                                the system's mobility and body forces at
//                                Stage::Dynamics, on a second State
//   adapter/inverse/simbody      Engine::inverse_dynamics(q, qd, qdd)
//
// Why the raw step restarts the clock too: on a running clock h =
// (t + dt) - t is off by up to ulp(t), so the raw and adapter paths would
// not be the same computation (simbody_engine.cpp). What the restart itself
// costs is the third benchmark, raw/step-running-clock/simbody:euler, which
// has no adapter pair.
//
// Same arm, state and (zero) torque; main checks that 1000 steps and one
// inverse agree to the last bit before timing. Compiled as C++17 without
// NDEBUG, as everything including Simbody's headers (CMakeLists.txt).
// Simbody headers stay in adapters/simbody/ (this file).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "engine/registry.hpp"
#include "model/model_file.hpp"
#include "raw_pair.hpp"
#include "simbody_integrators.hpp"
#include "simbody_system.hpp"

namespace {

using Eigen::VectorXd;
using namespace crossdyn;
using namespace crossdyn::simbody;

constexpr double kDt = 1e-4;  // [s], bench_engines' step
const VectorXd kQ0 = Eigen::Vector3d(0.3, -0.2, 0.1), kZero = Eigen::Vector3d::Zero();
const VectorXd kQd = Eigen::Vector3d(0.5, -0.7, 0.9), kQdd = Eigen::Vector3d(1.0, 2.0, 3.0);
using bench::kRestart;

struct Raw {
  ArmSystem system{default_arm()};
  std::unique_ptr<SimTK::Integrator> integ =
      make_integrator(find_variant("euler"), system.system(), {kDt, kDefaultAccuracy, 1});
  Raw() { reset(); }
  void reset() {
    SimTK::State s = system.default_state();
    system.set_joint_state(s, kQ0, kZero);
    integ->initialize(s);
  }
  // The adapter's step: clock back to 0, then one fixed step to t = dt. The
  // first stepTo after a (re)initialize returns at once, at the start of
  // the continuous interval; the next one takes the step.
  void step() {
    integ->updAdvancedState().updTime() = 0.0;
    integ->reinitialize(SimTK::Stage::Time, false);
    while (integ->getTime() < kDt) integ->stepTo(kDt);
  }
};

std::unique_ptr<Engine> adapter() {
  EngineConfig config;
  config.dt = kDt;
  auto e = Registry::instance().create(EngineId::parse("simbody:euler"), default_arm(), config);
  e->set_state(kQ0, kZero);
  return e;
}

void BM_RawStep(benchmark::State& st) {
  Raw raw;
  long k = 0;
  for (auto _ : st) {
    raw.step();
    if (++k % kRestart == 0) raw.reset();
  }
  st.SetItemsProcessed(st.iterations());
}

// Simbody as a plain user would step it: the clock runs on.
void BM_RawStepRunningClock(benchmark::State& st) {
  Raw raw;
  long k = 0;
  for (auto _ : st) {
    raw.integ->stepTo(raw.integ->getTime() + kDt);  // after a reset: returns once without stepping
    if (++k % kRestart == 0) raw.reset();
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_AdapterStep(benchmark::State& st) { bench::time_adapter_steps(st, *adapter(), kQ0); }

// Inverse dynamics on a State of its own, SimTK vectors made once.
struct RawInverse {
  ArmSystem system{default_arm()};
  SimTK::State s = system.default_state();
  SimTK::Vector udot{3}, residual{3};
  const SimTK::Vector& operator()() {
    for (int i = 0; i < 3; ++i) s.updQ()[i] = kQ0[i], s.updU()[i] = kQd[i], udot[i] = kQdd[i];
    system.system().realize(s, SimTK::Stage::Dynamics);
    system.matter().calcResidualForceIgnoringConstraints(
        s, system.system().getMobilityForces(s, SimTK::Stage::Dynamics),
        system.system().getRigidBodyForces(s, SimTK::Stage::Dynamics), udot, residual);
    return residual;
  }
};

void BM_RawInverse(benchmark::State& st) {
  RawInverse raw;
  for (auto _ : st) benchmark::DoNotOptimize(raw()[0]);
}

void BM_AdapterInverse(benchmark::State& st) { bench::time_adapter_inverse(st, *adapter(), kQ0, kQd, kQdd); }

BENCHMARK(BM_RawStep)->Name("raw/step/simbody:euler");
BENCHMARK(BM_AdapterStep)->Name("adapter/step/simbody:euler");
BENCHMARK(BM_RawStepRunningClock)->Name("raw/step-running-clock/simbody:euler");
BENCHMARK(BM_RawInverse)->Name("raw/inverse/simbody");
BENCHMARK(BM_AdapterInverse)->Name("adapter/inverse/simbody");

// The two must be the same computation: 1000 steps from the same state, and
// one inverse dynamics.
bool same_results() {
  Raw raw;
  auto e = adapter();
  for (int k = 0; k < 1000; ++k) {
    raw.step();
    e->step(kZero);
  }
  const double step_diff = (e->q() - raw.system.q(raw.integ->getState())).cwiseAbs().maxCoeff();
  std::printf("simbody:euler, 1000 steps of dt 1e-4 s: |adapter q - raw q| = %.3g rad\n", step_diff);
  RawInverse inverse;
  const SimTK::Vector& r = inverse();
  const VectorXd tau = e->inverse_dynamics(kQ0, kQd, kQdd);
  double inverse_diff = 0;
  for (int i = 0; i < 3; ++i) inverse_diff = std::max(inverse_diff, std::abs(tau[i] - r[i]));
  std::printf("simbody inverse dynamics: |adapter tau - raw tau| = %.3g N m\n", inverse_diff);
  return step_diff == 0.0 && inverse_diff == 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  return crossdyn::bench::run_if_same(argc, argv, "bench_raw_step_simbody", "raw Simbody", same_results);
}
