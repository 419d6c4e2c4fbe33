// Definitions of FastDynamicsT<Scalar> (src/analytic/fast_dynamics.hpp).
// Included by the one .cpp that instantiates each scalar type; a new
// precision is one more `template class FastDynamicsT<T>;` there and an
// `extern template` line in the header.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "analytic/fast_dynamics.hpp"

namespace crossdyn::analytic {

template <class Scalar>
FastDynamicsT<Scalar>::FastDynamicsT(const Arm& arm) : geometry_(arm) {
  for (const Link& l : arm.links) {
    const Scalar m(l.mass), a(l.length), w(l.width), h(l.height);
    mass_.push_back(m);
    damping_.push_back(Scalar(l.damping));
    // Solid cuboid about its centre (contract): Ixx = m(w² + h²)/12,
    // Iyy = m(a² + h²)/12, Izz = m(a² + w²)/12.
    inertia_.push_back(Vec3(m * (w * w + h * h), m * (a * a + h * h), m * (a * a + w * w)) / Scalar(12));
  }
  gravity_ = Vec3(Scalar(arm.gravity[0]), Scalar(arm.gravity[1]), Scalar(arm.gravity[2]));
  for (AxisKind k : geometry_.kind) planar_ = planar_ && k == AxisKind::z;
  frames_.resize(arm.links.size());
  M_ = Matrix::Zero(dof(), dof());
}

namespace fast_detail {

// B Rot(k, angle), k the link-frame axis: a rotation about x, y or z mixes
// two columns of B (the third is B's), summed in the order of the Eigen
// product chain_pose computes (kinematics.hpp); a general axis takes the
// full product.
template <class Scalar>
Matrix3<Scalar> rotate(const Matrix3<Scalar>& B, AxisKind kind, const Vector3<Scalar>& k,
                       const Scalar& angle) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle);
  Matrix3<Scalar> R;
  switch (kind) {
    case AxisKind::x:
      R.col(0) = B.col(0);
      R.col(1) = B.col(1) * c + B.col(2) * s;
      R.col(2) = B.col(1) * -s + B.col(2) * c;
      return R;
    case AxisKind::y:
      R.col(0) = B.col(0) * c + B.col(2) * -s;
      R.col(1) = B.col(1);
      R.col(2) = B.col(0) * s + B.col(2) * c;
      return R;
    case AxisKind::z:
      R.col(0) = B.col(0) * c + B.col(1) * s;
      R.col(1) = B.col(0) * -s + B.col(1) * c;
      R.col(2) = B.col(2);
      return R;
    case AxisKind::general: break;
  }
  return B * axis_rotation(kind, k, angle);
}

// R diag(d) Rᵀ, entry (a, b) = Σ_k d_k R_ak R_bk, both triangles.
template <class Scalar>
Matrix3<Scalar> rotate_inertia(const Matrix3<Scalar>& R, const Vector3<Scalar>& d) {
  Matrix3<Scalar> I;
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b)
      I(b, a) = I(a, b) = d[0] * R(a, 0) * R(b, 0) + d[1] * R(a, 1) * R(b, 1) + d[2] * R(a, 2) * R(b, 2);
  return I;
}

}  // namespace fast_detail

// R_i as chain_pose (kinematics.hpp) builds it: a run of joints about
// the same axis turns by the summed angle. ω_i = ω_{i−1} + z_i q̇_i,
// ω̇_i = ω̇_{i−1} + z_i q̈_i + ω_{i−1} × z_i q̇_i; a point at r from joint i has
// a = a_i + ω̇_i × r + ω_i × (ω_i × r), a_i that of the joint.
template <class Scalar>
void FastDynamicsT<Scalar>::kinematics(const In& q, const In& qd, const Scalar* qdd, bool velocities_too) {
  const int n = dof();
  Mat3 before = Mat3::Identity(), R = Mat3::Identity();
  Scalar angle(0);
  Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero(), a_joint = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    if (geometry_.same_axis_as_previous(i)) {
      angle += q[i];
    } else {
      before = R;
      angle = q[i];
    }
    R = fast_detail::rotate(before, geometry_.kind[i], geometry_.axis[i], angle);
    Frame& f = frames_[i];
    switch (geometry_.kind[i]) {  // R k_i without multiplying by exact zeros
      case AxisKind::x: f.axis = R.col(0); break;
      case AxisKind::y: f.axis = R.col(1); break;
      case AxisKind::z: f.axis = R.col(2); break;
      case AxisKind::general: f.axis = R * geometry_.axis[i]; break;
    }
    f.span = geometry_.length[i] * R.col(0);
    f.half = geometry_.length[i] / 2 * R.col(0);
    f.inertia = fast_detail::rotate_inertia(R, inertia_[i]);
    if (!velocities_too) continue;
    const Vec3 spin = f.axis * qd[i];
    alpha += omega.cross(spin);
    if (qdd) alpha += f.axis * qdd[i];
    omega += spin;
    f.omega = omega;
    f.alpha = alpha;
    f.a_com = a_joint + alpha.cross(f.half) + omega.cross(omega.cross(f.half));
    a_joint += alpha.cross(f.span) + omega.cross(omega.cross(f.span));
  }
}

