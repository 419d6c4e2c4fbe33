// Engine `bullet` (and `bullet-f32`): the arm as one btMultiBody
// (Featherstone, reduced coordinates) with a fixed base at the world origin
// and one revolute link per arm link, planar or spatial.
//
//   variants  euler  Bullet's semi-implicit Euler (default)
//             rk4    btMultiBody::useRK4Integration(true), classic RK4
//   options   link_damping=K            btMultiBody linear and angular damping
//                                       (0; Bullet's default is 0.04)
//             max_coordinate_velocity=V joint rate clamp [rad/s] (1e30;
//                                       Bullet's default is 100)
//             gyroscopic_term=on|off    omega x I omega in each link's bias
//                                       force (on, as Bullet's default;
//                                       off only to measure what it does)
//
// Frames (docs/conventions.md): each Bullet link frame has its origin at the
// link's centre of mass and is parallel to the world at q = 0
// (rotParentToThis = identity), so the contract's joint axis k_i, given in
// link i's frame, is setupRevolute's jointAxis ("in my frame") as it stands.
// Bullet turns the child by +q about that axis (its cached parent-to-child
// rotation is Rot(k_i, -q)), which is the contract's sign for any axis.
//
// Every setting that changes the physics is set explicitly and listed in
// EngineInfo::settings against Bullet's default (docs: engine-notes, Bullet).
//
// Forward dynamics is Bullet's own articulated-body algorithm
// (computeAccelerationsArticulatedBodyAlgorithmMultiDof) called without
// stepping; inverse dynamics, the mass matrix and the bias are derived from it
// exactly (n + 1 solves). Energy is read from Bullet's link states. The tip
// is Bullet's own: localPosToWorld on the last link, and the Jacobian from
// fillConstraintJacobianMultiDof (Bullet's contact Jacobian at a point). None
// of the queries disturbs the stepping state: joint positions and rates are
// saved and restored, and applied forces cleared.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bullet_common.hpp"

namespace crossdyn::bullet {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

constexpr double kBulletLinkDamping = 0.04;        // btMultiBody constructor
constexpr double kBulletMaxCoordinateVel = 100.0;  // btMultiBody constructor [rad/s]
constexpr double kLargeVelocity = 1e30;            // [rad/s], fits float too

// The Bullet objects, built in this order and destroyed in the reverse one
// (the multibody is taken out of the world first).
struct MultiBodyWorld {
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;

  MultiBodyWorld() = default;
  MultiBodyWorld(const MultiBodyWorld&) = delete;
  MultiBodyWorld& operator=(const MultiBodyWorld&) = delete;
  ~MultiBodyWorld() {
    if (world && body) world->removeMultiBody(body.get());
  }
};

class MultiBodyEngine final : public Engine {
 public:
  MultiBodyEngine(const Arm& arm, const EngineConfig& config)
      : Engine(arm, config), variant_(config.variant) {
    if (variant_ != "euler" && variant_ != "rk4")
      throw InputError(std::string(kMultiBodyName) + ": unknown variant '" + variant_ +
                       "' (use euler or rk4)");
    OptionReader options(kMultiBodyName, config.options);
    link_damping_ = options.number("link_damping", 0.0);
    max_velocity_ = options.number("max_coordinate_velocity", kLargeVelocity);
    const std::string gyro = options.text("gyroscopic_term", "on");
    options.finish();
    if (gyro != "on" && gyro != "off")
      throw InputError(std::string(kMultiBodyName) + ": option gyroscopic_term='" + gyro +
                       "' (use on or off)");
    gyro_term_ = gyro == "on";
    if (!(link_damping_ >= 0.0))
      throw InputError(std::string(kMultiBodyName) + ": option link_damping must be >= 0");
    if (!(max_velocity_ > 0.0))
      throw InputError(std::string(kMultiBodyName) + ": option max_coordinate_velocity must be > 0");
    build();
  }

