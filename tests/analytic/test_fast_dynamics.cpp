// The fast dynamics (composite rigid bodies, Newton–Euler bias, Cholesky;
// src/analytic/fast_dynamics.hpp) against the Lagrangian, an independent
// formulation (Jacobians and Christoffel symbols), on random planar and
// spatial arms of 1 to 8 links and on the committed models. Planar arms (all
// joints about z) take the fast model's planar passes, the others its 3-D
// passes, so both are held to the Lagrangian here.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "analytic/fast_dynamics.hpp"
#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "model/model_file.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::analytic {
namespace {

using crossdyn::testing::random_vector;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

// A random spatial arm: random_arm's links and damping, each joint about x,
// y, z or a random unit vector, gravity anywhere in space.
Arm random_spatial_arm(std::mt19937_64& rng, int n) {
  Arm arm = crossdyn::testing::random_arm(rng, n, true);
  std::uniform_real_distribution<double> g(-12.0, 12.0);
  std::uniform_int_distribution<int> pick(0, 3);
  arm.gravity = {g(rng), g(rng), g(rng)};
  for (Link& l : arm.links) {
    const int kind = pick(rng);
    if (kind < 3) {
      l.axis = {0.0, 0.0, 0.0};
      l.axis[static_cast<std::size_t>(kind)] = 1.0;
    } else {
      const Vector k = random_vector(rng, 3, 1.0).normalized();
      l.axis = {k[0], k[1], k[2]};
    }
  }
  return arm;
}

double max_abs(const Matrix& a) { return a.cwiseAbs().maxCoeff(); }

// Worst residuals over a set of states, printed so the bounds below can be
// re-measured. M is judged relative to max |M_ij|; torques relative to the
// size of the terms they sum, |M| (|qdd| + |qd|²) + |g| Σm Σa, since a torque
// can cancel to near zero while its round-off stays that of its terms.
struct Worst {
  double M = 0, bias = 0, inverse = 0, forward = 0;
  void take(const Arm& arm, FastDynamics& fast, const Lagrangian& lag, const Vector& q, const Vector& qd,
            const Vector& x) {
    const Matrix M_ref = lag.mass_matrix(q);
    M = std::max(M, max_abs(fast.mass_matrix(q) - M_ref) / max_abs(M_ref));
    double mass = 0, reach = 0;
    for (const Link& l : arm.links) mass += l.mass, reach += l.length;
    const double g = Eigen::Vector3d(arm.gravity[0], arm.gravity[1], arm.gravity[2]).norm();
    const double torque_scale = max_abs(M_ref) * (max_abs(x) + max_abs(qd) * max_abs(qd)) + g * mass * reach;
    bias = std::max(bias, max_abs(fast.bias(q, qd) - lag.bias(q, qd)) / torque_scale);
    inverse =
        std::max(inverse, max_abs(fast.inverse(q, qd, x) - lag.inverse_dynamics(q, qd, x)) / torque_scale);
    // Forward dynamics: an error in qdd is amplified by M's condition number,
    // so it is judged by the torque it leaves unexplained, M Δqdd, relative
    // to |M| |qdd| (the backward error of a Cholesky or LDLT solve is
    // bounded by a few eps |M| |qdd|, whatever the conditioning).
    const Vector qdd_ref = lag.forward_dynamics(q, qd, x);
    forward = std::max(
        forward, max_abs(M_ref * (fast.forward(q, qd, x) - qdd_ref)) / (max_abs(M_ref) * max_abs(qdd_ref)));
  }
};

// Bounds: round-off only (both sides are exact formulas in double), about
// 100x the worst measured over 20 states x 8 sizes x planar/spatial and the
// committed models (print-out of this test, GCC 12 -O2): M 3.3e-15 (spatial,
// 3 links), bias 2.6e-16, inverse 4.9e-16, forward 1.7e-15.
constexpr double kMassTol = 3e-13, kTorqueTol = 5e-14, kForwardTol = 2e-13;

enum class Shape { planar, spatial };

struct FastCase {
  Shape shape;
  int links;
};

class FastDynamicsVsLagrangian : public ::testing::TestWithParam<FastCase> {};

TEST_P(FastDynamicsVsLagrangian, AgreeToRoundOff) {
  const FastCase c = GetParam();
  std::mt19937_64 rng{4321u + static_cast<unsigned>(c.links) + (c.shape == Shape::spatial ? 100u : 0u)};
  Worst worst;
  for (int trial = 0; trial < 20; ++trial) {
    const Arm arm = c.shape == Shape::planar ? crossdyn::testing::random_arm(rng, c.links, trial % 2 == 1)
                                             : random_spatial_arm(rng, c.links);
    FastDynamics fast(arm);
    const Lagrangian lag(arm);
    const Vector q = random_vector(rng, c.links, 3.14), qd = random_vector(rng, c.links, 4.0),
                 x = random_vector(rng, c.links, 20.0);  // used as qdd [rad/s²] and as tau [N·m]
    worst.take(arm, fast, lag, q, qd, x);
  }
  std::printf("%s %d links: M %.2g, bias %.2g, inverse %.2g, forward %.2g (relative)\n",
              c.shape == Shape::planar ? "planar" : "spatial", c.links, worst.M, worst.bias, worst.inverse,
              worst.forward);
  EXPECT_LT(worst.M, kMassTol);
  EXPECT_LT(worst.bias, kTorqueTol);
  EXPECT_LT(worst.inverse, kTorqueTol);
  EXPECT_LT(worst.forward, kForwardTol);
}

std::vector<FastCase> all_cases() {
  std::vector<FastCase> out;
  for (Shape s : {Shape::planar, Shape::spatial})
    for (int n = 1; n <= 8; ++n) out.push_back({s, n});
  return out;
}

INSTANTIATE_TEST_SUITE_P(RandomArms, FastDynamicsVsLagrangian, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<FastCase>& p) {
                           return std::string(p.param.shape == Shape::planar ? "planar" : "spatial") +
                                  std::to_string(p.param.links);
                         });

