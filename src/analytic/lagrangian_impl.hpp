// Definitions of LagrangianT<Scalar> (src/analytic/lagrangian.hpp).
// Included by the one .cpp that instantiates each scalar type; a new
// precision is one more `template class LagrangianT<T>;` there and an
// `extern template` line in the header.
#pragma once

#include <algorithm>

#include "analytic/lagrangian.hpp"

namespace crossdyn::analytic {

template <class Scalar>
LagrangianT<Scalar>::LagrangianT(Arm arm) : arm_(std::move(arm)), geometry_(arm_) {
  for (const Link& l : arm_.links) {
    const Scalar m(l.mass), a(l.length), w(l.width), h(l.height);
    mass_.push_back(m);
    // Solid cuboid about its centre, link frame (crossdyn/arm.hpp):
    // Ixx = m(w² + h²)/12, Iyy = m(a² + h²)/12, Izz = m(a² + w²)/12.
    inertia_.push_back(Vec3(m * (w * w + h * h) / Scalar(12), m * (a * a + h * h) / Scalar(12),
                            m * (a * a + w * w) / Scalar(12)));
    damping_.push_back(Scalar(l.damping));
  }
  gravity_ = Vec3(Scalar(arm_.gravity[0]), Scalar(arm_.gravity[1]), Scalar(arm_.gravity[2]));
}

// ---- kinematics ------------------------------------------------------------

template <class Scalar>
auto LagrangianT<Scalar>::joint_position(const Vector& q, int i) const -> Vec3 {
  return pose(q).joint.at(i);
}
template <class Scalar>
auto LagrangianT<Scalar>::joint_axis(const Vector& q, int i) const -> Vec3 {
  return pose(q).axis.at(i);
}
template <class Scalar>
auto LagrangianT<Scalar>::link_rotation(const Vector& q, int i) const -> Mat3 {
  return pose(q).rotation.at(i);
}
template <class Scalar>
auto LagrangianT<Scalar>::com_position(const Vector& q, int i) const -> Vec3 {
  return analytic::com_position(geometry_, pose(q), i);
}
template <class Scalar>
auto LagrangianT<Scalar>::com_jacobian(const Vector& q, int i) const -> Matrix {
  return analytic::com_jacobian(geometry_, pose(q), i);
}
template <class Scalar>
auto LagrangianT<Scalar>::angular_jacobian(const Vector& q, int i) const -> Matrix {
  return analytic::angular_jacobian(pose(q), i);
}
template <class Scalar>
auto LagrangianT<Scalar>::tip_position(const Vector& q) const -> Vec3 {
  return pose(q).joint.back();
}
template <class Scalar>
auto LagrangianT<Scalar>::tip_jacobian(const Vector& q) const -> Matrix {
  return analytic::tip_jacobian(geometry_, pose(q));
}

// I_i = R_i diag(Ixx, Iyy, Izz) R_iᵀ: link i's inertia about c_i, world axes.
// For a planar arm R_i = Rz(φ_i) and I_i(2, 2) is Izz exactly.
template <class Scalar>
auto LagrangianT<Scalar>::world_inertia(const Pose& p, int i) const -> Mat3 {
  const Mat3& R = p.rotation[i];
  return R * inertia_[i].asDiagonal() * R.transpose();
}

// ---- mass matrix and its partials --------------------------------------------

template <class Scalar>
auto LagrangianT<Scalar>::mass_matrix(const Pose& p) const -> Matrix {
  const int n = dof();
  Matrix M = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const Matrix Jv = analytic::com_jacobian(geometry_, p, i);
    const Matrix Jw = analytic::angular_jacobian(p, i);
    M += mass_[i] * Jv.transpose() * Jv + Jw.transpose() * world_inertia(p, i) * Jw;
  }
  return M;
}

// ∂M/∂q_l = Σ_{i ≥ l} [m_i (Aᵀ J_vi + J_viᵀ A) + (Wᵀ I_i J_ωi + J_ωiᵀ I_i W)]
// (docs/derivation.md, "Spatial arms"):
//  - A = ∂J_vi/∂q_l has column j = z_min(j,l) × J_vi(:, max(j,l)): turning joint
//    l moves everything beyond it rigidly about z_l;
//  - W has column j = z_j × z_l for j < l and 0 for j ≥ l: the rate of change
//    of z_j seen from link i, which turns with q_l while z_j does not.
// Link i does not move with later joints, so only l ≤ i contributes.
template <class Scalar>
auto LagrangianT<Scalar>::mass_matrix_partials(const Pose& p) const -> std::vector<Matrix> {
  const int n = dof();
  std::vector<Matrix> dM(n, Matrix::Zero(n, n));
  Matrix A(3, n), W(3, n);
  for (int i = 0; i < n; ++i) {
    const Matrix Jv = analytic::com_jacobian(geometry_, p, i);
    const Matrix Jw = analytic::angular_jacobian(p, i);
    const Matrix IJw = world_inertia(p, i) * Jw;  // 3 x N
    for (int l = 0; l <= i; ++l) {
      A.setZero();
      for (int j = 0; j <= i; ++j) A.col(j) = p.axis[std::min(j, l)].cross(Vec3(Jv.col(std::max(j, l))));
      const Matrix term = A.transpose() * Jv;
      dM[l] += mass_[i] * (term + term.transpose());
      W.setZero();
      for (int j = 0; j < l; ++j) W.col(j) = p.axis[j].cross(p.axis[l]);
      const Matrix spin = W.transpose() * IJw;
      dM[l] += spin + spin.transpose();
    }
  }
  return dM;
}

