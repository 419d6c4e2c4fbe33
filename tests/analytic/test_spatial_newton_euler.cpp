// The spatial convention pinned before anything is built on it: the
// contract's cross-checked torque for models/arm3d.yaml (MuJoCo mj_inverse on
// an MJCF following the contract's frames, and an independent world-frame
// Newton–Euler, agree to 1e-14 there).
#include <gtest/gtest.h>

#include "analytic/newton_euler.hpp"
#include "model/model_file.hpp"

namespace crossdyn::analytic {
namespace {

TEST(SpatialNewtonEuler, ReproducesTheContractTorqueOnArm3d) {
  const Arm arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3d.yaml");
  const Eigen::Vector3d q(0.1, 0.2, 0.3), qd(0.5, -0.7, 0.9), qdd(1.0, 2.0, 3.0);
  const Eigen::VectorXd tau = newton_euler_inverse(arm, q, qd, qdd);
  const double want[3] = {8.447160151150133, 19.626820806346117, 0.0012020188654464081};
  // 1e-13 N·m: the contract's sources agree to 1e-14; the double evaluation
  // of this pass is good to a few ulps of the ~20 N·m terms (~1e-14).
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(tau[i], want[i], 1e-13) << "tau" << i + 1;
  std::printf("arm3d tau (rnea) = %.17g, %.17g, %.17g; error %.2g, %.2g, %.2g N·m\n", tau[0], tau[1], tau[2],
              tau[0] - want[0], tau[1] - want[1], tau[2] - want[2]);
}

}  // namespace
}  // namespace crossdyn::analytic
