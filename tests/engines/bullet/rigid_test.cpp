// Engine `bullet-rigid`: btRigidBody links and hinge constraints.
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

class BulletRigid : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(has_engine("bullet-rigid")) << registry_problems(); }
};

TEST_F(BulletRigid, SetStateRoundTripsWithTheContractsSigns) {
  std::mt19937_64 rng(1);
  const Arm arm = random_arm(rng, 5);
  const Lagrangian model(arm);
  auto engine = make_engine("bullet-rigid", arm);
  for (int k = 0; k < 20; ++k) {
    // Angles beyond +-pi too: the accumulated hinge angle keeps them.
    const Vector q = random_vector(rng, 5, 5.0), qd = random_vector(rng, 5, 3.0);
    engine->set_state(q, qd);
    EXPECT_LT((engine->q() - q).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((engine->qd() - qd).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT(engine->joint_separation(), 1e-14);
    // Bodies are posed consistently: their energy is the model's.
    const Energy e = engine->energy(), ref = model.energy(q, qd);
    EXPECT_NEAR(e.kinetic, ref.kinetic, 1e-12 * (1 + ref.kinetic));
    EXPECT_NEAR(e.potential, ref.potential, 1e-12 * (1 + std::abs(ref.potential)));
  }
}

TEST_F(BulletRigid, OffersNoAccelerationsAndSaysWhy) {
  auto engine = make_engine("bullet-rigid", arm3());
  const Capabilities c = engine->capabilities();
  for (const Capability* cap : {&c.inverse_dynamics, &c.forward_dynamics, &c.mass_matrix, &c.bias}) {
    EXPECT_EQ(cap->support, Support::none);
    EXPECT_NE(cap->how.find("velocity-level"), std::string::npos);
  }
  EXPECT_EQ(c.energy.support, Support::native);
  EXPECT_EQ(c.joint_separation.support, Support::native);
  const Vector z = Vector::Zero(3);
  EXPECT_THROW(engine->inverse_dynamics(z, z, z), Unsupported);
  EXPECT_THROW(engine->forward_dynamics(z, z, z), Unsupported);
  EXPECT_THROW(engine->mass_matrix(z), Unsupported);
  EXPECT_EQ(engine->info().coordinates, "maximal");
  EXPECT_EQ(engine->info().id(), "bullet-rigid:sequential-impulse");
}

TEST_F(BulletRigid, FollowsTheReferenceOverAShortHorizon) {
  const Arm arm = arm3();
  auto rigid = make_engine("bullet-rigid", arm, 1e-4);
  auto euler = make_engine("analytic:euler", arm, 1e-4);
  const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), zero = Vector::Zero(3);
  rigid->set_state(q0, zero);
  euler->set_state(q0, zero);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 0.2 s
    rigid->step(zero);
    euler->step(zero);
    worst = std::max(worst, (rigid->q() - euler->q()).cwiseAbs().maxCoeff());
  }
  std::printf("bullet-rigid vs analytic:euler, 0.2 s at dt 1e-4: max |dq| = %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-2);
  EXPECT_GT((rigid->q() - q0).norm(), 0.05);
}

TEST_F(BulletRigid, TorquesActWithTheContractsSigns) {
  // Without gravity, a positive torque on joint 2 spins link 2 counter-
  // clockwise relative to link 1 and pushes link 1 back.
  Arm arm = arm3();
  arm.gravity = {0, 0, 0};
  auto rigid = make_engine("bullet-rigid", arm, 1e-4);
  auto model = make_engine("analytic:euler", arm, 1e-4);
  const Vector tau = (Vector(3) << 0.0, 1.0, 0.0).finished();
  for (int k = 0; k < 100; ++k) {
    rigid->step(tau);
    model->step(tau);
  }
  std::printf("bullet-rigid qd after 0.01 s of tau_2 = 1: %s (model %s)\n",
              ::testing::PrintToString(rigid->qd()).c_str(), ::testing::PrintToString(model->qd()).c_str());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(rigid->qd()[i], model->qd()[i], 1e-3 * model->qd().norm()) << i;
}

TEST_F(BulletRigid, JointAnglesUnwrapPastPi) {
  Arm arm = arm3();
  arm.gravity = {0, 0, 0};
  auto engine = make_engine("bullet-rigid", arm, 1e-3);
  engine->set_state(Vector::Zero(3), (Vector(3) << 10.0, 0.0, 0.0).finished());
  for (int k = 0; k < 2000; ++k) engine->step(Vector::Zero(3));  // 2 s at 10 rad/s: over three turns
  // A wrapped angle would be off by a multiple of 2 pi; the solver's drift is ~1e-2.
  std::printf("bullet-rigid spinning at 10 rad/s for 2 s: q = %s\n",
              ::testing::PrintToString(engine->q()).c_str());
  EXPECT_NEAR(engine->q()[0], 20.0, 0.1);
  EXPECT_NEAR(engine->q()[1], 0.0, 0.1);
}

TEST_F(BulletRigid, SettingsAreAudited) {
  auto engine = make_engine("bullet-rigid", arm3(), 1e-3, {{"iterations", "50"}});
  const EngineInfo info = engine->info();
  const Setting* it = find_setting(info, "solver_iterations");
  ASSERT_NE(it, nullptr);
  EXPECT_EQ(it->value, "50");
  EXPECT_EQ(it->engine_default, "10");
  for (const char* name : {"erp", "global_cfm", "split_impulse", "gyroscopic", "linear_damping",
                           "angular_damping", "sleeping", "steps_per_call", "gravity", "collisions"})
    EXPECT_NE(find_setting(info, name), nullptr) << name;
  EXPECT_TRUE(find_setting(info, "sleeping")->overridden());
  EXPECT_THROW(make_engine("bullet-rigid", arm3(), 1e-3, {{"iterations", "0"}}), InputError);
  EXPECT_THROW(make_engine("bullet-rigid", arm3(), 1e-3, {{"iteration", "10"}}), InputError);
  EXPECT_THROW(make_engine("bullet-rigid:pgs", arm3()), InputError);
}

// The figures for the report: energy drift over 10 s and the largest joint
// separation, at dt = 1e-3 and 1e-4, default solver settings.
TEST_F(BulletRigid, EnergyDriftAndJointSeparationFigures) {
  const Arm arm = arm3();
  const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), zero = Vector::Zero(3);
  for (const double dt : {1e-3, 1e-4}) {
    auto engine = make_engine("bullet-rigid", arm, dt);
    engine->set_state(q0, zero);
    const double e0 = engine->energy().total();
    double drift = 0.0, separation = 0.0;
    const long steps = std::lround(10.0 / dt);
    for (long k = 0; k < steps; ++k) {
      engine->step(zero);
      drift = std::max(drift, std::abs(engine->energy().total() - e0) / arm.energy_scale());
      separation = std::max(separation, engine->joint_separation());
    }
    std::printf(
        "bullet-rigid arm3 q0 (0.3,-0.2,0.1), 10 s at dt %.0e: max |E-E0|/energy_scale = %.3g, "
        "max joint separation = %.3g m\n",
        dt, drift, separation);
    RecordProperty("drift_dt" + std::to_string(dt), std::to_string(drift));
    // Loose guards: the arm stays together and keeps most of its energy.
    EXPECT_LT(drift, 0.1) << dt;
    EXPECT_LT(separation, 1e-2) << dt;
  }
}

}  // namespace
}  // namespace crossdyn::testing