  EngineInfo info() const override {
    EngineInfo i;
    i.name = kMultiBodyName;
    i.variant = variant_;
    i.library = "Bullet btMultiBody";
    i.version = version();
    i.version_source = kVersionSource;
    i.precision = kPrecision;
    i.coordinates = "reduced";
    const bool rk4 = variant_ == "rk4";
    i.integrator = rk4 ? "classic RK4 (btMultiBody::useRK4Integration)" : "semi-implicit Euler";
    // The joint damping torque is held at its start-of-step value over all
    // four RK4 stages, so with damping the scheme is first order.
    i.integrator_order = rk4 && !arm().has_damping() ? 4 : 1;
    // Semi-implicit Euler evaluates the damping torque at the step's start,
    // as Bullet's Euler does; RK4 with a frozen damping torque has no match.
    i.matched_integrator = rk4 ? (arm().has_damping() ? "" : "rk4") : "euler";
    const std::string damping_note =
        "applied inside Bullet's forward dynamics as a drag on every link; left on, accelerations are off "
        "by ~1 rad/s^2 and the swinging arm loses its energy (option link_damping)";
    i.settings = {
        {"integrator", rk4 ? "rk4 (useRK4Integration(true))" : "semi-implicit Euler", "semi-implicit Euler",
         "variant"},
        {"linear_damping", format(link_damping_), format(kBulletLinkDamping),
         "btMultiBody::setLinearDamping, " + damping_note},
        {"angular_damping", format(link_damping_), format(kBulletLinkDamping),
         "btMultiBody::setAngularDamping, " + damping_note},
        {"max_coordinate_velocity", format(max_velocity_), format(kBulletMaxCoordinateVel),
         "[rad/s] joint rates are clamped to it after every velocity update"},
        {"gyroscopic_term", gyro_term_ ? "on" : "off", "on",
         "setUseGyroTerm (option gyroscopic_term): omega x I omega in each link's bias force. Zero on a "
         "planar arm (omega along a principal axis); part of the dynamics of a spatial arm: off, arm3d's "
         "accelerations are off by up to 2.35 rad/s^2 (2.8e-4 of the largest) at random states, and a 10 s "
         "zero-gravity spin loses 1.6e-2 of its angular momentum about z_1 at any dt while its energy stays "
         "conserved (tests/engines/bullet/gyroscopic_test.cpp)"},
        {"joint_axes", "k_i in the child link frame (setupRevolute jointAxis), rotParentToThis identity",
         "no default (setupRevolute argument)",
         "the contract's frames: link frames parallel to the world at q = 0"},
        {"steps_per_call", "1 internal step of exactly dt (stepSimulation(dt, 0), counted every call)",
         "stepSimulation(dt): maxSubSteps 1, fixedTimeStep 1/60 s",
         "with the defaults, 1000 calls of 1e-3 s take 60 steps of 1/60 s"},
        {"gravity", format_vector(arm().gravity) + " m/s^2", "(0, -10, 0) m/s^2",
         "btMultiBodyDynamicsWorld::setGravity; applied by the world as link forces m g"},
        // Value and default say only what acts ("none" when d = 0, as
        // Bullet's own default), so the report's by-value comparison sees
        // no override; the why goes in the note.
        {"joint_damping",
         arm().has_damping() ? "joint torque -d qd added before each step (qd at the step's start)" : "none",
         "none",
         "Bullet has none of its own (btMultibodyLink::m_jointDamping is unused); crossdyn's torque is exact "
         "in "
         "forward/inverse dynamics and for semi-implicit Euler; with rk4 it is frozen over the step's four "
         "stages, a first-order error ~ (dt/2) |M^-1 D qdd| per unit time"},
        {"collisions", "none (no link colliders)", "none until btMultiBodyLinkColliders are added", ""},
        {"sleeping", "off (canSleep = false)", "constructor argument", "a sleeping body stops stepping"},
        {"base", "fixed at the world origin (mass 1 kg, unused)", "constructor argument", ""},
    };
    return i;
  }

