// Engine `bullet-rigid`: the arm the way many Bullet users build one, as
// btRigidBody links joined by hinge constraints in a btDiscreteDynamicsWorld
// (maximal coordinates, sequential-impulse velocity-level constraint solver).
//
//   variant  sequential-impulse (the only one)
//   options  iterations=N  solver iterations (Bullet's default 10)
//            erp=E         joint error reduction, Baumgarte (Bullet's default 0.2)
//            gyroscopic=implicit_body|implicit_world|explicit|none
//                          the btRigidBody gyroscopic flag (Bullet's default
//                          implicit_body; the others only to measure it)
//
// Link i is a body with its origin at its centre of mass and its axes along
// the link's (the contract's link frame, R_i), so its principal inertia is
// the cuboid's (Ixx, Iyy, Izz). Joint i is a btHingeAccumulatedAngleConstraint
// with body A = link i and body B = link i-1 (a static body at the origin for
// joint 1). Both hinge frames have the same rotation H_i, whose z column is
// the joint axis k_i (identity for k_i = z): frame A sits at the pivot
// (-a_i/2, 0, 0) in the child, frame B at (a_{i-1}/2, 0, 0) in the parent
// (the origin for the base). The frames coincide at q = 0, and Bullet's hinge
// angle is frame A's turn relative to frame B about their z, so it is q_i with
// the contract's sign for any axis (tests/engines/bullet/quirks_test.cpp pins
// it), and the accumulated angle keeps counting past +-pi.
//
// Joint rates are the relative angular velocity of child and parent projected
// on the hinge axis as body A holds it (z_i = R_i k_i); torques are applied as
// +tau_i z_i on the child and -tau_i z_i on the parent.
//
// Tip queries pose a second, never-stepped copy of the bodies and hinges at q
// (the same joint-to-body map as set_state) and read them back from Bullet:
// the tip from the last body's transform, the Jacobian from the hinges' world
// pivots and axes (contract formula), so the stepping state is never touched.
//
// No collision shapes take part: every body has a btEmptyShape and the
// collision filter group and mask 0.
#include <BulletCollision/CollisionShapes/btEmptyShape.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "bullet_common.hpp"

namespace crossdyn::bullet {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

constexpr int kBulletIterations = 10;  // btContactSolverInfo
constexpr double kBulletErp = 0.2;     // btContactSolverInfo::m_erp

// The btRigidBody gyroscopic flags (btRigidBody.h), by option name.
struct GyroscopicMode {
  const char* option;
  int flags;
  const char* flag_name;
};
constexpr GyroscopicMode kGyroscopicModes[] = {
    {"implicit_body", BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY, "BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY"},
    {"implicit_world", BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD,
     "BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD"},
    {"explicit", BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT, "BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT"},
    {"none", 0, "0 (no gyroscopic term)"},
};
constexpr int kBulletGyroscopicMode = 0;  // btRigidBody's constructor sets IMPLICIT_BODY

// The Bullet objects, built in this order and destroyed in the reverse one,
// after the constraints and bodies are taken out of the world.
struct RigidWorld {
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<btEmptyShape> shape;  // shared by every body, collides with nothing
  std::unique_ptr<btRigidBody> base;    // static, at the origin: "link 0"
  std::vector<std::unique_ptr<btRigidBody>> links;
  std::vector<std::unique_ptr<btHingeAccumulatedAngleConstraint>> hinges;

  RigidWorld() = default;
  RigidWorld(const RigidWorld&) = delete;
  RigidWorld& operator=(const RigidWorld&) = delete;
  ~RigidWorld() {
    if (!world) return;
    for (auto& h : hinges) world->removeConstraint(h.get());
    for (auto& b : links) world->removeRigidBody(b.get());
    if (base) world->removeRigidBody(base.get());
  }

  // Hinge i's pivot and axis in the world, as body A (the child) holds them.
  btVector3 pivot(int i) const {
    const btHingeConstraint& h = *hinges[i];
    return h.getRigidBodyA().getCenterOfMassTransform() * h.getAFrame().getOrigin();
  }
  btVector3 axis(int i) const {
    const btHingeConstraint& h = *hinges[i];
    return h.getRigidBodyA().getCenterOfMassTransform().getBasis() * h.getAFrame().getBasis().getColumn(2);
  }
};

// A rotation whose z column is the unit axis k: the hinge frames' basis H.
// Identity for k = +z, so a planar arm is built exactly as before spatial
// arms; otherwise x is the world axis least aligned with k, made orthogonal
// to it, and y = k x x (right-handed).
btMatrix3x3 hinge_basis(const btVector3& k) {
  if (k == btVector3(0, 0, 1)) return btMatrix3x3::getIdentity();
  int least = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(k[c]) < std::abs(k[least])) least = c;
  btVector3 x(0, 0, 0);
  x[least] = 1;
  x = (x - k * k.dot(x)).normalized();
  const btVector3 y = k.cross(x);
  return btMatrix3x3(x.x(), y.x(), k.x(), x.y(), y.y(), k.y(), x.z(), y.z(), k.z());
}