template <class Scalar>
auto LagrangianT<Scalar>::coriolis_matrix(const std::vector<Matrix>& dM, const Vector& qd) const -> Matrix {
  const int n = dof();
  Matrix C = Matrix::Zero(n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) C(k, j) += (dM[i](k, j) + dM[j](k, i) - dM[k](i, j)) / 2 * qd[i];
  return C;
}

// G = ∂U/∂q = −Σ m_i J_viᵀ g.
template <class Scalar>
auto LagrangianT<Scalar>::gravity_torque(const Pose& p) const -> Vector {
  Vector G = Vector::Zero(dof());
  for (int i = 0; i < dof(); ++i)
    G -= mass_[i] * analytic::com_jacobian(geometry_, p, i).transpose() * gravity_;
  return G;
}

// ---- public dynamics ---------------------------------------------------------

template <class Scalar>
auto LagrangianT<Scalar>::mass_matrix(const Vector& q) const -> Matrix {
  return mass_matrix(pose(q));
}
template <class Scalar>
auto LagrangianT<Scalar>::mass_matrix_partials(const Vector& q) const -> std::vector<Matrix> {
  return mass_matrix_partials(pose(q));
}
template <class Scalar>
auto LagrangianT<Scalar>::coriolis_matrix(const Vector& q, const Vector& qd) const -> Matrix {
  return coriolis_matrix(mass_matrix_partials(pose(q)), qd);
}
template <class Scalar>
auto LagrangianT<Scalar>::gravity_torque(const Vector& q) const -> Vector {
  return gravity_torque(pose(q));
}
template <class Scalar>
auto LagrangianT<Scalar>::bias(const Vector& q, const Vector& qd) const -> Vector {
  const Pose p = pose(q);
  return coriolis_matrix(mass_matrix_partials(p), qd) * qd + gravity_torque(p);
}
template <class Scalar>
auto LagrangianT<Scalar>::damping_torque(const Vector& qd) const -> Vector {
  Vector d(dof());
  for (int i = 0; i < dof(); ++i) d[i] = damping_[i] * qd[i];
  return d;
}

template <class Scalar>
auto LagrangianT<Scalar>::inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) const
    -> Vector {
  const Pose p = pose(q);
  return mass_matrix(p) * qdd + (coriolis_matrix(mass_matrix_partials(p), qd) * qd + gravity_torque(p)) +
         damping_torque(qd);
}

template <class Scalar>
auto LagrangianT<Scalar>::forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const
    -> Vector {
  const Pose p = pose(q);
  const Vector bias = coriolis_matrix(mass_matrix_partials(p), qd) * qd + gravity_torque(p);
  return mass_matrix(p).ldlt().solve(tau - bias - damping_torque(qd));
}

// ---- energy and momentum -------------------------------------------------------

template <class Scalar>
Scalar LagrangianT<Scalar>::kinetic_energy(const Vector& q, const Vector& qd) const {
  return qd.dot(mass_matrix(pose(q)) * qd) / 2;
}

template <class Scalar>
Scalar LagrangianT<Scalar>::potential_energy(const Vector& q) const {
  const Pose p = pose(q);
  Scalar u(0);
  for (int i = 0; i < dof(); ++i) u -= mass_[i] * gravity_.dot(analytic::com_position(geometry_, p, i));
  return u;
}

template <class Scalar>
Energy LagrangianT<Scalar>::energy(const Vector& q, const Vector& qd) const {
  return {static_cast<double>(kinetic_energy(q, qd)), static_cast<double>(potential_energy(q))};
}

template <class Scalar>
auto LagrangianT<Scalar>::angular_momentum(const Vector& q, const Vector& qd) const -> Vec3 {
  const Pose p = pose(q);
  Vec3 h = Vec3::Zero();
  for (int i = 0; i < dof(); ++i) {
    const Vec3 c = analytic::com_position(geometry_, p, i);
    const Vec3 v = analytic::com_jacobian(geometry_, p, i) * qd;
    const Vec3 w = analytic::angular_jacobian(p, i) * qd;
    h += mass_[i] * c.cross(v) + world_inertia(p, i) * w;
  }
  return h;
}

template <class Scalar>
Scalar LagrangianT<Scalar>::base_angular_momentum(const Vector& q, const Vector& qd) const {
  // z_1 = R_1 k_1 = k_1: a rotation leaves its own axis fixed.
  return geometry_.axis[0].dot(angular_momentum(q, qd));
}

}  // namespace crossdyn::analytic
