// The conformance suite: written once, run for every engine variant the
// build produced (every plugin the registry finds), the analytic model
// included. An unsupported capability is a skip carrying the engine's own
// reason, never a silent pass. The comparisons are in checks.hpp (shared
// with the catches tests), their bounds in tolerances.hpp.
#include <gtest/gtest.h>

#include <random>

#include "analytic/lagrangian.hpp"
#include "conformance/checks.hpp"
#include "conformance/tolerances.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::conformance {
namespace {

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
  // Fails with the measured residual, the bound and where both come from;
  // with CROSSDYN_TOLERANCE_SCALE=0 every check prints its residual here.
  void expect_below(const char* what, const Residual& r, double bound) {
    EXPECT_LT(r.worst, bound) << what << ": worst residual " << r.worst << " at state " << r.state
                              << ", bound " << bound << " (" << to_string(engine_class(info))
                              << ", tolerances.hpp)";
    RecordProperty(std::string("worst_") + what, std::to_string(r.worst));
  }

  Arm arm;
  std::unique_ptr<Engine> engine;
  EngineInfo info;
  Capabilities caps;
  std::unique_ptr<analytic::Lagrangian> reference;
  std::mt19937_64 rng{42};  // for the few checks below that need one state only
  Vector angles() { return uniform(3.1); }
  Vector rates() { return uniform(3.0); }
  Vector uniform(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Vector v(arm.dof());
    for (auto& x : v) x = u(rng);
    return v;
  }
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
  const StateResidual r = state_residual(*engine);
  expect_below("state_q", r.q, state_q_tolerance(info));
  expect_below("state_qd", r.qd, state_qd_tolerance(info));
}

TEST_P(Conformance, InverseDynamicsMatchesAnalytic) {
  SKIP_UNLESS(caps.inverse_dynamics, "inverse dynamics");
  expect_below("inverse_dynamics", inverse_dynamics_residual(*engine, *reference),
               dynamics_tolerance(Quantity::inverse_dynamics, info));
}

TEST_P(Conformance, ForwardDynamicsMatchesAnalytic) {
  SKIP_UNLESS(caps.forward_dynamics, "forward dynamics");
  expect_below("forward_dynamics", forward_dynamics_residual(*engine, *reference),
               dynamics_tolerance(Quantity::forward_dynamics, info));
}

TEST_P(Conformance, MassMatrixMatchesAnalytic) {
  SKIP_UNLESS(caps.mass_matrix, "mass matrix");
  expect_below("mass_matrix", mass_matrix_residual(*engine, *reference),
               dynamics_tolerance(Quantity::mass_matrix, info));
}

TEST_P(Conformance, BiasMatchesAnalytic) {
  SKIP_UNLESS(caps.bias, "bias");
  expect_below("bias", bias_residual(*engine, *reference), dynamics_tolerance(Quantity::bias, info));
}

TEST_P(Conformance, QueriesDoNotDisturbTheState) {
  const Vector q = angles(), qd = rates();
  engine->set_state(q, qd);
  const Vector q0 = engine->q(), qd0 = engine->qd();
  const Vector x = angles(), v = rates(), a = uniform(5.0);
  if (caps.inverse_dynamics.offered()) engine->inverse_dynamics(x, v, a);
  if (caps.forward_dynamics.offered()) engine->forward_dynamics(x, v, a);
  if (caps.mass_matrix.offered()) engine->mass_matrix(x);
  if (caps.bias.offered()) engine->bias(x, v);
  if (caps.energy.offered()) engine->energy();
  EXPECT_EQ(engine->q(), q0);
  EXPECT_EQ(engine->qd(), qd0);
}

// One step from rest, dt and reference chosen by the engine's class
// (tolerances.hpp, one_step_plan): the analytic model stepped by the same
// scheme where one reproduces the engine's stepper, else qdd(q0).
TEST_P(Conformance, OneStepFromRestFollowsTheAnalyticAcceleration) {
  const OneStepPlan plan = one_step_plan(info);
  const Residual r = one_step_residual([&](double dt) { return make(arm, dt); }, *reference, plan);
  EXPECT_LT(r.worst, plan.tolerance) << "one step of " << plan.dt << " s against "
                                     << (plan.scheme.empty() ? "dt qdd(q0)" : "analytic " + plan.scheme)
                                     << ": worst residual " << r.worst << " at state " << r.state
                                     << ", bound " << plan.tolerance << " (" << to_string(engine_class(info))
                                     << ", " << plan.kind << ", tolerances.hpp)";
  RecordProperty("worst_one_step", std::to_string(r.worst));
}

TEST_P(Conformance, IdenticalInputGivesIdenticalNextState) {
  auto a = make(arm, 1e-3), b = make(arm, 1e-3);
  const Vector q = angles(), qd = rates(), tau = uniform(5.0);
  a->set_state(q, qd);
  b->set_state(q, qd);
  for (int k = 0; k < 10; ++k) a->step(tau), b->step(tau);
  EXPECT_EQ(a->q(), b->q());
  EXPECT_EQ(a->qd(), b->qd());
}

// The engine's energy against the analytic energy of the state the engine
// actually holds (a maximal-coordinate engine may round the pose).
TEST_P(Conformance, EnergyMatchesAnalyticEnergyOfTheSameState) {
  SKIP_UNLESS(caps.energy, "energy");
  expect_below("energy", energy_residual(*engine, *reference), energy_tolerance(info));
}

TEST_P(Conformance, JointsDoNotSeparateWhenPosed) {
  SKIP_UNLESS(caps.joint_separation, "joint separation");
  expect_below("joint_separation", joint_separation_residual(*engine), joint_separation_tolerance());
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
