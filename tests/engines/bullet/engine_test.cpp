// Engine `bullet` (btMultiBody, float64) and `bullet-f32` against the
// analytic Lagrangian, through the plugins as the harness loads them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/lagrangian.hpp"
#include "bullet_test_support.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::testing {
namespace {

using analytic::Lagrangian;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

// Bullet's btMultiBody reproduces the model to round-off: anything above
// this is a modelling bug (frame, offset, inertia, sign, damping). Relative to
// the largest entry of the reference (random arms reach qdd ~ 1e3 rad/s^2);
// absolute on the default arm.
constexpr double kTol = 1e-12;

std::vector<ArmCase> cases() {
  std::mt19937_64 rng(20240611);
  return {{"arm3", arm3()},
          {"random5_damped", random_arm(rng, 5, true)},
          {"random2", random_arm(rng, 2, false)},
          {"random8_damped", random_arm(rng, 8, true)}};
}

class BulletMultiBody : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(has_engine("bullet")) << registry_problems(); }
};

TEST_F(BulletMultiBody, ForwardDynamicsMatchesLagrangian) {
  for (const std::string variant : {"euler", "rk4"}) {
    for (const ArmCase& c : cases()) {
      const Lagrangian model(c.arm);
      auto engine = make_engine("bullet:" + variant, c.arm);
      std::mt19937_64 rng(7);
      double worst = 0.0, worst_abs = 0.0;
      for (int k = 0; k < 200; ++k) {
        const int n = c.arm.dof();
        const Vector q = random_vector(rng, n, M_PI), qd = random_vector(rng, n, 3.0),
                     tau = random_vector(rng, n, 20.0);
        const Vector ref = model.forward_dynamics(q, qd, tau);
        worst = std::max(worst, relative(engine->forward_dynamics(q, qd, tau), ref));
        worst_abs = std::max(worst_abs, (engine->forward_dynamics(q, qd, tau) - ref).cwiseAbs().maxCoeff());
      }
      std::printf("bullet:%s %s forward dynamics: max |qdd - qdd_ref| = %.3g rad/s^2, relative %.3g\n",
                  variant.c_str(), c.name.c_str(), worst_abs, worst);
      if (c.name == "arm3") {
        EXPECT_LT(worst_abs, kTol);
      }
      EXPECT_LT(worst, kTol) << c.name << " " << variant;
    }
  }
}

TEST_F(BulletMultiBody, DerivedInverseMassMatrixAndBiasMatchLagrangian) {
  for (const ArmCase& c : cases()) {
    const Lagrangian model(c.arm);
    auto engine = make_engine("bullet", c.arm);
    std::mt19937_64 rng(11);
    double worst_tau = 0, worst_m = 0, worst_b = 0;
    for (int k = 0; k < 100; ++k) {
      const int n = c.arm.dof();
      const Vector q = random_vector(rng, n, M_PI), qd = random_vector(rng, n, 3.0),
                   qdd = random_vector(rng, n, 5.0);
      worst_tau = std::max(
          worst_tau, relative(engine->inverse_dynamics(q, qd, qdd), model.inverse_dynamics(q, qd, qdd)));
      worst_m = std::max(worst_m, relative(engine->mass_matrix(q), model.mass_matrix(q)));
      worst_b = std::max(worst_b, relative(engine->bias(q, qd), model.bias(q, qd)));
    }
    std::printf("bullet %s: max relative error tau %.3g, M %.3g, bias %.3g\n", c.name.c_str(), worst_tau,
                worst_m, worst_b);
    EXPECT_LT(worst_tau, kTol) << c.name;
    EXPECT_LT(worst_m, kTol) << c.name;
    EXPECT_LT(worst_b, kTol) << c.name;
  }
}

TEST_F(BulletMultiBody, InverseDynamicsOfArm3ToE13) {
  const Arm arm = arm3();
  const Lagrangian model(arm);
  auto engine = make_engine("bullet", arm);
  // The reference state of docs/engine-notes (DART and Simbody agree to all digits).
  const Vector tau =
      engine->inverse_dynamics(Vector::LinSpaced(3, 0.1, 0.3), (Vector(3) << 0.5, -0.7, 0.9).finished(),
                               Vector::LinSpaced(3, 1.0, 3.0));
  const Vector expected =
      (Vector(3) << 65.869089899031479, 22.924211349240579, 4.1401236647959951).finished();
  EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-13) << tau.transpose();
}

