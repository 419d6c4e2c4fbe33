// Spatial arms whose answer is known in closed form or from the planar
// model: each pins one part of the generalisation (which inertia component
// a joint feels, the sign of a rotation, the tip) by an exact statement.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "model/model_file.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::analytic {
namespace {

using crossdyn::testing::random_arm;
using crossdyn::testing::random_vector;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

double relative(const Matrix& x, const Matrix& ref) {
  return (x - ref).cwiseAbs().maxCoeff() / std::max(1.0, ref.cwiseAbs().maxCoeff());
}

// Every joint about x: each link spins about its own length, the arm stays
// on the world x axis, and only Ixx enters: M_jl = Σ_{i ≥ max(j,l)} Ixx_i,
// C = 0, G = 0 whatever the gravity.
TEST(SpatialReduction, AllJointsAboutXFeelOnlyIxx) {
  std::mt19937_64 rng(11);
  for (int n = 1; n <= 5; ++n) {
    Arm arm = random_arm(rng, n, /*damped=*/true);
    arm.gravity = {3.0, -9.81, 4.0};
    for (Link& l : arm.links) l.axis = {1.0, 0.0, 0.0};
    const Lagrangian m(arm);
    const Vector q = random_vector(rng, n, 3.14), qd = random_vector(rng, n, 4.0),
                 qdd = random_vector(rng, n, 10.0);
    Matrix want = Matrix::Zero(n, n);
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l)
        for (int i = std::max(j, l); i < n; ++i) want(j, l) += arm.links[i].ixx();
    // Measured 0 for the Lagrangian (rotations about x are written out
    // exactly) and 1.5e-16 for Newton–Euler; bounds round-off (~65x).
    const Vector tau = want * qdd + m.damping_torque(qd);
    const double rm = relative(m.mass_matrix(q), want), rb = m.bias(q, qd).cwiseAbs().maxCoeff();
    const double rl = relative(m.inverse_dynamics(q, qd, qdd), tau);
    const double rn = relative(newton_euler_inverse(arm, q, qd, qdd), tau);
    std::printf("all-x, %d links: M %.3g, bias %.3g N·m, tau %.3g (Lagrangian) %.3g (rnea)\n", n, rm, rb, rl,
                rn);
    EXPECT_LT(rm, 1e-14) << n << " links";
    EXPECT_LT(rb, 1e-14) << n << " links";
    EXPECT_LT(rl, 1e-14);
    EXPECT_LT(rn, 1e-14);
  }
}

// Every joint about y: the arm moves in the world x-z plane. It is the
// planar arm seen from below: (X, Y) = (x, −z) maps the y-rotation by q onto
// the z-rotation by q, gravity (gx, gy, gz) onto (gx, −gz) (gy does no work),
// and the joints feel Iyy = m(a² + h²)/12, the planar Izz = m(a² + w²)/12 of
// a link whose width is this one's height.
TEST(SpatialReduction, AllJointsAboutYArePlanarArmsFeelingIyy) {
  std::mt19937_64 rng(12);
  for (int n = 1; n <= 5; ++n) {
    Arm arm = random_arm(rng, n, /*damped=*/true);
    arm.gravity = {2.5, -9.81, 7.0};
    Arm planar = arm;
    planar.gravity = {2.5, -7.0, 0.0};
    for (std::size_t i = 0; i < arm.links.size(); ++i) {
      arm.links[i].axis = {0.0, 1.0, 0.0};
      planar.links[i].width = arm.links[i].height;
      planar.links[i].height = arm.links[i].width;
    }
    const Vector q = random_vector(rng, n, 3.14), qd = random_vector(rng, n, 4.0),
                 qdd = random_vector(rng, n, 10.0);
    const Lagrangian m(arm), p(planar);
    // The same arithmetic in another plane: measured 0 for the Lagrangian
    // (bit for bit) and 6.9e-16 for Newton–Euler (its own rotations);
    // bounds round-off (~100x).
    const double rm = relative(m.mass_matrix(q), p.mass_matrix(q)),
                 rb = relative(m.bias(q, qd), p.bias(q, qd));
    const double rl = relative(m.inverse_dynamics(q, qd, qdd), p.inverse_dynamics(q, qd, qdd));
    const double rn = relative(newton_euler_inverse(arm, q, qd, qdd), p.inverse_dynamics(q, qd, qdd));
    std::printf("all-y, %d links: M %.3g, bias %.3g, tau %.3g (Lagrangian) %.3g (rnea)\n", n, rm, rb, rl, rn);
    EXPECT_LT(rm, 1e-14) << n << " links";
    EXPECT_LT(rb, 1e-14) << n << " links";
    EXPECT_LT(rl, 1e-14);
    EXPECT_LT(rn, 1e-13);
    const Eigen::Vector3d tip = m.tip_position(q), flat = p.tip_position(q);
    EXPECT_NEAR(tip.x(), flat.x(), 1e-15);
    EXPECT_NEAR(tip.y(), 0.0, 1e-15);
    EXPECT_NEAR(-tip.z(), flat.y(), 1e-15);
  }
}

