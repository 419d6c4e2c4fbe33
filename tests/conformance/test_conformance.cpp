// The conformance suite: written once, run for every engine variant the
// build produced (every plugin the registry finds), the analytic model
// included. An unsupported capability is a skip carrying the engine's own
// reason, never a silent pass. Tolerances: tolerances.hpp.
#include <gtest/gtest.h>

#include <random>

#include "analytic/lagrangian.hpp"
#include "conformance/tolerances.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::conformance {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

struct Case {
  std::string engine;  // canonical id
  std::string model;   // models/<model>.yaml
};

// Variants that are wrong on purpose are not held to the suite; the
// "catches" tests below show the suite failing them instead.
bool deliberately_wrong(const std::string& id) { return id == "analytic:handout"; }

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const LoadedEngine& e : Registry::instance().engines())
    for (const std::string& v : e.entry.variants) {
      const std::string id = e.entry.name + ":" + v;
      if (deliberately_wrong(id)) continue;
      for (const char* model : {"arm3", "arm2", "arm3_damped"}) cases.push_back({id, model});
    }
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<Case>& p) {
  std::string s = p.param.engine + "_" + p.param.model;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

double max_abs(const Eigen::MatrixXd& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }
double relative(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return max_abs(got - want) / std::max(1.0, max_abs(want));
}

// GTEST_SKIP returns from the function it is in, so this must be a macro
// used in the test body itself.
#define SKIP_UNLESS(capability, what) \
  if (!(capability).offered())        \
  GTEST_SKIP() << GetParam().engine << " offers no " << what << ": " << (capability).how

void PrintTo(const Case& c, std::ostream* os) { *os << c.engine << " on " << c.model; }

class Conformance : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + GetParam().model + ".yaml");
    engine = make(arm, 1e-3);
    info = engine->info();
    caps = engine->capabilities();
    reference = std::make_unique<analytic::Lagrangian>(arm);
  }
  std::unique_ptr<Engine> make(const Arm& a, double dt) const {
    EngineConfig config;
    config.dt = dt;
    return Registry::instance().create(EngineId::parse(GetParam().engine), a, config);
  }
  // A random state: angles anywhere, rates up to 3 rad/s, accelerations and
  // torques of the size the default arm sees swinging under gravity.
  Vector angles() { return rand(3.1); }
  Vector rates() { return rand(3.0); }
  Vector rand(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Vector v(arm.dof());
    for (auto& x : v) x = u(rng);
    return v;
  }

  Arm arm;
  std::unique_ptr<Engine> engine;
  EngineInfo info;
  Capabilities caps;
  std::unique_ptr<analytic::Lagrangian> reference;
  std::mt19937_64 rng{42};
  static constexpr int kStates = 20;
};

TEST_P(Conformance, BuildsAndReportsItself) {
  EXPECT_EQ(engine->dof(), arm.dof());
  EXPECT_EQ(info.id(), GetParam().engine);
  EXPECT_FALSE(info.version.empty());
  EXPECT_TRUE(info.precision == "float64" || info.precision == "float32") << info.precision;
  EXPECT_TRUE(info.coordinates == "reduced" || info.coordinates == "maximal") << info.coordinates;
  EXPECT_GT(info.integrator_order, 0);
  for (const Capability* c : {&caps.inverse_dynamics, &caps.forward_dynamics, &caps.mass_matrix, &caps.bias,
                              &caps.energy, &caps.joint_separation})
    if (c->support != Support::native) {
      EXPECT_FALSE(c->how.empty()) << "derived or none must say how or why";
    }
}

TEST_P(Conformance, StateRoundTrip) {
  for (int k = 0; k < kStates; ++k) {
    const Vector q = angles(), qd = rates();
    engine->set_state(q, qd);
    // Angles compare modulo 2π: a maximal-coordinate engine reads them back
    // from rotations, in (−π, π].
    Vector dq = engine->q() - q;
    for (auto& x : dq) x = std::remainder(x, 2 * M_PI);
    EXPECT_LT(max_abs(dq), state_tolerance(info));
    EXPECT_LT(relative(engine->qd(), qd), state_tolerance(info));
  }
}