// The committed spatial arms (one oblique) and the damped planar arm, at
// several states, including the contract's.
class FastDynamicsOnModels : public ::testing::TestWithParam<const char*> {};

TEST_P(FastDynamicsOnModels, AgreeWithLagrangianToRoundOff) {
  const Arm arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + GetParam());
  FastDynamics fast(arm);
  const Lagrangian lag(arm);
  std::mt19937_64 rng{99u};
  Worst worst;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector q = random_vector(rng, arm.dof(), 3.14), qd = random_vector(rng, arm.dof(), 4.0),
                 x = random_vector(rng, arm.dof(), 20.0);
    worst.take(arm, fast, lag, q, qd, x);
  }
  std::printf("%s: M %.2g, bias %.2g, inverse %.2g, forward %.2g (relative)\n", GetParam(), worst.M,
              worst.bias, worst.inverse, worst.forward);
  EXPECT_LT(worst.M, kMassTol);
  EXPECT_LT(worst.bias, kTorqueTol);
  EXPECT_LT(worst.inverse, kTorqueTol);
  EXPECT_LT(worst.forward, kForwardTol);
}

INSTANTIATE_TEST_SUITE_P(Committed, FastDynamicsOnModels,
                         ::testing::Values("arm3.yaml", "arm3_damped.yaml", "arm3d.yaml",
                                           "arm4_oblique.yaml"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string name = p.param;
                           return name.substr(0, name.find('.'));
                         });

// The contract's cross-checked torque on arm3d (MuJoCo's mj_inverse and an
// independent Newton–Euler agree to 1e-14). 1e-13 N·m as in
// test_spatial_contract.cpp: a few ulps of the ~20 N·m terms summed.
TEST(FastDynamics, ReproducesTheContractTorqueOnArm3d) {
  const Arm arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3d.yaml");
  FastDynamics fast(arm);
  const Vector tau = fast.inverse(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.5, -0.7, 0.9),
                                  Eigen::Vector3d(1.0, 2.0, 3.0));
  const double expected[3] = {8.447160151150133, 19.626820806346117, 0.0012020188654464081};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(tau[i], expected[i], 1e-13) << "tau" << i + 1;
}

// Forward and inverse are each other's inverse on one object, and a call
// leaves nothing behind that changes the next: the workspace is reused.
TEST(FastDynamics, ForwardUndoesInverseAndCallsDoNotInterfere) {
  std::mt19937_64 rng{7u};
  const Arm arm = random_spatial_arm(rng, 5);
  FastDynamics fast(arm);
  const Vector q = random_vector(rng, 5, 3.0), qd = random_vector(rng, 5, 3.0),
               qdd = random_vector(rng, 5, 3.0);
  const Vector tau = fast.inverse(q, qd, qdd);
  const Matrix M = fast.mass_matrix(q);
  const Vector back = fast.forward(q, qd, tau);
  // M Δqdd relative to |M| |qdd| as above, round-off: measured 9.0e-17.
  const double residual = max_abs(M * (back - qdd)) / (max_abs(M) * max_abs(qdd));
  std::printf("forward(inverse(qdd)) residual %.2g\n", residual);
  EXPECT_LT(residual, 1e-14);
  // Same inputs, same bits, whatever was computed in between.
  EXPECT_EQ(fast.forward(q, qd, tau), back);
  EXPECT_EQ(fast.mass_matrix(q), M);
  // M is symmetric bit for bit (one triangle is computed, then mirrored).
  EXPECT_EQ(M, M.transpose());
}

// The bias has no damping in it; inverse and forward do (tau = M qdd + bias
// + D qd).
TEST(FastDynamics, DampingEntersInverseAndForwardNotBias) {
  Arm arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3_damped.yaml");
  FastDynamics fast(arm);
  const Vector q = Eigen::Vector3d(0.3, -0.2, 0.1), qd = Eigen::Vector3d(1.0, -2.0, 3.0),
               zero = Vector::Zero(3);
  Vector d(3);
  for (int i = 0; i < 3; ++i) d[i] = arm.links[static_cast<std::size_t>(i)].damping * qd[i];
  ASSERT_GT(d.norm(), 0.0) << "arm3_damped.yaml should be damped";
  // Round-off on torques of ~10 N·m: 1e-13.
  EXPECT_LT(max_abs(fast.inverse(q, qd, zero) - fast.bias(q, qd) - d), 1e-13);
}

}  // namespace
}  // namespace crossdyn::analytic
