// The arm's link frames from joint coordinates, as contract.md ("Spatial
// arms") defines them: the poses and velocities the ODE adapter gives its
// bodies. No ODE here: plain Eigen over crossdyn::Arm.
//
//   R_0 = I, R_i = R_{i-1} Rot(k_i, q_i)   (right-handed, k_i in link i's frame)
//   p_1 = 0, p_{i+1} = p_i + R_i (a_i, 0, 0)
//   c_i = p_i + R_i (a_i/2, 0, 0),  z_i = R_i k_i
//   w_i = sum_{j<=i} z_j qd_j,      v_ci = sum_{j<=i} z_j x (c_i - p_j) qd_j
//
// Everything is in the world frame, SI units. Orientations are composed as
// unit quaternions (ODE stores a body's orientation as one) and the rotation
// matrices are taken from them, so a body's quaternion and the positions
// computed with its matrix describe the same pose to round-off.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "crossdyn/arm.hpp"

namespace crossdyn::ode {

struct LinkFrame {
  Eigen::Quaterniond orientation;  // R_i as a unit quaternion
  Eigen::Matrix3d rotation;        // R_i: link i's axes in the world
  Eigen::Vector3d joint;           // p_i, joint i (the link's proximal end) [m]
  Eigen::Vector3d com;             // c_i, centre of mass [m]
  Eigen::Vector3d axis;            // z_i = R_i k_i, joint i's axis (unit)
  Eigen::Vector3d omega;           // w_i, angular velocity [rad/s]
  Eigen::Vector3d com_velocity;    // v_ci [m/s]
};

// One frame per link, base to tip. q and qd have arm.dof() entries [rad],
// [rad/s].
inline std::vector<LinkFrame> link_frames(const Arm& arm, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& qd) {
  std::vector<LinkFrame> frames(arm.links.size());
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d joint = Eigen::Vector3d::Zero(), joint_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < arm.links.size(); ++i) {
    const Link& link = arm.links[i];
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    const Eigen::Vector3d k(link.axis[0], link.axis[1], link.axis[2]);
    orientation = (orientation * Eigen::Quaterniond(Eigen::AngleAxisd(q[j], k))).normalized();
    LinkFrame& f = frames[i];
    f.orientation = orientation;
    f.rotation = orientation.toRotationMatrix();
    f.joint = joint;
    const Eigen::Vector3d along = f.rotation.col(0);  // the link's x axis in the world
    f.com = joint + 0.5 * link.length * along;
    f.axis = f.rotation * k;
    omega += f.axis * qd[j];
    f.omega = omega;
    f.com_velocity = joint_velocity + omega.cross(f.com - joint);
    joint_velocity += omega.cross(link.length * along);
    joint += link.length * along;
  }
  return frames;
}

}  // namespace crossdyn::ode
