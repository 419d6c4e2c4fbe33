// DART 6.12 as a crossdyn engine (docs/engines.md, DART).
//
// Reduced coordinates: the arm is one Skeleton of BodyNodes joined by
// RevoluteJoints (dart_skeleton.hpp), q and qd are DART's generalized
// positions and velocities, exactly the contract's relative joint angles.
//
//   variant  euler  World::step, DART 6.12's only stepper: semi-implicit
//                   Euler (qd += h qdd, then q += h qd), with DART's joint
//                   damping integrated implicitly, (M + h D) qdd = ...
//
// DART has no RK4 of its own (dart::integration's integrators drive no
// World or Skeleton), and crossdyn offers none under DART's name.
//
// Two skeletons. The stepping one lives in a World and carries the model's
// joint damping as DART's damping coefficient. Queries (inverse and forward
// dynamics, mass matrix, bias, energy, tip) run on a second skeleton outside
// any world, so they never touch the stepping state; it has no joint
// damping, and the adapter adds -D qd itself, because DART's own damping
// term in both dynamics routines is the implicit one: -d (qd + h qdd) in
// computeInverseDynamics(_, withDampingForces = true, _) and (M + h D) in
// computeForwardDynamics, which is not the contract's tau = ... + D qd
// (tests/engines/dart/engine_test.cpp measures both).
//
// Every DART call goes through call_dart (dart_support.hpp): an assertion
// inside DART becomes EngineError instead of abort(), and DART's messages
// go to stderr, never stdout. After such an abort the engine refuses every
// further call.
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "crossdyn/engine.hpp"
#include "dart_defaults.hpp"
#include "dart_skeleton.hpp"
#include "dart_support.hpp"

namespace crossdyn::dart_adapter {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

constexpr const char* kName = "dart";
constexpr const char* kVariant = "euler";

class DartEngine final : public Engine {
 public:
  DartEngine(const Arm& arm, const EngineConfig& config) : Engine(arm, config) {
    if (config.variant != kVariant)
      throw InputError(std::string(kName) + ": unknown variant '" + config.variant + "' (use euler)");
    OptionReader options(kName, config.options);
    options.finish();  // no engine options: anything given is a typo
    for (const Link& l : arm.links) damping_.push_back(l.damping);
    guarded("building the skeleton", [&] {
      world_ = make_world(arm, dt());
      stepping_ = world_->getSkeleton(0);
      query_ = make_skeleton(arm, JointDamping::none);
      query_->setTimeStep(dt());  // unused: the query skeleton has no damping or springs
    });
    const Vector zero = Vector::Zero(dof());
    do_set_state(zero, zero);
  }

