// DART's stepper, World::step, against the analytic model: semi-implicit
// Euler to round-off on undamped arms (planar against analytic:euler,
// spatial against the same scheme over the spatial reference), joint
// damping integrated implicitly, one step of exactly dt per call, and a
// constraint solver that never has anything to do.
#include <gtest/gtest.h>
#include <dart/collision/CollisionResult.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <random>

#include "analytic/integrators.hpp"
#include "analytic/lagrangian.hpp"
#include "dart_skeleton.hpp"
#include "dart_support.hpp"
#include "dart_test_support.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::testing {
namespace {

using Vector = Eigen::VectorXd;

const Vector kQ0 = (Vector(3) << 0.3, -0.2, 0.1).finished();  // the suites' free-swing start [rad]

double max_abs(const Vector& v) { return v.cwiseAbs().maxCoeff(); }

// The CI suite's free swing: 2 s at dt 1e-4 from rest, zero torque.
TEST(DartStepping, EulerIsAnalyticEulerToRoundOff) {
  const Arm arm = arm3();
  auto dart = make_dart(arm, 1e-4);
  auto euler = make_engine("analytic:euler", arm, 1e-4);
  const Vector zero = Vector::Zero(3);
  dart->set_state(kQ0, zero);
  euler->set_state(kQ0, zero);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    dart->step(zero);
    euler->step(zero);
    worst = std::max(worst, max_abs(dart->q() - euler->q()));
  }
  std::printf("dart:euler vs analytic:euler, arm3, 2 s at dt 1e-4: max |dq| = %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-12);  // round-off, amplified by the chaotic arm: measured 2.4e-14
  EXPECT_GT(max_abs(dart->q() - kQ0), 0.1) << "the arm did not move";
}

// Random planar arms with torque held, and the spatial arms, against the
// same scheme over the analytic model.
TEST(DartStepping, EulerStepsMatchTheSameSchemeOnEveryUndampedArm) {
  std::mt19937_64 rng(5);
  std::vector<Arm> arms = {random_arm(rng, 2), random_arm(rng, 5), arm3d()};
  Arm oblique = arm4_oblique_damped();
  for (Link& l : oblique.links) l.damping = 0;
  arms.push_back(oblique);
  for (const Arm& arm : arms) {
    const int n = arm.dof();
    const double h = 1e-4;
    const int steps = arm.name == "arm3d" ? 20000 : 5000;  // arm3d over the CI suite's 2 s, others 0.5 s
    auto dart = make_dart(arm, h);
    Vector q = random_vector(rng, n, 1.0), qd = random_vector(rng, n, 0.5);
    const Vector tau = random_vector(rng, n, 1.0);
    dart->set_state(q, qd);
    const analytic::Lagrangian lagrangian(arm);
    const auto accel = [&](const Vector& a, const Vector& b) {
      return lagrangian.forward_dynamics(a, b, tau);
    };
    double worst = 0.0;
    for (int k = 0; k < steps; ++k) {
      dart->step(tau);
      analytic::semi_implicit_euler_step(accel, q, qd, h);
      worst = std::max(worst, max_abs(dart->q() - q));
    }
    std::printf("dart:euler vs semi-implicit Euler, %s (%d links), %g s at dt 1e-4: max |dq| = %.3g rad\n",
                arm.name.c_str(), n, steps * h, worst);
    // Round-off amplified by the chaotic arms: measured 2.3e-12 (arm3d,
    // 2 s; 6.4e-12 against another model's round-off), below 1e-14 on the
    // others. The growth depends on the seed, hence ~400x.
    EXPECT_LT(worst, 1e-9) << arm.name;
  }
}

// The spatial arm's free swing (from rest at (0.3, -0.2, 0.1), 0.5 s) at the
// CI sweep's steps against an RK4 reference over the analytic model at
// dt 1e-5: first order, as a semi-implicit Euler must be; and the energy
// drift of the 2 s swing at dt 1e-4.
TEST(DartStepping, SpatialFreeSwingIsFirstOrder) {
  const Arm arm = arm3d();
  const Vector zero = Vector::Zero(3);
  const analytic::Lagrangian lagrangian(arm);
  const auto accel = [&](const Vector& a, const Vector& b) {
    return lagrangian.forward_dynamics(a, b, zero);
  };
  Vector q_ref = kQ0, qd_ref = zero;
  for (int k = 0; k < 50000; ++k) analytic::rk4_step(accel, q_ref, qd_ref, 1e-5);
  std::vector<double> log_dt, log_err;
  for (const double dt : {4e-3, 2e-3, 1e-3, 5e-4}) {
    auto dart = make_dart(arm, dt);
    dart->set_state(kQ0, zero);
    for (int k = 0; k < std::lround(0.5 / dt); ++k) dart->step(zero);
    const double err = max_abs(dart->q() - q_ref);
    std::printf("dart:euler arm3d, 0.5 s at dt %g: |q - q_ref| = %.3g rad\n", dt, err);
    log_dt.push_back(std::log(dt));
    log_err.push_back(std::log(err));
  }
  // Least-squares slope of log error against log dt.
  const int m = static_cast<int>(log_dt.size());
  double mx = 0, my = 0, sxy = 0, sxx = 0;
  for (int i = 0; i < m; ++i) mx += log_dt[i] / m, my += log_err[i] / m;
  for (int i = 0; i < m; ++i)
    sxy += (log_dt[i] - mx) * (log_err[i] - my), sxx += (log_dt[i] - mx) * (log_dt[i] - mx);
  const double order = sxy / sxx;
  std::printf("dart:euler arm3d fitted order %.4f\n", order);
  EXPECT_NEAR(order, 1.0, 0.15);  // the CI suite's order bound

  auto dart = make_dart(arm, 1e-4);
  dart->set_state(kQ0, zero);
  const double e0 = dart->energy().total();
  double drift = 0;
  for (int k = 0; k < 20000; ++k) {
    dart->step(zero);
    if (k % 100 == 99) drift = std::max(drift, std::abs(dart->energy().total() - e0) / arm.energy_scale());
  }
  std::printf("dart:euler arm3d, 2 s at dt 1e-4: energy drift %.3g of energy_scale\n", drift);
  EXPECT_LT(drift, 1e-4);  // first-order truncation: measured 3.9e-5
}

// World::step integrates DART's joint damping implicitly: the velocity
// update solves (M + h D) qdd = tau - C qd - G - D qd, as MuJoCo's Euler
// does, not the explicit M qdd = tau - C qd - G - D qd of analytic:euler.
TEST(DartStepping, JointDampingIsIntegratedImplicitly) {
  for (const Arm& arm : {arm3_damped(), arm4_oblique_damped()}) {
    SCOPED_TRACE(arm.name);
    const int n = arm.dof();
    const double h = 1e-3;
    auto dart = make_dart(arm, h);
    std::mt19937_64 rng(9);
    const Vector q = random_vector(rng, n, 1.0), qd = random_vector(rng, n, 2.0),
                 tau = random_vector(rng, n, 3.0);
    dart->set_state(q, qd);
    dart->step(tau);
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) D(i, i) = arm.links[i].damping;
    const analytic::Lagrangian lagrangian(arm);
    const Vector b = lagrangian.bias(q, qd) + D * qd;  // C qd + G + D qd
    const Vector qdd_implicit = (lagrangian.mass_matrix(q) + h * D).ldlt().solve(tau - b);
    const Vector qd1 = qd + h * qdd_implicit, q1 = q + h * qd1;
    const Vector qd_explicit = qd + h * lagrangian.forward_dynamics(q, qd, tau);
    std::printf("one damped step, dt 1e-3: |qd - implicit| %.3g, |qd - explicit| %.3g rad/s\n",
                max_abs(dart->qd() - qd1), max_abs(dart->qd() - qd_explicit));
    EXPECT_LT(max_abs(dart->qd() - qd1), 1e-13);  // round-off of one step: measured 4.4e-16
    EXPECT_LT(max_abs(dart->q() - q1), 1e-14);
    EXPECT_GT(max_abs(dart->qd() - qd_explicit), 1e-6);  // O(h² D qdd) apart
    EXPECT_EQ(dart->info().matched_integrator, "") << "no analytic scheme is implicit in damping";
  }
  EXPECT_EQ(make_dart(arm3())->info().matched_integrator, "euler");
}

