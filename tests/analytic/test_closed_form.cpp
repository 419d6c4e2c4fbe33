// The handout's closed forms, corrected, equal the general Lagrangian; the
// handout's printed 2-link equations do not, and the differences are exactly
// the known mistakes (docs/derivation.md).
#include <gtest/gtest.h>

#include "analytic/closed_form.hpp"
#include "analytic/lagrangian.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::analytic {
namespace {

using crossdyn::testing::random_arm;
using crossdyn::testing::random_vector;
using Vector = Eigen::VectorXd;

class ClosedForm : public ::testing::TestWithParam<int> {};

TEST_P(ClosedForm, EqualsGeneralLagrangian) {
  const int n = GetParam();
  std::mt19937_64 rng(77u + n);
  for (int trial = 0; trial < 50; ++trial) {
    const Arm arm = random_arm(rng, n);
    const Lagrangian model(arm);
    const Vector q = random_vector(rng, n, 3.14), qd = random_vector(rng, n, 4.0);
    const EquationsOfMotion e = closed_form(arm, q, qd);
    const Vector G = model.gravity_torque(q);
    const Vector h = model.bias(q, qd) - G;
    // Same terms, different grouping: round-off of order eps · |term|.
    const double scale = model.mass_matrix(q).norm() * (1.0 + qd.squaredNorm()) + G.norm() + 1.0;
    EXPECT_LT((e.M - model.mass_matrix(q)).cwiseAbs().maxCoeff(), 1e-14 * scale);
    EXPECT_LT((e.h - h).cwiseAbs().maxCoeff(), 1e-14 * scale);
    EXPECT_LT((e.G - G).cwiseAbs().maxCoeff(), 1e-14 * scale);
  }
}

INSTANTIATE_TEST_SUITE_P(Links, ClosedForm, ::testing::Values(2, 3),
                         [](const auto& p) { return std::to_string(p.param) + "links"; });

TEST(ClosedForm, RefusesOtherLinkCounts) {
  std::mt19937_64 rng(1);
  EXPECT_THROW(closed_form(random_arm(rng, 4), Vector::Zero(4), Vector::Zero(4)), InputError);
  EXPECT_THROW(handout_printed(random_arm(rng, 3), Vector::Zero(3), Vector::Zero(3)), InputError);
}

// The handout's printed equations on the 2-link arm of models/arm2.yaml,
// term by term against the correct model. Each expectation names the term
// and states the size of the mistake in closed form.
class HandoutPrinted : public ::testing::Test {
 protected:
  Arm arm = [] {
    Arm a;
    a.links = {{1.0, 0.05, 0.05, 2.0, 0.0}, {0.8, 0.05, 0.05, 1.5, 0.0}};
    return a;
  }();
  const double m2 = 1.5, a1 = 1.0, a2 = 0.8;
  const Vector q = (Vector(2) << 0.4, 0.9).finished();
  const Vector qd = (Vector(2) << 1.3, -0.8).finished();
  EquationsOfMotion printed = handout_printed(arm, q, qd);
  EquationsOfMotion correct = closed_form(arm, q, qd);
};

TEST_F(HandoutPrinted, H11HasHalfA2SquaredForAQuarter) {
  // printed − correct = m2 (½ − ¼) a2² = 0.24 kg·m² for this arm.
  EXPECT_NEAR(printed.M(0, 0) - correct.M(0, 0), 0.25 * m2 * a2 * a2, 1e-15);
  EXPECT_NEAR(printed.M(0, 0) - correct.M(0, 0), 0.24, 1e-15);
  EXPECT_NEAR(printed.M(0, 1), correct.M(0, 1), 1e-15) << "H12 is printed right";
  EXPECT_NEAR(printed.M(1, 1), correct.M(1, 1), 1e-15) << "H22 is printed right";
}

TEST_F(HandoutPrinted, Tau1VelocityTermsLoseA1A2AndUseS1ForS2) {
  const double s1 = std::sin(q[0]), s2 = std::sin(q[1]);
  // printed: −m2 s2 q̇1q̇2 − ½ m2 a1 a2 s1 q̇2²; correct: −m2 a1 a2 s2 q̇1q̇2 − ½ m2 a1 a2 s2 q̇2².
  const double expected = (-m2 * s2 + m2 * a1 * a2 * s2) * qd[0] * qd[1] +
                          (-0.5 * m2 * a1 * a2 * s1 + 0.5 * m2 * a1 * a2 * s2) * qd[1] * qd[1];
  EXPECT_NEAR(printed.h[0] - correct.h[0], expected, 1e-14);
  EXPECT_GT(std::abs(printed.h[0] - correct.h[0]), 0.1) << "a mistake of this size must show";
}

TEST_F(HandoutPrinted, Tau2VelocityTermDropsDTdTheta2) {
  const double s1 = std::sin(q[0]), s2 = std::sin(q[1]);
  // printed: −½ m2 a1 a2 s1 q̇1q̇2; correct: +½ m2 a1 a2 s2 q̇1².
  const double expected = -0.5 * m2 * a1 * a2 * s1 * qd[0] * qd[1] - 0.5 * m2 * a1 * a2 * s2 * qd[0] * qd[0];
  EXPECT_NEAR(printed.h[1] - correct.h[1], expected, 1e-14);
  EXPECT_GT(std::abs(printed.h[1] - correct.h[1]), 0.1);
}

TEST_F(HandoutPrinted, GravityTermsArePrintedRight) {
  EXPECT_NEAR(printed.G[0], correct.G[0], 1e-13);
  EXPECT_NEAR(printed.G[1], correct.G[1], 1e-13);
}

TEST(HandoutJacobian, PrintedJv3FirstRowDiffersFromTheCorrectOne) {
  // The handout prints J_v3's first row as
  //   −a1 s1 − a2/2 s12 − a3 s123, −a2/2 s12 − a3/2 s123, −a3/2 s123
  // for the correct −a1 s1 − a2 s12 − a3/2 s123, −a2 s12 − a3/2 s123, −a3/2 s123.
  Arm arm;
  arm.links = {{1.0, 0.05, 0.05, 2.0, 0.0}, {0.8, 0.05, 0.05, 1.5, 0.0}, {0.6, 0.05, 0.05, 1.0, 0.0}};
  const Vector q = (Vector(3) << 0.3, 0.5, -0.4).finished();
  const double a1 = 1.0, a2 = 0.8, a3 = 0.6;
  const double s1 = std::sin(q[0]), s12 = std::sin(q[0] + q[1]), s123 = std::sin(q.sum());
  const Eigen::MatrixXd J = Lagrangian(arm).com_jacobian(q, 2);
  EXPECT_NEAR(J(0, 0), -a1 * s1 - a2 * s12 - 0.5 * a3 * s123, 1e-15);
  EXPECT_NEAR(J(0, 1), -a2 * s12 - 0.5 * a3 * s123, 1e-15);
  EXPECT_NEAR(J(0, 2), -0.5 * a3 * s123, 1e-15);
  EXPECT_GT(std::abs(J(0, 0) - (-a1 * s1 - 0.5 * a2 * s12 - a3 * s123)), 0.1);
  EXPECT_GT(std::abs(J(0, 1) - (-0.5 * a2 * s12 - 0.5 * a3 * s123)), 0.1);
}

}  // namespace
}  // namespace crossdyn::analytic
