// An independent model of the contract's spatial arm (contract.md, "Spatial
// arms"), for checking DART where crossdyn's analytic model is still planar
// only: frames straight from the contract's formulas, a world-frame
// recursive Newton–Euler for the torques, and M, G, T, U from the
// centre-of-mass Jacobians. No DART and no crossdyn internals inside. It is
// itself checked against the planar Lagrangian (arm3) and the contract's
// arm3d torque in dynamics_test.cpp.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <vector>

#include "crossdyn/arm.hpp"
#include "crossdyn/engine.hpp"

namespace crossdyn::testing {

// World-frame kinematics of one configuration q, per the contract:
// R_0 = I, R_i = R_{i-1} Rot(k_i, q_i), p_1 = 0, p_{i+1} = p_i + R_i (a_i, 0, 0),
// c_i = p_i + R_i (a_i/2, 0, 0), z_i = R_i k_i. Index i is 0-based here.
struct Frames {
  std::vector<Eigen::Matrix3d> R;  // link rotations
  std::vector<Eigen::Vector3d> p;  // joint positions [m], p[N] is the tip
  std::vector<Eigen::Vector3d> c;  // centres of mass [m]
  std::vector<Eigen::Vector3d> z;  // joint axes in the world [1]

  Frames(const Arm& arm, const Eigen::VectorXd& q) {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    for (int i = 0; i < arm.dof(); ++i) {
      const Link& l = arm.links[i];
      const Eigen::Vector3d k(l.axis[0], l.axis[1], l.axis[2]);
      r = r * Eigen::AngleAxisd(q[i], k).toRotationMatrix();
      R.push_back(r);
      p.push_back(at);
      z.push_back(r * k);
      c.push_back(at + r * Eigen::Vector3d(0.5 * l.length, 0, 0));
      at = at + r * Eigen::Vector3d(l.length, 0, 0);
    }
    p.push_back(at);
  }
};

inline Eigen::Matrix3d inertia_world(const Link& l, const Eigen::Matrix3d& R) {
  return R * Eigen::Vector3d(l.ixx(), l.iyy(), l.izz()).asDiagonal() * R.transpose();
}

inline Eigen::Vector3d gravity(const Arm& arm) { return {arm.gravity[0], arm.gravity[1], arm.gravity[2]}; }

// tau = M qdd + C qd + G + D qd by world-frame recursive Newton–Euler [N·m].
inline Eigen::VectorXd newton_euler(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& qdd, bool with_gravity = true) {
  const int n = arm.dof();
  const Frames f(arm, q);
  const Eigen::Vector3d g = with_gravity ? gravity(arm) : Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> w(n), dw(n), ac(n);
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero(), dw_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_joint = Eigen::Vector3d::Zero();  // acceleration of p_i [m/s²]
  for (int i = 0; i < n; ++i) {
    w[i] = w_prev + f.z[i] * qd[i];
    dw[i] = dw_prev + f.z[i] * qdd[i] + w_prev.cross(f.z[i] * qd[i]);
    const Eigen::Vector3d rc = f.c[i] - f.p[i], rn = f.p[i + 1] - f.p[i];
    ac[i] = a_joint + dw[i].cross(rc) + w[i].cross(w[i].cross(rc));
    a_joint = a_joint + dw[i].cross(rn) + w[i].cross(w[i].cross(rn));
    w_prev = w[i];
    dw_prev = dw[i];
  }
  Eigen::VectorXd tau(n);
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();  // from link i+1 on i
  for (int i = n - 1; i >= 0; --i) {
    const Link& l = arm.links[i];
    const Eigen::Matrix3d I = inertia_world(l, f.R[i]);
    const Eigen::Vector3d fi = l.mass * (ac[i] - g);
    // Moments about the joint p_i of everything acting on links i..N.
    moment = I * dw[i] + w[i].cross(I * w[i]) + (f.c[i] - f.p[i]).cross(fi) + moment +
             (f.p[i + 1] - f.p[i]).cross(force);
    force = fi + force;
    tau[i] = f.z[i].dot(moment) + l.damping * qd[i];
  }
  return tau;
}

// Linear and angular Jacobians of link i's centre of mass, 3 x N each.
inline void com_jacobians(const Arm& arm, const Frames& f, int i, Eigen::MatrixXd& Jv, Eigen::MatrixXd& Jw) {
  Jv = Eigen::MatrixXd::Zero(3, arm.dof());
  Jw = Eigen::MatrixXd::Zero(3, arm.dof());
  for (int j = 0; j <= i; ++j) {
    Jv.col(j) = f.z[j].cross(f.c[i] - f.p[j]);
    Jw.col(j) = f.z[j];
  }
}

// M = Σ m Jvᵀ Jv + Jwᵀ I Jw [kg·m²].
inline Eigen::MatrixXd mass_matrix(const Arm& arm, const Eigen::VectorXd& q) {
  const Frames f(arm, q);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(arm.dof(), arm.dof()), Jv, Jw;
  for (int i = 0; i < arm.dof(); ++i) {
    com_jacobians(arm, f, i, Jv, Jw);
    M += arm.links[i].mass * Jv.transpose() * Jv + Jw.transpose() * inertia_world(arm.links[i], f.R[i]) * Jw;
  }
  return M;
}

// qdd from M qdd = tau - (C qd + G + D qd), the bias taken from Newton–Euler at qdd = 0.
inline Eigen::VectorXd forward_dynamics(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& tau) {
  const Eigen::VectorXd b = newton_euler(arm, q, qd, Eigen::VectorXd::Zero(arm.dof()));
  return mass_matrix(arm, q).ldlt().solve(tau - b);
}

// T = Σ ½ m |v_c|² + ½ ωᵀ I ω, U = -Σ m g·c [J].
inline Energy energy(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Frames f(arm, q);
  Energy e;
  Eigen::MatrixXd Jv, Jw;
  for (int i = 0; i < arm.dof(); ++i) {
    com_jacobians(arm, f, i, Jv, Jw);
    const Eigen::Vector3d v = Jv * qd, w = Jw * qd;
    e.kinetic +=
        0.5 * arm.links[i].mass * v.squaredNorm() + 0.5 * w.dot(inertia_world(arm.links[i], f.R[i]) * w);
    e.potential -= arm.links[i].mass * gravity(arm).dot(f.c[i]);
  }
  return e;
}

// The tip's geometric Jacobian, 6 x N, linear rows first: column j is
// (z_j × (p_{N+1} − p_j), z_j).
inline Eigen::MatrixXd tip_jacobian(const Arm& arm, const Eigen::VectorXd& q) {
  const Frames f(arm, q);
  Eigen::MatrixXd J(6, arm.dof());
  for (int j = 0; j < arm.dof(); ++j) {
    J.col(j).head<3>() = f.z[j].cross(f.p[arm.dof()] - f.p[j]);
    J.col(j).tail<3>() = f.z[j];
  }
  return J;
}

// The contract's spatial headline arm (models/arm3d.yaml in contract.md;
// built here until the model loader reads `axis`).
inline Arm arm3d() {
  Arm arm;
  arm.name = "arm3d";
  arm.gravity = {0.0, -9.81, 0.0};
  arm.links = {{1.0, 0.10, 0.05, 2.0, 0.0, {0, 1, 0}},
               {0.8, 0.08, 0.05, 1.5, 0.0, {0, 0, 1}},
               {0.6, 0.06, 0.04, 1.0, 0.0, {1, 0, 0}}};
  return arm;
}

// A spatial arm with an oblique axis and damping, so that every term shows.
inline Arm oblique4_damped() {
  Arm arm;
  arm.name = "oblique4";
  arm.gravity = {0.3, -9.81, 1.2};
  const double s = 1.0 / std::sqrt(3.0);
  arm.links = {{0.9, 0.12, 0.07, 2.5, 0.4, {0, 0, 1}},
               {0.7, 0.05, 0.09, 1.2, 0.1, {0, 1, 0}},
               {0.5, 0.08, 0.04, 0.8, 0.0, {s, s, s}},
               {0.4, 0.03, 0.06, 0.5, 0.7, {1, 0, 0}}};
  return arm;
}

}  // namespace crossdyn::testing
