#include "harness/kinematics.hpp"

#include <cmath>
#include <stdexcept>

namespace crossdyn::harness {
namespace {

// Until the analytic model is spatial: planar arms only.
void require_planar_model(const Arm& arm) {
  for (int i = 0; i < arm.dof(); ++i)
    if (!arm.links[i].axis_is_z())
      throw EngineError(
          "crossdyn's analytic reference covers planar arms only in this build (every joint about "
          "+z); joint " +
          std::to_string(i + 1) + " of '" + arm.name +
          "' turns about another axis: no reference, so nothing is checked");
}

}  // namespace

analytic::Lagrangian analytic_model(const Arm& arm) {
  require_planar_model(arm);
  return analytic::Lagrangian(arm);
}

Eigen::Vector3d tip_position(const analytic::Lagrangian& model, const Eigen::VectorXd& q) {
  require_planar_model(model.arm());
  // p_{N+1} = Σ_i a_i (cos φ_i, sin φ_i, 0), φ_i = q_1 + … + q_i.
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double phi = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    phi += q[i];
    p += model.arm().links[i].length * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
  }
  return p;
}

Eigen::MatrixXd tip_jacobian(const analytic::Lagrangian& model, const Eigen::VectorXd& q) {
  require_planar_model(model.arm());
  const int n = model.dof();
  // z_j = +z, so z_j × (p_{N+1} − p_j) = (−d_y, d_x, 0) with
  // d = p_{N+1} − p_j = Σ_{i ≥ j} a_i (cos φ_i, sin φ_i).
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, n);
  double phi = 0.0;
  for (int i = 0; i < n; ++i) {
    phi += q[i];
    const double a = model.arm().links[i].length;
    for (int j = 0; j <= i; ++j) {
      J(0, j) -= a * std::sin(phi);
      J(1, j) += a * std::cos(phi);
    }
  }
  J.row(5).setOnes();
  return J;
}

double angular_momentum(const analytic::Lagrangian& model, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& qd) {
  require_planar_model(model.arm());
  // z_1 = +z: Σ m_i (p_ci × v_ci)_z + Izz_i φ̇_i.
  const Arm& arm = model.arm();
  double h = 0.0, omega = 0.0;
  for (int i = 0; i < arm.dof(); ++i) {
    omega += qd[i];
    const Eigen::Vector2d p = model.com_position(q, i);
    const Eigen::Vector2d v = model.com_jacobian(q, i) * qd;
    h += arm.links[i].mass * (p.x() * v.y() - p.y() * v.x()) + arm.links[i].izz() * omega;
  }
  return h;
}

std::vector<double> tip_distances(const analytic::Lagrangian& model, const Trajectory& run,
                                  const Trajectory& ref) {
  if (run.q.size() != ref.q.size()) throw std::logic_error("trajectories sampled differently");
  std::vector<double> d(run.q.size());
  for (std::size_t k = 0; k < d.size(); ++k)
    d[k] = (tip_position(model, run.q[k]) - tip_position(model, ref.q[k])).norm();
  return d;
}

}  // namespace crossdyn::harness
