// Definitions of the integrators (src/analytic/integrators.hpp) for any
// scalar type. Included by integrators.cpp, which instantiates each type.
// Quad needs quad.hpp included before this header (odeint's value-type
// trait for it).
#pragma once

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <stdexcept>
#include <vector>

#include "analytic/integrators.hpp"

namespace crossdyn::analytic {

template <class Scalar>
void semi_implicit_euler(const AccelerationT<Scalar>& f, VectorX<Scalar>& q, VectorX<Scalar>& qd,
                         const Scalar& h) {
  qd += h * f(q, qd);
  q += h * qd;
}

template <class Scalar>
void rk4(const AccelerationT<Scalar>& f, VectorX<Scalar>& q, VectorX<Scalar>& qd, const Scalar& h) {
  using Vector = VectorX<Scalar>;
  const Scalar half = h / 2, sixth = h / 6;
  // Stages on x = (q, qd), x' = (qd, f(q, qd)).
  const Vector k1q = qd, k1v = f(q, qd);
  const Vector q2 = q + half * k1q, v2 = qd + half * k1v;
  const Vector k2q = v2, k2v = f(q2, v2);
  const Vector q3 = q + half * k2q, v3 = qd + half * k2v;
  const Vector k3q = v3, k3v = f(q3, v3);
  const Vector q4 = q + h * k3q, v4 = qd + h * k3v;
  const Vector k4q = v4, k4v = f(q4, v4);
  q += sixth * (k1q + Scalar(2) * k2q + Scalar(2) * k3q + k4q);
  qd += sixth * (k1v + Scalar(2) * k2v + Scalar(2) * k3v + k4v);
}

namespace integrators_detail {

template <class Scalar>
using State = std::vector<Scalar>;  // x = (q, qd), odeint's range_algebra

template <class Scalar>
State<Scalar> pack(const VectorX<Scalar>& q, const VectorX<Scalar>& qd) {
  const Eigen::Index n = q.size();
  State<Scalar> x(static_cast<std::size_t>(2 * n));
  for (Eigen::Index i = 0; i < n; ++i) x[i] = q[i], x[n + i] = qd[i];
  return x;
}

template <class Scalar>
void unpack(const State<Scalar>& x, VectorX<Scalar>& q, VectorX<Scalar>& qd) {
  const Eigen::Index n = q.size();
  for (Eigen::Index i = 0; i < n; ++i) q[i] = x[i], qd[i] = x[n + i];
}

// x' = (qd, f(q, qd)), counting evaluations.
template <class Scalar>
auto system(const AccelerationT<Scalar>& f, Eigen::Index n, long& evaluations) {
  return [&f, n, &evaluations](const State<Scalar>& s, State<Scalar>& ds, const Scalar& /*t*/) {
    ++evaluations;
    VectorX<Scalar> q(n), qd(n);
    for (Eigen::Index i = 0; i < n; ++i) q[i] = s[i], qd[i] = s[n + i];
    const VectorX<Scalar> qdd = f(q, qd);
    for (Eigen::Index i = 0; i < n; ++i) ds[i] = qd[i], ds[n + i] = qdd[i];
  };
}

template <class Scalar>
using Fehlberg78 =
    boost::numeric::odeint::runge_kutta_fehlberg78<State<Scalar>, Scalar, State<Scalar>, Scalar>;

}  // namespace integrators_detail

template <class Scalar>
long rkf78(const AccelerationT<Scalar>& f, VectorX<Scalar>& q, VectorX<Scalar>& qd, const Scalar& h,
           const Scalar& abs_tol, const Scalar& rel_tol, const Scalar& max_step) {
  namespace odeint = boost::numeric::odeint;
  namespace d = integrators_detail;
  d::State<Scalar> x = d::pack(q, qd);
  long evaluations = 0;
  const bool limited = max_step > 0;
  const Scalar first = limited ? std::min(h, max_step) : h;
  auto stepper = odeint::make_controlled(abs_tol, rel_tol, limited ? max_step : h, d::Fehlberg78<Scalar>());
  odeint::integrate_adaptive(stepper, d::system(f, q.size(), evaluations), x, Scalar(0), h, first);
  d::unpack(x, q, qd);
  return evaluations;
}

template <class Scalar>
Rkf78Sequence<Scalar>::Rkf78Sequence(const Scalar& abs_tol, const Scalar& rel_tol, const Scalar& first_step)
    : abs_tol_(abs_tol), rel_tol_(rel_tol), step_(first_step) {
  if (!(abs_tol > 0) || !(rel_tol > 0) || !(first_step > 0))
    throw std::invalid_argument("Rkf78Sequence: tolerances and first step must be > 0");
}

template <class Scalar>
void Rkf78Sequence<Scalar>::advance(const AccelerationT<Scalar>& f, VectorX<Scalar>& q, VectorX<Scalar>& qd,
                                    const Scalar& h) {
  namespace odeint = boost::numeric::odeint;
  namespace d = integrators_detail;
  d::State<Scalar> x = d::pack(q, qd);
  auto stepper = odeint::make_controlled(abs_tol_, rel_tol_, d::Fehlberg78<Scalar>());
  const auto rhs = d::system(f, q.size(), evaluations_);
  Scalar t = 0;
  while (t < h) {
    const Scalar remaining = h - t;
    const bool last = step_ >= remaining;
    Scalar dt = last ? remaining : step_, t_try = t;
    if (stepper.try_step(rhs, x, t_try, dt) == odeint::success) {
      ++accepted_;
      // The shortened last step lands on h exactly; it says nothing about
      // a full step, so it only ever lets the carried size grow.
      t = last ? h : t_try;
      step_ = last ? std::max(step_, dt) : dt;
    } else {
      ++rejected_;
      step_ = dt;  // odeint shrank it
    }
    using std::isfinite;
    if (!(step_ > 0) || !isfinite(step_))
      throw std::runtime_error("Rkf78Sequence: the step size collapsed (non-finite state?)");
  }
  d::unpack(x, q, qd);
}

}  // namespace crossdyn::analytic
