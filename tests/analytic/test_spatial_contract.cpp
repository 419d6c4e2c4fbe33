// The spatial convention pinned before anything is built on it: the
// contract's cross-checked torque for models/arm3d.yaml (MuJoCo mj_inverse on
// an MJCF following the contract's frames, and an independent world-frame
// Newton–Euler, agree to 1e-14 there), reproduced by both of crossdyn's
// formulations.
#include <gtest/gtest.h>

#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "model/model_file.hpp"

namespace crossdyn::analytic {
namespace {

const double kContractTau[3] = {8.447160151150133, 19.626820806346117, 0.0012020188654464081};

struct ContractState {
  Arm arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3d.yaml");
  Eigen::VectorXd q = Eigen::Vector3d(0.1, 0.2, 0.3), qd = Eigen::Vector3d(0.5, -0.7, 0.9),
                  qdd = Eigen::Vector3d(1.0, 2.0, 3.0);
};

// 1e-13 N·m: the contract's sources agree to 1e-14; each double evaluation
// is good to a few ulps of the ~20 N·m terms summed (measured: rnea 0, 0,
// -1.7e-16; Lagrangian 0, -7.1e-15, -1.4e-16 N·m).
constexpr double kTol = 1e-13;

void expect_contract(const Eigen::VectorXd& tau, const char* who) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(tau[i], kContractTau[i], kTol) << who << " tau" << i + 1;
  std::printf("arm3d tau (%s) = %.17g, %.17g, %.17g; error %.2g, %.2g, %.2g N·m\n", who, tau[0], tau[1],
              tau[2], tau[0] - kContractTau[0], tau[1] - kContractTau[1], tau[2] - kContractTau[2]);
}

TEST(SpatialContract, NewtonEulerReproducesTheContractTorqueOnArm3d) {
  const ContractState s;
  expect_contract(newton_euler_inverse(s.arm, s.q, s.qd, s.qdd), "rnea");
}

TEST(SpatialContract, LagrangianReproducesTheContractTorqueOnArm3d) {
  const ContractState s;
  expect_contract(Lagrangian(s.arm).inverse_dynamics(s.q, s.qd, s.qdd), "Lagrangian");
}

}  // namespace
}  // namespace crossdyn::analytic