class RigidEngine final : public Engine {
 public:
  RigidEngine(const Arm& arm, const EngineConfig& config) : Engine(arm, config), variant_(config.variant) {
    if (variant_ != "sequential-impulse")
      throw InputError(std::string(kRigidName) + ": unknown variant '" + variant_ +
                       "' (use sequential-impulse)");
    OptionReader options(kRigidName, config.options);
    iterations_ = options.integer("iterations", kBulletIterations);
    erp_ = options.number("erp", kBulletErp);
    const std::string gyro = options.text("gyroscopic", kGyroscopicModes[kBulletGyroscopicMode].option);
    options.finish();
    if (iterations_ < 1) throw InputError(std::string(kRigidName) + ": option iterations must be >= 1");
    if (!(erp_ >= 0.0 && erp_ <= 1.0))
      throw InputError(std::string(kRigidName) + ": option erp must be in [0, 1]");
    gyro_ = -1;
    for (int m = 0; m < int(std::size(kGyroscopicModes)); ++m)
      if (gyro == kGyroscopicModes[m].option) gyro_ = m;
    if (gyro_ < 0)
      throw InputError(std::string(kRigidName) + ": option gyroscopic='" + gyro +
                       "' (use implicit_body, implicit_world, explicit or none)");
    build(w_);
    build(probe_);
  }

  EngineInfo info() const override {
    EngineInfo i;
    i.name = kRigidName;
    i.variant = variant_;
    i.library = "Bullet btRigidBody";
    i.version = version();
    i.version_source = kVersionSource;
    i.precision = kPrecision;
    i.coordinates = "maximal";
    i.integrator = "semi-implicit Euler with velocity-level sequential-impulse joint constraints";
    i.integrator_order = 1;
    i.matched_integrator = "";  // the constraint solver has no analytic counterpart
    const btContactSolverInfo& s = w_.world->getSolverInfo();
    const btContactSolverInfo bullet;  // Bullet's defaults
    const btRigidBody& b = *w_.links.front();
    i.settings = {
        {"solver", "btSequentialImpulseConstraintSolver", "btSequentialImpulseConstraintSolver", ""},
        {"solver_iterations", std::to_string(s.m_numIterations), std::to_string(bullet.m_numIterations),
         "option iterations; joints are enforced only approximately per step"},
        {"erp", format(s.m_erp), format(bullet.m_erp),
         "option erp; Baumgarte feedback of the joint position error into the velocity constraint (adds or "
         "removes energy)"},
        {"global_cfm", format(s.m_globalCfm), format(bullet.m_globalCfm), "constraint force mixing"},
        {"solver_damping", format(s.m_damping), format(bullet.m_damping), "btContactSolverInfo::m_damping"},
        {"sor", format(s.m_sor), format(bullet.m_sor), "successive over-relaxation"},
        {"split_impulse", std::to_string(s.m_splitImpulse), std::to_string(bullet.m_splitImpulse),
         "acts on contact penetration only; there are no contacts"},
        {"warmstarting_factor", format(s.m_warmstartingFactor), format(bullet.m_warmstartingFactor),
         "SOLVER_USE_WARMSTARTING is in the default solver mode"},
        {"solver_mode", std::to_string(s.m_solverMode), std::to_string(bullet.m_solverMode),
         "SOLVER_USE_WARMSTARTING | SOLVER_SIMD"},
        {"least_squares_residual_threshold", format(s.m_leastSquaresResidualThreshold),
         format(bullet.m_leastSquaresResidualThreshold), "0: every iteration runs"},
        {"hinge_erp_cfm", "solver's (no per-hinge setParam)", "solver's", ""},
        {"hinge_frames",
         "both frames' z along k_i (rotation H_i, identity for z), pivots (-a_i/2, 0, 0) in the child and "
         "(a_{i-1}/2, 0, 0) in the parent, coincident at q = 0",
         "no default (btHingeConstraint constructor arguments)",
         "hinge angle = q_i with the contract's sign"},
        {"gyroscopic", kGyroscopicModes[gyro_].flag_name, kGyroscopicModes[kBulletGyroscopicMode].flag_name,
         "btRigidBody flags (option gyroscopic), on by default: Bullet's solver adds each body's omega x I "
         "omega impulse, implicit in the body frame with one Newton step. Zero on a planar arm (omega along "
         "a "
         "principal axis); on a spatial arm it is part of the dynamics: arm3d's 10 s zero-gravity spin keeps "
         "its energy to 1.7e-3 and its angular momentum about z_1 to 1.0e-3 of |L| at dt 1e-3 (1.7e-4 and "
         "7.9e-5 at 1e-4: first order); with none the energy keeps better (6.1e-5) but 1.5e-2 of the "
         "momentum "
         "is lost at any dt; implicit_world and explicit do as well as the default "
         "(tests/engines/bullet/gyroscopic_test.cpp)"},
        {"max_gyroscopic_force", format(s.m_maxGyroscopicForce), format(bullet.m_maxGyroscopicForce),
         "[N m] clamp of the explicit gyroscopic torque (the explicit flag only)"},
        {"linear_damping", format(b.getLinearDamping()), "0", "btRigidBody::setDamping"},
        {"angular_damping", format(b.getAngularDamping()), "0", "btRigidBody::setDamping"},
        {"additional_damping", "off", "off", "btRigidBodyConstructionInfo::m_additionalDamping"},
        {"sleeping", "off (DISABLE_DEACTIVATION)", "on: a body below 0.8 m/s and 1 rad/s for 2 s is frozen",
         "a swinging arm at rest at a turning point would otherwise stop"},
        {"max_angular_speed", "pi/2 per step (" + format(double(SIMD_HALF_PI) / dt()) + " rad/s)",
         "pi/2 per step", "hard-coded in btRigidBody::integrateVelocities"},
        {"steps_per_call", "1 internal step of exactly dt (stepSimulation(dt, 0), counted every call)",
         "stepSimulation(dt): maxSubSteps 1, fixedTimeStep 1/60 s", ""},
        {"gravity", format_vector(arm().gravity) + " m/s^2", "(0, -10, 0) m/s^2",
         "btDynamicsWorld::setGravity"},
        {"joint_damping",
         arm().has_damping() ? "torque pair -d qd about z_i on links i and i-1 before each step" : "none",
         "none", ""},
        {"collisions", "none (btEmptyShape, filter group and mask 0)",
         "every body pair with overlapping shapes", ""},
    };
    return i;
  }

