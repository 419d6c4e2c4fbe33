// Engine `bullet-rigid`: the arm the way many Bullet users build one, as
// btRigidBody links joined by hinge constraints in a btDiscreteDynamicsWorld
// (maximal coordinates, sequential-impulse velocity-level constraint solver).
//
//   variant  sequential-impulse (the only one)
//   options  iterations=N  solver iterations (Bullet's default 10)
//            erp=E         joint error reduction, Baumgarte (Bullet's default 0.2)
//
// Link i is a body with its origin at its centre of mass. Joint i is a
// btHingeAccumulatedAngleConstraint with body A = link i and body B = link
// i-1 (a static body at the origin for joint 1), both frames aligned with
// their links: then the hinge angle is q_i with the contract's sign
// (counter-clockwise about +z, link i relative to link i-1), and the
// accumulated angle keeps counting past +-pi.
//
// No collision shapes take part: every body has a btEmptyShape and the
// collision filter group and mask 0.
#include <BulletCollision/CollisionShapes/btEmptyShape.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bullet_common.hpp"

namespace crossdyn::bullet {
namespace {

using Vector = Eigen::VectorXd;

constexpr int kBulletIterations = 10;  // btContactSolverInfo
constexpr double kBulletErp = 0.2;     // btContactSolverInfo::m_erp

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
};

class RigidEngine final : public Engine {
 public:
  RigidEngine(const Arm& arm, const EngineConfig& config) : Engine(arm, config), variant_(config.variant) {
    require_planar(arm, "bullet-rigid (this adapter version)");
    if (variant_ != "sequential-impulse")
      throw InputError(std::string(kRigidName) + ": unknown variant '" + variant_ +
                       "' (use sequential-impulse)");
    OptionReader options(kRigidName, config.options);
    iterations_ = options.integer("iterations", kBulletIterations);
    erp_ = options.number("erp", kBulletErp);
    options.finish();
    if (iterations_ < 1) throw InputError(std::string(kRigidName) + ": option iterations must be >= 1");
    if (!(erp_ >= 0.0 && erp_ <= 1.0))
      throw InputError(std::string(kRigidName) + ": option erp must be in [0, 1]");
    build();
  }

  EngineInfo info() const override {
    EngineInfo i;
    i.name = kRigidName;
    i.variant = variant_;
    i.library = "Bullet btRigidBody";
    i.version = version();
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
        {"gyroscopic", "BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY", "BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY",
         "btRigidBody flags; zero effect for rotation about a principal axis (this planar arm)"},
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
         arm().has_damping() ? "torque pair -d qd on links i and i-1 before each step" : "none (d = 0)",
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
    c.tip_position = c.tip_jacobian = {Support::none, "not built yet for ABI 3 in this adapter"};
    return c;
  }

 protected:
  // Poses the bodies from joint coordinates, base to tip.
  void do_set_state(const Vector& q, const Vector& qd) override {
    btVector3 joint(0, 0, 0), joint_vel(0, 0, 0);  // joint i in the world
    double phi = 0.0, omega = 0.0;                 // link i's angle and rate [rad, rad/s]
    for (int i = 0; i < dof(); ++i) {
      const double a = arm().links[i].length;
      phi += q[i];
      omega += qd[i];
      const btVector3 along(btScalar(std::cos(phi)), btScalar(std::sin(phi)), 0);
      const btVector3 w(0, 0, btScalar(omega));
      const btVector3 com = joint + along * btScalar(0.5 * a);
      btRigidBody& b = *w_.links[i];
      b.setCenterOfMassTransform(btTransform(btQuaternion(btVector3(0, 0, 1), btScalar(phi)), com));
      b.setLinearVelocity(joint_vel + w.cross(along * btScalar(0.5 * a)));
      b.setAngularVelocity(w);
      b.clearForces();
      w_.hinges[i]->setAccumulatedHingeAngle(btScalar(q[i]));
      joint_vel += w.cross(along * btScalar(a));
      joint += along * btScalar(a);
    }
  }
  Vector do_q() const override {
    Vector q(dof());
    for (int i = 0; i < dof(); ++i) q[i] = double(w_.hinges[i]->getAccumulatedHingeAngle());
    return q;
  }
  Vector do_qd() const override {
    Vector qd(dof());
    double parent = 0.0;
    for (int i = 0; i < dof(); ++i) {
      const double w = double(w_.links[i]->getAngularVelocity().z());
      qd[i] = w - parent;
      parent = w;
    }
    return qd;
  }