TEST_F(BulletMultiBody, QueriesDoNotDisturbTheStepper) {
  const Arm arm = cases()[1].arm;
  const int n = arm.dof();
  for (const std::string variant : {"euler", "rk4"}) {
    auto probed = make_engine("bullet:" + variant, arm);
    auto quiet = make_engine("bullet:" + variant, arm);
    std::mt19937_64 rng(3);
    const Vector q0 = random_vector(rng, n, 1.0), qd0 = random_vector(rng, n, 1.0),
                 tau = random_vector(rng, n, 2.0);
    probed->set_state(q0, qd0);
    quiet->set_state(q0, qd0);
    for (int k = 0; k < 50; ++k) {
      probed->forward_dynamics(random_vector(rng, n, 3), random_vector(rng, n, 3), random_vector(rng, n, 3));
      probed->inverse_dynamics(random_vector(rng, n, 3), random_vector(rng, n, 3), random_vector(rng, n, 3));
      probed->mass_matrix(random_vector(rng, n, 3));
      probed->bias(random_vector(rng, n, 3), random_vector(rng, n, 3));
      probed->energy();
      probed->step(tau);
      quiet->step(tau);
      ASSERT_EQ(probed->q(), quiet->q()) << variant << " step " << k;
      ASSERT_EQ(probed->qd(), quiet->qd()) << variant << " step " << k;
    }
  }
}

// If a call took 0 or 2 internal steps (Bullet's stepSimulation(dt) default
// takes one 1/60 s step whenever 1/60 s has accumulated), the trajectory
// could not match the analytic semi-implicit Euler at the same dt.
TEST_F(BulletMultiBody, ExactlyOneStepOfDtPerCall) {
  const Arm arm = arm3();
  for (const double dt : {1e-3, 1.0 / 60.0, 0.05}) {
    auto bullet = make_engine("bullet:euler", arm, dt);
    auto reference = make_engine("analytic:euler", arm, dt);
    const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), zero = Vector::Zero(3);
    bullet->set_state(q0, zero);
    reference->set_state(q0, zero);
    const int steps = static_cast<int>(std::lround(0.5 / dt));
    for (int k = 0; k < steps; ++k) {
      bullet->step(zero);
      reference->step(zero);
    }
    const double err = (bullet->q() - reference->q()).cwiseAbs().maxCoeff();
    std::printf("bullet:euler vs analytic:euler, dt %.4g, %d calls: max |dq| = %.3g rad\n", dt, steps, err);
    EXPECT_LT(err, 2e-13) << "dt " << dt;  // round-off: measured 2.0e-15, 100x
    EXPECT_GT((bullet->q() - q0).norm(), 0.1) << "the arm did not move";
  }
}

TEST_F(BulletMultiBody, EulerMatchesAnalyticEulerToRoundOff) {
  for (const ArmCase& c : cases()) {
    const int n = c.arm.dof();
    auto bullet = make_engine("bullet:euler", c.arm, 1e-4);
    auto reference = make_engine("analytic:euler", c.arm, 1e-4);
    std::mt19937_64 rng(5);
    const Vector q0 = random_vector(rng, n, 1.0), qd0 = random_vector(rng, n, 0.5),
                 tau = random_vector(rng, n, 1.0);
    bullet->set_state(q0, qd0);
    reference->set_state(q0, qd0);
    double worst = 0.0;
    for (int k = 0; k < 5000; ++k) {  // 0.5 s
      bullet->step(tau);
      reference->step(tau);
      worst = std::max(worst, (bullet->q() - reference->q()).cwiseAbs().maxCoeff());
    }
    std::printf("bullet:euler vs analytic:euler %s, 0.5 s at dt 1e-4: %.3g rad\n", c.name.c_str(), worst);
    // Round-off, measured 2.2e-15 rad (random8_damped) over 0.5 s: 90x.
    EXPECT_LT(worst, 2e-13) << c.name;
  }
}

TEST_F(BulletMultiBody, Rk4FollowsTheReference) {
  const Arm arm = arm3();
  auto bullet = make_engine("bullet:rk4", arm, 1e-4);
  auto rk4 = make_engine("analytic:rk4", arm, 1e-4);
  auto reference = make_engine("analytic", arm, 1e-4);  // adaptive RKF78
  const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), zero = Vector::Zero(3);
  for (auto* e : {bullet.get(), rk4.get(), reference.get()}) e->set_state(q0, zero);
  double worst_ref = 0, worst_rk4 = 0;
  for (int k = 0; k < 5000; ++k) {  // 0.5 s (the CLI measurement covers 2 s)
    for (auto* e : {bullet.get(), rk4.get(), reference.get()}) e->step(zero);
    worst_ref = std::max(worst_ref, (bullet->q() - reference->q()).cwiseAbs().maxCoeff());
    worst_rk4 = std::max(worst_rk4, (bullet->q() - rk4->q()).cwiseAbs().maxCoeff());
  }
  std::printf("bullet:rk4, 0.5 s at dt 1e-4: vs reference %.3g rad, vs analytic:rk4 %.3g rad\n", worst_ref,
              worst_rk4);
  // RK4's own truncation against the RKF78 reference: measured 1.2e-14 rad
  // (1.76e-13 at dt 2e-4: 14.7x, fourth order), 3.3x. Against the same
  // scheme, round-off: measured 7.7e-16 rad, 130x.
  EXPECT_LT(worst_ref, 4e-14);
  EXPECT_LT(worst_rk4, 1e-13);
}

