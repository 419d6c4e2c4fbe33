// The dart plugin's dynamics against references, through the registry as
// the CLI loads it: the contract's torques at its test state (arm3, arm3d),
// inverse and forward dynamics, mass matrix, bias, energy, tip and tip
// Jacobian against the analytic Lagrangian, on planar and spatial arms.
#include <gtest/gtest.h>

#include <random>

#include "analytic/lagrangian.hpp"
#include "dart_test_support.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::testing {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

const Vector kQ = (Vector(3) << 0.1, 0.2, 0.3).finished();
const Vector kQd = (Vector(3) << 0.5, -0.7, 0.9).finished();
const Vector kQdd = (Vector(3) << 1.0, 2.0, 3.0).finished();

// The contract's reference torques (contract.md; docs: engine-notes).
TEST(DartDynamics, ContractTorqueOfArm3) {
  const Vector expected =
      (Vector(3) << 65.869089899031479, 22.924211349240579, 4.1401236647959951).finished();
  const Vector tau = make_dart(arm3())->inverse_dynamics(kQ, kQd, kQdd);
  std::printf("dart arm3 tau = %.17g %.17g %.17g, max |error| %.3g N·m\n", tau[0], tau[1], tau[2],
              (tau - expected).cwiseAbs().maxCoeff());
  EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(DartDynamics, ContractTorqueOfArm3d) {
  const Vector expected =
      (Vector(3) << 8.447160151150133, 19.626820806346117, 0.0012020188654464081).finished();
  const Vector tau = make_dart(arm3d())->inverse_dynamics(kQ, kQd, kQdd);  // models/arm3d.yaml
  std::printf("dart arm3d tau = %.17g %.17g %.17g, max |error| %.3g N·m\n", tau[0], tau[1], tau[2],
              (tau - expected).cwiseAbs().maxCoeff());
  EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-13);
}

// Worst residuals of every dynamics query over random states.
struct Residuals {
  double tau_abs = 0, tau_rel = 0, qdd_rel = 0, m_rel = 0, bias_rel = 0, energy_rel = 0;
};

// Against the analytic Lagrangian (spatial since milestone c).
Residuals measure(const Arm& arm, unsigned seed) {
  auto dart = make_dart(arm);
  const analytic::Lagrangian lagrangian(arm);
  std::mt19937_64 rng(seed);
  const int n = arm.dof();
  const double scale = arm.energy_scale_or_kinetic();
  Residuals r;
  for (int k = 0; k < 200; ++k) {
    const Vector q = random_vector(rng, n, M_PI), qd = random_vector(rng, n, 3.0),
                 qdd = random_vector(rng, n, 10.0), tau_in = random_vector(rng, n, 20.0);
    const Vector tau = lagrangian.inverse_dynamics(q, qd, qdd);
    const Vector qdd_ref = lagrangian.forward_dynamics(q, qd, tau_in);
    const Matrix m_ref = lagrangian.mass_matrix(q);
    const Vector bias_ref = lagrangian.bias(q, qd);
    const Energy e_ref = lagrangian.energy(q, qd);

    const Vector tau_dart = dart->inverse_dynamics(q, qd, qdd);
    r.tau_abs = std::max(r.tau_abs, (tau_dart - tau).cwiseAbs().maxCoeff());
    r.tau_rel = std::max(r.tau_rel, relative(tau_dart, tau));
    r.qdd_rel = std::max(r.qdd_rel, relative(dart->forward_dynamics(q, qd, tau_in), qdd_ref));
    r.m_rel = std::max(r.m_rel, relative(dart->mass_matrix(q), m_ref));
    r.bias_rel = std::max(r.bias_rel, relative(dart->bias(q, qd), bias_ref));
    dart->set_state(q, qd);
    const Energy e = dart->energy();
    r.energy_rel = std::max({r.energy_rel, std::abs(e.kinetic - e_ref.kinetic) / scale,
                             std::abs(e.potential - e_ref.potential) / scale});
  }
  std::printf(
      "dart %-14s 200 states: tau max |err| %.3g N·m (rel %.3g), qdd rel %.3g, M rel %.3g, bias rel %.3g, "
      "energy rel %.3g\n",
      arm.name.c_str(), r.tau_abs, r.tau_rel, r.qdd_rel, r.m_rel, r.bias_rel, r.energy_rel);
  return r;
}

// Native routines against exact references: round-off only, relative to
// max(1, largest reference entry). Measured (printed above): <= 3e-15 on
// the 3- and 4-link arms, 9.5e-15 on the random 6-link arm (torque);
// forward dynamics loses cond(M) more: 9.7e-14. Bounds ~100x the worst; a
// modelling error (a 5% inertia, DART's implicit damping left in) is
// >= 3e-5 (defaults_test.cpp).
constexpr double kRoundOff = 1e-12;
constexpr double kForwardRoundOff = 1e-11;

