// The arm as an ODE world: one rigid body per link, its origin at the link's
// centre of mass, chained by hinges. What the engine steps, and what its
// queries (tip position, Jacobian) pose on a second copy.
//
// Built at q = 0, where every link frame is the world frame: body i at
// c_i = p_i + (a_i/2, 0, 0), identity rotation, the cuboid's mass
// (dMassSetBoxTotal with the full side lengths a, w, h along the link's x, y,
// z); hinge i anchored at p_i with its axis k_i (the link-frame axis, which
// at q = 0 reads the same in the world). ODE captures each hinge's zero
// angle here, so q = 0 is this pose. Hinge i attaches (link i, link i-1),
// hinge 1 (link 1, the static world): dJointGetHingeAngle is body 1
// relative to body 2 about the axis, dJointAddHingeTorque pushes body 1
// positively, so q_i, qd_i and tau_i read with the contract's signs for
// every axis (tests/engines/ode checks arbitrary and negative components).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "crossdyn/engine.hpp"
#include "frames.hpp"
#include "ode_support.hpp"

namespace crossdyn::ode {

// World settings, as crossdyn chose them (the engine reads them from options).
struct WorldSettings {
  double erp = 0.2;        // error reduction parameter
  double cfm = 1e-10;      // constraint force mixing
  int iterations = 20;     // dWorldQuickStep SOR iterations
  double sor_w = 1.3;      // dWorldQuickStep over-relaxation
  bool gyroscopic = true;  // per-body gyroscopic mode (ODE's default: on)
};

class OdeArm {
 public:
  OdeArm(const Arm& arm, const WorldSettings& settings);
  OdeArm(const OdeArm&) = delete;
  OdeArm& operator=(const OdeArm&) = delete;

  dWorldID world() const { return world_.get(); }
  int dof() const { return static_cast<int>(hinges_.size()); }

  // Every body at its frame's pose and velocity, force and torque
  // accumulators cleared, bodies enabled. Positions are chained through
  // ODE's own hinge anchors (see the definition).
  void pose(const std::vector<LinkFrame>& frames);

  double hinge_angle(int i) const { return dJointGetHingeAngle(hinges_[idx(i)]); }          // (-pi, pi] [rad]
  double hinge_rate(int i) const { return dJointGetHingeAngleRate(hinges_[idx(i)]); }       // [rad/s]
  void add_hinge_torque(int i, double tau) { dJointAddHingeTorque(hinges_[idx(i)], tau); }  // [N·m]

  // From the body states (positions, rotations, velocities), not joint
  // coordinates: T = sum 1/2 m |v|^2 + 1/2 w^T (R I R^T) w with ODE's
  // world-frame angular velocity w and the body-frame inertia I of
  // dBodyGetMass; U = -sum m g.x_com [J].
  Energy energy(const std::array<double, 3>& gravity) const;
  // Largest |dJointGetHingeAnchor - dJointGetHingeAnchor2| over the hinges [m].
  double joint_separation() const;
  // The tip p_{N+1}: dBodyGetRelPointPos of the last body at (a_N/2, 0, 0),
  // its centre of mass plus R_N (a_N/2, 0, 0) [m], world.
  Eigen::Vector3d tip() const;
  // 6 x N, column j = (z_j x (tip - p_j), z_j) with p_j = dJointGetHingeAnchor
  // and z_j = dJointGetHingeAxis (hinge j's anchor and axis as ODE carries
  // them on link j's body), tip as above; linear rows first.
  Eigen::MatrixXd tip_jacobian() const;

 private:
  static std::size_t idx(int i) { return static_cast<std::size_t>(i); }

  double last_half_length_ = 0.0;               // a_N / 2 [m]
  std::vector<Eigen::Vector3d> local_anchors_;  // hinge i's anchor in body i's frame [m]

  // Declaration order is destruction order reversed: the joint group and the
  // bodies go before the world that owns them.
  World world_;
  std::vector<Body> bodies_;
  JointGroup group_;
  std::vector<dJointID> hinges_;  // owned by group_
};

}  // namespace crossdyn::ode