TEST_P(Conformance, InverseDynamicsMatchesAnalytic) {
  SKIP_UNLESS(caps.inverse_dynamics, "inverse dynamics");
  const double tol = dynamics_tolerance(caps.inverse_dynamics, info);
  double worst = 0.0;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = angles(), qd = rates(), qdd = rand(10.0);
    const double err =
        relative(engine->inverse_dynamics(q, qd, qdd), reference->inverse_dynamics(q, qd, qdd));
    worst = std::max(worst, err);
    EXPECT_LT(err, tol) << "state " << k;
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST_P(Conformance, ForwardDynamicsMatchesAnalytic) {
  SKIP_UNLESS(caps.forward_dynamics, "forward dynamics");
  const double tol = dynamics_tolerance(caps.forward_dynamics, info);
  for (int k = 0; k < kStates; ++k) {
    const Vector q = angles(), qd = rates(), tau = rand(30.0);
    EXPECT_LT(relative(engine->forward_dynamics(q, qd, tau), reference->forward_dynamics(q, qd, tau)), tol)
        << "state " << k;
  }
}

TEST_P(Conformance, MassMatrixMatchesAnalytic) {
  SKIP_UNLESS(caps.mass_matrix, "mass matrix");
  const double tol = dynamics_tolerance(caps.mass_matrix, info);
  for (int k = 0; k < kStates; ++k) {
    const Vector q = angles();
    EXPECT_LT(relative(engine->mass_matrix(q), reference->mass_matrix(q)), tol) << "state " << k;
  }
}

TEST_P(Conformance, BiasMatchesAnalytic) {
  SKIP_UNLESS(caps.bias, "bias");
  const double tol = dynamics_tolerance(caps.bias, info);
  for (int k = 0; k < kStates; ++k) {
    const Vector q = angles(), qd = rates();
    EXPECT_LT(relative(engine->bias(q, qd), reference->bias(q, qd)), tol) << "state " << k;
  }
}

TEST_P(Conformance, QueriesDoNotDisturbTheState) {
  const Vector q = angles(), qd = rates();
  engine->set_state(q, qd);
  const Vector q0 = engine->q(), qd0 = engine->qd();
  const Vector x = angles(), v = rates(), a = rand(5.0);
  if (caps.inverse_dynamics.offered()) engine->inverse_dynamics(x, v, a);
  if (caps.forward_dynamics.offered()) engine->forward_dynamics(x, v, a);
  if (caps.mass_matrix.offered()) engine->mass_matrix(x);
  if (caps.bias.offered()) engine->bias(x, v);
  if (caps.energy.offered()) engine->energy();
  EXPECT_EQ(engine->q(), q0);
  EXPECT_EQ(engine->qd(), qd0);
}

TEST_P(Conformance, OneStepFromRestFollowsTheAnalyticAcceleration) {
  auto stepper = make(arm, kStepDt);
  for (int k = 0; k < 5; ++k) {
    const Vector q = angles(), zero = Vector::Zero(arm.dof());
    const Vector tau = rand(5.0);
    stepper->set_state(q, zero);
    stepper->step(tau);
    const Vector qdd = reference->forward_dynamics(q, zero, tau);
    EXPECT_LT(relative(stepper->qd() / kStepDt, qdd), one_step_tolerance()) << "state " << k;
  }
}

TEST_P(Conformance, IdenticalInputGivesIdenticalNextState) {
  auto a = make(arm, 1e-3), b = make(arm, 1e-3);
  const Vector q = angles(), qd = rates(), tau = rand(5.0);
  a->set_state(q, qd);
  b->set_state(q, qd);
  for (int k = 0; k < 10; ++k) a->step(tau), b->step(tau);
  EXPECT_EQ(a->q(), b->q());
  EXPECT_EQ(a->qd(), b->qd());
}

TEST_P(Conformance, EnergyMatchesAnalyticEnergyOfTheSameState) {
  SKIP_UNLESS(caps.energy, "energy");
  const double scale = arm.energy_scale_or_kinetic();
  for (int k = 0; k < kStates; ++k) {
    const Vector q = angles(), qd = rates();
    engine->set_state(q, qd);
    const Energy got = engine->energy();
    // The analytic energy of the state the engine actually holds (a
    // maximal-coordinate engine may round the pose).
    const Energy want = reference->energy(engine->q(), engine->qd());
    EXPECT_LT(std::abs(got.kinetic - want.kinetic) / scale, energy_tolerance(info)) << "state " << k;
    EXPECT_LT(std::abs(got.potential - want.potential) / scale, energy_tolerance(info)) << "state " << k;
  }
}

TEST_P(Conformance, JointsDoNotSeparateWhenPosed) {
  SKIP_UNLESS(caps.joint_separation, "joint separation");
  engine->set_state(angles(), rates());
  EXPECT_LT(engine->joint_separation(), 1e-12);  // metres; posed exactly, only round-off
}

TEST_P(Conformance, RefusesBadInput) {
  const int n = arm.dof();
  const Vector good = Vector::Zero(n), short_v = Vector::Zero(n - 1), long_v = Vector::Zero(n + 1);
  Vector nan_v = good;
  nan_v[0] = std::nan("");
  Vector inf_v = good;
  inf_v[n - 1] = INFINITY;
  for (const Vector* bad : std::vector<const Vector*>{&short_v, &long_v, &nan_v, &inf_v}) {
    EXPECT_THROW(engine->set_state(*bad, good), InputError);
    EXPECT_THROW(engine->set_state(good, *bad), InputError);
    EXPECT_THROW(engine->step(*bad), InputError);
    if (caps.inverse_dynamics.offered()) {
      EXPECT_THROW(engine->inverse_dynamics(good, good, *bad), InputError);
    }
    if (caps.forward_dynamics.offered()) {
      EXPECT_THROW(engine->forward_dynamics(*bad, good, good), InputError);
    }
    if (caps.mass_matrix.offered()) {
      EXPECT_THROW(engine->mass_matrix(*bad), InputError);
    }
  }
  for (double dt : {0.0, -1e-3, std::nan(""), double(INFINITY)})
    EXPECT_THROW(make(arm, dt), InputError) << dt;
  if (!caps.inverse_dynamics.offered()) {
    EXPECT_THROW(engine->inverse_dynamics(good, good, good), Unsupported);
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, Conformance, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace crossdyn::conformance