// The damped arm's trajectory against analytic:euler differs at first order
// in dt (implicit vs explicit damping) and equals an Euler step with
// implicit damping to round-off.
TEST(DartStepping, DampedTrajectoryAgainstBothSchemes) {
  const Arm arm = arm3_damped();
  const double h = 1e-4;
  auto dart = make_dart(arm, h);
  auto explicit_euler = make_engine("analytic:euler", arm, h);
  const analytic::Lagrangian lagrangian(arm);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3, 3);
  for (int i = 0; i < 3; ++i) D(i, i) = arm.links[i].damping;
  Vector q = kQ0, qd = Vector::Zero(3);
  dart->set_state(q, qd);
  explicit_euler->set_state(q, qd);
  double to_implicit = 0, to_explicit = 0;
  for (int k = 0; k < 20000; ++k) {  // 2 s
    dart->step(Vector::Zero(3));
    explicit_euler->step(Vector::Zero(3));
    const Vector rhs = -lagrangian.bias(q, qd) - D * qd;
    qd += h * (lagrangian.mass_matrix(q) + h * D).ldlt().solve(rhs);
    q += h * qd;
    to_implicit = std::max(to_implicit, max_abs(dart->q() - q));
    to_explicit = std::max(to_explicit, max_abs(dart->q() - explicit_euler->q()));
  }
  std::printf(
      "dart:euler on arm3_damped, 2 s at dt 1e-4: vs implicit-damping Euler %.3g rad, vs analytic:euler %.3g "
      "rad\n",
      to_implicit, to_explicit);
  EXPECT_LT(to_implicit, 1e-12);  // round-off, as undamped: measured 6e-15
  EXPECT_GT(to_explicit, 1e-5);   // first order in h, a different scheme: measured 5.5e-4
}

