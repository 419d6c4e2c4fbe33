// Bullet's own defaults that would silently change crossdyn's physics, pinned
// against the installed library (float64 build, linked directly; this
// executable never loads a plugin). If one of these fails, Bullet changed and
// the adapters' settings audit needs another look.
#include <BulletCollision/CollisionShapes/btEmptyShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLink.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>

namespace {

struct Pendulum {
  std::unique_ptr<btDefaultCollisionConfiguration> config =
      std::make_unique<btDefaultCollisionConfiguration>();
  std::unique_ptr<btCollisionDispatcher> dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
  std::unique_ptr<btDbvtBroadphase> broadphase = std::make_unique<btDbvtBroadphase>();
  std::unique_ptr<btMultiBodyConstraintSolver> solver = std::make_unique<btMultiBodyConstraintSolver>();
  std::unique_ptr<btMultiBodyDynamicsWorld> world = std::make_unique<btMultiBodyDynamicsWorld>(
      dispatcher.get(), broadphase.get(), solver.get(), config.get());
  std::unique_ptr<btMultiBody> body = std::make_unique<btMultiBody>(1, 1.0, btVector3(1, 1, 1), true, false);
  long ticks = 0;

  Pendulum() {
    body->setupRevolute(0, 1.0, btVector3(0.01, 0.1, 0.1), -1, btQuaternion::getIdentity(),
                        btVector3(0, 0, 1), btVector3(0, 0, 0), btVector3(0.5, 0, 0), true);
    body->finalizeMultiDof();
    world->setGravity(btVector3(0, -9.81, 0));
    world->addMultiBody(body.get());
    world->setInternalTickCallback(
        [](btDynamicsWorld* w, btScalar) { ++static_cast<Pendulum*>(w->getWorldUserInfo())->ticks; }, this);
  }
  ~Pendulum() { world->removeMultiBody(body.get()); }

  double accel() {
    btAlignedObjectArray<btScalar> r;
    btAlignedObjectArray<btVector3> v;
    btAlignedObjectArray<btMatrix3x3> m;
    body->clearForcesAndTorques();
    body->addLinkForce(0, btVector3(0, -9.81, 0));
    body->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, r, v, m, false, false, false);
    body->clearForcesAndTorques();
    return r[body->getNumDofs() + 6];
  }
};

TEST(BulletQuirks, IsTheDoublePrecisionBuild) { EXPECT_EQ(sizeof(btScalar), sizeof(double)); }

TEST(BulletQuirks, MultiBodyDefaults) {
  Pendulum p;
  // 0.04f: a float literal, so 0.039999999105930328 in the float64 build.
  EXPECT_EQ(p.body->getLinearDamping(), double(0.04f));
  EXPECT_EQ(p.body->getAngularDamping(), double(0.04f));
  EXPECT_DOUBLE_EQ(p.body->getMaxCoordinateVelocity(), 100.0);
  EXPECT_TRUE(p.body->getUseGyroTerm());
  EXPECT_FALSE(p.body->isUsingRK4Integration());
  EXPECT_DOUBLE_EQ(btDiscreteDynamicsWorld(p.dispatcher.get(), p.broadphase.get(), nullptr, p.config.get())
                       .getGravity()
                       .y(),
                   -10.0);
}

TEST(BulletQuirks, DefaultStepSimulationTakesSixtiethSecondSteps) {
  Pendulum defaults, exact;
  for (int k = 0; k < 1000; ++k) {
    defaults.world->stepSimulation(1e-3);  // maxSubSteps 1, fixedTimeStep 1/60
    exact.world->stepSimulation(1e-3, 0);  // one step of exactly 1e-3
  }
  std::printf("1000 calls of stepSimulation(1e-3): %ld internal steps; stepSimulation(1e-3, 0): %ld\n",
              defaults.ticks, exact.ticks);
  EXPECT_EQ(defaults.ticks, 60);
  EXPECT_EQ(exact.ticks, 1000);
}

TEST(BulletQuirks, DefaultLinkDampingChangesAccelerations) {
  Pendulum p;
  p.body->setJointPos(0, 0.3);
  p.body->setJointVel(0, 2.0);
  const double damped = p.accel();
  p.body->setLinearDamping(0);
  p.body->setAngularDamping(0);
  const double clean = p.accel();
  // Point mass 1 kg at 0.5 m plus Izz 0.1: qdd = -m g r cos q / (Izz + m r^2).
  const double expected = -9.81 * 0.5 * std::cos(0.3) / (0.1 + 0.25);
  std::printf("pendulum qdd: damping 0.04 %.17g, damping 0 %.17g, exact %.17g\n", damped, clean, expected);
  EXPECT_NEAR(clean, expected, 1e-13);
  EXPECT_GT(std::abs(damped - expected), 1e-2);
}