// One loop, tip to base, two jobs.
//
// Newton–Euler (as newton_euler_impl.hpp): f_i, n_i the force and the moment
// about joint i that link i−1 exerts on link i; f_i = m_i (c̈_i − g) + f_{i+1},
// n_i = I_i ω̇_i + ω_i × I_i ω_i + (c_i − p_i) × m_i (c̈_i − g) + n_{i+1}
// + (p_{i+1} − p_i) × f_{i+1}; tau_i = z_i · n_i + d_i q̇_i.
//
// Composite rigid bodies: links i..N−1 as one body, kept about joint i as
// mass m, first moment s = Σ m_k (c_k − p_i) and rotational inertia
// J = Σ I_k + m_k (|r_k|² 1 − r_k r_kᵀ), r_k = c_k − p_i. Moving the child's
// (m, s', J') from p_{i+1} to p_i = p_{i+1} − l (l the span) gives
// s = s' + m l and J = J' + (m |l|² + 2 l·s') 1 − (m l lᵀ + s' lᵀ + l s'ᵀ).
// A unit q̈_i (no velocity, no gravity) turns the composite about z_i: it
// needs the force f = z_i × s and the moment J z_i about p_i; moved to joint
// j < i, the moment gains (p_i − p_j) × f, and M_ji = z_j · moment.
template <class Scalar>
void FastDynamicsT<Scalar>::tip_to_base(const In& qd, Scalar* tau, bool damping, bool crba) {
  const int n = dof();
  const Mat3 one = Mat3::Identity();
  Vec3 f_child = Vec3::Zero(), n_child = Vec3::Zero();  // Newton–Euler
  Scalar m_c(0);                                        // composite mass [kg]
  Vec3 s = Vec3::Zero();                                // its first moment about the current joint [kg·m]
  Mat3 J = Mat3::Zero();                                // its inertia about the current joint [kg·m²]
  for (int i = n - 1; i >= 0; --i) {
    const Frame& k = frames_[i];
    if (tau) {
      const Vec3 inertial = mass_[i] * (k.a_com - gravity_);
      const Vec3 moment = k.inertia * k.alpha + k.omega.cross(k.inertia * k.omega) + k.half.cross(inertial) +
                          n_child + k.span.cross(f_child);
      tau[i] = k.axis.dot(moment) + (damping ? damping_[i] * qd[i] : Scalar(0));
      f_child += inertial;
      n_child = moment;
    }
    if (!crba) continue;
    if (i < n - 1) {  // the child's composite, moved from p_{i+1} to p_i
      const Vec3& l = k.span;
      J += (m_c * l.squaredNorm() + 2 * l.dot(s)) * one -
           (m_c * l * l.transpose() + s * l.transpose() + l * s.transpose());
      s += m_c * l;
    }
    J += k.inertia + mass_[i] * (k.half.squaredNorm() * one - k.half * k.half.transpose());
    s += mass_[i] * k.half;
    m_c += mass_[i];
    const Vec3 force = k.axis.cross(s);
    Vec3 moment = J * k.axis;
    M_(i, i) = k.axis.dot(moment);
    for (int j = i - 1; j >= 0; --j) {
      moment += frames_[j].span.cross(force);
      M_(i, j) = frames_[j].axis.dot(moment);
    }
  }
}