// Every call advances exactly one step of dt, whatever dt is.
TEST(DartStepping, OneStepOfDtPerCall) {
  const Arm arm = arm3();
  for (const double dt : {1e-3, 1.0 / 60.0, 0.05}) {
    auto dart = make_dart(arm, dt);
    auto euler = make_engine("analytic:euler", arm, dt);
    const Vector zero = Vector::Zero(3);
    dart->set_state(kQ0, zero);
    euler->set_state(kQ0, zero);
    const int steps = static_cast<int>(std::lround(0.5 / dt));
    for (int k = 0; k < steps; ++k) dart->step(zero), euler->step(zero);
    EXPECT_LT(max_abs(dart->q() - euler->q()), 1e-12) << "dt " << dt;
  }
}

// The adapter's world, stepped through a swinging, spinning motion: no
// contact found, no constraint ever registered, no impulse applied.
TEST(DartStepping, ConstraintSolverNeverHasAConstraint) {
  const Arm arm = arm4_oblique_damped();
  dart::simulation::WorldPtr world;
  dart_adapter::call_dart("world", [&] { world = dart_adapter::make_world(arm, 1e-3); });
  const dart::dynamics::SkeletonPtr s = world->getSkeleton(0);
  s->setVelocities(Eigen::Vector4d(3.0, -2.0, 5.0, 4.0));
  for (int k = 0; k < 2000; ++k) {
    world->step();
    ASSERT_EQ(world->getLastCollisionResult().getNumContacts(), 0u) << "step " << k;
    ASSERT_EQ(world->getConstraintSolver()->getNumConstraints(), 0u);
    for (std::size_t j = 0; j < s->getNumDofs(); ++j) ASSERT_EQ(s->getDof(j)->getVelocityChange(), 0.0);
  }
  EXPECT_EQ(world->getSimFrames(), 2000);
  EXPECT_NEAR(world->getTime(), 2.0, 1e-12);  // DART sums the time step by step
}

}  // namespace
}  // namespace crossdyn::testing
