#include "dart_skeleton.hpp"

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Inertia.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>

#include <limits>
#include <string>

namespace crossdyn::dart_adapter {

using dart::dynamics::BodyNode;
using dart::dynamics::Joint;
using dart::dynamics::RevoluteJoint;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector3d to_eigen(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

// The joint properties that change the physics, explicitly (DART's defaults
// are the same except damping; tests/engines/dart/defaults_test.cpp reads
// them from a fresh joint).
void set_joint_physics(RevoluteJoint& joint, double damping) {
  joint.setActuatorType(Joint::FORCE);  // tau is a command; clipped to the force limits
  joint.setLimitEnforcement(false);     // no JointLimitConstraint
  joint.setPositionLowerLimit(0, -kInf);
  joint.setPositionUpperLimit(0, kInf);
  joint.setVelocityLowerLimit(0, -kInf);
  joint.setVelocityUpperLimit(0, kInf);
  joint.setAccelerationLowerLimit(0, -kInf);
  joint.setAccelerationUpperLimit(0, kInf);
  joint.setForceLowerLimit(0, -kInf);
  joint.setForceUpperLimit(0, kInf);
  joint.setSpringStiffness(0, 0.0);
  joint.setRestPosition(0, 0.0);
  joint.setCoulombFriction(0, 0.0);  // nonzero would add a JointCoulombFrictionConstraint
  joint.setDampingCoefficient(0, damping);
}

}  // namespace

dart::dynamics::SkeletonPtr make_skeleton(const Arm& arm, JointDamping damping) {
  auto skeleton = dart::dynamics::Skeleton::create("arm");
  BodyNode* parent = nullptr;  // the world, for joint 1
  for (int i = 0; i < arm.dof(); ++i) {
    const Link& l = arm.links[i];
    const std::string n = std::to_string(i + 1);

    RevoluteJoint::Properties joint;
    joint.mName = "joint" + n;
    joint.mAxis = to_eigen(l.axis);  // in the joint frame = link i's frame
    joint.mT_ParentBodyToJoint = Eigen::Isometry3d::Identity();
    if (i > 0) joint.mT_ParentBodyToJoint.translation() = Eigen::Vector3d(arm.links[i - 1].length, 0, 0);
    joint.mT_ChildBodyToJoint = Eigen::Isometry3d::Identity();

    BodyNode::Properties body;
    body.mName = "link" + n;
    const Eigen::Vector3d moments(l.ixx(), l.iyy(), l.izz());  // [kg·m²] about the centre of mass
    body.mInertia =
        dart::dynamics::Inertia(l.mass, Eigen::Vector3d(0.5 * l.length, 0, 0), moments.asDiagonal());
    body.mGravityMode = true;

    auto [j, b] = skeleton->createJointAndBodyNodePair<RevoluteJoint>(parent, joint, body);
    set_joint_physics(*j, damping == JointDamping::from_model ? l.damping : 0.0);
    parent = b;
  }
  skeleton->setGravity(to_eigen(arm.gravity));
  skeleton->setSelfCollisionCheck(false);
  skeleton->setMobile(true);
  skeleton->setPositions(Eigen::VectorXd::Zero(arm.dof()));
  skeleton->setVelocities(Eigen::VectorXd::Zero(arm.dof()));
  return skeleton;
}

dart::simulation::WorldPtr make_world(const Arm& arm, double dt) {
  auto world = dart::simulation::World::create("crossdyn");
  world->setTimeStep(dt);
  world->setGravity(to_eigen(arm.gravity));
  world->addSkeleton(make_skeleton(arm, JointDamping::from_model));  // takes the world's dt and gravity
  return world;
}

}  // namespace crossdyn::dart_adapter
