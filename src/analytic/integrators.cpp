#include "analytic/integrators.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <vector>

namespace crossdyn::analytic {

void semi_implicit_euler_step(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h) {
  qd += h * f(q, qd);
  q += h * qd;
}

void rk4_step(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h) {
  // Stages on x = (q, qd), x' = (qd, f(q, qd)).
  const Eigen::VectorXd k1q = qd, k1v = f(q, qd);
  const Eigen::VectorXd q2 = q + 0.5 * h * k1q, v2 = qd + 0.5 * h * k1v;
  const Eigen::VectorXd k2q = v2, k2v = f(q2, v2);
  const Eigen::VectorXd q3 = q + 0.5 * h * k2q, v3 = qd + 0.5 * h * k2v;
  const Eigen::VectorXd k3q = v3, k3v = f(q3, v3);
  const Eigen::VectorXd q4 = q + h * k3q, v4 = qd + h * k3v;
  const Eigen::VectorXd k4q = v4, k4v = f(q4, v4);
  q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  qd += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

long adaptive_rkf78(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h, double abs_tol,
                    double rel_tol, double max_step) {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<double>;
  const Eigen::Index n = q.size();
  State x(2 * n);
  Eigen::Map<Eigen::VectorXd>(x.data(), n) = q;
  Eigen::Map<Eigen::VectorXd>(x.data() + n, n) = qd;
  long evaluations = 0;
  auto rhs = [&](const State& s, State& ds, double /*t*/) {
    ++evaluations;
    const Eigen::Map<const Eigen::VectorXd> sq(s.data(), n), sv(s.data() + n, n);
    Eigen::Map<Eigen::VectorXd>(ds.data(), n) = sv;
    Eigen::Map<Eigen::VectorXd>(ds.data() + n, n) = f(sq, sv);
  };
  const double first = max_step > 0.0 ? std::min(h, max_step) : h;
  auto stepper = odeint::make_controlled(abs_tol, rel_tol, max_step > 0.0 ? max_step : h,
                                         odeint::runge_kutta_fehlberg78<State>());
  odeint::integrate_adaptive(stepper, rhs, x, 0.0, h, first);
  q = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  qd = Eigen::Map<const Eigen::VectorXd>(x.data() + n, n);
  return evaluations;
}

}  // namespace crossdyn::analytic
