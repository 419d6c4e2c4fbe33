// Recursive Newton–Euler inverse dynamics of the arm, planar or spatial: an
// independent formulation (link velocities, accelerations and forces; no
// mass matrix, no Jacobians) that the Lagrangian model is tested against.
//
// Everything is in the world frame: link orientations are composed from
// Eigen::AngleAxis (not the Lagrangian's own rotation code), angular
// velocities and accelerations are propagated base to tip, forces and
// moments tip to base. Conventions and units as in crossdyn/arm.hpp.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "analytic/scalar_types.hpp"
#include "crossdyn/arm.hpp"
#include "crossdyn/engine.hpp"

namespace crossdyn::analytic {

template <class Scalar>
class NewtonEulerT {
 public:
  using Vector = VectorX<Scalar>;
  using Matrix = MatrixX<Scalar>;
  using Vec3 = Vector3<Scalar>;
  using Mat3 = Matrix3<Scalar>;

  explicit NewtonEulerT(const Arm& arm);

  int dof() const { return static_cast<int>(links_.size()); }

  // tau [N·m] that produces qdd at (q, qd), damping included.
  Vector inverse(const Vector& q, const Vector& qd, const Vector& qdd) const;
  // The mass matrix, column j from qdd = e_j without velocity, gravity or
  // damping (n passes) [kg·m²].
  Matrix mass_matrix(const Vector& q) const;
  // C qd + G + D qd: one pass with qdd = 0 [N·m].
  Vector bias_and_damping(const Vector& q, const Vector& qd) const;
  // Forward dynamics from Newton–Euler alone: M from n passes, bias from one
  // more, then LDLT [rad/s²].
  Vector forward(const Vector& q, const Vector& qd, const Vector& tau) const;

  // From the link velocities, as the contract defines them:
  // T = Σ ½ m_i |v_ci|² + ½ ω_iᵀ I_i ω_i [J], U = −Σ m_i g·c_i [J].
  Scalar kinetic_energy(const Vector& q, const Vector& qd) const;
  Scalar potential_energy(const Vector& q) const;
  // Σ (m_i c_i × v_ci + I_i ω_i), about the world origin (joint 1), world
  // frame [kg·m²/s].
  Vec3 angular_momentum(const Vector& q, const Vector& qd) const;

 private:
  struct Body {  // one link, in the link frame, as Scalar
    Scalar length, mass, damping;
    Vec3 axis;     // k_i, scaled to length 1 in Scalar
    Vec3 inertia;  // (Ixx, Iyy, Izz) about the centre of mass [kg·m²]
  };
  struct Motion;  // one link's pose, velocity and acceleration
  std::vector<Motion> forward_pass(const Vector& q, const Vector& qd, const Vector& qdd) const;
  Vector backward_pass(const std::vector<Motion>& links, const Vector& qd, bool gravity, bool damping) const;

  std::vector<Body> links_;
  Vec3 gravity_;  // [m/s²], world
};

extern template class NewtonEulerT<double>;
extern template class NewtonEulerT<long double>;  // and Quad (quad.hpp), instantiated in the .cpp

// The double API the harness and adapters use.

// tau = joint torques [N·m] that produce qdd at (q, qd), damping included.
Eigen::VectorXd newton_euler_inverse(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd);

// Forward dynamics from Newton–Euler alone: M column by column from unit
// accelerations without velocity or gravity, bias from qdd = 0, then LDLT
// (n + 1 inverse-dynamics calls) [rad/s²].
Eigen::VectorXd newton_euler_forward(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& tau);

// Energy from the link velocities, as the contract defines it:
// T = Σ ½ m_i |v_ci|² + ½ ω_iᵀ I_i ω_i, U = −Σ m_i g·c_i [J]
// (for a planar arm ½ ω_iᵀ I_i ω_i is ½ Izz_i φ̇_i²).
Energy link_energy(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

}  // namespace crossdyn::analytic