  EngineInfo info() const override {
    EngineInfo i;
    i.name = kName;
    i.variant = kVariant;
    i.library = "DART";
    i.version = build_version();
    i.version_source = "build";  // DART 6.12 has no run-time version query
    i.precision = "float64";
    i.coordinates = "reduced";
    i.integrator = "semi-implicit Euler (World::step; joint damping implicit)";
    i.integrator_order = 1;
    // Measured: undamped, World::step is analytic:euler to round-off; with
    // damping it is not (implicit damping), as for MuJoCo's Euler.
    if (!arm().has_damping()) i.matched_integrator = "euler";
    // Both columns read from DART: this engine's world and stepping
    // skeleton, and fresh ones.
    const Reading& d = defaults();
    Reading u;
    // Getters only: safe even on an engine that DART aborted in.
    call_dart(std::string(kName) + ": reading the settings", [&] { u = read_settings(*world_, *stepping_); });
    const std::string inert = "inert: the constraint solver never has a constraint (see constraint_solver)";
    i.settings = {
        {"integrator", "semi-implicit Euler (World::step)", "semi-implicit Euler (World::step)",
         "DART 6.12's only stepper: computeForwardDynamics, qd += h qdd, constraint impulses, q += h qd"},
        {"time_step", u.time_step, d.time_step,
         "s, World::setTimeStep from --dt; World::addSkeleton gives the skeleton the world's"},
        {"gravity", u.gravity, d.gravity,
         "m/s², World::setGravity from the model; World::addSkeleton overwrites the skeleton's own "
         "(default " +
             d.skeleton_gravity + ") with the world's"},
        {"gravity_mode", u.gravity_mode, d.gravity_mode, "BodyNode::setGravityMode, every link"},
        {"joint_damping", u.joint_damping, d.joint_damping,
         "N·m·s/rad per joint, the model's, as DART's joint damping coefficient: a joint force -d qd that "
         "World::step integrates implicitly ((M + h D) qdd = tau - C qd - G - D qd); queries add -D qd "
         "explicitly instead"},
        {"spring_stiffness", u.spring_stiffness, d.spring_stiffness, "N·m/rad, joint springs"},
        {"rest_position", u.rest_position, d.rest_position, "rad, of the joint springs"},
        {"coulomb_friction", u.coulomb_friction, d.coulomb_friction,
         "N·m, dry joint friction (a JointCoulombFrictionConstraint when nonzero)"},
        {"armature", "none", "none", "rotor inertia: DART 6.12's joints have no such property"},
        {"actuator_type", u.actuator_type, d.actuator_type,
         "tau is each joint's command, clipped to the force limits; World::step clears the commands after "
         "every step, so they are set before each"},
        {"limit_enforcement", u.limit_enforcement, d.limit_enforcement,
         "Joint::setLimitEnforcement: when on, position and velocity limits become JointLimitConstraints"},
        {"position_limits", u.position_limits, d.position_limits, "rad, lower upper"},
        {"velocity_limits", u.velocity_limits, d.velocity_limits,
         "rad/s, lower upper; enforced only with limit_enforcement"},
        {"acceleration_limits", u.acceleration_limits, d.acceleration_limits,
         "rad/s², lower upper; clip ACCELERATION-actuator commands only"},
        {"force_limits", u.force_limits, d.force_limits,
         "N·m, lower upper; GenericJoint::setCommand clips the torque to them"},
        {"collision_shapes", u.shapes, d.shapes,
         "ShapeNodes on the links: with none the collision detector (" + u.collision_detector +
             ") finds nothing; BodyNode collidable flag left at " + u.collidable},
        {"self_collision_check", u.self_collision_check, d.self_collision_check,
         "Skeleton::setSelfCollisionCheck"},
        {"mobile", u.mobile, d.mobile, "Skeleton::setMobile: an immobile skeleton is not stepped"},
        {"constraint_solver", u.constraint_solver, d.constraint_solver,
         "inert: no contacts, no enforced limits and no Coulomb friction, so it never has a constraint to "
         "solve (tests/engines/dart checks it stays empty)"},
        {"contact_erp", u.contact_erp, d.contact_erp, "ContactConstraint error reduction; " + inert},
        {"contact_cfm", u.contact_cfm, d.contact_cfm, "ContactConstraint constraint force mixing; " + inert},
        {"contact_error_allowance", u.contact_error_allowance, d.contact_error_allowance, "m; " + inert},
        {"contact_max_error_reduction_velocity", u.contact_max_erv, d.contact_max_erv, "m/s; " + inert},
        {"joint_limit_erp", u.limit_erp, d.limit_erp, "JointLimitConstraint error reduction; " + inert},
        {"joint_limit_cfm", u.limit_cfm, d.limit_cfm, inert},
        {"joint_limit_error_allowance", u.limit_error_allowance, d.limit_error_allowance, "rad; " + inert},
        {"joint_limit_max_error_reduction_velocity", u.limit_max_erv, d.limit_max_erv, "rad/s; " + inert},
        {"split_impulse", "none", "none", "DART 6.12's constraint solver has no split impulse"},
        {"sleeping", "none", "none", "DART 6.12 has no body deactivation"},
        {"masses", u.masses, d.masses,
         "kg, per link; BodyNode::setInertia with the cuboid's moments about the centre of mass (a/2, 0, 0) "
         "in the link frame (DART's default: 1 kg, identity moment, centre of mass at the origin)"},
    };
    return i;
  }

