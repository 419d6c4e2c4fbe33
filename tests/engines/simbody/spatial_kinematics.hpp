// The tip and its Jacobian from contract.md's "Spatial arms" alone, for
// checking Simbody's station and frame Jacobians (crossdyn's analytic model
// offers no tip on this branch yet). Frames: R_0 = I, R_i = R_{i-1}
// Rot(k_i, q_i); p_1 = 0, p_{i+1} = p_i + R_i (a_i, 0, 0); z_i = R_i k_i;
// the tip is p_{N+1}. World frame, SI units.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <vector>

#include "crossdyn/arm.hpp"

namespace crossdyn::test {

struct SpatialKinematics {
  std::vector<Eigen::Vector3d> p;  // joint positions p_1 .. p_{N+1} [m]
  std::vector<Eigen::Vector3d> z;  // joint axes in the world

  SpatialKinematics(const Arm& arm, const Eigen::VectorXd& q) {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    p.push_back(Eigen::Vector3d::Zero());
    for (int i = 0; i < arm.dof(); ++i) {
      const Link& l = arm.links[i];
      const Eigen::Vector3d k(l.axis[0], l.axis[1], l.axis[2]);
      R = R * Eigen::AngleAxisd(q[i], k).toRotationMatrix();
      z.push_back(R * k);
      p.push_back(p.back() + R * Eigen::Vector3d(l.length, 0, 0));
    }
  }

  Eigen::Vector3d tip() const { return p.back(); }

  // 6 x N; column j is (z_j × (p_{N+1} − p_j), z_j), linear rows first.
  Eigen::MatrixXd tip_jacobian() const {
    Eigen::MatrixXd J(6, static_cast<Eigen::Index>(z.size()));
    for (std::size_t j = 0; j < z.size(); ++j) {
      const auto c = static_cast<Eigen::Index>(j);
      J.col(c).head<3>() = z[j].cross(p.back() - p[j]);
      J.col(c).tail<3>() = z[j];
    }
    return J;
  }
};

}  // namespace crossdyn::test