  Capabilities capabilities() const override {
    const std::string why =
        "velocity-level sequential-impulse constraint solver: a step's velocity change is a truncated, "
        "Baumgarte-corrected impulse solve, not the arm's acceleration, so it gives no consistent "
        "accelerations";
    Capabilities c;
    c.inverse_dynamics = c.forward_dynamics = c.mass_matrix = c.bias = {Support::none, why};
    c.energy = {Support::native,
                "from the bodies: COM velocities, angular velocities and positions (any joint-anchor gap "
                "included)"};
    c.joint_separation = {Support::native,
                          "largest distance between the two bodies' world copies of a hinge anchor [m]"};
    c.tip_position = {Support::derived,
                      "a second copy of the bodies posed at q (set_state's joint-to-body map), then the last "
                      "body's Bullet transform applied to (a_N/2, 0, 0)"};
    c.tip_jacobian = {Support::derived,
                      "the bodies posed at q; column j = (z_j x (p_tip - p_j), z_j) from hinge j's world "
                      "pivot p_j and axis z_j as Bullet holds them in body A (transform x frame A)"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override { pose(w_, q, qd); }
  Vector do_q() const override {
    Vector q(dof());
    for (int i = 0; i < dof(); ++i) q[i] = double(w_.hinges[i]->getAccumulatedHingeAngle());
    return q;
  }
  // Relative angular velocity of child and parent about the hinge axis.
  Vector do_qd() const override {
    Vector qd(dof());
    btVector3 parent(0, 0, 0);  // the base is static
    for (int i = 0; i < dof(); ++i) {
      const btVector3& w = w_.links[i]->getAngularVelocity();
      qd[i] = double((w - parent).dot(w_.axis(i)));
      parent = w;
    }
    return qd;
  }

  void do_step(const Vector& tau) override {
    const Vector qd = do_qd();
    for (int i = 0; i < dof(); ++i) {
      const btVector3 torque = w_.axis(i) * btScalar(tau[i] - arm().links[i].damping * qd[i]);
      w_.links[i]->applyTorque(torque);                  // on link i ...
      if (i > 0) w_.links[i - 1]->applyTorque(-torque);  // ... from link i-1
    }
    const long before = ticks_;
    const int steps = w_.world->stepSimulation(btScalar(dt()), 0);  // one internal step of exactly dt
    if (steps != 1 || ticks_ != before + 1)
      throw EngineError(std::string(kRigidName) + ": stepSimulation took " + std::to_string(ticks_ - before) +
                        " internal steps instead of 1");
    for (int i = 0; i < dof(); ++i) w_.hinges[i]->getAccumulatedHingeAngle();  // keep the unwrapping current
    if (!do_q().allFinite() || !do_qd().allFinite())
      throw EngineError(std::string(kRigidName) + ": the state diverged");
  }

  Energy do_energy() override {
    const btVector3 g = to_bt(arm().gravity);
    Energy e;
    for (const auto& body : w_.links) {
      const double m = 1.0 / double(body->getInvMass());
      const btVector3 inertia = body->getLocalInertia();  // principal, body frame
      const btVector3 w = body->getWorldTransform().getBasis().transpose() * body->getAngularVelocity();
      e.kinetic += 0.5 * m * double(body->getLinearVelocity().length2()) +
                   0.5 * double(inertia.x() * w.x() * w.x() + inertia.y() * w.y() * w.y() +
                                inertia.z() * w.z() * w.z());
      e.potential -= m * double(g.dot(body->getCenterOfMassPosition()));
    }
    return e;
  }

  double do_joint_separation() override {
    double worst = 0.0;
    for (const auto& h : w_.hinges) {
      const btVector3 a = h->getRigidBodyA().getCenterOfMassTransform() * h->getAFrame().getOrigin();
      const btVector3 b = h->getRigidBodyB().getCenterOfMassTransform() * h->getBFrame().getOrigin();
      worst = std::max(worst, double((a - b).length()));
    }
    return worst;
  }

  Eigen::Vector3d do_tip_position(const Vector& q) override {
    pose(probe_, q, Vector::Zero(dof()));
    return to_eigen(tip(probe_));
  }

  Matrix do_tip_jacobian(const Vector& q) override {
    pose(probe_, q, Vector::Zero(dof()));
    const btVector3 p = tip(probe_);
    Matrix J(6, dof());
    for (int j = 0; j < dof(); ++j) {
      const btVector3 z = probe_.axis(j);
      J.col(j).head<3>() = to_eigen(z.cross(p - probe_.pivot(j)));
      J.col(j).tail<3>() = to_eigen(z);
    }
    return J;
  }

 private:
  static Eigen::Vector3d to_eigen(const btVector3& v) {
    return {double(v.x()), double(v.y()), double(v.z())};
  }

  // The far end of the last link's centre line, from the last body's pose [m].
  btVector3 tip(const RigidWorld& w) const {
    return w.links.back()->getCenterOfMassTransform() *
           btVector3(btScalar(0.5 * arm().links.back().length), 0, 0);
  }

  // Poses the bodies of `w` from joint coordinates, base to tip, per the
  // contract: R_i = R_{i-1} Rot(k_i, q_i), c_i = p_i + R_i (a_i/2, 0, 0),
  // omega_i = omega_{i-1} + z_i qd_i, v_ci = v_pi + omega_i x (c_i - p_i).
  void pose(RigidWorld& w, const Vector& q, const Vector& qd) const {
    btQuaternion rotation(0, 0, 0, 1);                             // R_i
    btVector3 joint(0, 0, 0), joint_vel(0, 0, 0), omega(0, 0, 0);  // p_i, its velocity, omega_i
    for (int i = 0; i < dof(); ++i) {
      const Link& l = arm().links[i];
      const btVector3 k = to_bt(l.axis);
      rotation = rotation * btQuaternion(k, btScalar(q[i]));
      const btMatrix3x3 basis(rotation);
      omega += (basis * k) * btScalar(qd[i]);
      const btVector3 half = basis * btVector3(btScalar(0.5 * l.length), 0, 0);  // c_i - p_i
      const btVector3 full = basis * btVector3(btScalar(l.length), 0, 0);        // p_{i+1} - p_i
      btRigidBody& b = *w.links[i];
      b.setCenterOfMassTransform(btTransform(rotation, joint + half));
      b.setLinearVelocity(joint_vel + omega.cross(half));
      b.setAngularVelocity(omega);
      b.clearForces();
      w.hinges[i]->setAccumulatedHingeAngle(btScalar(q[i]));
      joint_vel += omega.cross(full);
      joint += full;
    }
  }

  void build(RigidWorld& w) {
    const int n = dof();
    w.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
    w.dispatcher = std::make_unique<btCollisionDispatcher>(w.collision_config.get());
    w.broadphase = std::make_unique<btDbvtBroadphase>();
    w.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
    w.world = std::make_unique<btDiscreteDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(),
                                                        w.solver.get(), w.collision_config.get());
    w.world->setGravity(to_bt(arm().gravity));
    w.world->setInternalTickCallback(&RigidEngine::count_tick, this);
    btContactSolverInfo& s = w.world->getSolverInfo();
    const btContactSolverInfo bullet;
    s.m_numIterations = iterations_;
    s.m_erp = btScalar(erp_);
    s.m_globalCfm = bullet.m_globalCfm;
    s.m_damping = bullet.m_damping;
    s.m_sor = bullet.m_sor;
    s.m_splitImpulse = bullet.m_splitImpulse;
    s.m_warmstartingFactor = bullet.m_warmstartingFactor;
    s.m_solverMode = bullet.m_solverMode;
    s.m_leastSquaresResidualThreshold = bullet.m_leastSquaresResidualThreshold;
    s.m_maxGyroscopicForce = bullet.m_maxGyroscopicForce;

    const int group = 0, mask = 0;  // collides with nothing
    w.shape = std::make_unique<btEmptyShape>();
    {
      btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, w.shape.get(), btVector3(0, 0, 0));
      w.base = std::make_unique<btRigidBody>(ci);
      w.base->setCenterOfMassTransform(btTransform::getIdentity());
      w.world->addRigidBody(w.base.get(), group, mask);
    }
    double x = 0.0;  // joint i at q = 0
    for (int i = 0; i < n; ++i) {
      const Link& l = arm().links[i];
      btRigidBody::btRigidBodyConstructionInfo ci(
          btScalar(l.mass), nullptr, w.shape.get(),
          btVector3(btScalar(l.ixx()), btScalar(l.iyy()), btScalar(l.izz())));
      ci.m_linearDamping = 0;
      ci.m_angularDamping = 0;
      ci.m_additionalDamping = false;
      ci.m_startWorldTransform =
          btTransform(btQuaternion(0, 0, 0, 1), btVector3(btScalar(x + 0.5 * l.length), 0, 0));
      auto body = std::make_unique<btRigidBody>(ci);
      body->setFlags(kGyroscopicModes[gyro_].flags);
      body->setActivationState(DISABLE_DEACTIVATION);
      w.world->addRigidBody(body.get(), group, mask);
      body->setGravity(to_bt(arm().gravity));
      body->setDamping(0, 0);
      w.links.push_back(std::move(body));
      x += l.length;
    }
    for (int i = 0; i < n; ++i) {
      btRigidBody& child = *w.links[i];
      btRigidBody& parent = i == 0 ? *w.base : *w.links[i - 1];
      // The same rotation in both bodies: their frames coincide at q = 0.
      const btMatrix3x3 h = hinge_basis(to_bt(arm().links[i].axis));
      const btTransform in_child(h, btVector3(btScalar(-0.5 * arm().links[i].length), 0, 0));
      const btTransform in_parent(
          h, btVector3(i == 0 ? btScalar(0) : btScalar(0.5 * arm().links[i - 1].length), 0, 0));
      auto hinge = std::make_unique<btHingeAccumulatedAngleConstraint>(child, parent, in_child, in_parent,
                                                                       /*useReferenceFrameA=*/false);
      w.world->addConstraint(hinge.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
      w.hinges.push_back(std::move(hinge));
    }
    pose(w, Vector::Zero(n), Vector::Zero(n));
  }

  static void count_tick(btDynamicsWorld* world, btScalar) {
    ++static_cast<RigidEngine*>(world->getWorldUserInfo())->ticks_;
  }

  std::string variant_;
  int iterations_ = kBulletIterations;
  double erp_ = kBulletErp;
  int gyro_ = kBulletGyroscopicMode;  // index into kGyroscopicModes
  RigidWorld w_;                      // the arm that steps
  RigidWorld probe_;                  // posed for tip queries, never stepped
  long ticks_ = 0;
};

}  // namespace

std::unique_ptr<Engine> make_rigid_engine(const Arm& arm, const EngineConfig& config) {
  return std::make_unique<RigidEngine>(arm, config);
}

}  // namespace crossdyn::bullet