  Capabilities capabilities() const override {
    Capabilities c;
    c.inverse_dynamics = {Support::native,
                          "Skeleton::computeInverseDynamics (recursive Newton-Euler) without DART's damping "
                          "term, plus D qd (DART's damping term is the implicit -d (qd + h qdd))"};
    c.forward_dynamics = {Support::native,
                          "Skeleton::computeForwardDynamics (articulated-body algorithm) with commands "
                          "tau - D qd on a skeleton without DART damping (DART's is implicit, (M + h D))"};
    c.mass_matrix = {Support::native, "Skeleton::getMassMatrix"};
    c.bias = {Support::native, "Skeleton::getCoriolisAndGravityForces"};
    c.energy = {Support::derived,
                "T = Skeleton::computeKineticEnergy; U = -sum m g.c from BodyNode::getCOM, because DART "
                "6.12's computePotentialEnergy puts each link's mass at its frame origin (the joint), not "
                "at its centre of mass"};
    c.joint_separation = {Support::none, "reduced coordinates: joints cannot separate"};
    c.tip_position = {Support::native, "the last BodyNode's world transform applied to (a_N, 0, 0)"};
    c.tip_jacobian = {Support::native,
                      "Skeleton::getWorldJacobian of the last BodyNode at (a_N, 0, 0), rows reordered "
                      "linear first (DART's are angular first)"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override {
    guarded("set_state", [&] {
      stepping_->setPositions(q);
      stepping_->setVelocities(qd);
      stepping_->resetCommands();
    });
  }
  Vector do_q() const override { return stepping_->getPositions(); }
  Vector do_qd() const override { return stepping_->getVelocities(); }

  void do_step(const Vector& tau) override {
    const double t0 = world_->getTime();  // [s]
    guarded("World::step", [&] {
      stepping_->setCommands(tau);  // FORCE actuators: the joint torques [N·m]
      world_->step(/*resetCommand=*/true);
    });
    // Read in place: do_q() and do_qd() would allocate two vectors per step (bench/run_all.sh).
    bool finite = true;
    for (std::size_t i = 0; i < stepping_->getNumDofs() && finite; ++i)
      finite = std::isfinite(stepping_->getPosition(i)) && std::isfinite(stepping_->getVelocity(i));
    if (!finite)
      throw EngineError(std::string(kName) + ": the state diverged in the step from t = " + format_exact(t0) +
                        " s");
  }

  Vector do_inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) override {
    Vector tau;
    guarded("inverse dynamics", [&] {
      load_query(q, qd);
      query_->setAccelerations(qdd);
      query_->computeInverseDynamics(/*withExternalForces=*/false, /*withDampingForces=*/false,
                                     /*withSpringForces=*/false);
      tau = query_->getForces();
    });
    tau += damping().cwiseProduct(qd);  // + D qd, in place: no temporaries (bench/run_all.sh)
    return tau;
  }
  Vector do_forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) override {
    Vector qdd;
    const Vector applied = tau - damping().cwiseProduct(qd);  // tau - D qd
    guarded("forward dynamics", [&] {
      load_query(q, qd);
      query_->setCommands(applied);
      query_->computeForwardDynamics();
      qdd = query_->getAccelerations();
      query_->resetCommands();
    });
    return qdd;
  }
  Matrix do_mass_matrix(const Vector& q) override {
    Matrix m;
    const Vector zero = Vector::Zero(dof());
    guarded("mass matrix", [&] {
      load_query(q, zero);
      m = query_->getMassMatrix();
    });
    return m;
  }
  Vector do_bias(const Vector& q, const Vector& qd) override {
    Vector b;
    guarded("bias", [&] {
      load_query(q, qd);
      b = query_->getCoriolisAndGravityForces();  // C qd + G; no damping on this skeleton
    });
    return b;
  }
  Energy do_energy() override {
    Energy e;
    const Vector q = do_q(), qd = do_qd();
    const Eigen::Vector3d g(arm().gravity[0], arm().gravity[1], arm().gravity[2]);
    guarded("energy", [&] {
      load_query(q, qd);
      e.kinetic = query_->computeKineticEnergy();
      for (std::size_t i = 0; i < query_->getNumBodyNodes(); ++i) {
        const dart::dynamics::BodyNode* b = query_->getBodyNode(i);
        e.potential -= b->getMass() * g.dot(b->getCOM());  // world-frame centre of mass [m]
      }
    });
    return e;
  }
  Eigen::Vector3d do_tip_position(const Vector& q) override {
    Eigen::Vector3d p;
    const Vector zero = Vector::Zero(dof());
    guarded("tip position", [&] {
      load_query(q, zero);
      p = last_body()->getWorldTransform() * tip_offset();
    });
    return p;
  }
  Matrix do_tip_jacobian(const Vector& q) override {
    Matrix angular_first;
    const Vector zero = Vector::Zero(dof());
    guarded("tip Jacobian", [&] {
      load_query(q, zero);
      angular_first = query_->getWorldJacobian(last_body(), tip_offset());
    });
    Matrix j(6, dof());
    j.topRows(3) = angular_first.bottomRows(3);  // linear [m/rad]
    j.bottomRows(3) = angular_first.topRows(3);  // angular [1]
    return j;
  }

 private:
  // call_dart, refusing to touch DART again once it has aborted.
  template <class F>
  void guarded(const char* what, F&& f) const {
    if (!broken_.empty())
      throw EngineError(std::string(kName) + ": " + what + ": refused, DART aborted earlier (" + broken_ +
                        ")");
    try {
      call_dart(kName, what, std::forward<F>(f));
    } catch (const EngineError& e) {
      broken_ = what;
      throw;
    }
  }

  void load_query(const Vector& q, const Vector& qd) {
    query_->setPositions(q);
    query_->setVelocities(qd);
  }
  Eigen::Map<const Vector> damping() const { return {damping_.data(), dof()}; }  // d_i [N·m·s/rad]
  const dart::dynamics::BodyNode* last_body() const {
    return query_->getBodyNode(query_->getNumBodyNodes() - 1);
  }
  Eigen::Vector3d tip_offset() const { return {arm().links.back().length, 0, 0}; }  // link N's frame [m]

  std::vector<double> damping_;  // d_i [N·m·s/rad]
  dart::simulation::WorldPtr world_;
  dart::dynamics::SkeletonPtr stepping_;  // in world_, with the model's joint damping
  dart::dynamics::SkeletonPtr query_;     // no world, no damping
  mutable std::string broken_;            // what DART aborted in ("" while healthy)
};

class DartPlugin final : public Plugin {
 public:
  std::vector<EngineEntry> engines() const override {
    return {{kName,
             kVariant,
             {kVariant},
             "DART " + build_version() + " (reduced coordinates, World::step semi-implicit Euler)"}};
  }
  std::unique_ptr<Engine> create(const std::string&, const Arm& arm,
                                 const EngineConfig& config) const override {
    return std::make_unique<DartEngine>(arm, config);
  }
};

}  // namespace
}  // namespace crossdyn::dart_adapter

CROSSDYN_DEFINE_PLUGIN(crossdyn::dart_adapter::DartPlugin)
