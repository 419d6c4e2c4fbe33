// The analytic model checked against itself before it judges any engine:
// structure of M and C, energy balance, and the Euler–Lagrange equations
// evaluated by finite differences of an independently computed Lagrangian.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::analytic {
namespace {

using crossdyn::testing::random_arm;
using crossdyn::testing::random_vector;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

constexpr double kEps = 2.220446049250313e-16;

// Each property is checked on 1- to 8-link arms, 20 random states each.
class LagrangianProperties : public ::testing::TestWithParam<int> {
 protected:
  std::mt19937_64 rng{1234u + static_cast<unsigned>(GetParam())};
  int n() const { return GetParam(); }
};

TEST_P(LagrangianProperties, MassMatrixSymmetricPositiveDefinite) {
  for (int trial = 0; trial < 20; ++trial) {
    const Lagrangian model(random_arm(rng, n()));
    const Matrix M = model.mass_matrix(random_vector(rng, n(), 3.14));
    // Built as Σ m JᵀJ + Izz jjᵀ: symmetric by construction, bit for bit.
    EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);
    const double min_eig = Eigen::SelfAdjointEigenSolver<Matrix>(M).eigenvalues().minCoeff();
    EXPECT_GT(min_eig, 0.0);
  }
}

TEST_P(LagrangianProperties, MassMatrixPartialsMatchFiniteDifferences) {
  for (int trial = 0; trial < 20; ++trial) {
    const Lagrangian model(random_arm(rng, n()));
    const Vector q = random_vector(rng, n(), 3.14);
    const std::vector<Matrix> dM = model.mass_matrix_partials(q);
    const double h = 1e-5;  // central differences: error h² M''' ≈ 1e-10 · |M|
    for (int l = 0; l < n(); ++l) {
      const Vector e = Vector::Unit(n(), l);
      const Matrix fd = (model.mass_matrix(q + h * e) - model.mass_matrix(q - h * e)) / (2 * h);
      const double scale = model.mass_matrix(q).norm();
      EXPECT_LT((fd - dM[l]).norm(), 1e-8 * scale) << "l = " << l;
    }
  }
}

TEST_P(LagrangianProperties, MdotMinusTwoCIsSkewSymmetric) {
  for (int trial = 0; trial < 20; ++trial) {
    const Lagrangian model(random_arm(rng, n()));
    const Vector q = random_vector(rng, n(), 3.14), qd = random_vector(rng, n(), 4.0);
    const std::vector<Matrix> dM = model.mass_matrix_partials(q);
    Matrix Mdot = Matrix::Zero(n(), n());
    for (int l = 0; l < n(); ++l) Mdot += dM[l] * qd[l];
    const Matrix N = Mdot - 2 * model.coriolis_matrix(q, qd);
    // Round-off only: a few eps times the size of the terms summed.
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 100 * kEps * (Mdot.norm() + 1.0));
  }
}

// dE/dt = qdᵀ tau without damping: the derivative of E along the vector
// field, by central differences in time, equals the power of the torques.
TEST_P(LagrangianProperties, EnergyRateEqualsPowerOfTorques) {
  for (int trial = 0; trial < 20; ++trial) {
    const Arm arm = random_arm(rng, n());
    const Lagrangian model(arm);
    const Vector q = random_vector(rng, n(), 3.14), qd = random_vector(rng, n(), 4.0);
    const Vector tau = random_vector(rng, n(), 20.0);
    const Vector qdd = model.forward_dynamics(q, qd, tau);
    const double h = 1e-5;  // error h² E''' / 6 ≈ 1e-9 of the power; round-off eps E / h ≈ 1e-10
    const double e_plus = model.energy(q + h * qd, qd + h * qdd).total();
    const double e_minus = model.energy(q - h * qd, qd - h * qdd).total();
    const double rate = (e_plus - e_minus) / (2 * h);
    const double power = qd.dot(tau);
    EXPECT_NEAR(rate, power, 1e-6 * (std::abs(power) + model.energy(q, qd).kinetic + 1.0));
  }
}

