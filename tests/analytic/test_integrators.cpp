// The analytic integrators have the orders they claim (semi-implicit Euler 1,
// RK4 4), and the adaptive reference is far more accurate than either.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic/integrators.hpp"
#include "analytic/lagrangian.hpp"
#include "model/model_file.hpp"

namespace crossdyn::analytic {
namespace {

using Vector = Eigen::VectorXd;

struct Trajectory {
  Vector q, qd;
};

// The default arm released from rest at (0.3, -0.2, 0.1), 0.5 s, no torque.
template <class Step>
Trajectory run(double h, Step step) {
  const Lagrangian model(default_arm());
  const Acceleration f = [&](const Vector& q, const Vector& qd) {
    return model.forward_dynamics(q, qd, Vector::Zero(3));
  };
  Trajectory r{(Vector(3) << 0.3, -0.2, 0.1).finished(), Vector::Zero(3)};
  const long steps = std::lround(0.5 / h);
  for (long k = 0; k < steps; ++k) step(f, r.q, r.qd, h);
  return r;
}

Trajectory reference(double tol) {
  return run(0.5, [tol](const Acceleration& f, Vector& q, Vector& qd, double h) {
    adaptive_rkf78(f, q, qd, h, tol, tol);
  });
}

double order(double e_coarse, double e_fine, double ratio) {
  return std::log(e_coarse / e_fine) / std::log(ratio);
}

TEST(Integrators, ReferenceConvergesAsToleranceTightens) {
  const Trajectory tight = reference(1e-15), loose = reference(1e-13);
  // The default 1e-13 run differs from a 1e-15 run by ~1e-13 rad (measured
  // here); the bound leaves a 100x margin, and this is the figure the
  // harness reports as the reference's own error.
  EXPECT_LT((tight.q - loose.q).cwiseAbs().maxCoeff(), 1e-11);
  std::printf("reference self-difference (1e-13 vs 1e-15): %.3g rad\n",
              (tight.q - loose.q).cwiseAbs().maxCoeff());
}

TEST(Integrators, SemiImplicitEulerIsFirstOrder) {
  const Trajectory ref = reference(1e-15);
  const double e1 = (run(1e-3, semi_implicit_euler_step).q - ref.q).cwiseAbs().maxCoeff();
  const double e2 = (run(2.5e-4, semi_implicit_euler_step).q - ref.q).cwiseAbs().maxCoeff();
  // Global order 1: the measured slope is 1.0 ± 0.1 on this smooth 0.5 s run.
  EXPECT_NEAR(order(e1, e2, 4.0), 1.0, 0.1) << e1 << " " << e2;
}

TEST(Integrators, Rk4IsFourthOrder) {
  const Trajectory ref = reference(1e-15);
  const double e1 = (run(1e-2, rk4_step).q - ref.q).cwiseAbs().maxCoeff();
  const double e2 = (run(5e-3, rk4_step).q - ref.q).cwiseAbs().maxCoeff();
  // Global order 4; at these steps the error (1e-8 .. 1e-9 rad) is far above
  // the reference's 1e-13, so the slope is clean: 4.0 ± 0.2.
  EXPECT_NEAR(order(e1, e2, 2.0), 4.0, 0.2) << e1 << " " << e2;
}

}  // namespace
}  // namespace crossdyn::analytic