  Capabilities capabilities() const override {
    Capabilities c;
    c.forward_dynamics = {
        Support::native,
        "computeAccelerationsArticulatedBodyAlgorithmMultiDof (gravity as link forces, joint "
        "damping as joint torques)"};
    c.mass_matrix = {
        Support::derived,
        "column j of M^-1 = ABA accelerations for unit torque e_j at qd = 0 without gravity; M by "
        "LDLT inversion (n solves)"};
    c.inverse_dynamics = {
        Support::derived,
        "tau = M (qdd - a0), a0 = ABA accelerations for tau = 0 with gravity and damping (n + 1 "
        "solves)"};
    c.bias = {Support::derived,
              "b = -M a0, a0 = ABA accelerations for tau = 0 with gravity, without damping"};
    c.energy = {Support::native,
                "from Bullet's link states: compTreeLinkVelocities (COM velocity, angular velocity) and "
                "localPosToWorld (COM positions)"};
    c.joint_separation = {Support::none, "reduced coordinates: joints cannot separate"};
    c.tip_position = {
        Support::native,
        "btMultiBody::localPosToWorld(last link, (a_N/2, 0, 0)) at q (the link frame's origin is "
        "its centre of mass)"};
    c.tip_jacobian = {Support::native,
                      "btMultiBody::fillConstraintJacobianMultiDof at the tip on the last link, one call per "
                      "world row (unit linear normal for rows 1-3, unit angular normal for rows 4-6)"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override {
    btMultiBody& body = *w_.body;
    for (int i = 0; i < dof(); ++i) {
      body.setJointPos(i, btScalar(q[i]));
      body.setJointVel(i, btScalar(qd[i]));
    }
    body.clearForcesAndTorques();
  }
  Vector do_q() const override {
    Vector q(dof());
    for (int i = 0; i < dof(); ++i) q[i] = double(w_.body->getJointPos(i));
    return q;
  }
  Vector do_qd() const override {
    Vector qd(dof());
    for (int i = 0; i < dof(); ++i) qd[i] = double(w_.body->getJointVel(i));
    return qd;
  }

  void do_step(const Vector& tau) override {
    btMultiBody& body = *w_.body;
    body.clearForcesAndTorques();
    for (int i = 0; i < dof(); ++i)
      body.addJointTorque(i, btScalar(tau[i] - arm().links[i].damping * double(body.getJointVel(i))));
    const long before = ticks_;
    const int steps = w_.world->stepSimulation(btScalar(dt()), 0);  // one internal step of exactly dt
    if (steps != 1 || ticks_ != before + 1)
      throw EngineError(std::string(kMultiBodyName) + ": stepSimulation took " +
                        std::to_string(ticks_ - before) + " internal steps instead of 1");
    // Read in place: do_q() and do_qd() would allocate two vectors per step (bench/run_all.sh).
    bool finite = true;
    for (int i = 0; i < dof() && finite; ++i)
      finite = std::isfinite(double(body.getJointPos(i))) && std::isfinite(double(body.getJointVel(i)));
    if (!finite) throw EngineError(std::string(kMultiBodyName) + ": the state diverged");
  }

  Vector do_forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) override {
    return accelerations(q, qd, tau, true, true);
  }
  Matrix do_mass_matrix(const Vector& q) override { return inverse_mass_matrix(q).ldlt().solve(identity()); }
  Vector do_inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) override {
    const Vector a0 = accelerations(q, qd, Vector::Zero(dof()), true, true);
    // M^-1 tau = qdd - a0, solved against M^-1 rather than multiplying by an inverted M.
    return inverse_mass_matrix(q).ldlt().solve(qdd - a0);
  }
  Vector do_bias(const Vector& q, const Vector& qd) override {
    const Vector a0 = accelerations(q, qd, Vector::Zero(dof()), true, false);
    return -inverse_mass_matrix(q).ldlt().solve(a0);
  }

