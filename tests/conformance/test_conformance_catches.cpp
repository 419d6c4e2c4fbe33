// The conformance suite can fail: the same comparisons, run against engines
// given a deliberately wrong model, exceed the suite's tolerances by orders
// of magnitude. This is what "conformance green" is worth.
#include <gtest/gtest.h>

#include <random>

#include "analytic/lagrangian.hpp"
#include "conformance/tolerances.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::conformance {
namespace {

using Vector = Eigen::VectorXd;

Arm model(const char* name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}

double relative(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).cwiseAbs().maxCoeff() / std::max(1.0, want.cwiseAbs().maxCoeff());
}

std::vector<std::string> engine_ids() {
  std::vector<std::string> ids;
  for (const LoadedEngine& e : Registry::instance().engines())
    ids.push_back(e.entry.name + ":" + e.entry.default_variant);
  return ids;
}

class ConformanceCatches : public ::testing::TestWithParam<std::string> {};

// Every engine, built from the default arm with link 3 three times as wide
// (Izz_3 up by a factor 1 + 8 w²/(a² + w²) ≈ 1.05), is told apart from the
// correct analytic model by the suite's own comparisons: whichever of
// inverse dynamics, mass matrix or one step from rest the engine offers.
TEST_P(ConformanceCatches, AWrongInertiaFailsTheSuite) {
  const Arm right = model("arm3");
  Arm wrong = right;
  wrong.links[2].width *= 3.0;
  EngineConfig config;
  config.dt = kStepDt;
  auto engine = Registry::instance().create(EngineId::parse(GetParam()), wrong, config);
  if (engine->info().precision == "float32") GTEST_SKIP() << "float32 bounds are too loose for a 5% inertia";
  const analytic::Lagrangian reference(right);
  const Capabilities caps = engine->capabilities();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const Vector q = (Vector(3) << u(rng), u(rng), u(rng)).finished();
  const Vector qd = (Vector(3) << u(rng), u(rng), u(rng)).finished();
  const Vector qdd = (Vector(3) << 1.0, 2.0, 3.0).finished();
  if (caps.inverse_dynamics.offered()) {
    const double err = relative(engine->inverse_dynamics(q, qd, qdd), reference.inverse_dynamics(q, qd, qdd));
    EXPECT_GT(err, 1e3 * dynamics_tolerance(caps.inverse_dynamics, engine->info())) << err;
  }
  if (caps.mass_matrix.offered()) {
    const double err = relative(engine->mass_matrix(q), reference.mass_matrix(q));
    EXPECT_GT(err, 1e3 * dynamics_tolerance(caps.mass_matrix, engine->info())) << err;
  }
  // One step from rest with a torque on the last joint only: its
  // acceleration is set by the wrong inertia. Meant to exceed the bound of
  // OneStepFromRestFollowsTheAnalyticAcceleration.
  const Vector zero = Vector::Zero(3), tau = (Vector(3) << 0.0, 0.0, 2.0).finished();
  const Vector q_level = Vector::Zero(3);
  engine->set_state(q_level, zero);
  engine->step(tau);
  const double err = relative(engine->qd() / kStepDt, reference.forward_dynamics(q_level, zero, tau));
  EXPECT_GT(err, one_step_tolerance()) << err;
}

INSTANTIATE_TEST_SUITE_P(Engines, ConformanceCatches, ::testing::ValuesIn(engine_ids()), [](const auto& p) {
  std::string s = p.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
});

// The handout's printed 2-link equations (analytic:handout) fail the
// inverse dynamics, mass matrix and bias checks of the suite.
TEST(ConformanceCatchesHandout, PrintedEquationsFailInverseMassAndBias) {
  const Arm arm = model("arm2");
  EngineConfig config;
  auto engine = Registry::instance().create(EngineId::parse("analytic:handout"), arm, config);
  const analytic::Lagrangian reference(arm);
  const Vector q = (Vector(2) << 0.4, 0.9).finished(), qd = (Vector(2) << 1.3, -0.8).finished();
  const Vector qdd = (Vector(2) << 1.0, -2.0).finished();
  EXPECT_GT(relative(engine->inverse_dynamics(q, qd, qdd), reference.inverse_dynamics(q, qd, qdd)), 1e-3);
  EXPECT_GT(relative(engine->mass_matrix(q), reference.mass_matrix(q)), 1e-3);
  EXPECT_GT(relative(engine->bias(q, qd), reference.bias(q, qd)), 1e-3);
  // ... while gravity alone (bias at qd = 0) is printed right.
  EXPECT_LT(relative(engine->bias(q, Vector::Zero(2)), reference.gravity_torque(q)), kNativeRelative);
}

}  // namespace
}  // namespace crossdyn::conformance
