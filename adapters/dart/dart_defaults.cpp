#include "dart_defaults.hpp"

#include <dart/collision/CollisionDetector.hpp>
#include <dart/constraint/BoxedLcpConstraintSolver.hpp>
#include <dart/constraint/BoxedLcpSolver.hpp>
#include <dart/constraint/ContactConstraint.hpp>
#include <dart/constraint/JointLimitConstraint.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>

#include <cxxabi.h>

#include <cstdlib>
#include <memory>
#include <typeinfo>

#include "dart_support.hpp"

namespace crossdyn::dart_adapter {
namespace {

std::string demangled(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status),
                                              std::free);
  return status == 0 && name ? name.get() : t.name();
}

Defaults read_defaults() {
  using namespace dart;
  Defaults d;
  auto world = simulation::World::create("defaults");
  d.time_step = world->getTimeStep();
  d.world_gravity = world->getGravity();
  constraint::ConstraintSolver* solver = world->getConstraintSolver();
  d.constraint_solver = demangled(typeid(*solver));
  d.lcp_solver = d.lcp_secondary = "none";
  if (auto* boxed = dynamic_cast<constraint::BoxedLcpConstraintSolver*>(solver)) {
    if (boxed->getBoxedLcpSolver()) d.lcp_solver = boxed->getBoxedLcpSolver()->getType();
    if (boxed->getSecondaryBoxedLcpSolver()) d.lcp_secondary = boxed->getSecondaryBoxedLcpSolver()->getType();
  }
  d.collision_detector = solver->getCollisionDetector() ? solver->getCollisionDetector()->getType() : "none";

  auto skeleton = dynamics::Skeleton::create("defaults");
  d.skeleton_gravity = skeleton->getGravity();
  d.self_collision_check = skeleton->isEnabledSelfCollisionCheck();
  d.mobile = skeleton->isMobile();
  auto [joint, body] = skeleton->createJointAndBodyNodePair<dynamics::RevoluteJoint>();
  d.gravity_mode = body->getGravityMode();
  d.collidable = body->isCollidable();
  d.mass = body->getMass();
  d.moment = body->getInertia().getMoment();
  d.com = body->getLocalCOM();
  d.actuator_type = actuator_name(joint->getActuatorType());
  d.limits_enforced = joint->areLimitsEnforced();
  d.position_lower = joint->getPositionLowerLimit(0);
  d.position_upper = joint->getPositionUpperLimit(0);
  d.velocity_lower = joint->getVelocityLowerLimit(0);
  d.velocity_upper = joint->getVelocityUpperLimit(0);
  d.acceleration_lower = joint->getAccelerationLowerLimit(0);
  d.acceleration_upper = joint->getAccelerationUpperLimit(0);
  d.force_lower = joint->getForceLowerLimit(0);
  d.force_upper = joint->getForceUpperLimit(0);
  d.damping = joint->getDampingCoefficient(0);
  d.spring_stiffness = joint->getSpringStiffness(0);
  d.rest_position = joint->getRestPosition(0);
  d.coulomb_friction = joint->getCoulombFriction(0);

  d.contact_erp = constraint::ContactConstraint::getErrorReductionParameter();
  d.contact_error_allowance = constraint::ContactConstraint::getErrorAllowance();
  d.contact_max_erv = constraint::ContactConstraint::getMaxErrorReductionVelocity();
  d.contact_cfm = constraint::ContactConstraint::getConstraintForceMixing();
  d.limit_erp = constraint::JointLimitConstraint::getErrorReductionParameter();
  d.limit_error_allowance = constraint::JointLimitConstraint::getErrorAllowance();
  d.limit_max_erv = constraint::JointLimitConstraint::getMaxErrorReductionVelocity();
  d.limit_cfm = constraint::JointLimitConstraint::getConstraintForceMixing();
  return d;
}

}  // namespace

const Defaults& defaults() {
  static const Defaults d = [] {
    Defaults out;
    call_dart("dart: reading DART's defaults", [&] { out = read_defaults(); });
    return out;
  }();
  return d;
}

std::string actuator_name(int type) {
  switch (type) {
    case dart::dynamics::Joint::FORCE: return "FORCE";
    case dart::dynamics::Joint::PASSIVE: return "PASSIVE";
    case dart::dynamics::Joint::SERVO: return "SERVO";
    case dart::dynamics::Joint::MIMIC: return "MIMIC";
    case dart::dynamics::Joint::ACCELERATION: return "ACCELERATION";
    case dart::dynamics::Joint::VELOCITY: return "VELOCITY";
    case dart::dynamics::Joint::LOCKED: return "LOCKED";
  }
  return "unknown (" + std::to_string(type) + ")";
}

}  // namespace crossdyn::dart_adapter
