// Adapter overhead on Bullet's btMultiBody: the same step through the raw
// Bullet API and through crossdyn's adapter (the bullet plugin, dlopen'ed as
// the harness loads it), side by side in one binary (bench/run_all.sh):
//
//   raw/step/bullet:euler       btMultiBodyDynamicsWorld::stepSimulation(dt, 0)
//                               on the default arm built as the adapter
//                               builds it (MultiBodyEngine::build), dt 1e-4 s
//   adapter/step/bullet:euler   Engine::step(tau) of bullet:euler
//
// Compiled twice, as multibody_engine.cpp is: bench_raw_step_bullet against
// the float64 Bullet, bench_raw_step_bullet_f32 (CROSSDYN_BULLET_F32) against
// the float one, with names bullet-f32:euler. Each binary links one Bullet
// build and opens only the plugin built against the same one
// (plugins/crossdyn-bullet.so or crossdyn-bullet-f32.so), never the
// Registry, which would dlopen both: the float plugin's Bullet symbols would
// bind to the float64 library this executable already has in its global
// scope (engine-notes: their C++ symbols collide).
//
// The adapter builds its world inside a class of multibody_engine.cpp, so
// the raw world below repeats that construction call for call; main checks
// that 1000 raw and adapter steps agree to the last bit before timing, which
// is what holds the two to the same arm. No inverse pair: the adapter's
// inverse dynamics is derived from Bullet's forward dynamics (n + 1 ABA
// solves), not a Bullet routine, and Debian ships no btInverseDynamics
// (MultiBodyTree) headers (engine-notes). Bullet headers stay in
// adapters/bullet/ (this file).
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "bullet_common.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"
#include "raw_pair.hpp"

namespace {

using Eigen::VectorXd;
using namespace crossdyn;

constexpr double kDt = 1e-4;  // [s], bench_engines' step
const VectorXd kQ0 = Eigen::Vector3d(0.3, -0.2, 0.1), kZero = Eigen::Vector3d::Zero();
using bench::kRestart;
#ifdef CROSSDYN_BULLET_F32
constexpr const char* kPlugin = "crossdyn-bullet-f32.so";
#define ENGINE_ID "bullet-f32:euler"
#else
constexpr const char* kPlugin = "crossdyn-bullet.so";
#define ENGINE_ID "bullet:euler"
#endif

// The adapter's world (MultiBodyEngine::build, variant euler, no options:
// link damping 0, rate clamp 1e30 rad/s, gyroscopic term on), without its
// tick counter.
struct Raw {
  const Arm arm = default_arm();
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::unique_ptr<btMultiBody> body;

  Raw() {
    const int n = arm.dof();
    world.setGravity(bullet::to_bt(arm.gravity));
    body = std::make_unique<btMultiBody>(n, btScalar(1), btVector3(1, 1, 1), /*fixedBase=*/true,
                                         /*canSleep=*/false);
    body->setBasePos(btVector3(0, 0, 0));
    body->setWorldToBaseRot(btQuaternion(0, 0, 0, 1));
    for (int i = 0; i < n; ++i) {
      const Link& l = arm.links[i];
      const btVector3 parent_com_to_pivot(i == 0 ? btScalar(0) : btScalar(0.5 * arm.links[i - 1].length), 0,
                                          0);
      const btVector3 pivot_to_com(btScalar(0.5 * l.length), 0, 0);
      const btVector3 inertia(btScalar(l.ixx()), btScalar(l.iyy()), btScalar(l.izz()));
      body->setupRevolute(i, btScalar(l.mass), inertia, i - 1, btQuaternion(0, 0, 0, 1),
                          bullet::to_bt(l.axis), parent_com_to_pivot, pivot_to_com,
                          /*disableParentCollision=*/true);
    }
    body->finalizeMultiDof();
    body->setLinearDamping(0);
    body->setAngularDamping(0);
    body->setMaxCoordinateVelocity(btScalar(1e30));
    body->setUseGyroTerm(true);
    body->useRK4Integration(false);
    body->setCanSleep(false);
    body->setHasSelfCollision(false);
    world.addMultiBody(body.get());
    reset();
  }
  ~Raw() { world.removeMultiBody(body.get()); }
  Raw(const Raw&) = delete;
  Raw& operator=(const Raw&) = delete;
  void reset() {
    for (int i = 0; i < arm.dof(); ++i) {
      body->setJointPos(i, btScalar(kQ0[i]));
      body->setJointVel(i, btScalar(0));
    }
    body->clearForcesAndTorques();
  }
  void step() { world.stepSimulation(btScalar(kDt), 0); }  // one internal step of exactly dt
};

std::unique_ptr<Engine> adapter() {
  static const Plugin* plugin = open_plugin(executable_dir() + "/plugins/" + kPlugin);
  EngineConfig config;
  config.dt = kDt;
  config.variant = "euler";
  auto e = plugin->create(bullet::kMultiBodyName, default_arm(), config);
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

void BM_AdapterStep(benchmark::State& st) { bench::time_adapter_steps(st, *adapter(), kQ0); }

BENCHMARK(BM_RawStep)->Name("raw/step/" ENGINE_ID);
BENCHMARK(BM_AdapterStep)->Name("adapter/step/" ENGINE_ID);

// The two must be the same computation: 1000 steps from the same state.
bool same_steps() {
  Raw raw;
  auto e = adapter();
  for (int k = 0; k < 1000; ++k) {
    raw.step();
    e->step(kZero);
  }
  const VectorXd q = e->q();
  double diff = 0;
  for (int i = 0; i < 3; ++i) diff = std::max(diff, std::abs(q[i] - double(raw.body->getJointPos(i))));
  std::printf(ENGINE_ID ", 1000 steps of dt 1e-4 s: |adapter q - raw q| = %.3g rad\n", diff);
  return diff == 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  return crossdyn::bench::run_if_same(argc, argv, "bench_raw_step " ENGINE_ID, "raw stepSimulation",
                                      same_steps);
}