// For a planar arm the tip is the handout's end-effector position and the
// geometric Jacobian's x, y rows are its end-effector Jacobian.
TEST(SpatialReduction, PlanarTipIsTheHandoutsEndEffector) {
  const Arm arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml");
  const Vector q = Eigen::Vector3d(0.3, 0.5, -0.4);
  const double a[3] = {1.0, 0.8, 0.6}, phi[3] = {0.3, 0.8, 0.4};
  const Lagrangian m(arm);
  const Eigen::Vector3d tip = m.tip_position(q);
  const Matrix J = m.tip_jacobian(q);
  double x = 0.0, y = 0.0;
  for (int k = 0; k < 3; ++k) x += a[k] * std::cos(phi[k]), y += a[k] * std::sin(phi[k]);
  EXPECT_NEAR(tip.x(), x, 1e-15);
  EXPECT_NEAR(tip.y(), y, 1e-15);
  EXPECT_EQ(tip.z(), 0.0);
  for (int j = 0; j < 3; ++j) {
    double jx = 0.0, jy = 0.0;
    for (int k = j; k < 3; ++k) jx -= a[k] * std::sin(phi[k]), jy += a[k] * std::cos(phi[k]);
    EXPECT_NEAR(J(0, j), jx, 1e-15);
    EXPECT_NEAR(J(1, j), jy, 1e-15);
    EXPECT_EQ(J(2, j), 0.0);
    EXPECT_EQ(J.col(j).tail<3>(), Eigen::Vector3d(0.0, 0.0, 1.0));
  }
}

// arm3d's tip by hand: R_1 = Ry(q1), R_2 = R_1 Rz(q2), R_3 = R_2 Rx(q3), and
// the roll q3 keeps link 3 along link 2, so
// tip = a1 (c1, 0, −s1) + (a2 + a3) (c1 c2, s2, −s1 c2).
TEST(SpatialReduction, Arm3dTipByHand) {
  const Arm arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3d.yaml");
  const Vector q = Eigen::Vector3d(0.7, -0.4, 1.1);
  const double c1 = std::cos(0.7), s1 = std::sin(0.7), c2 = std::cos(-0.4), s2 = std::sin(-0.4);
  const Eigen::Vector3d want =
      1.0 * Eigen::Vector3d(c1, 0.0, -s1) + (0.8 + 0.6) * Eigen::Vector3d(c1 * c2, s2, -s1 * c2);
  const Lagrangian m(arm);
  EXPECT_LT((m.tip_position(q) - want).cwiseAbs().maxCoeff(), 1e-15);
  // Joint axes in the world: z_1 = y, z_2 = Ry(q1) z, z_3 = link 2's direction.
  EXPECT_EQ(m.joint_axis(q, 0), Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_LT((m.joint_axis(q, 1) - Eigen::Vector3d(s1, 0.0, c1)).norm(), 1e-16);
  EXPECT_LT((m.joint_axis(q, 2) - Eigen::Vector3d(c1 * c2, s2, -s1 * c2)).norm(), 1e-16);
}

}  // namespace
}  // namespace crossdyn::analytic