// The Euler–Lagrange equations from finite differences of L = T − U, with
// T and U from the link velocities (newton_euler.cpp's link_energy, which
// never forms M): tau = d/dt ∂L/∂qd − ∂L/∂q + D qd.
TEST_P(LagrangianProperties, EulerLagrangeByFiniteDifferencesOfTheLagrangian) {
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Arm arm = random_arm(rng, n(), /*damped=*/true);
    const Lagrangian model(arm);
    const Vector q = random_vector(rng, n(), 3.14), qd = random_vector(rng, n(), 4.0);
    const Vector qdd = random_vector(rng, n(), 10.0);
    auto L = [&](const Vector& x, const Vector& v) {
      const Energy e = link_energy(arm, x, v);
      return e.kinetic - e.potential;
    };
    // ∂L/∂qd: L is quadratic in qd, so a central difference is exact but
    // for round-off whatever the step; δ = 1 keeps that at eps |L| ≈ 1e-12.
    auto momentum = [&](const Vector& x, const Vector& v) {
      Vector p(n());
      for (int i = 0; i < n(); ++i) {
        const Vector e = Vector::Unit(n(), i);
        p[i] = (L(x, v + e) - L(x, v - e)) / 2.0;
      }
      return p;
    };
    // d/dt along (qd, qdd) and ∂L/∂q by central differences, h = 1e-5:
    // truncation h² |d³p/dt³| ≈ 1e-10 ω³ |p| (ω up to ~30 rad/s at the tip of
    // these arms, so ≲ 3e-6 |p|) and round-off eps |L| / h ≈ 1e-7.
    const double h = 1e-5;
    const Vector dp = (momentum(q + h * qd, qd + h * qdd) - momentum(q - h * qd, qd - h * qdd)) / (2 * h);
    Vector dLdq(n());
    for (int i = 0; i < n(); ++i) {
      const Vector e = Vector::Unit(n(), i);
      dLdq[i] = (L(q + h * e, qd) - L(q - h * e, qd)) / (2 * h);
    }
    const Vector tau_fd = dp - dLdq + model.damping_torque(qd);
    const Vector tau = model.inverse_dynamics(q, qd, qdd);
    // 1e-6 relative to the largest torque: the worst residual measured over
    // these 80 states is 2.2e-8 (printed below), so a 45x margin; a wrong
    // inertia or lever arm shows at 1e-3 and more.
    const double rel = (tau_fd - tau).cwiseAbs().maxCoeff() / (tau.cwiseAbs().maxCoeff() + 1.0);
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-6) << "tau " << tau.transpose() << "\nfd  " << tau_fd.transpose();
  }
  std::printf("worst relative finite-difference residual: %.3g\n", worst);
}

TEST_P(LagrangianProperties, KineticEnergyEqualsHalfQdMQd) {
  for (int trial = 0; trial < 20; ++trial) {
    const Arm arm = random_arm(rng, n());
    const Vector q = random_vector(rng, n(), 3.14), qd = random_vector(rng, n(), 4.0);
    const Energy from_m = Lagrangian(arm).energy(q, qd), from_links = link_energy(arm, q, qd);
    EXPECT_NEAR(from_m.kinetic, from_links.kinetic, 1e-13 * (from_links.kinetic + 1.0));
    EXPECT_NEAR(from_m.potential, from_links.potential, 1e-13 * (std::abs(from_links.potential) + 1.0));
  }
}

TEST_P(LagrangianProperties, ForwardInvertsInverse) {
  for (int trial = 0; trial < 20; ++trial) {
    const Lagrangian model(random_arm(rng, n(), /*damped=*/true));
    const Vector q = random_vector(rng, n(), 3.14), qd = random_vector(rng, n(), 4.0);
    const Vector qdd = random_vector(rng, n(), 10.0);
    const Vector back = model.forward_dynamics(q, qd, model.inverse_dynamics(q, qd, qdd));
    // LDLT of a well-conditioned M: error cond(M) eps |qdd|; cond(M) for
    // these arms stays below ~1e4, so 1e-10 |qdd| has a 50x margin.
    EXPECT_LT((back - qdd).cwiseAbs().maxCoeff(), 1e-10 * 10.0);
  }
}

TEST_P(LagrangianProperties, NewtonEulerEqualsLagrangian) {
  for (int trial = 0; trial < 20; ++trial) {
    const Arm arm = random_arm(rng, n(), /*damped=*/true);
    const Vector q = random_vector(rng, n(), 3.14), qd = random_vector(rng, n(), 4.0);
    const Vector qdd = random_vector(rng, n(), 10.0);
    const Vector a = Lagrangian(arm).inverse_dynamics(q, qd, qdd);
    const Vector b = newton_euler_inverse(arm, q, qd, qdd);
    // Two formulations, same doubles in: they differ by round-off only, a
    // few hundred eps of the largest term for up to 8 links.
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12 * (a.cwiseAbs().maxCoeff() + 1.0));
    const Vector f = Lagrangian(arm).forward_dynamics(q, qd, a);
    EXPECT_LT((newton_euler_forward(arm, q, qd, a) - f).cwiseAbs().maxCoeff(), 1e-10);
  }
}

INSTANTIATE_TEST_SUITE_P(Links, LagrangianProperties, ::testing::Range(1, 9),
                         [](const auto& p) { return std::to_string(p.param) + "links"; });

}  // namespace
}  // namespace crossdyn::analytic
