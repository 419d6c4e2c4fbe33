#include "harness/kinematics.hpp"

#include <stdexcept>

namespace crossdyn::harness {

Eigen::Vector3d tip_position(const analytic::Lagrangian& model, const Eigen::VectorXd& q) {
  return model.tip_position(q);
}

Eigen::MatrixXd tip_jacobian(const analytic::Lagrangian& model, const Eigen::VectorXd& q) {
  return model.tip_jacobian(q);
}

double angular_momentum(const analytic::Lagrangian& model, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& qd) {
  return model.base_angular_momentum(q, qd);
}

std::vector<double> tip_distances(const analytic::Lagrangian& model, const Trajectory& run,
                                  const Trajectory& ref) {
  if (run.q.size() != ref.q.size()) throw std::logic_error("trajectories sampled differently");
  std::vector<double> d(run.q.size());
  for (std::size_t k = 0; k < d.size(); ++k)
    d[k] = (model.tip_position(run.q[k]) - model.tip_position(ref.q[k])).norm();
  return d;
}

}  // namespace crossdyn::harness
