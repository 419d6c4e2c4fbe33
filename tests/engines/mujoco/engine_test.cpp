// The mujoco plugin against the analytic Lagrangian: inverse and forward
// dynamics, mass matrix, bias and energy on random states, with and without
// damping; queries leave the stepping state alone; one Euler step matches
// the analytic semi-implicit Euler step.
#include <gtest/gtest.h>

#include <random>

#include <mujoco/mujoco.h>

#include "analytic/integrators.hpp"
#include "analytic/lagrangian.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"
#include "mujoco_test_support.hpp"

namespace crossdyn {
namespace {

using Vector = Eigen::VectorXd;

using crossdyn::testing::make_engine;

Arm damped_arm() {
  Arm arm = default_arm();
  arm.name = "arm3-damped";
  arm.links[0].damping = 0.5;
  arm.links[1].damping = 0.25;
  arm.links[2].damping = 1.5;
  return arm;
}

struct States {
  explicit States(int n, unsigned seed = 7) : n_(n), rng_(seed) {}
  Vector next(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Vector v(n_);
    for (int i = 0; i < n_; ++i) v[i] = u(rng_);
    return v;
  }
  int n_;
  std::mt19937 rng_;
};

// Torques here are of order 10 N·m; MuJoCo and the Lagrangian agree to
// round-off (~1e-14), so 1e-13 leaves room only for round-off.
constexpr double kTorqueTol = 1e-13;

class MujocoVsLagrangian : public ::testing::TestWithParam<std::string> {};

TEST_P(MujocoVsLagrangian, InverseForwardMassBiasEnergy) {
  for (const Arm& arm : {default_arm(), damped_arm()}) {
    SCOPED_TRACE(arm.name + " " + GetParam());
    auto engine = make_engine(GetParam(), arm);
    const analytic::Lagrangian ref(arm);
    States states(arm.dof());
    double worst_tau = 0.0, worst_qdd = 0.0;
    for (int k = 0; k < 200; ++k) {
      const Vector q = states.next(3.14), qd = states.next(3.0), qdd = states.next(10.0);
      const Vector tau = ref.inverse_dynamics(q, qd, qdd);
      worst_tau = std::max(worst_tau, (engine->inverse_dynamics(q, qd, qdd) - tau).cwiseAbs().maxCoeff());
      worst_qdd = std::max(worst_qdd, (engine->forward_dynamics(q, qd, tau) - qdd).cwiseAbs().maxCoeff());
      EXPECT_LT((engine->mass_matrix(q) - ref.mass_matrix(q)).cwiseAbs().maxCoeff(), 1e-14);
      EXPECT_LT((engine->bias(q, qd) - ref.bias(q, qd)).cwiseAbs().maxCoeff(), kTorqueTol);
      engine->set_state(q, qd);
      const Energy e = engine->energy(), r = ref.energy(q, qd);
      EXPECT_NEAR(e.kinetic, r.kinetic, 1e-13);
      EXPECT_NEAR(e.potential, r.potential, 1e-13);
    }
    EXPECT_LT(worst_tau, kTorqueTol);
    EXPECT_LT(worst_qdd, 1e-12);  // qdd = M⁻¹ (...) loses cond(M) in round-off
    RecordProperty("worst_tau_" + arm.name, std::to_string(worst_tau));
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, MujocoVsLagrangian,
                         ::testing::Values("mujoco:euler", "mujoco:rk4", "mujoco:implicit"),
                         [](const auto& p) { return p.param.substr(p.param.find(':') + 1); });

TEST(MujocoEngine, QueriesLeaveTheStateAlone) {
  auto engine = make_engine("mujoco:rk4", default_arm());
  const Vector q0 = Vector::LinSpaced(3, 0.3, -0.2), qd0 = Vector::LinSpaced(3, 0.1, 0.5);
  engine->set_state(q0, qd0);
  const Vector zero = Vector::Zero(3);
  engine->step(zero);
  const Vector q1 = engine->q(), qd1 = engine->qd();
  // Queries on other states in between...
  engine->inverse_dynamics(Vector::Ones(3), Vector::Ones(3), Vector::Ones(3));
  engine->forward_dynamics(Vector::Ones(3), Vector::Ones(3), Vector::Ones(3));
  engine->mass_matrix(Vector::Ones(3));
  engine->bias(Vector::Ones(3), Vector::Ones(3));
  engine->energy();
  EXPECT_EQ(engine->q(), q1);
  EXPECT_EQ(engine->qd(), qd1);
  engine->step(zero);
  // ...change nothing: same as a run without them.
  auto plain = make_engine("mujoco:rk4", default_arm());
  plain->set_state(q0, qd0);
  plain->step(zero);
  plain->step(zero);
  EXPECT_EQ(engine->q(), plain->q());
  EXPECT_EQ(engine->qd(), plain->qd());
}

TEST(MujocoEngine, EulerStepIsSemiImplicitEuler) {
  // Undamped: MuJoCo's Euler is qd += h qdd(q, qd); q += h qd.
  const Arm arm = default_arm();
  const double h = 1e-3;
  auto engine = make_engine("mujoco:euler", arm, h);
  const analytic::Lagrangian ref(arm);
  Vector q = Vector::LinSpaced(3, 0.3, 0.1), qd = Vector::LinSpaced(3, -0.4, 0.7);
  const Vector tau = Vector::LinSpaced(3, 1.0, -2.0);
  engine->set_state(q, qd);
  for (int k = 0; k < 10; ++k) {
    engine->step(tau);
    analytic::semi_implicit_euler_step(
        [&](const Vector& a, const Vector& b) { return ref.forward_dynamics(a, b, tau); }, q, qd, h);
  }
  // Round-off over 10 steps: measured q 0, qd 1.5e-16 rad/s (qd: 130x).
  EXPECT_LT((engine->q() - q).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((engine->qd() - qd).cwiseAbs().maxCoeff(), 2e-14);
}

TEST(MujocoEngine, EulerTreatsDampingImplicitly) {
  // MuJoCo 2.2's Euler solves (M + h D) qdd = tau - C qd - G - D qd, then
  // qd += h qdd, q += h qd: damping is integrated implicitly, so with damping
  // mujoco:euler is not analytic:euler (both first order; they differ by
  // O(h) in qd per unit time).
  const Arm arm = damped_arm();
  const double h = 1e-3;
  auto engine = make_engine("mujoco:euler", arm, h);
  const analytic::Lagrangian ref(arm);
  const Vector q = Vector::LinSpaced(3, 0.3, 0.1), qd = Vector::LinSpaced(3, -0.4, 0.7);
  const Vector tau = Vector::LinSpaced(3, 1.0, -2.0);
  engine->set_state(q, qd);
  engine->step(tau);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3, 3);
  for (int i = 0; i < 3; ++i) D(i, i) = arm.links[i].damping;
  const Vector qdd = (ref.mass_matrix(q) + h * D).ldlt().solve(tau - ref.bias(q, qd) - D * qd);
  const Vector qd1 = qd + h * qdd, q1 = q + h * qd1;
  EXPECT_LT((engine->qd() - qd1).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((engine->q() - q1).cwiseAbs().maxCoeff(), 1e-15);
  // The explicit step differs at first order in h: measured 4.7e-3 rad/s
  // in one step (required: a third of that).
  const Vector qd_explicit = qd + h * ref.forward_dynamics(q, qd, tau);
  EXPECT_GT((engine->qd() - qd_explicit).cwiseAbs().maxCoeff(), 1.5e-3);
}

TEST(MujocoEngine, InfoAndExport) {
  auto engine = make_engine("mujoco", default_arm());
  const EngineInfo i = engine->info();
  EXPECT_EQ(i.id(), "mujoco:euler");
  EXPECT_EQ(i.version, std::string(mj_versionString()));  // "2.2.2"
  EXPECT_EQ(i.precision, "float64");
  EXPECT_EQ(i.coordinates, "reduced");
  EXPECT_EQ(i.integrator_order, 1);
  EXPECT_EQ(make_engine("mujoco:rk4", default_arm())->info().integrator_order, 4);
  const LoadedEngine* loaded = Registry::instance().find("mujoco");
  ASSERT_NE(loaded, nullptr);
  EXPECT_EQ(loaded->plugin->export_formats(), std::vector<std::string>{"mjcf"});
  EXPECT_NE(loaded->plugin->export_model("mjcf", default_arm()).find("<mujoco model=\"arm3\">"),
            std::string::npos);
  EXPECT_THROW(loaded->plugin->export_model("urdf", default_arm()), InputError);
  EngineConfig config;
  config.options["typo"] = "1";
  EXPECT_THROW(Registry::instance().create(EngineId::parse("mujoco"), default_arm(), config), InputError);
  EXPECT_THROW(make_engine("mujoco:rk45", default_arm()), InputError);
}

TEST(MujocoEngine, DivergenceIsAnError) {
  // A huge torque drives qacc past MuJoCo's bad-number threshold (1e10).
  auto engine = make_engine("mujoco:euler", default_arm());
  EXPECT_THROW(engine->step(Vector::Constant(3, 1e300)), EngineError);
}

}  // namespace
}  // namespace crossdyn
