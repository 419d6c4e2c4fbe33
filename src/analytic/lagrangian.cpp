#include "analytic/lagrangian.hpp"

#include <cmath>

namespace crossdyn::analytic {

// Sines and cosines of the absolute link angles φ_k = q_1 + ... + q_k,
// computed once per call of a public function.
struct Angles {
  Vector s, c;
  explicit Angles(const Vector& q) : s(q.size()), c(q.size()) {
    double phi = 0.0;
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      phi += q[k];
      s[k] = std::sin(phi);
      c[k] = std::cos(phi);
    }
  }
};

Lagrangian::Lagrangian(Arm arm) : arm_(std::move(arm)) {
  for (const Link& l : arm_.links) izz_.push_back(l.izz());
}

// Lever arm of link k in the position of link i's centre of mass: the whole
// link for k < i, half of it for k = i [m].
static double lever(const Arm& arm, int k, int i) {
  return k < i ? arm.links[k].length : 0.5 * arm.links[k].length;
}

Eigen::Vector2d Lagrangian::com_position(const Vector& q, int i) const {
  const Angles a(q);
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k <= i; ++k) p += lever(arm_, k, i) * Eigen::Vector2d(a.c[k], a.s[k]);
  return p;
}

Matrix Lagrangian::com_jacobian(const Vector& q, int i) const { return jacobian(Angles(q), i); }

Matrix Lagrangian::jacobian(const Angles& a, int i) const {
  Matrix J = Matrix::Zero(2, dof());
  // ∂p_ci/∂q_j = Σ_{k=j..i} r_k (−sin φ_k, cos φ_k), since ∂φ_k/∂q_j = 1 for j ≤ k.
  for (int j = 0; j <= i; ++j)
    for (int k = j; k <= i; ++k) {
      const double r = lever(arm_, k, i);
      J(0, j) -= r * a.s[k];
      J(1, j) += r * a.c[k];
    }
  return J;
}

Matrix Lagrangian::jacobian_partial(const Angles& a, int i, int l) const {
  Matrix dJ = Matrix::Zero(2, dof());
  // ∂/∂q_l of column j: Σ_{k=max(j,l)..i} r_k (−cos φ_k, −sin φ_k).
  for (int j = 0; j <= i; ++j)
    for (int k = std::max(j, l); k <= i; ++k) {
      const double r = lever(arm_, k, i);
      dJ(0, j) -= r * a.c[k];
      dJ(1, j) -= r * a.s[k];
    }
  return dJ;
}

Matrix Lagrangian::mass_matrix(const Vector& q) const {
  const int n = dof();
  const Angles a(q);
  Matrix M = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const Matrix Jv = jacobian(a, i);
    // Jω_i has z-row (1 ... 1 0 ... 0): ones for the joints at or below link i.
    Vector jw = Vector::Zero(n);
    jw.head(i + 1).setOnes();
    M += arm_.links[i].mass * Jv.transpose() * Jv + izz_[i] * jw * jw.transpose();
  }
  return M;
}

std::vector<Matrix> Lagrangian::mass_matrix_partials(const Vector& q) const {
  const int n = dof();
  const Angles a(q);
  std::vector<Matrix> dM(n, Matrix::Zero(n, n));
  for (int i = 0; i < n; ++i) {
    const Matrix Jv = jacobian(a, i);
    // ∂Jv_i/∂q_l vanishes for l > i (link i does not move with later joints).
    for (int l = 0; l <= i; ++l) {
      const Matrix dJ = jacobian_partial(a, i, l);
      const Matrix term = dJ.transpose() * Jv;  // Jω is constant: no rotational term
      dM[l] += arm_.links[i].mass * (term + term.transpose());
    }
  }
  return dM;
}

Matrix Lagrangian::coriolis_matrix(const Vector& q, const Vector& qd) const {
  const int n = dof();
  const std::vector<Matrix> dM = mass_matrix_partials(q);
  Matrix C = Matrix::Zero(n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) C(k, j) += 0.5 * (dM[i](k, j) + dM[j](k, i) - dM[k](i, j)) * qd[i];
  return C;
}

Vector Lagrangian::gravity_torque(const Vector& q) const {
  const Eigen::Vector2d g(arm_.gravity[0], arm_.gravity[1]);  // gz does no work in the plane
  const Angles a(q);
  Vector G = Vector::Zero(dof());
  for (int i = 0; i < dof(); ++i) G -= arm_.links[i].mass * jacobian(a, i).transpose() * g;
  return G;
}

Vector Lagrangian::bias(const Vector& q, const Vector& qd) const {
  return coriolis_matrix(q, qd) * qd + gravity_torque(q);
}

Vector Lagrangian::damping_torque(const Vector& qd) const {
  Vector d(dof());
  for (int i = 0; i < dof(); ++i) d[i] = arm_.links[i].damping * qd[i];
  return d;
}

Vector Lagrangian::inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) const {
  return mass_matrix(q) * qdd + bias(q, qd) + damping_torque(qd);
}

Vector Lagrangian::forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const {
  return mass_matrix(q).ldlt().solve(tau - bias(q, qd) - damping_torque(qd));
}

Energy Lagrangian::energy(const Vector& q, const Vector& qd) const {
  Energy e;
  e.kinetic = 0.5 * qd.dot(mass_matrix(q) * qd);
  const Eigen::Vector2d g(arm_.gravity[0], arm_.gravity[1]);
  for (int i = 0; i < dof(); ++i) e.potential -= arm_.links[i].mass * g.dot(com_position(q, i));
  return e;
}

}  // namespace crossdyn::analytic
