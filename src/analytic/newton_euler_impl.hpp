// Definitions of NewtonEulerT<Scalar> (src/analytic/newton_euler.hpp).
// Included by the one .cpp that instantiates each scalar type; a new
// precision is one more `template class NewtonEulerT<T>;` there and an
// `extern template` line in the header.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "analytic/newton_euler.hpp"

namespace crossdyn::analytic {

template <class Scalar>
struct NewtonEulerT<Scalar>::Motion {
  Mat3 rotation;  // R_i: link frame to world
  Vec3 axis;      // z_i = R_i k_i, world
  Vec3 span;      // p_{i+1} − p_i = R_i (a_i, 0, 0) [m]
  Vec3 half;      // c_i − p_i = R_i (a_i/2, 0, 0) [m]
  Vec3 com;       // c_i [m]
  Vec3 omega;     // ω_i [rad/s]
  Vec3 alpha;     // ω̇_i [rad/s²]
  Vec3 v_com;     // ċ_i [m/s]
  Vec3 a_com;     // c̈_i [m/s²]
  Mat3 inertia;   // I_i = R_i diag(Ixx, Iyy, Izz) R_iᵀ about c_i [kg·m²]
};

template <class Scalar>
NewtonEulerT<Scalar>::NewtonEulerT(const Arm& arm) {
  using std::sqrt;
  for (const Link& l : arm.links) {
    Body b;
    b.length = Scalar(l.length);
    b.mass = Scalar(l.mass);
    b.damping = Scalar(l.damping);
    const Scalar w = Scalar(l.width), h = Scalar(l.height);
    // Solid cuboid about its centre: Ixx = m(w² + h²)/12 (across the length's
    // cross-section), Iyy = m(a² + h²)/12, Izz = m(a² + w²)/12.
    b.inertia = Vec3(b.mass * (w * w + h * h), b.mass * (b.length * b.length + h * h),
                     b.mass * (b.length * b.length + w * w)) /
                Scalar(12);
    b.axis = Vec3(Scalar(l.axis[0]), Scalar(l.axis[1]), Scalar(l.axis[2]));
    b.axis /= sqrt(b.axis.squaredNorm());  // unit in Scalar, whatever the precision
    links_.push_back(b);
  }
  gravity_ = Vec3(Scalar(arm.gravity[0]), Scalar(arm.gravity[1]), Scalar(arm.gravity[2]));
}

// Base to tip. A point at offset r from joint i on link i moves with
// v = v_i + ω × r and a = a_i + ω̇ × r + ω × (ω × r), v_i, a_i those of the
// joint; ω_i = ω_{i−1} + z_i q̇_i and ω̇_i = ω̇_{i−1} + z_i q̈_i + ω_{i−1} × z_i q̇_i.
template <class Scalar>
auto NewtonEulerT<Scalar>::forward_pass(const Vector& q, const Vector& qd, const Vector& qdd) const
    -> std::vector<Motion> {
  std::vector<Motion> out(links_.size());
  Mat3 R = Mat3::Identity();
  Vec3 joint = Vec3::Zero(), v_joint = Vec3::Zero(), a_joint = Vec3::Zero();
  Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Body& b = links_[i];
    R = R * Eigen::AngleAxis<Scalar>(q[i], b.axis).toRotationMatrix();
    Motion& m = out[i];
    m.rotation = R;
    m.axis = R * b.axis;
    const Vec3 spin = m.axis * qd[i];
    alpha = alpha + m.axis * qdd[i] + omega.cross(spin);
    omega = omega + spin;
    m.omega = omega;
    m.alpha = alpha;
    m.span = R.col(0) * b.length;
    m.half = R.col(0) * (b.length / 2);
    m.com = joint + m.half;
    m.v_com = v_joint + omega.cross(m.half);
    m.a_com = a_joint + alpha.cross(m.half) + omega.cross(omega.cross(m.half));
    m.inertia = R * b.inertia.asDiagonal() * R.transpose();
    joint += m.span;
    v_joint += omega.cross(m.span);
    a_joint += alpha.cross(m.span) + omega.cross(omega.cross(m.span));
  }
  return out;
}

