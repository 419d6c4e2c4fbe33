// The analytic Lagrangian model of an N-link arm, planar or spatial, built
// the handout's way and generalised to joint axes other than +z:
//
//   M = Σ_i (m_i J_viᵀ J_vi + J_ωiᵀ I_i J_ωi),
//
// J_vi = ∂c_i/∂q and J_ωi the centre-of-mass and angular-velocity Jacobians
// of link i, I_i = R_i diag(Ixx, Iyy, Izz) R_iᵀ its full inertia about the
// centre of mass in the world; C from the Christoffel symbols of M with ∂M/∂q
// computed analytically; G = ∂U/∂q. Derivation: docs/derivation.md.
//
// Everything is expressed in the world frame; positions are 3-vectors and
// Jacobians 3 x N (a planar arm's z rows are zero). Units as in
// crossdyn/arm.hpp. Templated on the scalar type (see scalar_types.hpp);
// `Lagrangian` is the double model the harness and adapters use.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "analytic/kinematics.hpp"
#include "analytic/scalar_types.hpp"
#include "crossdyn/arm.hpp"
#include "crossdyn/engine.hpp"

namespace crossdyn::analytic {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

template <class Scalar>
class LagrangianT {
 public:
  using Vector = VectorX<Scalar>;
  using Matrix = MatrixX<Scalar>;
  using Vec3 = Vector3<Scalar>;
  using Mat3 = Matrix3<Scalar>;

  explicit LagrangianT(Arm arm);

  const Arm& arm() const { return arm_; }
  int dof() const { return arm_.dof(); }

  // ---- kinematics (world frame; links and joints 0-based) ----
  // Joint i's position p_i for i = 0..N: joint 0 is the base at the origin,
  // joint N the tip [m].
  Vec3 joint_position(const Vector& q, int i) const;
  // Joint i's axis in the world, z_i = R_i k_i, i = 0..N−1 [1].
  Vec3 joint_axis(const Vector& q, int i) const;
  // Link i's orientation R_i (link frame to world).
  Mat3 link_rotation(const Vector& q, int i) const;
  // Centre of mass of link i, c_i [m].
  Vec3 com_position(const Vector& q, int i) const;
  // ∂c_i/∂q, 3 x N [m/rad]: column j is z_j × (c_i − p_j), zero for j > i.
  Matrix com_jacobian(const Vector& q, int i) const;
  // ω_i = J_ωi q̇, 3 x N [1]: column j is z_j, zero for j > i.
  Matrix angular_jacobian(const Vector& q, int i) const;
  // The tip p_{N+1}, the far end of the last link's centre line [m].
  Vec3 tip_position(const Vector& q) const;
  // Its geometric Jacobian, 6 x N: column j is (z_j × (p_{N+1} − p_j), z_j),
  // linear rows [m/rad] first, so (v_tip, ω_N) = J q̇.
  Matrix tip_jacobian(const Vector& q) const;

  // ---- dynamics ----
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

  // T = ½ qdᵀ M qd [J].
  Scalar kinetic_energy(const Vector& q, const Vector& qd) const;
  // U = −Σ m_i g·c_i [J], zero at the height of the base.
  Scalar potential_energy(const Vector& q) const;
  // Both, as doubles.
  Energy energy(const Vector& q, const Vector& qd) const;

  // Angular momentum about the base (the world origin, joint 1), world
  // frame: H = Σ_i (m_i c_i × v_ci + I_i ω_i), v_ci = J_vi q̇, ω_i = J_ωi q̇
  // [kg·m²/s].
  Vec3 angular_momentum(const Vector& q, const Vector& qd) const;
  // Its component along the base axis z_1 (fixed in the world), the one
  // that is conserved without gravity, torque and damping. For a planar arm
  // it is Σ m_i (c_i × v_ci)_z + Izz_i φ̇_i [kg·m²/s].
  Scalar base_angular_momentum(const Vector& q, const Vector& qd) const;

 private:
  using Pose = ChainPose<Scalar>;
  Pose pose(const Vector& q) const { return chain_pose(geometry_, q); }
  Mat3 world_inertia(const Pose& p, int i) const;
  Matrix mass_matrix(const Pose& p) const;
  std::vector<Matrix> mass_matrix_partials(const Pose& p) const;
  Matrix coriolis_matrix(const std::vector<Matrix>& dM, const Vector& qd) const;
  Vector gravity_torque(const Pose& p) const;

  Arm arm_;
  ChainGeometry<Scalar> geometry_;
  std::vector<Scalar> mass_;     // m_i [kg]
  std::vector<Vec3> inertia_;    // (Ixx, Iyy, Izz) about c_i, link frame [kg·m²]
  std::vector<Scalar> damping_;  // d_i [N·m·s/rad]
  Vec3 gravity_;                 // [m/s²], world
};

extern template class LagrangianT<double>;
extern template class LagrangianT<long double>;  // and Quad (quad.hpp), instantiated in the .cpp

// The double model the harness, the adapters and the tests use.
using Lagrangian = LagrangianT<double>;

}  // namespace crossdyn::analytic
