// Engine `bullet-rigid`: btRigidBody links and hinge constraints.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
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
    // Round-off: measured q 1.8e-15 rad, qd 8.9e-16 rad/s, gap 2.6e-16 m.
    const Vector q = random_vector(rng, 5, 5.0), qd = random_vector(rng, 5, 3.0);
    engine->set_state(q, qd);
    EXPECT_LT((engine->q() - q).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((engine->qd() - qd).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT(engine->joint_separation(), 1e-14);
    // Bodies are posed consistently: their energy is the model's, to
    // round-off (measured 6.2e-16 relative for T, 2.4e-16 for U; 160x).
    const Energy e = engine->energy(), ref = model.energy(q, qd);
    EXPECT_NEAR(e.kinetic, ref.kinetic, 1e-13 * (1 + ref.kinetic));
    EXPECT_NEAR(e.potential, ref.potential, 1e-13 * (1 + std::abs(ref.potential)));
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
  // Truncation: Euler on bodies and Euler on joints differ at O(dt);
  // measured 2.6e-5 rad, 3x.
  EXPECT_LT(worst, 8e-5);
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
  // Measured 6.4e-10 rad/s apart (4.2e-9 of |qd|: O(dt) of body against
  // joint Euler); a sign error would be 100% off. 3x.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(rigid->qd()[i], model->qd()[i], 1.3e-8 * model->qd().norm()) << i;
}

TEST_F(BulletRigid, JointAnglesUnwrapPastPi) {
  Arm arm = arm3();
  arm.gravity = {0, 0, 0};
  auto engine = make_engine("bullet-rigid", arm, 1e-3);
  engine->set_state(Vector::Zero(3), (Vector(3) << 10.0, 0.0, 0.0).finished());
  for (int k = 0; k < 2000; ++k) engine->step(Vector::Zero(3));  // 2 s at 10 rad/s: over three turns
  // A wrapped angle would be off by a multiple of 2 pi. The solver's drift:
  // measured 1.19e-2 rad on joint 1, 2.8e-6 and 9.9e-6 rad on joints 2 and
  // 3 (bounds 3x).
  std::printf("bullet-rigid spinning at 10 rad/s for 2 s: q = %s\n",
              ::testing::PrintToString(engine->q()).c_str());
  EXPECT_NEAR(engine->q()[0], 20.0, 0.036);
  EXPECT_NEAR(engine->q()[1], 0.0, 3e-5);
  EXPECT_NEAR(engine->q()[2], 0.0, 3e-5);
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
// separation, at dt = 1e-3 and 1e-4, default solver settings. Truncation and
// constraint drift: bounds 3x the measured figures.
TEST_F(BulletRigid, EnergyDriftAndJointSeparationFigures) {
  const Arm arm = arm3();
  const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), zero = Vector::Zero(3);
  struct Case {
    double dt;
    double drift;       // measured max |E - E0| / energy_scale over 10 s
    double separation;  // measured largest joint separation [m]
  };
  for (const Case& c : {Case{1e-3, 1.26e-2, 1.11e-3}, Case{1e-4, 1.52e-4, 1.34e-5}}) {
    auto engine = make_engine("bullet-rigid", arm, c.dt);
    engine->set_state(q0, zero);
    const double e0 = engine->energy().total();
    double drift = 0.0, separation = 0.0;
    const long steps = std::lround(10.0 / c.dt);
    for (long k = 0; k < steps; ++k) {
      engine->step(zero);
      drift = std::max(drift, std::abs(engine->energy().total() - e0) / arm.energy_scale());
      separation = std::max(separation, engine->joint_separation());
    }
    std::printf(
        "bullet-rigid arm3 q0 (0.3,-0.2,0.1), 10 s at dt %.0e: max |E-E0|/energy_scale = %.3g, "
        "max joint separation = %.3g m\n",
        c.dt, drift, separation);
    RecordProperty("drift_dt" + std::to_string(c.dt), std::to_string(drift));
    EXPECT_LT(drift, 3.0 * c.drift) << c.dt;
    EXPECT_LT(separation, 3.0 * c.separation) << c.dt;
  }
}

// One step from rest: qd1 / dt against the analytic acceleration, five
// random states and torques, dt = 1e-3.
double one_step_error(const Arm& arm, std::map<std::string, std::string> options) {
  const Lagrangian nominal(arm3());
  auto engine = make_engine("bullet-rigid", arm, 1e-3, std::move(options));
  std::mt19937_64 rng(3);
  double worst = 0.0;
  for (int k = 0; k < 5; ++k) {
    const Vector q0 = random_vector(rng, 3, 3.0), tau = random_vector(rng, 3, 5.0), zero = Vector::Zero(3);
    engine->set_state(q0, zero);
    engine->step(tau);
    const Vector qdd = nominal.forward_dynamics(q0, zero, tau);
    worst = std::max(
        worst, (engine->qd() / 1e-3 - qdd).cwiseAbs().maxCoeff() / std::max(1.0, qdd.cwiseAbs().maxCoeff()));
  }
  return worst;
}

// The conformance suite's one-step residual of bullet-rigid, 6.7e-4 at any
// dt, is Bullet's 10 sequential-impulse iterations not converging, not an
// adapter error (measured here: 1.0e-3 by default). With 100 iterations and
// erp = 0 (erp feeds the round-off gaps of the posed anchors back as
// velocity) the step is the analytic acceleration to round-off (measured
// 1.7e-15; bound 120x), and a gravity error of 1e-9 shows (1.1e-9).
TEST_F(BulletRigid, OneStepFromRestIsTheAnalyticAccelerationOnceTheSolverConverges) {
  const std::map<std::string, std::string> converged = {{"iterations", "100"}, {"erp", "0"}};
  const double by_default = one_step_error(arm3(), {});
  const double exact = one_step_error(arm3(), converged);
  Arm wrong = arm3();
  for (double& g : wrong.gravity) g *= 1.0 + 1e-9;
  const double wrong_g = one_step_error(wrong, converged);
  std::printf(
      "bullet-rigid one step from rest vs qdd: default solver %.3g, 100 iterations erp 0 %.3g, "
      "same with g off by 1e-9 %.3g\n",
      by_default, exact, wrong_g);
  EXPECT_GT(by_default, 1e-4) << "Bullet's default solver converged: revisit tolerances.hpp";
  EXPECT_LT(exact, 2e-13);  // round-off
  EXPECT_GT(wrong_g, 2e-13);
}

// The conformance suite's one-step bound for maximal coordinates cannot see
// a 0.1% gravity error (tests/conformance/tolerances.hpp). A trajectory
// with Bullet's default solver does: 0.5 s from q0 = (0.3, -0.2, 0.1) at
// rest, dt = 1e-4, against analytic:euler on the nominal arm. The right arm
// stays within 8.54e-5 rad (Euler on bodies against Euler on joints, O(dt);
// bound 3x); g off by 0.1% puts it 1.3e-3 rad away. The analytic energy of
// the nominal arm along Bullet's path drifts by 1.28e-4 of energy_scale
// (bound 3x) against 7.0e-4 and 9.1e-4 with g off by +-0.1%.
struct PathError {
  double joints = 0.0;  // max |q - q_ref| [rad]
  double energy = 0.0;  // max |E_nominal(q, qd) - E_nominal(q0, 0)| / energy_scale
};

// energy = false skips the energy (the finer-step runs only need joints).
PathError path_error(const Arm& arm, double dt, double duration, bool energy = true) {
  const Arm nominal = arm3();
  const Lagrangian model(nominal);
  const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), zero = Vector::Zero(3);
  auto rigid = make_engine("bullet-rigid", arm, dt);
  auto euler = make_engine("analytic:euler", nominal, dt);
  rigid->set_state(q0, zero);
  euler->set_state(q0, zero);
  const double e0 = model.energy(q0, zero).total();
  PathError err;
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) {
    rigid->step(zero);
    euler->step(zero);
    err.joints = std::max(err.joints, (rigid->q() - euler->q()).cwiseAbs().maxCoeff());
    if (!energy) continue;
    err.energy = std::max(
        err.energy, std::abs(model.energy(rigid->q(), rigid->qd()).total() - e0) / nominal.energy_scale());
  }
  return err;
}

