#include "ode_arm.hpp"

#include <algorithm>
#include <cmath>

namespace crossdyn::ode {
namespace {

using RowMajor3x4 = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>;  // dMatrix3's layout

Eigen::Matrix3d rotation_of(dBodyID b) {
  return Eigen::Map<const RowMajor3x4>(dBodyGetRotation(b)).leftCols<3>();
}
Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

}  // namespace

OdeArm::OdeArm(const Arm& arm, const WorldSettings& s) : last_half_length_(0.5 * arm.links.back().length) {
  world_.reset(dWorldCreate());
  dWorldID w = world_.get();
  dWorldSetGravity(w, arm.gravity[0], arm.gravity[1], arm.gravity[2]);
  dWorldSetERP(w, s.erp);
  dWorldSetCFM(w, s.cfm);
  dWorldSetDamping(w, 0.0, 0.0);
  dWorldSetAutoDisableFlag(w, 0);
  dWorldSetMaxAngularSpeed(w, dInfinity);
  dWorldSetQuickStepNumIterations(w, s.iterations);
  dWorldSetQuickStepW(w, s.sor_w);

  group_.reset(dJointGroupCreate(0));
  double x = 0.0;  // joint i on the world x axis at q = 0 [m]
  for (const Link& link : arm.links) {
    Body body(dBodyCreate(w));
    dBodyID b = body.get();
    dMass m;
    // Full side lengths along the body's x, y, z: length, width, height.
    dMassSetBoxTotal(&m, link.mass, link.length, link.width, link.height);
    dBodySetMass(b, &m);
    dBodySetPosition(b, x + 0.5 * link.length, 0.0, 0.0);  // c_i at q = 0
    dBodySetAutoDisableFlag(b, 0);
    dBodySetDamping(b, 0.0, 0.0);
    dBodySetMaxAngularSpeed(b, dInfinity);
    dBodySetGyroscopicMode(b, s.gyroscopic ? 1 : 0);
    dBodySetFiniteRotationMode(b, 0);

    dJointID h = dJointCreateHinge(w, group_.get());
    dJointAttach(h, b, bodies_.empty() ? nullptr : bodies_.back().get());  // (child, parent)
    dJointSetHingeAnchor(h, x, 0.0, 0.0);
    dJointSetHingeAxis(h, link.axis[0], link.axis[1], link.axis[2]);
    // The anchor in the body's frame, computed as ODE does (identity
    // rotation: anchor minus body position).
    local_anchors_.emplace_back(x - (x + 0.5 * link.length), 0.0, 0.0);
    hinges_.push_back(h);
    bodies_.push_back(std::move(body));
    x += link.length;
  }
}

void OdeArm::pose(const std::vector<LinkFrame>& frames) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const LinkFrame& f = frames[i];
    dBodyID b = bodies_[i].get();
    const dQuaternion rot{f.orientation.w(), f.orientation.x(), f.orientation.y(), f.orientation.z()};
    dBodySetQuaternion(b, rot);
    // The centre of mass c_i = p_i - R_i l_i, with p_i the hinge's anchor as
    // ODE carries it on the parent already posed (or in the world, for hinge
    // 1), R_i ODE's own matrix of the quaternion just set and l_i the
    // anchor in body i's frame: both copies of every anchor then agree to
    // about 1 ulp. (The same point as the contract's c_i, to round-off;
    // anchors computed independently for each body would leave gaps a few
    // ulp wide, which ERP then "corrects" with velocities of gap/dt.)
    dVector3 anchor;
    dJointGetHingeAnchor2(hinges_[i], anchor);
    const Eigen::Vector3d com = vec(anchor) - rotation_of(b) * local_anchors_[i];
    dBodySetPosition(b, com.x(), com.y(), com.z());
    dBodySetLinearVel(b, f.com_velocity.x(), f.com_velocity.y(), f.com_velocity.z());
    dBodySetAngularVel(b, f.omega.x(), f.omega.y(), f.omega.z());
    dBodySetForce(b, 0.0, 0.0, 0.0);
    dBodySetTorque(b, 0.0, 0.0, 0.0);
    dBodyEnable(b);
  }
}

Energy OdeArm::energy(const std::array<double, 3>& gravity) const {
  const Eigen::Vector3d g(gravity[0], gravity[1], gravity[2]);
  Energy e;
  for (const Body& body : bodies_) {
    dBodyID b = body.get();
    dMass m;
    dBodyGetMass(b, &m);
    const Eigen::Matrix3d inertia_body = Eigen::Map<const RowMajor3x4>(m.I).leftCols<3>();
    const Eigen::Matrix3d R = rotation_of(b);
    const Eigen::Matrix3d inertia_world = R * inertia_body * R.transpose();
    const Eigen::Vector3d v = vec(dBodyGetLinearVel(b)), w = vec(dBodyGetAngularVel(b));
    e.kinetic += 0.5 * m.mass * v.squaredNorm() + 0.5 * w.dot(inertia_world * w);
    e.potential -= m.mass * g.dot(vec(dBodyGetPosition(b)));
  }
  return e;
}

double OdeArm::joint_separation() const {
  double worst = 0.0;
  for (dJointID h : hinges_) {
    dVector3 a1, a2;
    dJointGetHingeAnchor(h, a1);
    dJointGetHingeAnchor2(h, a2);
    worst = std::max(worst, (vec(a1) - vec(a2)).norm());
  }
  return worst;
}

Eigen::Vector3d OdeArm::tip() const {
  dVector3 p;
  dBodyGetRelPointPos(bodies_.back().get(), last_half_length_, 0.0, 0.0, p);
  return vec(p);
}

Eigen::MatrixXd OdeArm::tip_jacobian() const {
  const Eigen::Vector3d tip_point = tip();
  Eigen::MatrixXd J(6, dof());
  for (int j = 0; j < dof(); ++j) {
    dVector3 anchor, axis;
    dJointGetHingeAnchor(hinges_[idx(j)], anchor);
    dJointGetHingeAxis(hinges_[idx(j)], axis);
    const Eigen::Vector3d z = vec(axis);
    J.col(j).head<3>() = z.cross(tip_point - vec(anchor));
    J.col(j).tail<3>() = z;
  }
  return J;
}

}  // namespace crossdyn::ode