  Energy do_energy() override {
    const btMultiBody& body = *w_.body;
    const int n = dof();
    btAlignedObjectArray<btVector3> omega, vel;  // link frames, index 0 is the base
    omega.resize(n + 1);
    vel.resize(n + 1);
    body.compTreeLinkVelocities(&omega[0], &vel[0]);
    const btVector3 g = to_bt(arm().gravity);
    Energy e;
    for (int i = 0; i < n; ++i) {
      const double m = double(body.getLinkMass(i));
      const btVector3& inertia = body.getLinkInertia(i);  // diagonal about the COM, link frame
      const btVector3& w = omega[i + 1];
      e.kinetic += 0.5 * m * double(vel[i + 1].length2()) +
                   0.5 * double(inertia.x() * w.x() * w.x() + inertia.y() * w.y() * w.y() +
                                inertia.z() * w.z() * w.z());
      // The link frame's origin is its centre of mass.
      e.potential -= m * double(g.dot(body.localPosToWorld(i, btVector3(0, 0, 0))));
    }
    return e;
  }

  Eigen::Vector3d do_tip_position(const Vector& q) override {
    const PosedAt posed(*this, q);
    const btVector3 p = tip();
    return {double(p.x()), double(p.y()), double(p.z())};
  }

  Matrix do_tip_jacobian(const Vector& q) override {
    btMultiBody& body = *w_.body;
    const PosedAt posed(*this, q);
    const btVector3 p = tip();
    const int columns = 6 + body.getNumDofs();  // 6 base entries (fixed base: unused), then the joints
    jacobian_row_.resize(columns);
    Matrix J(6, dof());
    for (int r = 0; r < 6; ++r) {
      btVector3 unit(0, 0, 0);
      unit[r % 3] = 1;
      const btVector3 zero(0, 0, 0);
      // Row r of J is unit . (v_tip, omega_N): linear rows first.
      body.fillConstraintJacobianMultiDof(dof() - 1, p, r < 3 ? zero : unit, r < 3 ? unit : zero,
                                          &jacobian_row_[0], scratch_r_, scratch_v_, scratch_m_);
      for (int j = 0; j < dof(); ++j) J(r, j) = double(jacobian_row_[6 + j]);
    }
    return J;
  }

 private:
  Matrix identity() const { return Matrix::Identity(dof(), dof()); }

  void build() {
    const int n = dof();
    w_.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
    w_.dispatcher = std::make_unique<btCollisionDispatcher>(w_.collision_config.get());
    w_.broadphase = std::make_unique<btDbvtBroadphase>();
    w_.solver = std::make_unique<btMultiBodyConstraintSolver>();
    w_.world = std::make_unique<btMultiBodyDynamicsWorld>(w_.dispatcher.get(), w_.broadphase.get(),
                                                          w_.solver.get(), w_.collision_config.get());
    w_.world->setGravity(to_bt(arm().gravity));
    w_.world->setInternalTickCallback(&MultiBodyEngine::count_tick, this);

    // Fixed base at the origin; its mass and inertia never enter the dynamics.
    w_.body = std::make_unique<btMultiBody>(n, btScalar(1), btVector3(1, 1, 1), /*fixedBase=*/true,
                                            /*canSleep=*/false);
    w_.body->setBasePos(btVector3(0, 0, 0));
    w_.body->setWorldToBaseRot(btQuaternion(0, 0, 0, 1));
    for (int i = 0; i < n; ++i) {
      const Link& l = arm().links[i];
      // Base: its origin is joint 1. Link i-1: its COM is a_{i-1}/2 before joint i.
      const btVector3 parent_com_to_pivot(i == 0 ? btScalar(0) : btScalar(0.5 * arm().links[i - 1].length), 0,
                                          0);
      const btVector3 pivot_to_com(btScalar(0.5 * l.length), 0, 0);
      const btVector3 inertia(btScalar(l.ixx()), btScalar(l.iyy()), btScalar(l.izz()));
      // Link frames are parallel to the world at q = 0: k_i reads the same in the child frame.
      w_.body->setupRevolute(i, btScalar(l.mass), inertia, i - 1, btQuaternion(0, 0, 0, 1), to_bt(l.axis),
                             parent_com_to_pivot, pivot_to_com, /*disableParentCollision=*/true);
    }
    w_.body->finalizeMultiDof();
    w_.body->setLinearDamping(btScalar(link_damping_));
    w_.body->setAngularDamping(btScalar(link_damping_));
    w_.body->setMaxCoordinateVelocity(btScalar(max_velocity_));
    w_.body->setUseGyroTerm(gyro_term_);
    w_.body->useRK4Integration(variant_ == "rk4");
    w_.body->setCanSleep(false);
    w_.body->setHasSelfCollision(false);
    w_.world->addMultiBody(w_.body.get());
    do_set_state(Vector::Zero(n), Vector::Zero(n));
  }