// kinematics and tip_to_base for joints all about z, in the plane: span l_i
// and half h_i are a_i (cos φ_i, sin φ_i) and half that; ẑ × r = (−r_y, r_x);
// ω × I ω = 0 (ω along z, a principal axis); the composite's inertia about
// joint i is its zz entry J, shifted by m |l|² + 2 l·s; (l_j × (ẑ × s))_z = l_j·s.
template <class Scalar>
void FastDynamicsT<Scalar>::planar_passes(const In& q, const In& qd, const Scalar* qdd, Scalar* tau,
                                          bool damping, bool crba) {
  using std::cos;
  using std::sin;
  const int n = dof();
  Scalar phi(0), omega(0), alpha(0), ax(0), ay(0);  // joint acceleration (ax, ay) [m/s²]
  for (int i = 0; i < n; ++i) {
    phi = i == 0 ? q[0] : phi + q[i];
    const Scalar c = cos(phi), s = sin(phi), a = geometry_.length[i], half = a / 2;
    Frame& f = frames_[i];
    f.span = Vec3(a * c, a * s, Scalar(0));
    f.half = Vec3(half * c, half * s, Scalar(0));
    if (!tau) continue;
    omega += qd[i];
    if (qdd) alpha += qdd[i];
    const Scalar w2 = omega * omega;
    f.omega.z() = omega;
    f.alpha.z() = alpha;
    f.a_com.x() = ax - alpha * f.half.y() - w2 * f.half.x();
    f.a_com.y() = ay + alpha * f.half.x() - w2 * f.half.y();
    ax += -alpha * f.span.y() - w2 * f.span.x();
    ay += alpha * f.span.x() - w2 * f.span.y();
  }
  Scalar fx(0), fy(0), nz(0);         // Newton–Euler, from the child
  Scalar m_c(0), sx(0), sy(0), J(0);  // composite about the current joint
  for (int i = n - 1; i >= 0; --i) {
    const Frame& k = frames_[i];
    const Scalar lx = k.span.x(), ly = k.span.y(), hx = k.half.x(), hy = k.half.y(), m = mass_[i];
    if (tau) {
      const Scalar ix = m * (k.a_com.x() - gravity_.x()), iy = m * (k.a_com.y() - gravity_.y());
      const Scalar moment = inertia_[i].z() * k.alpha.z() + (hx * iy - hy * ix) + nz + (lx * fy - ly * fx);
      tau[i] = moment + (damping ? damping_[i] * qd[i] : Scalar(0));
      fx += ix;
      fy += iy;
      nz = moment;
    }
    if (!crba) continue;
    J += m_c * (lx * lx + ly * ly) + 2 * (lx * sx + ly * sy);
    sx += m_c * lx;
    sy += m_c * ly;
    J += inertia_[i].z() + m * (hx * hx + hy * hy);
    sx += m * hx;
    sy += m * hy;
    m_c += m;
    Scalar moment = J;
    M_(i, i) = moment;
    for (int j = i - 1; j >= 0; --j) {
      moment += frames_[j].span.x() * sx + frames_[j].span.y() * sy;
      M_(i, j) = moment;
    }
  }
}

template <class Scalar>
void FastDynamicsT<Scalar>::evaluate(const In& q, const In& qd, const Scalar* qdd, Scalar* tau, bool damping,
                                     bool crba) {
  if (planar_) return planar_passes(q, qd, qdd, tau, damping, crba);
  kinematics(q, qd, qdd, tau != nullptr);
  tip_to_base(qd, tau, damping, crba);
}

// Cholesky–Banachiewicz on the lower triangle of M_, then L y = rhs and
// Lᵀ x = y. M is symmetric positive definite for any real arm; a state that
// is not finite gives NaN here, which the caller's divergence check reports.
template <class Scalar>
void FastDynamicsT<Scalar>::cholesky_solve(Vector& rhs) {
  using std::sqrt;
  const int n = dof();
  for (int j = 0; j < n; ++j) {
    Scalar d = M_(j, j);
    for (int k = 0; k < j; ++k) d -= M_(j, k) * M_(j, k);
    M_(j, j) = sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      Scalar e = M_(i, j);
      for (int k = 0; k < j; ++k) e -= M_(i, k) * M_(j, k);
      M_(i, j) = e / M_(j, j);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < i; ++k) rhs[i] -= M_(i, k) * rhs[k];
    rhs[i] /= M_(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int k = i + 1; k < n; ++k) rhs[i] -= M_(k, i) * rhs[k];
    rhs[i] /= M_(i, i);
  }
}

template <class Scalar>
void FastDynamicsT<Scalar>::forward(const In& q, const In& qd, const In& tau, Vector& qdd) {
  qdd.resize(dof());
  evaluate(q, qd, nullptr, qdd.data(), true, true);  // qdd holds C qd + G + D qd for now
  qdd = tau - qdd;
  cholesky_solve(qdd);
}

template <class Scalar>
auto FastDynamicsT<Scalar>::forward(const In& q, const In& qd, const In& tau) -> Vector {
  Vector qdd(dof());
  forward(q, qd, tau, qdd);
  return qdd;
}

template <class Scalar>
void FastDynamicsT<Scalar>::inverse(const In& q, const In& qd, const In& qdd, Vector& tau) {
  tau.resize(dof());
  evaluate(q, qd, qdd.data(), tau.data(), true, false);
}

template <class Scalar>
auto FastDynamicsT<Scalar>::inverse(const In& q, const In& qd, const In& qdd) -> Vector {
  Vector tau(dof());
  inverse(q, qd, qdd, tau);
  return tau;
}

template <class Scalar>
auto FastDynamicsT<Scalar>::mass_matrix(const In& q) -> const Matrix& {
  evaluate(q, q, nullptr, nullptr, false, true);
  for (int i = 0; i < dof(); ++i)
    for (int j = 0; j < i; ++j) M_(j, i) = M_(i, j);
  return M_;
}

template <class Scalar>
void FastDynamicsT<Scalar>::bias(const In& q, const In& qd, Vector& out) {
  out.resize(dof());
  evaluate(q, qd, nullptr, out.data(), false, false);
}

template <class Scalar>
auto FastDynamicsT<Scalar>::bias(const In& q, const In& qd) -> Vector {
  Vector out(dof());
  bias(q, qd, out);
  return out;
}

}  // namespace crossdyn::analytic
