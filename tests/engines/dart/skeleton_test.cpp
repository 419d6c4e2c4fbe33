// The Skeleton the adapter builds (adapters/dart/dart_skeleton.cpp) is the
// contract's arm: names, masses, inertias, centres of mass, axes, joint
// offsets, and the world frames they give at random angles, on the planar
// default arm and on spatial arms. White-box: DART is linked directly.
#include <gtest/gtest.h>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <limits>
#include <random>
#include <set>

#include "analytic/lagrangian.hpp"
#include "dart_skeleton.hpp"
#include "dart_support.hpp"
#include "dart_test_support.hpp"
#include "model/model_file.hpp"

namespace crossdyn::testing {
namespace {

using dart::dynamics::Joint;
using dart::dynamics::RevoluteJoint;
using dart_adapter::JointDamping;
using dart_adapter::make_skeleton;

dart::dynamics::SkeletonPtr build(const Arm& arm, JointDamping damping = JointDamping::from_model) {
  dart::dynamics::SkeletonPtr s;
  dart_adapter::call_dart("build", [&] { s = make_skeleton(arm, damping); });
  return s;
}

std::vector<Arm> arms() { return {arm3(), arm3_damped(), arm3d(), arm4_oblique_damped()}; }

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(DartSkeleton, BodiesAndJointsAreTheArmsLinks) {
  for (const Arm& arm : arms()) {
    SCOPED_TRACE(arm.name);
    const auto s = build(arm);
    ASSERT_EQ(s->getNumBodyNodes(), std::size_t(arm.dof()));
    ASSERT_EQ(s->getNumJoints(), std::size_t(arm.dof()));
    ASSERT_EQ(s->getNumDofs(), std::size_t(arm.dof()));
    std::set<std::string> names;
    for (int i = 0; i < arm.dof(); ++i) {
      SCOPED_TRACE("link " + std::to_string(i + 1));
      const Link& l = arm.links[i];
      const dart::dynamics::BodyNode* b = s->getBodyNode(i);
      const auto* j = dynamic_cast<const RevoluteJoint*>(b->getParentJoint());
      ASSERT_NE(j, nullptr);
      EXPECT_EQ(b->getName(), "link" + std::to_string(i + 1));
      EXPECT_EQ(j->getName(), "joint" + std::to_string(i + 1));
      names.insert(b->getName());
      names.insert(j->getName());
      // Chain: body i's parent is body i-1 (the world for the first).
      EXPECT_EQ(b->getParentBodyNode(), i == 0 ? nullptr : s->getBodyNode(i - 1));
      EXPECT_EQ(j->getIndexInSkeleton(0), std::size_t(i));
      // Mass, centre of mass and inertia about it, in the link frame: exact.
      EXPECT_EQ(b->getMass(), l.mass);
      EXPECT_EQ(b->getLocalCOM(), Eigen::Vector3d(0.5 * l.length, 0, 0));
      const Eigen::Matrix3d moment = b->getInertia().getMoment();
      EXPECT_EQ(moment, Eigen::Matrix3d(Eigen::Vector3d(l.ixx(), l.iyy(), l.izz()).asDiagonal()));
      EXPECT_TRUE(b->getGravityMode());
      EXPECT_EQ(b->getNumShapeNodes(), 0u) << "no collision or visual shapes";
      // Axis k_i in the joint frame, which is the link frame.
      const Eigen::Vector3d k(l.axis[0], l.axis[1], l.axis[2]);
      EXPECT_LT((j->getAxis() - k).cwiseAbs().maxCoeff(), 1e-16);
      EXPECT_TRUE(j->getTransformFromChildBodyNode().isApprox(Eigen::Isometry3d::Identity(), 0.0));
      Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();
      if (i > 0) parent_to_joint.translation() = Eigen::Vector3d(arm.links[i - 1].length, 0, 0);
      EXPECT_EQ(j->getTransformFromParentBodyNode().matrix(), parent_to_joint.matrix());
      // Physics-changing joint properties.
      EXPECT_EQ(j->getDampingCoefficient(0), l.damping);
      EXPECT_EQ(j->getSpringStiffness(0), 0.0);
      EXPECT_EQ(j->getCoulombFriction(0), 0.0);
      EXPECT_EQ(j->getActuatorType(), Joint::FORCE);
      EXPECT_FALSE(j->areLimitsEnforced());
      EXPECT_EQ(j->getPositionLowerLimit(0), -kInf);
      EXPECT_EQ(j->getPositionUpperLimit(0), kInf);
      EXPECT_EQ(j->getVelocityLowerLimit(0), -kInf);
      EXPECT_EQ(j->getVelocityUpperLimit(0), kInf);
      EXPECT_EQ(j->getForceLowerLimit(0), -kInf);
      EXPECT_EQ(j->getForceUpperLimit(0), kInf);
    }
    EXPECT_EQ(names.size(), std::size_t(2 * arm.dof())) << "names are unique";
    EXPECT_EQ(s->getGravity(), gravity(arm));
    EXPECT_FALSE(s->isEnabledSelfCollisionCheck());
    EXPECT_TRUE(s->isMobile());
  }
}

TEST(DartSkeleton, QuerySkeletonHasNoJointDamping) {
  const Arm arm = arm4_oblique_damped();
  const auto s = build(arm, JointDamping::none);
  for (std::size_t i = 0; i < s->getNumJoints(); ++i)
    EXPECT_EQ(s->getJoint(i)->getDampingCoefficient(0), 0.0);
}

// DART's forward kinematics at random angles reproduce the contract's frames
// (R_i, p_i, c_i, the tip; the analytic model's kinematics) to round-off.
TEST(DartSkeleton, WorldFramesFollowTheContract) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  double worst = 0.0;
  for (const Arm& arm : arms()) {
    const auto s = build(arm);
    const analytic::Lagrangian model(arm);
    for (int k = 0; k < 50; ++k) {
      Eigen::VectorXd q(arm.dof());
      for (auto& x : q) x = u(rng);
      s->setPositions(q);
      for (int i = 0; i < arm.dof(); ++i) {
        const dart::dynamics::BodyNode* b = s->getBodyNode(i);
        worst = std::max(worst,
                         (b->getWorldTransform().linear() - model.link_rotation(q, i)).cwiseAbs().maxCoeff());
        worst = std::max(
            worst, (b->getWorldTransform().translation() - model.joint_position(q, i)).cwiseAbs().maxCoeff());
        worst = std::max(worst, (b->getCOM() - model.com_position(q, i)).cwiseAbs().maxCoeff());
      }
      const Eigen::Vector3d tip =
          s->getBodyNode(arm.dof() - 1)->getWorldTransform() * Eigen::Vector3d(arm.links.back().length, 0, 0);
      worst = std::max(worst, (tip - model.tip_position(q)).cwiseAbs().maxCoeff());
    }
  }
  std::printf("DART frames vs contract frames, 4 arms x 50 poses: max |error| %.3g (m or 1)\n", worst);
  EXPECT_LT(worst, 1e-13);  // round-off on lengths <= 3 m: measured 8.9e-16
}

}  // namespace
}  // namespace crossdyn::testing
