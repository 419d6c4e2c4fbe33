// The analytic model on spatial arms checked against itself before it judges
// any engine, as tests/analytic/test_lagrangian_properties.cpp does for
// planar arms: structure of M and C, energy balance, the Euler–Lagrange
// equations by finite differences of a Lagrangian built from link
// velocities, the independent Newton–Euler, the tip Jacobian, and angular
// momentum about z_1 along a free, weightless trajectory.
//
// Cases: models/arm3d.yaml, models/arm4_oblique.yaml (20 random states
// each) and random spatial arms of 1 to 6 links (random unit axes: x, y, z
// or oblique; 20 arms each). Every test prints its worst residuals, so the
// figures behind the bounds are repeatable:
//   ./build/foundation_tests --gtest_filter='Spatial/*'
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <functional>
#include <map>

#include "analytic/integrators.hpp"
#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "model/model_file.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::analytic {
namespace {

using crossdyn::testing::random_spatial_arm;
using crossdyn::testing::random_vector;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

constexpr int kTrials = 20;

struct SpatialCase {
  std::string name;
  int links;  // 0: a committed model file
};

Arm model(const std::string& name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}

class Spatial : public ::testing::TestWithParam<SpatialCase> {
 protected:
  std::mt19937_64 rng{777u + static_cast<unsigned>(GetParam().links)};
  // The arm of one trial: the model file, or a fresh random spatial arm.
  Arm arm(bool damped = false) {
    if (GetParam().links == 0) {
      Arm a = model(GetParam().name);
      if (damped)
        for (Link& l : a.links) l.damping = std::uniform_real_distribution<double>(0.0, 2.0)(rng);
      return a;
    }
    return random_spatial_arm(rng, GetParam().links, damped);
  }
  Vector angles(int n) { return random_vector(rng, n, 3.14); }
  Vector rates(int n) { return random_vector(rng, n, 4.0); }
  Vector accelerations(int n) { return random_vector(rng, n, 10.0); }
  // Records a residual; the worst of each kind is printed after the test.
  void record(const std::string& what, double r) { worst_[what] = std::max(worst_[what], r); }
  void TearDown() override {
    const char* test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (const auto& [what, r] : worst_)
      std::printf("%s %s: worst %s %.3g\n", test, GetParam().name.c_str(), what.c_str(), r);
  }