  void do_step(const Vector& tau) override {
    const Vector qd = do_qd();
    const btVector3 z(0, 0, 1);
    for (int i = 0; i < dof(); ++i) {
      const btScalar t = btScalar(tau[i] - arm().links[i].damping * qd[i]);
      w_.links[i]->applyTorque(z * t);                  // on link i ...
      if (i > 0) w_.links[i - 1]->applyTorque(z * -t);  // ... from link i-1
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

 private:
  void build() {
    const int n = dof();
    w_.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
    w_.dispatcher = std::make_unique<btCollisionDispatcher>(w_.collision_config.get());
    w_.broadphase = std::make_unique<btDbvtBroadphase>();
    w_.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
    w_.world = std::make_unique<btDiscreteDynamicsWorld>(w_.dispatcher.get(), w_.broadphase.get(),
                                                         w_.solver.get(), w_.collision_config.get());
    w_.world->setGravity(to_bt(arm().gravity));
    w_.world->setInternalTickCallback(&RigidEngine::count_tick, this);
    btContactSolverInfo& s = w_.world->getSolverInfo();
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

    const int group = 0, mask = 0;  // collides with nothing
    w_.shape = std::make_unique<btEmptyShape>();
    {
      btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, w_.shape.get(), btVector3(0, 0, 0));
      w_.base = std::make_unique<btRigidBody>(ci);
      w_.base->setCenterOfMassTransform(btTransform::getIdentity());
      w_.world->addRigidBody(w_.base.get(), group, mask);
    }
    double x = 0.0;  // joint i at q = 0
    for (int i = 0; i < n; ++i) {
      const Link& l = arm().links[i];
      btRigidBody::btRigidBodyConstructionInfo ci(
          btScalar(l.mass), nullptr, w_.shape.get(),
          btVector3(btScalar(l.ixx()), btScalar(l.iyy()), btScalar(l.izz())));
      ci.m_linearDamping = 0;
      ci.m_angularDamping = 0;
      ci.m_additionalDamping = false;
      ci.m_startWorldTransform =
          btTransform(btQuaternion(0, 0, 0, 1), btVector3(btScalar(x + 0.5 * l.length), 0, 0));
      auto body = std::make_unique<btRigidBody>(ci);
      body->setFlags(BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
      body->setActivationState(DISABLE_DEACTIVATION);
      w_.world->addRigidBody(body.get(), group, mask);
      body->setGravity(to_bt(arm().gravity));
      body->setDamping(0, 0);
      w_.links.push_back(std::move(body));
      x += l.length;
    }
    for (int i = 0; i < n; ++i) {
      btRigidBody& child = *w_.links[i];
      btRigidBody& parent = i == 0 ? *w_.base : *w_.links[i - 1];
      const btTransform in_child(btQuaternion(0, 0, 0, 1),
                                 btVector3(btScalar(-0.5 * arm().links[i].length), 0, 0));
      const btTransform in_parent(
          btQuaternion(0, 0, 0, 1),
          btVector3(i == 0 ? btScalar(0) : btScalar(0.5 * arm().links[i - 1].length), 0, 0));
      auto hinge = std::make_unique<btHingeAccumulatedAngleConstraint>(child, parent, in_child, in_parent,
                                                                       /*useReferenceFrameA=*/false);
      w_.world->addConstraint(hinge.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
      w_.hinges.push_back(std::move(hinge));
    }
    do_set_state(Vector::Zero(n), Vector::Zero(n));
  }

  static void count_tick(btDynamicsWorld* world, btScalar) {
    ++static_cast<RigidEngine*>(world->getWorldUserInfo())->ticks_;
  }

  std::string variant_;
  int iterations_ = kBulletIterations;
  double erp_ = kBulletErp;
  RigidWorld w_;
  long ticks_ = 0;
};

}  // namespace

std::unique_ptr<Engine> make_rigid_engine(const Arm& arm, const EngineConfig& config) {
  return std::make_unique<RigidEngine>(arm, config);
}

}  // namespace crossdyn::bullet