  static void count_tick(btDynamicsWorld* world, btScalar) {
    ++static_cast<MultiBodyEngine*>(world->getWorldUserInfo())->ticks_;
  }

  // The joints set to q for one query (rates zero); the stepping state comes
  // back when it goes out of scope. setJointPos refreshes Bullet's cached
  // parent-to-child rotations and offsets, which localPosToWorld and the
  // Jacobian read.
  class PosedAt {
   public:
    PosedAt(MultiBodyEngine& e, const Vector& q) : e_(e), q_(e.do_q()), qd_(e.do_qd()) {
      e_.do_set_state(q, Vector::Zero(e_.dof()));
    }
    ~PosedAt() { e_.do_set_state(q_, qd_); }
    PosedAt(const PosedAt&) = delete;
    PosedAt& operator=(const PosedAt&) = delete;

   private:
    MultiBodyEngine& e_;
    Vector q_, qd_;
  };

  // The far end of the last link's centre line, world frame [m].
  btVector3 tip() const {
    return w_.body->localPosToWorld(dof() - 1, btVector3(btScalar(0.5 * arm().links.back().length), 0, 0));
  }

  // Bullet's ABA at (q, qd) for joint torques tau, with gravity (as the world
  // applies it) and joint damping optional. Restores the stepping state.
  Vector accelerations(const Vector& q, const Vector& qd, const Vector& tau, bool gravity, bool damping) {
    btMultiBody& body = *w_.body;
    const int n = dof();
    const Vector q_saved = do_q(), qd_saved = do_qd();
    do_set_state(q, qd);
    const btVector3 g = to_bt(arm().gravity);
    for (int i = 0; i < n; ++i) {
      if (gravity) body.addLinkForce(i, g * body.getLinkMass(i));
      const double d = damping ? arm().links[i].damping : 0.0;
      body.addJointTorque(i, btScalar(tau[i] - d * qd[i]));
    }
    body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(btScalar(0), scratch_r_, scratch_v_, scratch_m_,
                                                              /*isConstraintPass=*/false,
                                                              /*jointFeedbackInWorldSpace=*/false,
                                                              /*jointFeedbackInJointFrame=*/false);
    // Output layout: scratch_r[ndof ..]: 6 base entries, then qdd.
    Vector qdd(n);
    for (int i = 0; i < n; ++i) qdd[i] = double(scratch_r_[body.getNumDofs() + 6 + i]);
    do_set_state(q_saved, qd_saved);
    return qdd;
  }

  // Columns: ABA accelerations for unit torques at rest without gravity.
  Matrix inverse_mass_matrix(const Vector& q) {
    const Vector zero = Vector::Zero(dof());
    Matrix minv(dof(), dof());
    for (int j = 0; j < dof(); ++j)
      minv.col(j) = accelerations(q, zero, Vector::Unit(dof(), j), false, false);
    return minv;
  }

  std::string variant_;
  double link_damping_ = 0.0;
  double max_velocity_ = kLargeVelocity;
  bool gyro_term_ = true;
  MultiBodyWorld w_;
  long ticks_ = 0;  // internal steps taken, counted by the world's tick callback
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
  btAlignedObjectArray<btScalar> jacobian_row_;  // fillConstraintJacobianMultiDof output
};

}  // namespace

std::unique_ptr<Engine> make_multibody_engine(const Arm& arm, const EngineConfig& config) {
  return std::make_unique<MultiBodyEngine>(arm, config);
}

}  // namespace crossdyn::bullet
