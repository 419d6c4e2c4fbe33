// The analytic Lagrangian model of an N-link planar arm, built the
// handout's way: M = sum_i (m_i Jv_iᵀ Jv_i + Jω_iᵀ I_i Jω_i) from the
// centre-of-mass Jacobians, C from the Christoffel symbols of M with ∂M/∂q
// computed analytically, G = ∂U/∂q.
//
// Everything is expressed in the world frame; Jacobians are 2 x N (the x and
// y rows; z rows are zero for a planar arm). Units as in crossdyn/arm.hpp.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "crossdyn/arm.hpp"
#include "crossdyn/engine.hpp"

namespace crossdyn::analytic {

struct Angles;

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

class Lagrangian {
 public:
  explicit Lagrangian(Arm arm);

  const Arm& arm() const { return arm_; }
  int dof() const { return arm_.dof(); }

  // Centre of mass of link i (0-based) in the world frame [m], 2-vector.
  Eigen::Vector2d com_position(const Vector& q, int i) const;
  // ∂p_ci/∂q, 2 x N [m/rad]: column j is zero for j > i.
  Matrix com_jacobian(const Vector& q, int i) const;

  // M(q), N x N [kg·m²], symmetric positive definite.
  Matrix mass_matrix(const Vector& q) const;
  // ∂M/∂q_l for l = 0..N-1, each N x N [kg·m²/rad].
  std::vector<Matrix> mass_matrix_partials(const Vector& q) const;
  // C(q, qd) from the Christoffel symbols of the first kind:
  // C_kj = Σ_i ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k) qd_i  [kg·m²/s].
  // With this choice Ṁ − 2C is skew-symmetric.
  Matrix coriolis_matrix(const Vector& q, const Vector& qd) const;
  // G(q) = ∂U/∂q [N·m].
  Vector gravity_torque(const Vector& q) const;
  // C(q, qd) qd + G(q) [N·m]; damping excluded (the contract's "bias").
  Vector bias(const Vector& q, const Vector& qd) const;
  // D qd [N·m], D the diagonal of joint damping.
  Vector damping_torque(const Vector& qd) const;

  // tau = M qdd + C qd + G + D qd [N·m].
  Vector inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) const;
  // qdd solving M qdd = tau − C qd − G − D qd, by LDLT [rad/s²].
  Vector forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const;

  // T = ½ qdᵀ M qd, U = −Σ m_i g·p_ci [J].
  Energy energy(const Vector& q, const Vector& qd) const;

 private:
  // com_jacobian from precomputed sines and cosines, and its ∂/∂q_l
  // (2 x N [m/rad²]), used for ∂M/∂q.
  Matrix jacobian(const Angles& a, int i) const;
  Matrix jacobian_partial(const Angles& a, int i, int l) const;

  Arm arm_;
  std::vector<double> izz_;  // [kg·m²]
};

}  // namespace crossdyn::analytic