 private:
  std::map<std::string, double> worst_;
};

TEST_P(Spatial, MassMatrixSymmetricPositiveDefinite) {
  for (int trial = 0; trial < kTrials; ++trial) {
    const Lagrangian m(arm());
    const Matrix M = m.mass_matrix(angles(m.dof()));
    // Jwᵀ (R D Rᵀ) Jw is symmetric only to round-off once R is not a
    // z rotation: measured 5.1e-17 |M| worst; bound 100x (round-off).
    const double asym = (M - M.transpose()).cwiseAbs().maxCoeff() / M.norm();
    record("asymmetry / |M|", asym);
    EXPECT_LT(asym, 5e-15);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix>(M).eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(Spatial, MassMatrixPartialsMatchFiniteDifferences) {
  for (int trial = 0; trial < kTrials; ++trial) {
    const Lagrangian m(arm());
    const int n = m.dof();
    const Vector q = angles(n);
    const std::vector<Matrix> dM = m.mass_matrix_partials(q);
    const double h = 1e-5, scale = m.mass_matrix(q).norm();
    for (int l = 0; l < n; ++l) {
      const Vector e = Vector::Unit(n, l);
      const Matrix fd = (m.mass_matrix(q + h * e) - m.mass_matrix(q - h * e)) / (2 * h);
      // Central differences: truncation h^2 |M'''| / 6 ~ 1e-11 |M| and
      // round-off eps |M| / h ~ 2e-11 |M|; measured 9.7e-11 worst; bound as
      // for planar arms (1e-8, 100x), which a wrong term misses by orders.
      const double r = (fd - dM[l]).norm() / scale;
      record("|fd - dM/dq| / |M|", r);
      EXPECT_LT(r, 1e-8) << "l = " << l;
    }
  }
}

// Ṁ from the analytic partials contracted with q̇, checked by a finite
// difference along q̇, and Ṁ − 2C skew-symmetric.
TEST_P(Spatial, MdotMinusTwoCIsSkewSymmetric) {
  for (int trial = 0; trial < kTrials; ++trial) {
    const Lagrangian m(arm());
    const int n = m.dof();
    const Vector q = angles(n), qd = rates(n);
    const std::vector<Matrix> dM = m.mass_matrix_partials(q);
    Matrix Mdot = Matrix::Zero(n, n);
    for (int l = 0; l < n; ++l) Mdot += dM[l] * qd[l];
    const double h = 2e-6;  // |qd| up to ~7 rad/s: steps up to ~1.4e-5 rad
    const Matrix fd = (m.mass_matrix(q + h * qd) - m.mass_matrix(q - h * qd)) / (2 * h);
    // Truncation (h |qd|)^2 |M'''| / 6 and round-off eps |M| / (h |qd|);
    // at this step round-off dominates: measured 2.3e-10 worst; bound 1e-8
    // as for the partials above (~45x).
    const double fd_r = (fd - Mdot).norm() / (Mdot.norm() + m.mass_matrix(q).norm());
    record("|fd - Mdot| / (|Mdot| + |M|)", fd_r);
    EXPECT_LT(fd_r, 1e-8);
    const Matrix N = Mdot - 2 * m.coriolis_matrix(q, qd);
    // Round-off only: measured 9.4e-16 (|Mdot| + 1) worst; bound ~100x.
    const double skew = (N + N.transpose()).cwiseAbs().maxCoeff() / (Mdot.norm() + 1.0);
    record("|N + N^T| / (|Mdot| + 1)", skew);
    EXPECT_LT(skew, 1e-13);
  }
}

// dE/dt = q̇ᵀ tau without damping: the derivative of E along the vector
// field, by finite differences, equals the power of the torques.
TEST_P(Spatial, EnergyRateEqualsPowerOfTorques) {
  for (int trial = 0; trial < kTrials; ++trial) {
    const Lagrangian m(arm());
    const int n = m.dof();
    const Vector q = angles(n), qd = rates(n), tau = random_vector(rng, n, 20.0);
    const Vector qdd = m.forward_dynamics(q, qd, tau);
    // E along the line (q + s q̇, q̇ + s q̈), whose derivative at s = 0 is
    // dE/dt. Thin links spinning about their length reach q̈ ~ 1e3 rad/s²,
    // so the planar test's 3-point difference (h = 1e-5) would leave h^2
    // truncation up to 3e-7 relative here; the 5-point stencil leaves h^4.
    auto E = [&](double s) { return m.energy(q + s * qd, qd + s * qdd).total(); };
    const double h = 1e-4;
    const double rate = (-E(2 * h) + 8 * E(h) - 8 * E(-h) + E(-2 * h)) / (12 * h);
    const double power = qd.dot(tau);
    // Measured 3.1e-11 relative worst: round-off eps E / h ~ 2e-11 (halving
    // h does not lower it) plus h^4 truncation (16x per doubling of h above
    // 1e-4); bound 1e-9 (30x), far below what a wrong term gives (> 1e-4).
    const double r = std::abs(rate - power) / (std::abs(power) + m.energy(q, qd).kinetic + 1.0);
    record("|dE/dt - qd.tau| / (|qd.tau| + T + 1)", r);
    EXPECT_LT(r, 1e-9);
  }
}

// The Euler–Lagrange equations from finite differences of L = T − U, with
// T and U from the link velocities (Newton–Euler's link_energy, which never
// forms M or a Jacobian): tau = d/dt ∂L/∂q̇ − ∂L/∂q + D q̇.
TEST_P(Spatial, EulerLagrangeByFiniteDifferencesOfTheLagrangian) {
  for (int trial = 0; trial < kTrials / 2; ++trial) {
    const Arm a = arm(/*damped=*/true);
    const Lagrangian m(a);
    const int n = m.dof();
    const Vector q = angles(n), qd = rates(n), qdd = accelerations(n);
    auto L = [&](const Vector& x, const Vector& v) {
      const Energy e = link_energy(a, x, v);
      return e.kinetic - e.potential;
    };
    // L is quadratic in q̇: a central difference of step 1 is exact but for
    // round-off.
    auto momentum = [&](const Vector& x, const Vector& v) {
      Vector p(n);
      for (int i = 0; i < n; ++i) {
        const Vector e = Vector::Unit(n, i);
        p[i] = (L(x, v + e) - L(x, v - e)) / 2.0;
      }
      return p;
    };
    const double h = 1e-5;
    const Vector dp = (momentum(q + h * qd, qd + h * qdd) - momentum(q - h * qd, qd - h * qdd)) / (2 * h);
    Vector dLdq(n);
    for (int i = 0; i < n; ++i) {
      const Vector e = Vector::Unit(n, i);
      dLdq[i] = (L(q + h * e, qd) - L(q - h * e, qd)) / (2 * h);
    }
    const Vector tau_fd = dp - dLdq + m.damping_torque(qd);
    const Vector tau = m.inverse_dynamics(q, qd, qdd);
    // Truncation h^2 dominates round-off eps |L| / h here: measured 3.2e-9
    // worst (random6), 1.3e-8 at h = 2e-5 and 8.6e-10 at h = 5e-6 (~h^2);
    // bound 1e-8 (3x, truncation). A wrong inertia component shows at 1e-3.
    const double r = (tau_fd - tau).cwiseAbs().maxCoeff() / (tau.cwiseAbs().maxCoeff() + 1.0);
    record("|tau_fd - tau| / (|tau| + 1)", r);
    EXPECT_LT(r, 1e-8) << "tau " << tau.transpose() << "\nfd  " << tau_fd.transpose();
  }
}

TEST_P(Spatial, KineticEnergyEqualsLinkEnergy) {
  for (int trial = 0; trial < kTrials; ++trial) {
    const Arm a = arm();
    const int n = a.dof();
    const Vector q = angles(n), qd = rates(n);
    const Energy from_m = Lagrangian(a).energy(q, qd), from_links = link_energy(a, q, qd);
    // Round-off: measured 1.1e-15 relative worst; bound ~100x.
    const double r = std::abs(from_m.kinetic - from_links.kinetic) / (from_links.kinetic + 1.0);
    record("|T_M - T_links| / (T + 1)", r);
    EXPECT_LT(r, 1e-13);
    EXPECT_NEAR(from_m.potential, from_links.potential, 1e-13 * (std::abs(from_links.potential) + 1.0));
  }
}

TEST_P(Spatial, NewtonEulerEqualsLagrangian) {
  for (int trial = 0; trial < kTrials; ++trial) {
    const Arm a = arm(/*damped=*/true);
    const int n = a.dof();
    const Vector q = angles(n), qd = rates(n), qdd = accelerations(n);
    const Lagrangian m(a);
    const Vector lag = m.inverse_dynamics(q, qd, qdd), rnea = newton_euler_inverse(a, q, qd, qdd);
    // Two formulations, same doubles in: round-off only. Measured 2.2e-15
    // relative to the largest torque worst; bound 1e-12 as planar (~450x,
    // the contract's bar for agreement).
    const double r = (lag - rnea).cwiseAbs().maxCoeff() / (lag.cwiseAbs().maxCoeff() + 1.0);
    record("|tau_lag - tau_rnea| / (|tau| + 1)", r);
    EXPECT_LT(r, 1e-12);
    // Mass matrix and bias separately, so a wrong term cannot cancel.
    const NewtonEulerT<double> ne(a);
    const Matrix M = m.mass_matrix(q);
    const double rm = (ne.mass_matrix(q) - M).cwiseAbs().maxCoeff() / M.cwiseAbs().maxCoeff();
    record("|M_lag - M_rnea| / |M|", rm);
    EXPECT_LT(rm, 1e-12);
    const Vector b = m.bias(q, qd) + m.damping_torque(qd);
    const double rb =
        (ne.bias_and_damping(q, qd) - b).cwiseAbs().maxCoeff() / (b.cwiseAbs().maxCoeff() + 1.0);
    record("|bias_lag - bias_rnea| / (|bias| + 1)", rb);
    EXPECT_LT(rb, 1e-12);
  }
}

TEST_P(Spatial, ForwardInvertsInverse) {
  for (int trial = 0; trial < kTrials; ++trial) {
    const Lagrangian m(arm(/*damped=*/true));
    const int n = m.dof();
    const Vector q = angles(n), qd = rates(n), qdd = accelerations(n);
    const Vector back = m.forward_dynamics(q, qd, m.inverse_dynamics(q, qd, qdd));
    // LDLT: error ~ cond(M) eps |qdd|; cond(M) reaches ~1e5 for thin links
    // spinning about their length. Measured 2.5e-12 rad/s² worst; bound ~80x.
    const double r = (back - qdd).cwiseAbs().maxCoeff();
    record("|qdd back - qdd| [rad/s^2]", r);
    EXPECT_LT(r, 2e-10);
  }
}

// The orientation's rate: ω̂ = Ṙ Rᵀ, by central differences of R along a
// unit step in q_j, read off as the vector of the skew part.
Eigen::Vector3d angular_rate(const Lagrangian& m, const Vector& q, int link, int j, double h) {
  const Vector e = Vector::Unit(q.size(), j);
  const Eigen::Matrix3d W = (m.link_rotation(q + h * e, link) - m.link_rotation(q - h * e, link)) / (2 * h) *
                            m.link_rotation(q, link).transpose();
  return Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

// The tip's geometric Jacobian against finite differences of the tip
// position (linear rows) and of the last link's orientation (angular rows);
// the same for every link's centre-of-mass and angular Jacobians.
TEST_P(Spatial, JacobiansMatchFiniteDifferencesOfPositionAndOrientation) {
  for (int trial = 0; trial < kTrials; ++trial) {
    const Lagrangian m(arm());
    const int n = m.dof();
    const Vector q = angles(n);
    const Matrix J = m.tip_jacobian(q);
    ASSERT_EQ(J.rows(), 6);
    ASSERT_EQ(J.cols(), n);
    // Central differences, h = 1e-5 rad: truncation h^2 |p'''| / 6 ~ 2e-11
    // |p| and round-off eps |p| / h ~ 2e-11 |p| (reach up to 9 m);
    // measured 1.3e-10 m/rad (linear rows) and 5.7e-11 (angular rows)
    // worst; bound 1e-8 (~80x), which a wrong axis or lever misses by far.
    const double h = 1e-5, tol = 1e-8;
    for (int j = 0; j < n; ++j) {
      const Vector e = Vector::Unit(n, j);
      const Eigen::Vector3d dp = (m.tip_position(q + h * e) - m.tip_position(q - h * e)) / (2 * h);
      const double lin = (dp - J.col(j).head<3>()).cwiseAbs().maxCoeff();
      record("tip linear |fd - J| [m/rad]", lin);
      EXPECT_LT(lin, tol) << "tip linear, column " << j;
      const double ang = (angular_rate(m, q, n - 1, j, h) - J.col(j).tail<3>()).cwiseAbs().maxCoeff();
      record("tip angular |fd - J|", ang);
      EXPECT_LT(ang, tol) << "tip angular, column " << j;
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d dc = (m.com_position(q + h * e, i) - m.com_position(q - h * e, i)) / (2 * h);
        const double com = (dc - m.com_jacobian(q, i).col(j)).cwiseAbs().maxCoeff();
        record("com |fd - Jv| [m/rad]", com);
        EXPECT_LT(com, tol) << "com " << i << ", " << j;
        const double w =
            (angular_rate(m, q, i, j, h) - m.angular_jacobian(q, i).col(j)).cwiseAbs().maxCoeff();
        record("link angular |fd - Jw|", w);
        EXPECT_LT(w, tol) << "angular " << i << ", " << j;
      }
    }
    // The contract's definition, column by column, from the joint positions
    // and axes: round-off of differencing positions, measured 6.7e-16 m;
    // bound ~150x.
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d z = m.joint_axis(q, j);
      const Eigen::Vector3d lin = z.cross(m.joint_position(q, n) - m.joint_position(q, j));
      record("tip |definition - J| [m/rad]", (lin - J.col(j).head<3>()).cwiseAbs().maxCoeff());
      EXPECT_LT((lin - J.col(j).head<3>()).cwiseAbs().maxCoeff(), 1e-13);
      EXPECT_EQ(J.col(j).tail<3>(), z);
    }
    EXPECT_EQ(m.joint_position(q, n), m.tip_position(q));
  }
}

// With zero gravity, torque and damping, E and the angular momentum about
// z_1 are conserved along the free motion (RKF78 reference integrator).
TEST_P(Spatial, MomentumAboutTheBaseAxisIsConservedWithoutGravity) {
  Arm a = arm();
  a.gravity = {0.0, 0.0, 0.0};
  const Lagrangian m(a);
  const int n = m.dof();
  Vector q = angles(n), qd = rates(n) / 2;
  const Acceleration f = [&](const Vector& x, const Vector& v) {
    return m.forward_dynamics(x, v, Vector::Zero(n));
  };
  const Eigen::Vector3d z1 = m.joint_axis(q, 0);
  const Eigen::Vector3d h0 = m.angular_momentum(q, qd);
  const double e0 = m.energy(q, qd).total(), l0 = m.base_angular_momentum(q, qd);
  const double scale = h0.norm() + 1e-3;  // [kg·m²/s]
  double drift = 0.0, energy_drift = 0.0, perpendicular_change = 0.0;
  for (int k = 0; k < 100; ++k) {  // 1 s in steps of 0.01 s
    adaptive_rkf78(f, q, qd, 0.01, 1e-13, 1e-13);
    drift = std::max(drift, std::abs(m.base_angular_momentum(q, qd) - l0) / scale);
    energy_drift = std::max(energy_drift, std::abs(m.energy(q, qd).total() - e0) / (e0 + 1e-6));
    const Eigen::Vector3d dh = m.angular_momentum(q, qd) - h0;
    perpendicular_change = std::max(perpendicular_change, (dh - z1.dot(dh) * z1).norm() / scale);
  }
  record("momentum drift about z_1 / |H|", drift);
  record("energy drift / E", energy_drift);
  record("momentum change off z_1 / |H|", perpendicular_change);
  // RKF78 at 1e-13 per step over 1 s leaves only round-off: measured
  // 1.2e-14 (momentum) and 5.1e-15 (energy) worst relative; bounds ~100x.
  // Leaving out the rotational term I ω, or a wrong inertia, gives O(1).
  EXPECT_LT(drift, 1e-12);
  EXPECT_LT(energy_drift, 5e-13);
  // Not vacuous: the committed models' momentum off z_1 changes by a
  // quarter of |H| (measured 0.25 arm3d, 0.24 arm4_oblique): the bearing
  // takes torque about the other axes.
  if (GetParam().links == 0) {
    EXPECT_GT(perpendicular_change, 0.1);
  }
  // The Lagrangian's momentum is the one Newton–Euler's link velocities
  // give: round-off, measured 5.3e-16; bound ~200x.
  const Eigen::Vector3d ne = NewtonEulerT<double>(a).angular_momentum(q, qd);
  record("|H_lag - H_rnea| / |H|", (ne - m.angular_momentum(q, qd)).norm() / scale);
  EXPECT_LT((ne - m.angular_momentum(q, qd)).norm(), 1e-13 * scale);
}

std::vector<SpatialCase> cases() {
  std::vector<SpatialCase> c = {{"arm3d", 0}, {"arm4_oblique", 0}};
  for (int n = 1; n <= 6; ++n) c.push_back({"random" + std::to_string(n), n});
  return c;
}

INSTANTIATE_TEST_SUITE_P(Spatial, Spatial, ::testing::ValuesIn(cases()),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace crossdyn::analytic
