// The analytic plugin on spatial arms, loaded as the harness loads it:
// every formulation but the handout's takes any joint axes, offers the tip
// natively and energy; closed and handout refuse a spatial arm as
// Unsupported but still run planar arms. Through the CLI too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "analytic/lagrangian.hpp"
#include "crossdyn/engine.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"
#include "support/run_command.hpp"

namespace crossdyn {
namespace {

using ::testing::HasSubstr;

Arm model(const std::string& name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}

std::unique_ptr<Engine> make(const std::string& id, const Arm& arm) {
  return Registry::instance().create(EngineId::parse(id), arm, EngineConfig{});
}

class AnalyticSpatial : public ::testing::TestWithParam<std::string> {};

TEST_P(AnalyticSpatial, RunsArm3dWithTipEnergyAndTheContractTorque) {
  const Arm arm = model("arm3d");
  auto engine = make("analytic:" + GetParam(), arm);
  const Capabilities c = engine->capabilities();
  EXPECT_EQ(c.tip_position.support, Support::native);
  EXPECT_EQ(c.tip_jacobian.support, Support::native);
  EXPECT_TRUE(c.energy.offered());
  const Eigen::Vector3d q(0.1, 0.2, 0.3), qd(0.5, -0.7, 0.9), qdd(1.0, 2.0, 3.0);
  const Eigen::VectorXd tau = engine->inverse_dynamics(q, qd, qdd);
  // The contract's figures; 1e-13 N·m as in tests/analytic/test_spatial_contract.cpp.
  EXPECT_NEAR(tau[0], 8.447160151150133, 1e-13);
  EXPECT_NEAR(tau[1], 19.626820806346117, 1e-13);
  EXPECT_NEAR(tau[2], 0.0012020188654464081, 1e-13);
  const analytic::Lagrangian ref(arm);
  EXPECT_EQ(engine->tip_position(q), ref.tip_position(q));
  EXPECT_EQ(engine->tip_jacobian(q), ref.tip_jacobian(q));
  engine->set_state(q, qd);
  const Energy e = engine->energy(), r = ref.energy(q, qd);
  // rnea's energy comes from its own link velocities: round-off apart.
  EXPECT_NEAR(e.kinetic, r.kinetic, 1e-14 * r.kinetic);
  EXPECT_NEAR(e.potential, r.potential, 1e-14 * std::abs(r.potential));
  engine->step(Eigen::Vector3d::Zero());  // and it integrates
  EXPECT_TRUE(engine->q().allFinite());
}

INSTANTIATE_TEST_SUITE_P(Variants, AnalyticSpatial, ::testing::Values("lagrange", "euler", "rk4", "rnea"));

TEST(AnalyticSpatial, ClosedAndHandoutRefuseASpatialArm) {
  for (const char* variant : {"closed", "handout"}) {
    Arm arm = model("arm3d");
    if (std::string(variant) == "handout") arm.links.resize(2);
    try {
      make(std::string("analytic:") + variant, arm);
      ADD_FAILURE() << variant << " accepted a spatial arm";
    } catch (const Unsupported& e) {
      EXPECT_THAT(e.what(), HasSubstr("supports planar arms only")) << variant;
      EXPECT_THAT(e.what(), HasSubstr("joint 1 of 'arm3d'")) << variant;
    }
  }
}

TEST(AnalyticSpatial, ClosedAndHandoutStillRunPlanarArms) {
  const Eigen::Vector3d q(0.1, 0.2, 0.3), qd(0.5, -0.7, 0.9), qdd(1.0, 2.0, 3.0);
  const Eigen::VectorXd tau = make("analytic:closed", model("arm3"))->inverse_dynamics(q, qd, qdd);
  // engine-notes.md's reference digits for arm3 (closed form: round-off of them).
  EXPECT_NEAR(tau[0], 65.869089899031479, 1e-12);
  EXPECT_NEAR(tau[1], 22.924211349240579, 1e-12);
  EXPECT_NEAR(tau[2], 4.1401236647959951, 1e-12);
  auto handout = make("analytic:handout", model("arm2"));
  EXPECT_TRUE(handout->inverse_dynamics(q.head(2), qd.head(2), qdd.head(2)).allFinite());
  // The planar tip: the handout's end-effector position, x-y plane.
  EXPECT_EQ(handout->tip_position(q.head(2))[2], 0.0);
}

TEST(AnalyticSpatial, CliInverseOnArm3dGivesTheContractDigitsAndClosedExitsTwo) {
  const std::string m = std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3d.yaml";
  const std::string in = "q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n0.1,0.2,0.3,0.5,-0.7,0.9,1,2,3\n";
  const testing::CommandResult ok =
      testing::run_crossdyn("inverse --model " + m + " --engine analytic:rnea -i -", in);
  ASSERT_EQ(ok.status, 0) << ok.err;
  double t[3];
  ASSERT_EQ(std::sscanf(ok.out.c_str(), "tau1,tau2,tau3\n%lf,%lf,%lf", &t[0], &t[1], &t[2]), 3) << ok.out;
  EXPECT_NEAR(t[0], 8.447160151150133, 1e-13);
  EXPECT_NEAR(t[1], 19.626820806346117, 1e-13);
  EXPECT_NEAR(t[2], 0.0012020188654464081, 1e-13);
  const testing::CommandResult no =
      testing::run_crossdyn("inverse --model " + m + " --engine analytic:closed -i -", in);
  EXPECT_EQ(no.status, 2);
  EXPECT_THAT(no.err, HasSubstr("supports planar arms only"));
  EXPECT_EQ(no.out, "");
}

}  // namespace
}  // namespace crossdyn
