// The scalar types the integrators are built for, and the double functions
// the engines and tests call.
#include "analytic/integrators.hpp"

#include "analytic/quad.hpp"
// quad.hpp first: odeint's value-type trait for Quad.
#include "analytic/integrators_impl.hpp"

namespace crossdyn::analytic {

#define CROSSDYN_INTEGRATORS(T)                                                                           \
  template void semi_implicit_euler<T>(const AccelerationT<T>&, VectorX<T>&, VectorX<T>&, const T&);      \
  template void rk4<T>(const AccelerationT<T>&, VectorX<T>&, VectorX<T>&, const T&);                      \
  template long rkf78<T>(const AccelerationT<T>&, VectorX<T>&, VectorX<T>&, const T&, const T&, const T&, \
                         const T&);                                                                       \
  template class Rkf78Sequence<T>;

CROSSDYN_INTEGRATORS(double)
CROSSDYN_INTEGRATORS(long double)
CROSSDYN_INTEGRATORS(Quad)
#undef CROSSDYN_INTEGRATORS

void semi_implicit_euler_step(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h) {
  semi_implicit_euler<double>(f, q, qd, h);
}

void rk4_step(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h) {
  rk4<double>(f, q, qd, h);
}

long adaptive_rkf78(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h, double abs_tol,
                    double rel_tol, double max_step) {
  return rkf78<double>(f, q, qd, h, abs_tol, rel_tol, max_step);
}

}  // namespace crossdyn::analytic
