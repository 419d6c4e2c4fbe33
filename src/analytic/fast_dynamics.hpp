// Fast forward and inverse dynamics of the arm, planar or spatial, without
// the Lagrangian's Christoffel machinery (the Lagrangian stays the
// independent check; tests/analytic/test_fast_dynamics.cpp holds the two
// together):
//
//   M(q)            composite-rigid-body algorithm, O(N²);
//   C qd + G + D qd recursive Newton–Euler with q̈ = 0, O(N): the recursion of
//                   newton_euler_impl.hpp (same equations, world frame),
//                   fused with the CRBA's tip-to-base pass;
//   q̈               M q̈ = tau − (C qd + G + D qd) by an in-place Cholesky
//                   factorisation M = L Lᵀ, O(N³) (N³/6 multiply-adds).
//
// An arm whose joints all turn about z (a planar arm) takes the same
// recursions written in the plane: absolute angles φ_i = q_1 + … + q_i as the
// Lagrangian uses them, scalar ω and ω̇, Izz only (the z-torques of a planar
// arm do not see the z component of gravity). About a third of the
// arithmetic of the 3-D passes; the tests hold both paths to the Lagrangian.
//
// Frames follow the contract's "Spatial arms" and kinematics.hpp: R_i built
// with the same axis_rotation and the same summed angle over runs of equal
// axes, so a planar arm's link frames are bit for bit the Lagrangian's.
// Everything is in the world frame; offsets between points are sums of link
// vectors, never differences of positions. Units as in crossdyn/arm.hpp.
//
// No heap allocation per call: the per-link workspace and M are sized once,
// in the constructor, and results go into the caller's vectors (resized only
// when their size is wrong). A FastDynamicsT is therefore not safe to share
// between threads; each engine owns one.
//
// Templated on the scalar type (see scalar_types.hpp); one source,
// fast_dynamics.cpp, instantiates double.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "analytic/kinematics.hpp"
#include "analytic/scalar_types.hpp"
#include "crossdyn/arm.hpp"

namespace crossdyn::analytic {

template <class Scalar>
class FastDynamicsT {
 public:
  using Vector = VectorX<Scalar>;
  using Matrix = MatrixX<Scalar>;
  using Vec3 = Vector3<Scalar>;
  using Mat3 = Matrix3<Scalar>;
  using In = Eigen::Ref<const Vector>;

  explicit FastDynamicsT(const Arm& arm);

  int dof() const { return geometry_.dof(); }

  // q̈ solving M q̈ = tau − C qd − G − D qd [rad/s²].
  void forward(const In& q, const In& qd, const In& tau, Vector& qdd);
  Vector forward(const In& q, const In& qd, const In& tau);
  // tau = M q̈ + C qd + G + D qd [N·m], one Newton–Euler pass.
  void inverse(const In& q, const In& qd, const In& qdd, Vector& tau);
  Vector inverse(const In& q, const In& qd, const In& qdd);
  // M(q) by composite rigid bodies, both triangles filled [kg·m²]. The
  // reference stays valid until the next call on this object.
  const Matrix& mass_matrix(const In& q);
  // C qd + G [N·m], damping excluded (the contract's "bias").
  void bias(const In& q, const In& qd, Vector& out);
  Vector bias(const In& q, const In& qd);

 private:
  // Link i at the current state, world frame.
  struct Frame {
    Vec3 axis;     // z_i = R_i k_i [1]
    Vec3 span;     // p_{i+1} − p_i = R_i (a_i, 0, 0) [m]
    Vec3 half;     // c_i − p_i = R_i (a_i/2, 0, 0) [m]
    Vec3 omega;    // ω_i [rad/s]
    Vec3 alpha;    // ω̇_i [rad/s²]
    Vec3 a_com;    // c̈_i [m/s²]
    Mat3 inertia;  // R_i diag(Ixx, Iyy, Izz) R_iᵀ about c_i [kg·m²]
  };
  // Base to tip: frames_, velocities and accelerations at (q, qd, qdd);
  // qdd == nullptr means q̈ = 0; velocities_too == false skips ω, ω̇, c̈.
  void kinematics(const In& q, const In& qd, const Scalar* qdd, bool velocities_too);
  // Tip to base over frames_: the Newton–Euler joint torques (gravity
  // included, damping when `damping`) into tau when tau != nullptr, and the
  // lower triangle of M into M_ when crba.
  void tip_to_base(const In& qd, Scalar* tau, bool damping, bool crba);
  // The same two passes for an arm whose joints all turn about z: planar
  // vectors, scalar angular velocities, Izz only, absolute angles φ_i.
  void planar_passes(const In& q, const In& qd, const Scalar* qdd, Scalar* tau, bool damping, bool crba);
  // Dispatches to planar_passes or kinematics + tip_to_base.
  void evaluate(const In& q, const In& qd, const Scalar* qdd, Scalar* tau, bool damping, bool crba);
  // M_ = L Lᵀ in place (lower triangle), then rhs ← M⁻¹ rhs.
  void cholesky_solve(Vector& rhs);

  ChainGeometry<Scalar> geometry_;
  bool planar_ = true;           // every joint about z exactly
  std::vector<Scalar> mass_;     // m_i [kg]
  std::vector<Vec3> inertia_;    // (Ixx, Iyy, Izz) about c_i, link frame [kg·m²]
  std::vector<Scalar> damping_;  // d_i [N·m·s/rad]
  Vec3 gravity_;                 // [m/s²], world
  std::vector<Frame> frames_;    // workspace, one per link
  Matrix M_;                     // workspace, N × N
};

extern template class FastDynamicsT<double>;
extern template class FastDynamicsT<long double>;  // and Quad (quad.hpp), instantiated in the .cpp

using FastDynamics = FastDynamicsT<double>;

}  // namespace crossdyn::analytic
