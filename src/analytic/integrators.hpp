// Time integrators for the analytic model. The fixed-step ones reproduce the
// engines' own schemes exactly, so that "same integrator, same dt" separates
// model error from integration error; the adaptive one is the high-accuracy
// reference.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace crossdyn::analytic {

// qdd = f(q, qd) with the torque held fixed over the step [rad/s²].
using Acceleration = std::function<Eigen::VectorXd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd)>;

// Semi-implicit (symplectic) Euler, as MuJoCo's Euler and btMultiBody's
// default: qd ← qd + h f(q, qd), then q ← q + h qd (with the new qd).
// Global order 1.
void semi_implicit_euler_step(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h);

// Classic 4-stage Runge–Kutta on (q, qd), as MuJoCo's RK4 and btMultiBody's
// useRK4Integration. Global order 4.
void rk4_step(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h);

// Adaptive Runge–Kutta–Fehlberg 7(8) (Boost.Odeint) from t to t + h, with
// per-step error control |err_i| ≤ abs_tol + rel_tol |x_i|.
// Steps never exceed max_step (0: no limit). Returns the number of
// right-hand-side evaluations it took.
long adaptive_rkf78(const Acceleration& f, Eigen::VectorXd& q, Eigen::VectorXd& qd, double h, double abs_tol,
                    double rel_tol, double max_step = 0.0);

}  // namespace crossdyn::analytic