// Tip to base. f_i is the force and n_i the moment about joint i that link
// i−1 exerts on link i. Newton: f_i = m_i (c̈_i − g) + f_{i+1}. Euler about
// c_i, moved to joint i: n_i = I_i ω̇_i + ω_i × I_i ω_i + (c_i − p_i) × m_i (c̈_i − g)
// + n_{i+1} + (p_{i+1} − p_i) × f_{i+1}. The joint carries the component
// along its axis: tau_i = z_i · n_i (+ d_i q̇_i).
template <class Scalar>
auto NewtonEulerT<Scalar>::backward_pass(const std::vector<Motion>& links, const Vector& qd, bool gravity,
                                         bool damping) const -> Vector {
  const int n = dof();
  Vector tau(n);
  Vec3 f_child = Vec3::Zero(), n_child = Vec3::Zero();
  const Vec3 g = gravity ? gravity_ : Vec3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Motion& k = links[i];
    const Vec3 inertial = links_[i].mass * (k.a_com - g);
    const Vec3 moment = k.inertia * k.alpha + k.omega.cross(k.inertia * k.omega) + k.half.cross(inertial) +
                        n_child + k.span.cross(f_child);
    tau[i] = k.axis.dot(moment) + (damping ? links_[i].damping * qd[i] : Scalar(0));
    f_child = inertial + f_child;
    n_child = moment;
  }
  return tau;
}

template <class Scalar>
auto NewtonEulerT<Scalar>::inverse(const Vector& q, const Vector& qd, const Vector& qdd) const -> Vector {
  return backward_pass(forward_pass(q, qd, qdd), qd, true, true);
}

template <class Scalar>
auto NewtonEulerT<Scalar>::mass_matrix(const Vector& q) const -> Matrix {
  const int n = dof();
  const Vector zero = Vector::Zero(n);
  Matrix M(n, n);
  for (int j = 0; j < n; ++j)
    M.col(j) = backward_pass(forward_pass(q, zero, Vector::Unit(n, j)), zero, false, false);
  return M;
}

template <class Scalar>
auto NewtonEulerT<Scalar>::bias_and_damping(const Vector& q, const Vector& qd) const -> Vector {
  return backward_pass(forward_pass(q, qd, Vector::Zero(dof())), qd, true, true);
}

template <class Scalar>
auto NewtonEulerT<Scalar>::forward(const Vector& q, const Vector& qd, const Vector& tau) const -> Vector {
  return mass_matrix(q).ldlt().solve(tau - bias_and_damping(q, qd));
}

template <class Scalar>
Scalar NewtonEulerT<Scalar>::kinetic_energy(const Vector& q, const Vector& qd) const {
  const std::vector<Motion> links = forward_pass(q, qd, Vector::Zero(dof()));
  Scalar t(0);
  for (int i = 0; i < dof(); ++i) {
    const Motion& k = links[i];
    t += links_[i].mass * k.v_com.squaredNorm() / 2 + k.omega.dot(k.inertia * k.omega) / 2;
  }
  return t;
}

template <class Scalar>
Scalar NewtonEulerT<Scalar>::potential_energy(const Vector& q) const {
  const Vector zero = Vector::Zero(dof());
  const std::vector<Motion> links = forward_pass(q, zero, zero);
  Scalar u(0);
  for (int i = 0; i < dof(); ++i) u -= links_[i].mass * gravity_.dot(links[i].com);
  return u;
}

template <class Scalar>
auto NewtonEulerT<Scalar>::angular_momentum(const Vector& q, const Vector& qd) const -> Vec3 {
  const std::vector<Motion> links = forward_pass(q, qd, Vector::Zero(dof()));
  Vec3 h = Vec3::Zero();
  for (int i = 0; i < dof(); ++i) {
    const Motion& k = links[i];
    h += links_[i].mass * k.com.cross(k.v_com) + k.inertia * k.omega;
  }
  return h;
}

}  // namespace crossdyn::analytic