class DartVsReference : public ::testing::TestWithParam<std::string> {};

TEST_P(DartVsReference, EveryQueryToRoundOff) {
  std::mt19937_64 rng(20240611);
  Arm arm;
  const std::string name = GetParam();
  if (name == "arm3") arm = arm3();
  if (name == "arm3_damped") arm = arm3_damped();
  if (name == "arm3d") arm = arm3d();
  if (name == "arm4_oblique_damped") arm = arm4_oblique_damped();
  if (name == "random6_damped") arm = random_arm(rng, 6, true), arm.name = "random6_damped";
  ASSERT_FALSE(arm.links.empty()) << name;
  const Residuals r = measure(arm, 7);
  EXPECT_LT(r.tau_rel, kRoundOff);
  EXPECT_LT(r.qdd_rel, kForwardRoundOff);
  EXPECT_LT(r.m_rel, kRoundOff);
  EXPECT_LT(r.bias_rel, kRoundOff);
  EXPECT_LT(r.energy_rel, kRoundOff);
}

INSTANTIATE_TEST_SUITE_P(Arms, DartVsReference,
                         ::testing::Values("arm3", "arm3_damped", "arm3d", "arm4_oblique_damped",
                                           "random6_damped"));

// Tip and its Jacobian against the analytic model, and the Jacobian against
// finite differences of DART's own tip (a check on the row order).
TEST(DartDynamics, TipPositionAndJacobian) {
  std::mt19937_64 rng(5);
  for (const Arm& arm : {arm3(), arm3d(), arm4_oblique_damped()}) {
    auto dart = make_dart(arm);
    const analytic::Lagrangian model(arm);
    double worst_p = 0, worst_j = 0, worst_fd = 0;
    for (int k = 0; k < 50; ++k) {
      const Vector q = random_vector(rng, arm.dof(), M_PI);
      worst_p = std::max(worst_p, (dart->tip_position(q) - model.tip_position(q)).cwiseAbs().maxCoeff());
      const Matrix J = dart->tip_jacobian(q);
      worst_j = std::max(worst_j, (J - model.tip_jacobian(q)).cwiseAbs().maxCoeff());
      for (int j = 0; j < arm.dof(); ++j) {  // central differences, step 1e-6
        const double h = 1e-6;
        const Vector dq = Vector::Unit(arm.dof(), j) * h;
        const Eigen::Vector3d d = (dart->tip_position(q + dq) - dart->tip_position(q - dq)) / (2 * h);
        worst_fd = std::max(worst_fd, (d - J.col(j).head<3>()).cwiseAbs().maxCoeff());
      }
    }
    std::printf("dart %s tip: position %.3g m, Jacobian %.3g, Jacobian vs finite differences %.3g\n",
                arm.name.c_str(), worst_p, worst_j, worst_fd);
    // Round-off: measured <= 6.7e-16 m (position) and 1.6e-15 (Jacobian).
    EXPECT_LT(worst_p, 1e-13);
    EXPECT_LT(worst_j, 1e-13);
    // Central differences: truncation h² ~ 1e-12 plus cancellation eps/h ~ 2e-10;
    // measured 4.4e-10. A transposed or misordered row block is off by ~1.
    EXPECT_LT(worst_fd, 1e-8);
  }
}

TEST(DartDynamics, QueriesDoNotDisturbTheStepper) {
  const Arm arm = arm4_oblique_damped();
  const int n = arm.dof();
  auto probed = make_dart(arm, 1e-3), quiet = make_dart(arm, 1e-3);
  std::mt19937_64 rng(3);
  const Vector q0 = random_vector(rng, n, 1.0), qd0 = random_vector(rng, n, 1.0),
               tau = random_vector(rng, n, 2.0);
  probed->set_state(q0, qd0);
  quiet->set_state(q0, qd0);
  for (int k = 0; k < 50; ++k) {
    probed->inverse_dynamics(random_vector(rng, n, 3), random_vector(rng, n, 3), random_vector(rng, n, 3));
    probed->forward_dynamics(random_vector(rng, n, 3), random_vector(rng, n, 3), random_vector(rng, n, 3));
    probed->mass_matrix(random_vector(rng, n, 3));
    probed->bias(random_vector(rng, n, 3), random_vector(rng, n, 3));
    probed->energy();
    probed->tip_position(random_vector(rng, n, 3));
    probed->tip_jacobian(random_vector(rng, n, 3));
    probed->step(tau);
    quiet->step(tau);
    ASSERT_EQ(probed->q(), quiet->q()) << "step " << k;
    ASSERT_EQ(probed->qd(), quiet->qd()) << "step " << k;
  }
}

}  // namespace
}  // namespace crossdyn::testing
