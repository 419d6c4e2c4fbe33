// The defaults audit's two columns, both read from DART at run time:
// what the adapter's own World and Skeleton do (the value used) and what a
// freshly made World and Skeleton with one RevoluteJoint do (DART's
// default). Nothing here is typed from memory, so a setting the adapter
// forgot to make shows up as "used = default".
#pragma once

#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>

#include <string>

namespace crossdyn::dart_adapter {

// Every physics-changing setting, formatted as the audit prints it
// (numbers to 17 digits). Per-joint and per-body values are printed once
// when all agree, else one per joint, base to tip.
struct Reading {
  std::string time_step;            // [s]
  std::string gravity;              // [m/s²], the world's
  std::string skeleton_gravity;     // [m/s²], the skeleton's own
  std::string gravity_mode;         // BodyNode::getGravityMode
  std::string collidable;           // BodyNode::isCollidable
  std::string shapes;               // ShapeNodes on the bodies ("none" or a count)
  std::string masses;               // [kg]
  std::string joint_damping;        // [N·m·s/rad]
  std::string spring_stiffness;     // [N·m/rad]
  std::string rest_position;        // [rad]
  std::string coulomb_friction;     // [N·m]
  std::string actuator_type;        // "FORCE", ...
  std::string limit_enforcement;    // "on" / "off"
  std::string position_limits;      // "lower upper" [rad]
  std::string velocity_limits;      // [rad/s]
  std::string acceleration_limits;  // [rad/s²]
  std::string force_limits;         // [N·m]
  std::string self_collision_check;
  std::string mobile;
  std::string constraint_solver;  // type, primary and fallback LCP solvers
  std::string collision_detector;
  // Process-wide in DART (static members): the same in both columns.
  std::string contact_erp, contact_cfm, contact_error_allowance, contact_max_erv;
  std::string limit_erp, limit_cfm, limit_error_allowance, limit_max_erv;
};

// What `world` and `skeleton` do now. Call inside call_dart.
Reading read_settings(const dart::simulation::World& world, const dart::dynamics::Skeleton& skeleton);

// read_settings of a fresh World and a fresh Skeleton (one RevoluteJoint and
// BodyNode, not added to the world, so its gravity is its own), read once
// per process.
const Reading& defaults();

}  // namespace crossdyn::dart_adapter