TEST_F(BulletMultiBody, EnergyFromLinkStatesMatchesModel) {
  for (const ArmCase& c : cases()) {
    const int n = c.arm.dof();
    const Lagrangian model(c.arm);
    auto engine = make_engine("bullet:rk4", c.arm, 1e-3);
    std::mt19937_64 rng(9);
    engine->set_state(random_vector(rng, n, 2.0), random_vector(rng, n, 2.0));
    for (int k = 0; k < 100; ++k) {
      engine->step(Vector::Zero(n));
      const Energy e = engine->energy(), ref = model.energy(engine->q(), engine->qd());
      // Round-off: measured 1.0e-15 (T, random8_damped), 8.5e-16 (U): 100x.
      ASSERT_NEAR(e.kinetic, ref.kinetic, 1e-13 * (1 + std::abs(ref.kinetic))) << c.name;
      ASSERT_NEAR(e.potential, ref.potential, 1e-13 * (1 + std::abs(ref.potential))) << c.name;
    }
  }
}

// Bullet's defaults left on would be caught: link damping 0.04 changes the
// accelerations by far more than the conformance tolerance, and drains energy.
TEST_F(BulletMultiBody, BulletDefaultLinkDampingWouldBeCaught) {
  const Arm arm = arm3();
  const Lagrangian model(arm);
  auto clean = make_engine("bullet", arm);
  const EngineInfo clean_info = clean->info();
  const Setting* s = find_setting(clean_info, "linear_damping");
  ASSERT_NE(s, nullptr);
  const std::string bullet_default = s->engine_default;  // 0.04f
  EXPECT_NEAR(std::stod(bullet_default), 0.04, 1e-8);
  auto damped = make_engine("bullet", arm, 1e-3, {{"link_damping", bullet_default}});
  EXPECT_FALSE(find_setting(damped->info(), "linear_damping")->overridden());
  EXPECT_FALSE(find_setting(damped->info(), "angular_damping")->overridden());
  EXPECT_TRUE(find_setting(clean->info(), "linear_damping")->overridden());
  EXPECT_TRUE(find_setting(clean->info(), "angular_damping")->overridden());
  EXPECT_TRUE(find_setting(clean->info(), "max_coordinate_velocity")->overridden());

  std::mt19937_64 rng(13);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const Vector q = random_vector(rng, 3, M_PI), qd = random_vector(rng, 3, 3.0), tau = Vector::Zero(3);
    worst = std::max(
        worst,
        (damped->forward_dynamics(q, qd, tau) - model.forward_dynamics(q, qd, tau)).cwiseAbs().maxCoeff());
  }
  std::printf("bullet with Bullet's default link damping 0.04: max |qdd - qdd_ref| = %.3g rad/s^2\n", worst);
  EXPECT_GT(worst, 1e6 * kTol);

  // A swinging arm loses energy, against none without the damping.
  const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), zero = Vector::Zero(3);
  auto damped_rk4 = make_engine("bullet:rk4", arm, 1e-3, {{"link_damping", bullet_default}});
  auto clean_rk4 = make_engine("bullet:rk4", arm, 1e-3);
  damped_rk4->set_state(q0, zero);
  clean_rk4->set_state(q0, zero);
  const double e0 = clean_rk4->energy().total();
  for (int k = 0; k < 2000; ++k) {
    damped_rk4->step(zero);
    clean_rk4->step(zero);
  }
  const double lost = (e0 - damped_rk4->energy().total()) / arm.energy_scale();
  const double drift = std::abs(clean_rk4->energy().total() - e0) / arm.energy_scale();
  std::printf("2 s, dt 1e-3: relative energy lost with link damping 0.04: %.3g, drift without: %.3g\n", lost,
              drift);
  EXPECT_GT(lost, 0.01);
  EXPECT_LT(drift, 2e-11);  // RK4 truncation at dt 1e-3: measured 7.2e-12, 2.8x
}