Arm with_gravity_scaled(double factor) {
  Arm a = arm3();
  for (double& g : a.gravity) g *= factor;
  return a;
}

TEST_F(BulletRigid, TrajectoryAndEnergyCatchATenthOfAPercentOfGravity) {
  const double joint_bound = 3.0 * 8.54e-5, energy_bound = 3.0 * 1.28e-4;
  const PathError right = path_error(arm3(), 1e-4, 0.5);
  const PathError heavy = path_error(with_gravity_scaled(1.001), 1e-4, 0.5);
  const PathError light = path_error(with_gravity_scaled(0.999), 1e-4, 0.5);
  std::printf(
      "bullet-rigid, 0.5 s at dt 1e-4 vs analytic:euler: max |dq| %.3g rad (g +0.1%%: %.3g, -0.1%%: %.3g); "
      "energy drift %.3g (%.3g, %.3g)\n",
      right.joints, heavy.joints, light.joints, right.energy, heavy.energy, light.energy);
  EXPECT_LT(right.joints, joint_bound);
  EXPECT_LT(right.energy, energy_bound);
  for (const PathError& wrong : {heavy, light}) {
    EXPECT_GT(wrong.joints, joint_bound);
    EXPECT_GT(wrong.energy, energy_bound);
  }
}

// A 0.1% mass error of link 2 moves the dt = 1e-4 path by only 2.4e-4 rad,
// inside the bound above; at dt = 1e-5 the right arm stays within 8.56e-6
// rad (bound 3x) and the wrong one is 1.6e-4 rad away.
TEST_F(BulletRigid, TrajectoryAtFinerStepCatchesATenthOfAPercentOfALinkMass) {
  Arm heavy = arm3();
  heavy.links[1].mass *= 1.001;
  const double right = path_error(arm3(), 1e-5, 0.5, false).joints;
  const double wrong = path_error(heavy, 1e-5, 0.5, false).joints;
  std::printf(
      "bullet-rigid, 0.5 s at dt 1e-5 vs analytic:euler: max |dq| %.3g rad, link 2 mass +0.1%%: %.3g rad\n",
      right, wrong);
  EXPECT_LT(right, 3.0 * 8.56e-6);
  EXPECT_GT(wrong, 3.0 * 8.56e-6);
}

}  // namespace
}  // namespace crossdyn::testing
