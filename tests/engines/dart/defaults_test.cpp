// The defaults audit and DART's own behaviours that the adapter works
// around, pinned against the installed library. Each default is read here
// from a freshly made DART object, independently of the adapter's reader
// (dart_defaults.cpp), and compared with the audit's engine_default; each
// quirk is shown to change the numbers by far more than any tolerance, so
// that getting it wrong would be caught.
#include <gtest/gtest.h>
#include <dart/config.hpp>
#include <dart/constraint/ContactConstraint.hpp>
#include <dart/constraint/JointLimitConstraint.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/Recording.hpp>
#include <dart/simulation/World.hpp>

#include <random>

#include "analytic/lagrangian.hpp"
#include "dart_skeleton.hpp"
#include "dart_support.hpp"
#include "dart_test_support.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::testing {
namespace {

using Vector = Eigen::VectorXd;
using dart_adapter::format_exact;
using dart_adapter::JointDamping;

std::string vec3(const Eigen::Vector3d& v) {
  return format_exact(v[0]) + " " + format_exact(v[1]) + " " + format_exact(v[2]);
}

dart::dynamics::SkeletonPtr skeleton(const Arm& arm, JointDamping d = JointDamping::from_model) {
  dart::dynamics::SkeletonPtr s;
  dart_adapter::call_dart("build", [&] { s = dart_adapter::make_skeleton(arm, d); });
  return s;
}

// Every physics-changing default, read from fresh DART objects here, beside
// the value the adapter uses.
TEST(DartDefaults, AuditListsEachDefaultReadFromAFreshObject) {
  const Arm arm = arm3_damped();
  const EngineInfo info = make_dart(arm, 2e-4)->info();
  auto world = dart::simulation::World::create();
  auto fresh = dart::dynamics::Skeleton::create();
  const Eigen::Vector3d skeleton_gravity = fresh->getGravity();
  auto [joint, body] = fresh->createJointAndBodyNodePair<dart::dynamics::RevoluteJoint>();
  const std::string inf_range = format_exact(-INFINITY) + " " + format_exact(INFINITY);
  std::string damping;  // the model's, one per joint
  for (const Link& l : arm.links) damping += (damping.empty() ? "" : " ") + format_exact(l.damping);
  struct Expect {
    const char* name;
    std::string value, engine_default;
  };
  const std::vector<Expect> expected = {
      {"time_step", "0.00020000000000000001", format_exact(world->getTimeStep())},
      {"gravity", "0 -9.8100000000000005 0", vec3(world->getGravity())},
      {"gravity_mode", "on", body->getGravityMode() ? "on" : "off"},
      {"joint_damping", damping, format_exact(joint->getDampingCoefficient(0))},
      {"spring_stiffness", "0", format_exact(joint->getSpringStiffness(0))},
      {"rest_position", "0", format_exact(joint->getRestPosition(0))},
      {"coulomb_friction", "0", format_exact(joint->getCoulombFriction(0))},
      {"actuator_type", "FORCE", joint->getActuatorType() == dart::dynamics::Joint::FORCE ? "FORCE" : "?"},
      {"limit_enforcement", "off", joint->areLimitsEnforced() ? "on" : "off"},
      {"position_limits", inf_range,
       format_exact(joint->getPositionLowerLimit(0)) + " " + format_exact(joint->getPositionUpperLimit(0))},
      {"velocity_limits", inf_range,
       format_exact(joint->getVelocityLowerLimit(0)) + " " + format_exact(joint->getVelocityUpperLimit(0))},
      {"force_limits", inf_range,
       format_exact(joint->getForceLowerLimit(0)) + " " + format_exact(joint->getForceUpperLimit(0))},
      {"self_collision_check", "off", fresh->isEnabledSelfCollisionCheck() ? "on" : "off"},
      {"mobile", "on", fresh->isMobile() ? "on" : "off"},
      {"masses", "2 1.5 1", format_exact(body->getMass())},
      {"collision_shapes", "none", body->getNumShapeNodes() == 0 ? "none" : "?"},
      {"contact_erp", format_exact(dart::constraint::ContactConstraint::getErrorReductionParameter()),
       format_exact(dart::constraint::ContactConstraint::getErrorReductionParameter())},
      {"contact_cfm", format_exact(dart::constraint::ContactConstraint::getConstraintForceMixing()),
       format_exact(dart::constraint::ContactConstraint::getConstraintForceMixing())},
      {"joint_limit_erp", format_exact(dart::constraint::JointLimitConstraint::getErrorReductionParameter()),
       format_exact(dart::constraint::JointLimitConstraint::getErrorReductionParameter())},
      {"joint_limit_cfm", format_exact(dart::constraint::JointLimitConstraint::getConstraintForceMixing()),
       format_exact(dart::constraint::JointLimitConstraint::getConstraintForceMixing())},
  };
  std::printf("%-22s %-34s %s\n", "setting", "crossdyn uses", "DART 6.12 default (fresh object)");
  for (const Expect& e : expected) {
    const Setting* s = find_setting(info, e.name);
    ASSERT_NE(s, nullptr) << e.name;
    EXPECT_EQ(s->value, e.value) << e.name;
    EXPECT_EQ(s->engine_default, e.engine_default) << e.name;
    std::printf("%-22s %-34s %s\n", e.name, s->value.c_str(), s->engine_default.c_str());
  }
  // What the values mean, spelled out once (what DART 6.12.1 does by default).
  EXPECT_EQ(world->getTimeStep(), 0.001);
  EXPECT_EQ(world->getGravity(), Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(skeleton_gravity, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(body->getMass(), 1.0);
  EXPECT_EQ(body->getInertia().getMoment(), Eigen::Matrix3d::Identity());
  EXPECT_EQ(find_setting(info, "time_step")->overridden(), true);
  EXPECT_EQ(find_setting(info, "gravity")->overridden(), true);
  EXPECT_EQ(find_setting(info, "joint_damping")->overridden(), true);
  EXPECT_EQ(find_setting(make_dart(arm3())->info(), "joint_damping")->overridden(), false);
  for (const char* name :
       {"integrator", "armature", "acceleration_limits", "collision_shapes", "constraint_solver",
        "contact_error_allowance", "contact_max_error_reduction_velocity", "joint_limit_error_allowance",
        "joint_limit_max_error_reduction_velocity", "split_impulse", "sleeping"})
    EXPECT_NE(find_setting(info, name), nullptr) << name;
  EXPECT_NE(find_setting(info, "constraint_solver")->engine_default.find("BoxedLcpConstraintSolver"),
            std::string::npos);
}

TEST(DartDefaults, InfoVersionAndCapabilities) {
  auto dart = make_dart(arm3());
  const EngineInfo i = dart->info();
  EXPECT_EQ(i.id(), "dart:euler");
  EXPECT_EQ(i.version, DART_VERSION);  // "6.12.1", from the headers: DART has no run-time query
  EXPECT_EQ(i.version_source, "build");
  EXPECT_EQ(i.precision, "float64");
  EXPECT_EQ(i.coordinates, "reduced");
  EXPECT_EQ(i.integrator_order, 1);
  const Capabilities c = dart->capabilities();
  EXPECT_EQ(c.inverse_dynamics.support, Support::native);
  EXPECT_EQ(c.forward_dynamics.support, Support::native);
  EXPECT_EQ(c.mass_matrix.support, Support::native);
  EXPECT_EQ(c.bias.support, Support::native);
  EXPECT_EQ(c.energy.support, Support::derived);
  EXPECT_EQ(c.tip_position.support, Support::native);
  EXPECT_EQ(c.tip_jacobian.support, Support::native);
  EXPECT_EQ(c.joint_separation.support, Support::none);
  EXPECT_THROW(dart->joint_separation(), Unsupported);
  EXPECT_THROW(make_engine("dart:rk4", arm3()), InputError);
  EXPECT_THROW(make_engine("dart", arm3(), 1e-3, {{"damping", "0"}}), InputError);
}

// DART 6.12's Skeleton::computePotentialEnergy puts each body's mass at its
// frame origin (here joint i), not at its centre of mass: for arm3 at the
// contract's test state it is 4.77 J against the right 9.15 J. Hence the
// adapter's U = -Σ m g·c from BodyNode::getCOM (energy is "derived").
TEST(DartQuirks, PotentialEnergyIsTakenAtTheBodyOrigin) {
  for (const Arm& arm : {arm3(), arm3d()}) {
    const auto s = skeleton(arm);
    const Vector q = (Vector(3) << 0.1, 0.2, 0.3).finished();
    s->setPositions(q);
    const analytic::Lagrangian model(arm);
    double at_origin = 0, at_com = 0;  // [J]
    for (int i = 0; i < arm.dof(); ++i) {
      at_origin -= arm.links[i].mass * gravity(arm).dot(model.joint_position(q, i));
      at_com -= arm.links[i].mass * gravity(arm).dot(model.com_position(q, i));
    }
    std::printf("%s: DART computePotentialEnergy %.17g J, -sum m g.origin %.17g, -sum m g.c %.17g\n",
                arm.name.c_str(), s->computePotentialEnergy(), at_origin, at_com);
    EXPECT_NEAR(s->computePotentialEnergy(), at_origin, 1e-14);
    EXPECT_GT(std::abs(s->computePotentialEnergy() - at_com), 1.0);
    EXPECT_NEAR(model.potential_energy(q), at_com, 1e-14);
    EXPECT_NEAR(make_dart(arm)->energy().potential, 0.0, 1e-15)
        << "at q = 0 the arm lies level with the base";
  }
}

// DART's damping term in inverse dynamics is the implicit one,
// -d (qd + h qdd): with withDampingForces it is off by h D qdd from the
// contract's D qd (1.5e-2 N·m on arm3_damped at dt 1e-3). The adapter adds
// D qd to the undamped inverse dynamics instead.
TEST(DartQuirks, InverseDynamicsDampingIsImplicit) {
  const Arm arm = arm3_damped();
  const double h = 1e-3;
  const auto s = skeleton(arm);
  s->setTimeStep(h);
  const Vector q = (Vector(3) << 0.1, 0.2, 0.3).finished(), qd = (Vector(3) << 0.5, -0.7, 0.9).finished();
  const Vector qdd = (Vector(3) << 1.0, 2.0, 3.0).finished();
  s->setPositions(q);
  s->setVelocities(qd);
  s->setAccelerations(qdd);
  s->computeInverseDynamics(false, /*withDampingForces=*/true, false);
  const Vector dart_tau = s->getForces();
  Vector d(3);  // [N·m·s/rad]
  for (int i = 0; i < 3; ++i) d[i] = arm.links[i].damping;
  const Vector contract_tau = analytic::Lagrangian(arm).inverse_dynamics(q, qd, qdd);
  std::printf("DART inverse dynamics with its damping - contract's: %.3g N·m (h D qdd: %.3g)\n",
              (dart_tau - contract_tau).cwiseAbs().maxCoeff(),
              (h * d.cwiseProduct(qdd)).cwiseAbs().maxCoeff());
  EXPECT_LT((dart_tau - contract_tau - h * d.cwiseProduct(qdd)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((make_dart(arm, h)->inverse_dynamics(q, qd, qdd) - contract_tau).cwiseAbs().maxCoeff(), 1e-13);
}

// World::addSkeleton gives the skeleton the world's gravity, whatever the
// skeleton had: a world left at its default (0, 0, -9.81) would silently
// turn the planar arm's gravity out of its plane.
TEST(DartQuirks, WorldGravityOverridesTheSkeletons) {
  const auto s = skeleton(arm3());
  EXPECT_EQ(s->getGravity(), Eigen::Vector3d(0, -9.81, 0));
  auto world = dart::simulation::World::create();
  world->addSkeleton(s);
  EXPECT_EQ(s->getGravity(), Eigen::Vector3d(0, 0, -9.81));
}

// FORCE actuators take the torque from the joint command (setForces sets
// the command too, measured), World::step clears the commands after every
// step (so the adapter sets them before each), and commands are clipped to
// the force limits (which the adapter leaves infinite).
TEST(DartQuirks, TorquesAreCommandsClearedEveryStep) {
  dart::simulation::WorldPtr world;
  dart_adapter::call_dart("world", [&] { world = dart_adapter::make_world(arm3(), 1e-3); });
  const auto s = world->getSkeleton(0);
  const Vector tau = (Vector(3) << 1.0, -2.0, 3.0).finished();
  s->setCommands(tau);
  s->computeForwardDynamics();
  const Vector by_command = s->getAccelerations();
  s->setCommands(Vector::Zero(3));
  s->setForces(tau);
  EXPECT_EQ(s->getCommands(), tau) << "setForces sets a FORCE actuator's command";
  s->computeForwardDynamics();
  EXPECT_EQ(s->getAccelerations(), by_command);
  s->setCommands(Vector::Zero(3));
  s->computeForwardDynamics();
  EXPECT_GT((s->getAccelerations() - by_command).cwiseAbs().maxCoeff(), 1.0);
  s->setCommands(tau);
  world->step();
  EXPECT_EQ(s->getCommands(), Vector::Zero(3));
  EXPECT_EQ(s->getForces(), Vector::Zero(3));
  s->getJoint(0)->setForceUpperLimit(0, 0.5);
  s->setCommand(0, 1.0);
  EXPECT_EQ(s->getCommand(0), 0.5);
}

// World::step records nothing (World::bake does), so a long run does not grow.
TEST(DartQuirks, StepDoesNotRecord) {
  dart::simulation::WorldPtr world;
  dart_adapter::call_dart("world", [&] { world = dart_adapter::make_world(arm3(), 1e-3); });
  for (int k = 0; k < 100; ++k) world->step();
  EXPECT_EQ(world->getRecording()->getNumFrames(), 0);
}

// Settings gone wrong are caught by the comparisons the tests and the
// conformance suite make: each is off by orders of magnitude more than the
// round-off bounds (1e-12 relative) that the adapter meets.
TEST(DartCatches, WrongSettingsAreFarOutsideTheBounds) {
  const Arm arm = arm3_damped();
  const analytic::Lagrangian lagrangian(arm);
  std::mt19937_64 rng(13);
  const Vector q = random_vector(rng, 3, M_PI), qd = random_vector(rng, 3, 3.0),
               qdd = random_vector(rng, 3, 10.0);
  const Vector want = lagrangian.inverse_dynamics(q, qd, qdd);
  const auto tau_of = [&](const dart::dynamics::SkeletonPtr& s, bool dart_damping) {
    s->setPositions(q);
    s->setVelocities(qd);
    s->setAccelerations(qdd);
    s->computeInverseDynamics(false, dart_damping, false);
    Vector d(3);
    for (int i = 0; i < 3; ++i) d[i] = arm.links[i].damping;
    return Vector(s->getForces() + (dart_damping ? Vector::Zero(3) : Vector(d.cwiseProduct(qd))));
  };
  // Right: the adapter's way.
  const double right = relative(tau_of(skeleton(arm, JointDamping::none), false), want);
  // DART's implicit damping left in the inverse dynamics.
  auto implicit = skeleton(arm);
  implicit->setTimeStep(1e-3);
  const double dart_damping = relative(tau_of(implicit, true), want);
  // A body left at DART's default inertia (mass 1 kg, identity moment).
  auto default_inertia = skeleton(arm, JointDamping::none);
  default_inertia->getBodyNode(2)->setInertia(dart::dynamics::Inertia());
  const double inertia = relative(tau_of(default_inertia, false), want);
  // Gravity left at DART's default (0, 0, -9.81): out of the arm's plane.
  auto default_gravity = skeleton(arm, JointDamping::none);
  default_gravity->setGravity(Eigen::Vector3d(0, 0, -9.81));
  const double gravity_error = relative(tau_of(default_gravity, false), want);
  std::printf(
      "relative torque error: right %.3g; DART damping %.3g; default inertia %.3g; default gravity %.3g\n",
      right, dart_damping, inertia, gravity_error);
  EXPECT_LT(right, 1e-13);
  for (double wrong : {dart_damping, inertia, gravity_error}) EXPECT_GT(wrong, 1e3 * 1e-12);
}

}  // namespace
}  // namespace crossdyn::testing
