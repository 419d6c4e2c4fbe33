#include "dart_defaults.hpp"

#include <dart/collision/CollisionDetector.hpp>
#include <dart/constraint/BoxedLcpConstraintSolver.hpp>
#include <dart/constraint/BoxedLcpSolver.hpp>
#include <dart/constraint/ContactConstraint.hpp>
#include <dart/constraint/JointLimitConstraint.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>

#include <cxxabi.h>

#include <cstdlib>
#include <functional>
#include <memory>
#include <typeinfo>
#include <vector>

#include "dart_support.hpp"

namespace crossdyn::dart_adapter {
namespace {

using dart::dynamics::Joint;

std::string demangled(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status),
                                              std::free);
  return status == 0 && name ? name.get() : t.name();
}

std::string vec3(const Eigen::Vector3d& v) {
  return format_exact(v[0]) + " " + format_exact(v[1]) + " " + format_exact(v[2]);
}
std::string on_off(bool b) { return b ? "on" : "off"; }

std::string actuator_name(Joint::ActuatorType type) {
  switch (type) {
    case Joint::FORCE: return "FORCE";
    case Joint::PASSIVE: return "PASSIVE";
    case Joint::SERVO: return "SERVO";
    case Joint::MIMIC: return "MIMIC";
    case Joint::ACCELERATION: return "ACCELERATION";
    case Joint::VELOCITY: return "VELOCITY";
    case Joint::LOCKED: return "LOCKED";
  }
  return "unknown (" + std::to_string(static_cast<int>(type)) + ")";
}

// One value when every entry agrees, else all of them, space-separated.
std::string once_or_each(const std::vector<std::string>& v) {
  bool same = true;
  for (const std::string& x : v) same = same && x == v.front();
  if (v.empty()) return "none";
  if (same) return v.front();
  std::string all;
  for (const std::string& x : v) all += (all.empty() ? "" : " ") + x;
  return all;
}

// A property of every joint's first (only) degree of freedom.
std::string per_joint(const dart::dynamics::Skeleton& s, const std::function<std::string(const Joint&)>& f) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < s.getNumJoints(); ++i) v.push_back(f(*s.getJoint(i)));
  return once_or_each(v);
}
std::string per_body(const dart::dynamics::Skeleton& s,
                     const std::function<std::string(const dart::dynamics::BodyNode&)>& f) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < s.getNumBodyNodes(); ++i) v.push_back(f(*s.getBodyNode(i)));
  return once_or_each(v);
}

}  // namespace

Reading read_settings(const dart::simulation::World& world, const dart::dynamics::Skeleton& s) {
  using namespace dart;
  Reading r;
  r.time_step = format_exact(world.getTimeStep());
  r.gravity = vec3(world.getGravity());
  r.skeleton_gravity = vec3(s.getGravity());
  r.gravity_mode = per_body(s, [](const auto& b) { return on_off(b.getGravityMode()); });
  r.collidable = per_body(s, [](const auto& b) { return on_off(b.isCollidable()); });
  std::size_t shapes = 0;
  for (std::size_t i = 0; i < s.getNumBodyNodes(); ++i) shapes += s.getBodyNode(i)->getNumShapeNodes();
  r.shapes = shapes == 0 ? "none" : std::to_string(shapes) + " ShapeNodes";
  r.masses = per_body(s, [](const auto& b) { return format_exact(b.getMass()); });
  r.joint_damping = per_joint(s, [](const Joint& j) { return format_exact(j.getDampingCoefficient(0)); });
  r.spring_stiffness = per_joint(s, [](const Joint& j) { return format_exact(j.getSpringStiffness(0)); });
  r.rest_position = per_joint(s, [](const Joint& j) { return format_exact(j.getRestPosition(0)); });
  r.coulomb_friction = per_joint(s, [](const Joint& j) { return format_exact(j.getCoulombFriction(0)); });
  r.actuator_type = per_joint(s, [](const Joint& j) { return actuator_name(j.getActuatorType()); });
  r.limit_enforcement = per_joint(s, [](const Joint& j) { return on_off(j.areLimitsEnforced()); });
  r.position_limits = per_joint(s, [](const Joint& j) {
    return format_exact(j.getPositionLowerLimit(0)) + " " + format_exact(j.getPositionUpperLimit(0));
  });
  r.velocity_limits = per_joint(s, [](const Joint& j) {
    return format_exact(j.getVelocityLowerLimit(0)) + " " + format_exact(j.getVelocityUpperLimit(0));
  });
  r.acceleration_limits = per_joint(s, [](const Joint& j) {
    return format_exact(j.getAccelerationLowerLimit(0)) + " " + format_exact(j.getAccelerationUpperLimit(0));
  });
  r.force_limits = per_joint(s, [](const Joint& j) {
    return format_exact(j.getForceLowerLimit(0)) + " " + format_exact(j.getForceUpperLimit(0));
  });
  r.self_collision_check = on_off(s.isEnabledSelfCollisionCheck());
  r.mobile = on_off(s.isMobile());

  const constraint::ConstraintSolver* solver = world.getConstraintSolver();
  std::string lcp = "none", fallback = "none";
  if (const auto* boxed = dynamic_cast<const constraint::BoxedLcpConstraintSolver*>(solver)) {
    if (boxed->getBoxedLcpSolver()) lcp = boxed->getBoxedLcpSolver()->getType();
    if (boxed->getSecondaryBoxedLcpSolver()) fallback = boxed->getSecondaryBoxedLcpSolver()->getType();
  }
  r.constraint_solver = demangled(typeid(*solver)) + " (" + lcp + ", fallback " + fallback + ")";
  r.collision_detector = solver->getCollisionDetector() ? solver->getCollisionDetector()->getType() : "none";

  r.contact_erp = format_exact(constraint::ContactConstraint::getErrorReductionParameter());
  r.contact_cfm = format_exact(constraint::ContactConstraint::getConstraintForceMixing());
  r.contact_error_allowance = format_exact(constraint::ContactConstraint::getErrorAllowance());
  r.contact_max_erv = format_exact(constraint::ContactConstraint::getMaxErrorReductionVelocity());
  r.limit_erp = format_exact(constraint::JointLimitConstraint::getErrorReductionParameter());
  r.limit_cfm = format_exact(constraint::JointLimitConstraint::getConstraintForceMixing());
  r.limit_error_allowance = format_exact(constraint::JointLimitConstraint::getErrorAllowance());
  r.limit_max_erv = format_exact(constraint::JointLimitConstraint::getMaxErrorReductionVelocity());
  return r;
}

const Reading& defaults() {
  static const Reading d = [] {
    Reading out;
    call_dart("dart: reading DART's defaults", [&] {
      auto world = dart::simulation::World::create("defaults");
      auto skeleton = dart::dynamics::Skeleton::create("defaults");
      skeleton->createJointAndBodyNodePair<dart::dynamics::RevoluteJoint>();
      out = read_settings(*world, *skeleton);
    });
    return out;
  }();
  return d;
}

}  // namespace crossdyn::dart_adapter
