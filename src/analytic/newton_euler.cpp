// The scalar types NewtonEulerT is built for, and its double API.
#include "analytic/newton_euler.hpp"

#include "analytic/newton_euler_impl.hpp"
#include "analytic/quad.hpp"

namespace crossdyn::analytic {

template class NewtonEulerT<double>;
template class NewtonEulerT<long double>;
template class NewtonEulerT<Quad>;  // the reference and the precision ladder

Eigen::VectorXd newton_euler_inverse(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd) {
  return NewtonEulerT<double>(arm).inverse(q, qd, qdd);
}

Eigen::VectorXd newton_euler_forward(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& tau) {
  return NewtonEulerT<double>(arm).forward(q, qd, tau);
}

Energy link_energy(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const NewtonEulerT<double> model(arm);
  return {model.kinetic_energy(q, qd), model.potential_energy(q)};
}

}  // namespace crossdyn::analytic
