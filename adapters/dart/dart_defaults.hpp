// What DART 6.12 does when left alone, read at run time from freshly made
// DART objects (a World, a Skeleton with one RevoluteJoint and BodyNode) and
// from the constraint classes' process-wide parameters, for the defaults
// audit in EngineInfo::settings. Nothing here is typed from memory.
#pragma once

#include <Eigen/Core>
#include <string>

namespace crossdyn::dart_adapter {

struct Defaults {
  // World
  double time_step = 0;            // [s]
  Eigen::Vector3d world_gravity;   // [m/s²]
  std::string constraint_solver;   // C++ type of World::getConstraintSolver()
  std::string lcp_solver;          // BoxedLcpConstraintSolver: primary boxed LCP solver
  std::string lcp_secondary;       // and the fallback ("none" if absent)
  std::string collision_detector;  // getCollisionDetector()->getType()
  // Skeleton
  Eigen::Vector3d skeleton_gravity;  // [m/s²], before World::addSkeleton overwrites it
  bool self_collision_check = false;
  bool mobile = false;
  // BodyNode
  bool gravity_mode = false;
  bool collidable = false;
  double mass = 0;         // [kg]
  Eigen::Matrix3d moment;  // [kg·m²] about the centre of mass
  Eigen::Vector3d com;     // [m], body frame
  // RevoluteJoint (dof 0)
  std::string actuator_type;  // "FORCE", ...
  bool limits_enforced = false;
  double position_lower = 0, position_upper = 0;          // [rad]
  double velocity_lower = 0, velocity_upper = 0;          // [rad/s]
  double acceleration_lower = 0, acceleration_upper = 0;  // [rad/s²]
  double force_lower = 0, force_upper = 0;                // [N·m]
  double damping = 0;                                     // [N·m·s/rad]
  double spring_stiffness = 0;                            // [N·m/rad]
  double rest_position = 0;                               // [rad]
  double coulomb_friction = 0;                            // [N·m]
  // Constraint parameters (static in DART: shared by every world)
  double contact_erp = 0, contact_error_allowance = 0, contact_max_erv = 0, contact_cfm = 0;
  double limit_erp = 0, limit_error_allowance = 0, limit_max_erv = 0, limit_cfm = 0;
};

// Read once per process (the first call builds the fresh objects).
const Defaults& defaults();

std::string actuator_name(int type);

}  // namespace crossdyn::dart_adapter
