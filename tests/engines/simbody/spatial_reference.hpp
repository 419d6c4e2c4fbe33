// An independent reference for spatial arms, written from contract.md's
// "Spatial arms" alone: world-frame kinematics and recursive Newton–Euler.
// crossdyn's analytic model covers planar arms only on this branch; this is
// what the Simbody tests hold spatial arms to (it reproduces the contract's
// arm3d torques to 1e-15, tested in dynamics_test.cpp).
//
// Frames: R_0 = I, R_i = R_{i-1} Rot(k_i, q_i); p_1 = 0,
// p_{i+1} = p_i + R_i (a_i, 0, 0); c_i = p_i + R_i (a_i/2, 0, 0);
// z_i = R_i k_i. Units SI; everything in the world frame.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <vector>

#include "crossdyn/arm.hpp"
#include "crossdyn/engine.hpp"

namespace crossdyn::test {

struct SpatialReference {
  explicit SpatialReference(Arm a) : arm(std::move(a)) {}

  using Vector = Eigen::VectorXd;
  using Matrix = Eigen::MatrixXd;
  using V3 = Eigen::Vector3d;
  using M3 = Eigen::Matrix3d;

  struct Pose {
    std::vector<M3> R;  // link frames, 1..N (index 0 = link 1)
    std::vector<V3> p;  // joint positions p_1..p_{N+1}
    std::vector<V3> c;  // centres of mass
    std::vector<V3> z;  // joint axes in the world
  };

  Pose pose(const Vector& q) const {
    Pose s;
    M3 R = M3::Identity();
    V3 p = V3::Zero();
    s.p.push_back(p);
    for (int i = 0; i < arm.dof(); ++i) {
      const Link& l = arm.links[i];
      const V3 k(l.axis[0], l.axis[1], l.axis[2]);
      R = R * Eigen::AngleAxisd(q[i], k).toRotationMatrix();
      s.R.push_back(R);
      s.z.push_back(R * k);
      s.c.push_back(p + R * V3(0.5 * l.length, 0, 0));
      p = p + R * V3(l.length, 0, 0);
      s.p.push_back(p);
    }
    return s;
  }

  M3 world_inertia(const Pose& s, int i) const {
    const Link& l = arm.links[i];
    return s.R[i] * V3(l.ixx(), l.iyy(), l.izz()).asDiagonal() * s.R[i].transpose();
  }

  // tau = M qdd + C qd + G + D qd, by recursive Newton–Euler in the world.
  Vector inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd, bool gravity = true,
                          bool damping = true) const {
    const int n = arm.dof();
    const Pose s = pose(q);
    const V3 g = gravity ? V3(arm.gravity[0], arm.gravity[1], arm.gravity[2]) : V3::Zero();
    std::vector<V3> force(n), moment(n);  // Newton and Euler terms of each link
    V3 w = V3::Zero(), alpha = V3::Zero(), a_joint = V3::Zero();
    for (int i = 0; i < n; ++i) {
      const V3 w_parent = w;
      w = w_parent + s.z[i] * qd[i];
      alpha = alpha + s.z[i] * qdd[i] + w_parent.cross(s.z[i] * qd[i]);
      const V3 rc = s.c[i] - s.p[i];
      const V3 a_com = a_joint + alpha.cross(rc) + w.cross(w.cross(rc));
      const M3 I = world_inertia(s, i);
      force[i] = arm.links[i].mass * (a_com - g);
      moment[i] = I * alpha + w.cross(I * w);
      const V3 r = s.p[i + 1] - s.p[i];
      a_joint = a_joint + alpha.cross(r) + w.cross(w.cross(r));
    }
    Vector tau(n);
    V3 f = V3::Zero(), m = V3::Zero();  // what link i+1 takes from link i, at p_{i+1}
    for (int i = n - 1; i >= 0; --i) {
      const V3 f_next = f, m_next = m;
      f = force[i] + f_next;
      m = moment[i] + (s.c[i] - s.p[i]).cross(force[i]) + m_next + (s.p[i + 1] - s.p[i]).cross(f_next);
      tau[i] = s.z[i].dot(m) + (damping ? arm.links[i].damping * qd[i] : 0.0);
    }
    return tau;
  }

  Matrix mass_matrix(const Vector& q) const {
    const int n = arm.dof();
    Matrix M(n, n);
    for (int j = 0; j < n; ++j)
      M.col(j) = inverse_dynamics(q, Vector::Zero(n), Vector::Unit(n, j), false, false);
    return M;
  }
  Vector bias(const Vector& q, const Vector& qd) const {
    return inverse_dynamics(q, qd, Vector::Zero(arm.dof()), true, false);
  }
  Vector forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const {
    return mass_matrix(q).ldlt().solve(tau - inverse_dynamics(q, qd, Vector::Zero(arm.dof())));
  }

  Energy energy(const Vector& q, const Vector& qd) const {
    const Pose s = pose(q);
    const V3 g(arm.gravity[0], arm.gravity[1], arm.gravity[2]);
    Energy e;
    V3 w = V3::Zero(), v_joint = V3::Zero();
    for (int i = 0; i < arm.dof(); ++i) {
      w = w + s.z[i] * qd[i];
      const V3 v_com = v_joint + w.cross(s.c[i] - s.p[i]);
      const double m = arm.links[i].mass;
      e.kinetic += 0.5 * m * v_com.squaredNorm() + 0.5 * w.dot(world_inertia(s, i) * w);
      e.potential -= m * g.dot(s.c[i]);
      v_joint = v_joint + w.cross(s.p[i + 1] - s.p[i]);
    }
    return e;
  }

  V3 tip(const Vector& q) const { return pose(q).p.back(); }

  // Column j: (z_j × (p_{N+1} − p_j), z_j), linear rows first.
  Matrix tip_jacobian(const Vector& q) const {
    const Pose s = pose(q);
    Matrix J(6, arm.dof());
    for (int j = 0; j < arm.dof(); ++j) {
      J.col(j).head<3>() = s.z[j].cross(s.p.back() - s.p[j]);
      J.col(j).tail<3>() = s.z[j];
    }
    return J;
  }

  Arm arm;
};

}  // namespace crossdyn::test
