// Time integrators for the analytic model. The fixed-step ones reproduce the
// engines' own schemes exactly, so that "same integrator, same dt" separates
// model error from integration error; the adaptive ones are the
// high-accuracy reference.
//
// Templated on the scalar type (double, long double, Quad from quad.hpp);
// one source, integrators_impl.hpp, instantiated in integrators.cpp. The
// double functions below are what the engines and tests call.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "analytic/scalar_types.hpp"

namespace crossdyn::analytic {

// qdd = f(q, qd) with the torque held fixed over the step [rad/s²].
template <class Scalar>
using AccelerationT = std::function<VectorX<Scalar>(const VectorX<Scalar>& q, const VectorX<Scalar>& qd)>;
using Acceleration = AccelerationT<double>;

// Semi-implicit (symplectic) Euler, as MuJoCo's Euler and btMultiBody's
// default: qd ← qd + h f(q, qd), then q ← q + h qd (with the new qd).
// Global order 1.
template <class Scalar>
void semi_implicit_euler(const AccelerationT<Scalar>& f, VectorX<Scalar>& q, VectorX<Scalar>& qd,
                         const Scalar& h);

// Classic 4-stage Runge–Kutta on (q, qd), as MuJoCo's RK4 and btMultiBody's
// useRK4Integration. Global order 4.
template <class Scalar>
void rk4(const AccelerationT<Scalar>& f, VectorX<Scalar>& q, VectorX<Scalar>& qd, const Scalar& h);

// Adaptive Runge–Kutta–Fehlberg 7(8) (Boost.Odeint) from t to t + h, with
// per-step error control |err_i| ≤ abs_tol + rel_tol |x_i|, the first step
// min(h, max_step). Steps never exceed max_step (0: no limit). Returns the
// number of right-hand-side evaluations it took.
template <class Scalar>
long rkf78(const AccelerationT<Scalar>& f, VectorX<Scalar>& q, VectorX<Scalar>& qd, const Scalar& h,
           const Scalar& abs_tol, const Scalar& rel_tol, const Scalar& max_step);

// The same RKF78 error control over a sequence of intervals, carrying the
// step size from one interval to the next: advance(f, q, qd, h) integrates
// over [0, h] with error-controlled steps, the last one shortened to end
// exactly at h (a shortened step that succeeds does not shrink the carried
// size). No step limit: the tolerance alone sets the accuracy. For the
// reference, which changes f (the held torque) only at interval ends.
template <class Scalar>
class Rkf78Sequence {
 public:
  Rkf78Sequence(const Scalar& abs_tol, const Scalar& rel_tol, const Scalar& first_step);
  void advance(const AccelerationT<Scalar>& f, VectorX<Scalar>& q, VectorX<Scalar>& qd, const Scalar& h);
  long evaluations() const { return evaluations_; }  // right-hand sides so far
  long accepted() const { return accepted_; }        // steps taken
  long rejected() const { return rejected_; }        // steps retried smaller
  const Scalar& step() const { return step_; }       // size the next step tries [s]

 private:
  Scalar abs_tol_, rel_tol_, step_;
  long evaluations_ = 0, accepted_ = 0, rejected_ = 0;
};

// ---- double, as the engines and tests call them ----
void semi_implicit_euler_step(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h);
void rk4_step(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h);
long adaptive_rkf78(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h, double abs_tol,
                    double rel_tol, double max_step = 0.0);

}  // namespace crossdyn::analytic
