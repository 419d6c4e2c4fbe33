// Forward kinematics of the arm for the Lagrangian model, templated on the
// scalar type: link frames, joint positions and axes, the tip and its
// geometric Jacobian (contract, "Spatial arms"; world frame, SI).
//
//   R_0 = I, R_i = R_{i−1} Rot(k_i, q_i);  p_1 = 0, p_{i+1} = p_i + R_i (a_i, 0, 0);
//   c_i = p_i + R_i (a_i/2, 0, 0);  z_i = R_i k_i.
//
// Indices here are 0-based: link i = 0..N−1 has joint i at joint[i]; joint[N]
// is the tip p_{N+1}.
//
// Two choices keep a planar arm exactly what it was before spatial arms:
//  - a run of joints about the same axis k composes into one rotation by
//    the summed angle, R_i = B Rot(k, q_j + … + q_i) (B the frame before the
//    run), so a planar arm's R_i is Rz(φ_i) built from cos φ_i, sin φ_i
//    of the absolute angle φ_i = q_1 + … + q_i, not a product of rotations;
//  - rotations about x, y, z are written out, exact zeros and ones, and
//    offsets between points are sums of link vectors, never differences of
//    positions.
// A planar arm's numbers are therefore bit for bit those of the planar
// model this replaces (checked when it was written), and spatial arms lose
// nothing to cancellation in 1 − cos q (it is 2 sin²(q/2)).
#pragma once

#include <cmath>
#include <vector>

#include "analytic/scalar_types.hpp"
#include "crossdyn/arm.hpp"

namespace crossdyn::analytic {

enum class AxisKind { x, y, z, general };

// The arm's geometry as Scalar: what the kinematics needs and nothing else.
template <class Scalar>
struct ChainGeometry {
  std::vector<Scalar> length;         // a_i [m]
  std::vector<Vector3<Scalar>> axis;  // k_i, link frame, unit in Scalar
  std::vector<AxisKind> kind;         // x, y, z exactly, or general

  explicit ChainGeometry(const Arm& arm) {
    using std::sqrt;
    for (const Link& l : arm.links) {
      length.push_back(Scalar(l.length));
      const auto& k = l.axis;
      AxisKind c = AxisKind::general;
      if (k[1] == 0.0 && k[2] == 0.0 && k[0] == 1.0) c = AxisKind::x;
      if (k[0] == 0.0 && k[2] == 0.0 && k[1] == 1.0) c = AxisKind::y;
      if (k[0] == 0.0 && k[1] == 0.0 && k[2] == 1.0) c = AxisKind::z;
      kind.push_back(c);
      Vector3<Scalar> u = Vector3<Scalar>(Scalar(k[0]), Scalar(k[1]), Scalar(k[2]));
      if (c == AxisKind::general) u /= sqrt(u.squaredNorm());  // unit in Scalar, whatever the precision
      axis.push_back(u);
    }
  }
  int dof() const { return static_cast<int>(length.size()); }
  // Joints i−1 and i turn about the same axis of their own frames, so their
  // rotations compose into one rotation by the summed angle.
  bool same_axis_as_previous(int i) const {
    return i > 0 && kind[i] == kind[i - 1] && axis[i] == axis[i - 1];
  }
};

// Right-handed rotation by `angle` about the unit axis k.
template <class Scalar>
Matrix3<Scalar> axis_rotation(AxisKind kind, const Vector3<Scalar>& k, const Scalar& angle) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle), one(1), zero(0);
  Matrix3<Scalar> R;
  switch (kind) {
    case AxisKind::x: R << one, zero, zero, zero, c, -s, zero, s, c; return R;
    case AxisKind::y: R << c, zero, s, zero, one, zero, -s, zero, c; return R;
    case AxisKind::z: R << c, -s, zero, s, c, zero, zero, zero, one; return R;
    case AxisKind::general: break;
  }
  // Rodrigues: R = c I + s [k]× + (1 − c) k kᵀ, with 1 − c = 2 sin²(angle/2)
  // (no cancellation for small angles).
  const Scalar h = sin(angle / 2), v = 2 * h * h;
  R << c + v * k.x() * k.x(), v * k.x() * k.y() - s * k.z(), v * k.x() * k.z() + s * k.y(),  //
      v * k.y() * k.x() + s * k.z(), c + v * k.y() * k.y(), v * k.y() * k.z() - s * k.x(),   //
      v * k.z() * k.x() - s * k.y(), v * k.z() * k.y() + s * k.x(), c + v * k.z() * k.z();
  return R;
}

