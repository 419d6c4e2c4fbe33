// Spatial arms whose answer is known in closed form or from the planar
// model: each pins one part of the generalisation (which inertia component
// a joint feels, the sign of a rotation, the tip) by an exact statement.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic/closed_form.hpp"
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

// Every joint about z, written out, with gravity out of the plane: the
// planar arm, whose closed form (analytic/closed_form.cpp, term by term from
// the handout, corrected) knows nothing of axes or of gz, which does no work
// on an arm in the plane z = 0.
TEST(SpatialReduction, AllJointsAboutZAreTheClosedFormPlanarArm) {
  std::mt19937_64 rng(13);
  for (int n = 2; n <= 3; ++n) {
    double worst_terms = 0.0, worst_lag = 0.0, worst_rnea = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      Arm arm = random_arm(rng, n, /*damped=*/true);
      for (Link& l : arm.links) l.axis = {0.0, 0.0, 1.0};
      const Vector q = random_vector(rng, n, 3.14), qd = random_vector(rng, n, 4.0),
                   qdd = random_vector(rng, n, 10.0);
      const EquationsOfMotion e = closed_form(arm, q, qd);
      const Vector tau = e.M * qdd + e.h + e.G + Lagrangian(arm).damping_torque(qd);
      arm.gravity[2] = 8.0;
      const Lagrangian m(arm);
      // Same terms, grouped differently: round-off, measured 4.1e-15 (M, h,
      // G), 3.4e-15 (Lagrangian tau) and 3.7e-15 (Newton-Euler tau) worst
      // relative to max(1, |ref|); bound ~80x.
      const double rm = relative(m.mass_matrix(q), e.M), rg = relative(m.gravity_torque(q), e.G);
      const double rh = relative(m.bias(q, qd) - m.gravity_torque(q), e.h);
      const double rl = relative(m.inverse_dynamics(q, qd, qdd), tau);
      const double rn = relative(newton_euler_inverse(arm, q, qd, qdd), tau);
      worst_terms = std::max({worst_terms, rm, rh, rg});
      worst_lag = std::max(worst_lag, rl);
      worst_rnea = std::max(worst_rnea, rn);
      EXPECT_LT(std::max({rm, rh, rg}), 3e-13) << n << " links";
      EXPECT_LT(rl, 3e-13);
      EXPECT_LT(rn, 3e-13);
      EXPECT_EQ(m.tip_position(q).z(), 0.0);
    }
    std::printf("all-z, %d links: worst M, h, G %.3g, tau %.3g (Lagrangian) %.3g (rnea)\n", n, worst_terms,
                worst_lag, worst_rnea);
  }
}

// Every joint about one oblique unit axis k (k the same in every link's
// frame): R_i = Rot(k, q_1 + … + q_i), so each link keeps its angle to k and
// the arm is a planar arm in the plane through the base normal to k, shifted
// along k. With e = (1, 0, 0) − k_x k, u = e / |e| (the links' direction at
// q = 0, in that plane) and v = k × u, the planar arm has lengths
// a' = a |e|, its links feel kᵀ diag(Ixx, Iyy, Izz) k = m (a'² + w'²)/12
// with w'² = w² (k_x² + k_z²) + h² (k_x² + k_y²), and gravity
// (g·u, g·v); the component of g along k does no work. The tip is
// k_x Σa k + X u + Y v, (X, Y) the planar tip. k = −z (the planar arm run
// backwards, through the general Rodrigues path) comes first.
TEST(SpatialReduction, AllJointsAboutOneObliqueAxisAreARotatedPlanarArm) {
  std::mt19937_64 rng(14);
  std::normal_distribution<double> normal(0.0, 1.0);
  double worst = 0.0, worst_tip = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 5;
    Eigen::Vector3d k(0.0, 0.0, -1.0);
    if (trial > 0) {
      do k = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      while (std::abs(k.x()) > 0.9);  // keep the planar links longer than a/2.3
    }
    Arm arm = random_arm(rng, n, /*damped=*/true);
    arm.gravity = {4.0, -9.81, 6.0};
    Arm planar = arm;
    const Eigen::Vector3d e = Eigen::Vector3d::UnitX() - k.x() * k;
    const Eigen::Vector3d u = e.normalized(), v = k.cross(u), g(arm.gravity.data());
    planar.gravity = {g.dot(u), g.dot(v), 0.0};
    double reach = 0.0;
    for (std::size_t i = 0; i < arm.links.size(); ++i) {
      Link& l = arm.links[i];
      l.axis = {k.x(), k.y(), k.z()};
      reach += l.length;
      planar.links[i].length = l.length * e.norm();
      planar.links[i].width = std::sqrt(l.width * l.width * (k.x() * k.x() + k.z() * k.z()) +
                                        l.height * l.height * (k.x() * k.x() + k.y() * k.y()));
    }
    const Vector q = random_vector(rng, n, 3.14), qd = random_vector(rng, n, 4.0),
                 qdd = random_vector(rng, n, 10.0);
    const Lagrangian m(arm), p(planar);
    const Vector tau = p.inverse_dynamics(q, qd, qdd);
    // Different arithmetic (Rodrigues, the projections u, v, w'): round-off,
    // measured 4.1e-15 worst relative to max(1, |ref|) (M, bias, tau of the
    // Lagrangian and Newton-Euler); bound ~70x.
    const double r =
        std::max({relative(m.mass_matrix(q), p.mass_matrix(q)), relative(m.bias(q, qd), p.bias(q, qd)),
                  relative(m.inverse_dynamics(q, qd, qdd), tau),
                  relative(newton_euler_inverse(arm, q, qd, qdd), tau)});
    worst = std::max(worst, r);
    EXPECT_LT(r, 3e-13) << n << " links, k = " << k.transpose();
    const Eigen::Vector3d flat = p.tip_position(q);
    const Eigen::Vector3d want = k.x() * reach * k + flat.x() * u + flat.y() * v;
    // Round-off of positions up to 7.5 m: measured 8.9e-16 m; bound ~110x.
    const double tip = (m.tip_position(q) - want).cwiseAbs().maxCoeff();
    worst_tip = std::max(worst_tip, tip);
    EXPECT_LT(tip, 1e-13) << n << " links, k = " << k.transpose();
  }
  std::printf("one oblique axis: worst relative M, bias, tau %.3g; tip %.3g m\n", worst, worst_tip);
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