TEST(BulletQuirks, LinkJointDampingFieldIsIgnored) {
  Pendulum p;
  p.body->setLinearDamping(0);
  p.body->setAngularDamping(0);
  p.body->setJointPos(0, 0.3);
  p.body->setJointVel(0, 2.0);
  const double before = p.accel();
  p.body->getLink(0).m_jointDamping = 5.0;  // "todo: implement this internally"
  EXPECT_EQ(p.accel(), before);
}

TEST(BulletQuirks, HingeAngleIsBodyARelativeToBodyBNegated) {
  // Why bullet-rigid attaches each hinge as (child, parent).
  btEmptyShape shape;
  btRigidBody a(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, &shape, btVector3(1, 1, 1)));
  btRigidBody b(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, &shape, btVector3(1, 1, 1)));
  btHingeConstraint hinge(a, b, btTransform::getIdentity(), btTransform::getIdentity());
  b.setCenterOfMassTransform(btTransform(btQuaternion(btVector3(0, 0, 1), 0.7)));
  EXPECT_NEAR(hinge.getHingeAngle(), -0.7, 1e-15);  // B rotated +0.7 relative to A
  a.setCenterOfMassTransform(btTransform(btQuaternion(btVector3(0, 0, 1), 1.0)));
  EXPECT_NEAR(hinge.getHingeAngle(), 0.3, 1e-15);
}

// What bullet-rigid relies on for spatial arms: with the same rotation H in
// both hinge frames (z column along the joint axis k), the hinge angle is
// zero where the frames coincide and +theta when body A is turned by +theta
// about k relative to body B, for an oblique k too; and it stays a
// projection about k when B is also turned about another axis.
TEST(BulletQuirks, HingeAngleAboutAnObliqueAxisIsAsTurnRelativeToB) {
  btEmptyShape shape;
  btRigidBody a(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, &shape, btVector3(1, 1, 1)));
  btRigidBody b(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, &shape, btVector3(1, 1, 1)));
  const btVector3 k = btVector3(0.48, 0.6, 0.64);                      // unit (arm4_oblique's joint 2)
  const btVector3 xo = (btVector3(1, 0, 0) - k * k.x()).normalized();  // any x orthogonal to k
  const btVector3 y = k.cross(xo);
  const btMatrix3x3 h(xo.x(), y.x(), k.x(), xo.y(), y.y(), k.y(), xo.z(), y.z(), k.z());
  btHingeConstraint hinge(a, b, btTransform(h), btTransform(h));
  EXPECT_NEAR(hinge.getHingeAngle(), 0.0, 1e-15);
  const btQuaternion parent(btVector3(1, 0, 0), 0.4);  // B turned about another axis
  b.setCenterOfMassTransform(btTransform(parent));
  a.setCenterOfMassTransform(btTransform(parent * btQuaternion(k, 0.7)));
  EXPECT_NEAR(hinge.getHingeAngle(), 0.7, 1e-15);
  a.setCenterOfMassTransform(btTransform(parent * btQuaternion(k, -2.5)));
  EXPECT_NEAR(hinge.getHingeAngle(), -2.5, 1e-15);
}

TEST(BulletQuirks, RigidBodyDefaults) {
  btEmptyShape shape;
  btRigidBody::btRigidBodyConstructionInfo ci(1, nullptr, &shape, btVector3(1, 1, 1));
  btRigidBody body(ci);
  EXPECT_EQ(body.getLinearDamping(), 0.0);
  EXPECT_EQ(body.getAngularDamping(), 0.0);
  EXPECT_EQ(body.getFlags(), BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  EXPECT_DOUBLE_EQ(body.getLinearSleepingThreshold(), 0.8);
  EXPECT_DOUBLE_EQ(body.getAngularSleepingThreshold(), 1.0);
  EXPECT_EQ(body.getActivationState(), ACTIVE_TAG);  // may fall asleep
  const btContactSolverInfo info;
  EXPECT_EQ(info.m_numIterations, 10);
  EXPECT_DOUBLE_EQ(info.m_erp, 0.2);
  EXPECT_EQ(info.m_globalCfm, 0.0);
  EXPECT_TRUE(info.m_splitImpulse);
  EXPECT_DOUBLE_EQ(info.m_maxGyroscopicForce, 100.0);  // the explicit flag's clamp [N m]
}

}  // namespace