// The report decides "overridden" by value: an undamped arm leaves Bullet's
// (absent) joint damping as it is, a damped one overrides it. The text
// once carried notes in parentheses ("none (d = 0)" against "none (...is
// unused...)") and the report's audit marked the undamped case overridden.
TEST_F(BulletMultiBody, JointDampingIsOverriddenOnlyWhenTheArmIsDamped) {
  for (const char* id : {"bullet", "bullet-rigid"}) {
    EXPECT_FALSE(find_setting(make_engine(id, arm3())->info(), "joint_damping")->overridden()) << id;
    EXPECT_TRUE(find_setting(make_engine(id, cases()[1].arm)->info(), "joint_damping")->overridden()) << id;
  }
}

TEST_F(BulletMultiBody, DampedRk4DeclaresFirstOrder) {
  const EngineInfo rk4 = make_engine("bullet:rk4", arm3())->info();
  const EngineInfo damped_rk4 = make_engine("bullet:rk4", cases()[1].arm)->info();
  const EngineInfo euler = make_engine("bullet:euler", cases()[1].arm)->info();
  EXPECT_EQ(rk4.integrator_order, 4);
  EXPECT_EQ(rk4.matched_integrator, "rk4");
  EXPECT_EQ(damped_rk4.integrator_order, 1);
  EXPECT_EQ(damped_rk4.matched_integrator, "") << "the damping torque is frozen over the RK4 stages";
  EXPECT_EQ(euler.integrator_order, 1);
  EXPECT_EQ(euler.matched_integrator, "euler");
  EXPECT_EQ(make_engine("bullet-rigid", arm3())->info().matched_integrator, "");
}

TEST_F(BulletMultiBody, InfoAndErrors) {
  auto engine = make_engine("bullet", arm3());
  const EngineInfo info = engine->info();
  EXPECT_EQ(info.id(), "bullet:euler");
  EXPECT_EQ(info.version, "3.24");
  EXPECT_EQ(info.precision, "float64");
  EXPECT_EQ(info.coordinates, "reduced");
  for (const char* name : {"linear_damping", "angular_damping", "max_coordinate_velocity", "gyroscopic_term",
                           "steps_per_call", "gravity", "joint_damping", "collisions", "sleeping"})
    EXPECT_NE(find_setting(info, name), nullptr) << name;
  EXPECT_EQ(engine->capabilities().forward_dynamics.support, Support::native);
  EXPECT_EQ(engine->capabilities().inverse_dynamics.support, Support::derived);
  EXPECT_THROW(engine->joint_separation(), Unsupported);
  EXPECT_THROW(make_engine("bullet", arm3(), 1e-3, {{"link_dampin", "0"}}), InputError);
  EXPECT_THROW(make_engine("bullet", arm3(), 1e-3, {{"link_damping", "-1"}}), InputError);
  EXPECT_THROW(make_engine("bullet:implicit", arm3()), InputError);
}

TEST_F(BulletMultiBody, FastJointsAreNotClamped) {
  // Bullet clamps joint rates to 100 rad/s by default; crossdyn lifts it.
  Arm arm = arm3();
  arm.gravity = {0, 0, 0};
  arm.links.resize(1);
  auto engine = make_engine("bullet:euler", arm, 1e-4);
  engine->set_state(Vector::Zero(1), Vector::Constant(1, 150.0));
  engine->step(Vector::Constant(1, 1.0));
  EXPECT_GT(engine->qd()[0], 150.0);
  auto clamped = make_engine("bullet:euler", arm, 1e-4, {{"max_coordinate_velocity", "100"}});
  clamped->set_state(Vector::Zero(1), Vector::Constant(1, 150.0));
  clamped->step(Vector::Constant(1, 1.0));
  EXPECT_EQ(clamped->qd()[0], 100.0);
}

TEST(BulletF32, ForwardDynamicsToSinglePrecision) {
  if (!has_engine("bullet-f32")) GTEST_SKIP() << "bullet-f32 not built" << registry_problems();
  const Arm arm = arm3();
  const Lagrangian model(arm);
  auto engine = make_engine("bullet-f32", arm);
  EXPECT_EQ(engine->info().precision, "float32");
  std::mt19937_64 rng(17);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const Vector q = random_vector(rng, 3, M_PI), qd = random_vector(rng, 3, 3.0),
                 tau = random_vector(rng, 3, 20.0);
    const Vector ref = model.forward_dynamics(q, qd, tau);
    worst = std::max(worst, (engine->forward_dynamics(q, qd, tau) - ref).cwiseAbs().maxCoeff() /
                                (1.0 + ref.cwiseAbs().maxCoeff()));
  }
  std::printf("bullet-f32 forward dynamics: max relative error %.3g\n", worst);
  EXPECT_LT(worst, 5e-5);  // float round-off: measured 4.9e-7, 100x
  EXPECT_GT(worst, 1e-10) << "suspiciously exact for float32: is it really the float build?";
}

}  // namespace
}  // namespace crossdyn::testing