// The arm at one set of joint angles, world frame.
template <class Scalar>
struct ChainPose {
  std::vector<Matrix3<Scalar>> rotation;  // R_i, link i's frame to the world
  std::vector<Vector3<Scalar>> along;     // R_i (1, 0, 0): unit vector along link i
  std::vector<Vector3<Scalar>> axis;      // z_i = R_i k_i
  std::vector<Vector3<Scalar>> joint;     // p_i for i = 0..N (joint[N] is the tip) [m]
};

template <class Scalar>
ChainPose<Scalar> chain_pose(const ChainGeometry<Scalar>& g, const VectorX<Scalar>& q) {
  const int n = g.dof();
  ChainPose<Scalar> pose;
  pose.rotation.reserve(n);
  pose.along.reserve(n);
  pose.axis.reserve(n);
  pose.joint.reserve(n + 1);
  pose.joint.push_back(Vector3<Scalar>::Zero());
  Matrix3<Scalar> before = Matrix3<Scalar>::Identity();  // frame before the current run of equal axes
  Scalar angle(0);                                       // summed angle of that run [rad]
  for (int i = 0; i < n; ++i) {
    if (g.same_axis_as_previous(i)) {
      angle += q[i];
    } else {
      if (i > 0) before = pose.rotation.back();
      angle = q[i];
    }
    pose.rotation.push_back(before * axis_rotation(g.kind[i], g.axis[i], angle));
    const Matrix3<Scalar>& R = pose.rotation.back();
    pose.along.push_back(R.col(0));
    pose.axis.push_back(R * g.axis[i]);
    pose.joint.push_back(pose.joint.back() + g.length[i] * pose.along.back());
  }
  return pose;
}

// Σ_{k=from..to} ℓ_k R_k (1, 0, 0), ℓ_k = a_k, except ℓ_to = a_to/2 when
// `half_last`: the vector from joint `from` to link `to`'s centre of mass
// (half_last) or to joint to+1, summed from `from` upward [m].
template <class Scalar>
Vector3<Scalar> link_offset(const ChainGeometry<Scalar>& g, const ChainPose<Scalar>& pose, int from, int to,
                            bool half_last) {
  Vector3<Scalar> d = Vector3<Scalar>::Zero();
  for (int k = from; k <= to; ++k)
    d += (half_last && k == to ? g.length[k] / 2 : g.length[k]) * pose.along[k];
  return d;
}

// Centre of mass of link i, c_i [m].
template <class Scalar>
Vector3<Scalar> com_position(const ChainGeometry<Scalar>& g, const ChainPose<Scalar>& pose, int i) {
  return pose.joint[i] + g.length[i] / 2 * pose.along[i];
}

// ∂c_i/∂q, 3 × N [m/rad]: column j ≤ i is z_j × (c_i − p_j), later columns 0.
template <class Scalar>
MatrixX<Scalar> com_jacobian(const ChainGeometry<Scalar>& g, const ChainPose<Scalar>& pose, int i) {
  MatrixX<Scalar> J = MatrixX<Scalar>::Zero(3, g.dof());
  for (int j = 0; j <= i; ++j) J.col(j) = pose.axis[j].cross(link_offset(g, pose, j, i, true));
  return J;
}

// ω_i = J_ωi q̇, 3 × N [1]: column j ≤ i is z_j, later columns 0.
template <class Scalar>
MatrixX<Scalar> angular_jacobian(const ChainPose<Scalar>& pose, int i) {
  MatrixX<Scalar> J = MatrixX<Scalar>::Zero(3, static_cast<Eigen::Index>(pose.axis.size()));
  for (int j = 0; j <= i; ++j) J.col(j) = pose.axis[j];
  return J;
}

// The tip's geometric Jacobian, 6 × N: column j is (z_j × (p_{N+1} − p_j), z_j),
// linear rows [m/rad] first, then angular rows [1].
template <class Scalar>
MatrixX<Scalar> tip_jacobian(const ChainGeometry<Scalar>& g, const ChainPose<Scalar>& pose) {
  const int n = g.dof();
  MatrixX<Scalar> J(6, n);
  for (int j = 0; j < n; ++j) {
    J.col(j).template head<3>() = pose.axis[j].cross(link_offset(g, pose, j, n - 1, false));
    J.col(j).template tail<3>() = pose.axis[j];
  }
  return J;
}

}  // namespace crossdyn::analytic
