// The conformance suite's comparisons, one function each, returning the
// worst residual over the suite's states. test_conformance.cpp holds every
// engine variant to tolerances.hpp with them; test_conformance_catches.cpp
// runs the very same functions on engines given a deliberately wrong arm,
// to show what each bound can and cannot see.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "analytic/integrators.hpp"
#include "analytic/lagrangian.hpp"
#include "conformance/tolerances.hpp"
#include "crossdyn/engine.hpp"

namespace crossdyn::conformance {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

inline double max_abs(const Matrix& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }
// |got - want| / max(1, |want|), entrywise maxima.
inline double relative(const Matrix& got, const Matrix& want) {
  return max_abs(got - want) / std::max(1.0, max_abs(want));
}

// The worst residual of a check and the state it came from.
struct Residual {
  double worst = 0.0;
  int state = -1;
  void add(double r, int k) {
    if (state < 0 || r > worst || std::isnan(r)) worst = r, state = k;
  }
};

// The suite's random states: every check starts from the same seed, so a
// check sees the same states in every engine and in the catches tests.
class States {
 public:
  explicit States(int dof, std::uint64_t seed = 42) : dof_(dof), rng_(seed) {}
  // Angles anywhere, rates up to 3 rad/s; accelerations and torques of the
  // size the default arm sees swinging under gravity.
  Vector angles() { return uniform(3.1); }
  Vector rates() { return uniform(3.0); }
  Vector uniform(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Vector v(dof_);
    for (auto& x : v) x = u(rng_);
    return v;
  }

 private:
  int dof_;
  std::mt19937_64 rng_;
};

inline constexpr int kStates = 20;        // per dynamics, state and energy check
inline constexpr int kOneStepStates = 5;  // per one-step check

inline Residual inverse_dynamics_residual(Engine& e, const analytic::Lagrangian& ref) {
  States s(e.dof());
  Residual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles(), qd = s.rates(), qdd = s.uniform(10.0);
    r.add(relative(e.inverse_dynamics(q, qd, qdd), ref.inverse_dynamics(q, qd, qdd)), k);
  }
  return r;
}

inline Residual forward_dynamics_residual(Engine& e, const analytic::Lagrangian& ref) {
  States s(e.dof());
  Residual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles(), qd = s.rates(), tau = s.uniform(30.0);
    r.add(relative(e.forward_dynamics(q, qd, tau), ref.forward_dynamics(q, qd, tau)), k);
  }
  return r;
}

inline Residual mass_matrix_residual(Engine& e, const analytic::Lagrangian& ref) {
  States s(e.dof());
  Residual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles();
    r.add(relative(e.mass_matrix(q), ref.mass_matrix(q)), k);
  }
  return r;
}

inline Residual bias_residual(Engine& e, const analytic::Lagrangian& ref) {
  States s(e.dof());
  Residual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles(), qd = s.rates();
    r.add(relative(e.bias(q, qd), ref.bias(q, qd)), k);
  }
  return r;
}

// State written and read back: q absolute [rad] modulo 2π (a
// maximal-coordinate engine reads angles back from rotations, in (−π, π]),
// qd relative.
struct StateResidual {
  Residual q, qd;
};
inline StateResidual state_residual(Engine& e) {
  States s(e.dof());
  StateResidual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles(), qd = s.rates();
    e.set_state(q, qd);
    Vector dq = e.q() - q;
    for (auto& x : dq) x = std::remainder(x, 2 * M_PI);
    r.q.add(max_abs(dq), k);
    r.qd.add(relative(e.qd(), qd), k);
  }
  return r;
}

// The engine's T and U against the analytic energy of the state the engine
// holds, each relative to the nominal arm's energy scale; the worse of the two.
inline Residual energy_residual(Engine& e, const analytic::Lagrangian& ref) {
  const double scale = ref.arm().energy_scale_or_kinetic();
  States s(e.dof());
  Residual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles(), qd = s.rates();
    e.set_state(q, qd);
    const Energy got = e.energy(), want = ref.energy(e.q(), e.qd());
    r.add(std::max(std::abs(got.kinetic - want.kinetic), std::abs(got.potential - want.potential)) / scale,
          k);
  }
  return r;
}

// Largest joint-anchor gap right after posing the bodies [m].
inline Residual joint_separation_residual(Engine& e) {
  States s(e.dof());
  Residual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles(), qd = s.rates();
    e.set_state(q, qd);
    r.add(e.joint_separation(), k);
  }
  return r;
}

// The engine's tip p_{N+1}(q) [m] and its 6 x N geometric Jacobian against
// the analytic forward kinematics, relative to max(1, largest entry).
inline Residual tip_position_residual(Engine& e, const analytic::Lagrangian& ref) {
  States s(e.dof(), 5);
  Residual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles();
    r.add(relative(e.tip_position(q), ref.tip_position(q)), k);
  }
  return r;
}
inline Residual tip_jacobian_residual(Engine& e, const analytic::Lagrangian& ref) {
  States s(e.dof(), 6);
  Residual r;
  for (int k = 0; k < kStates; ++k) {
    const Vector q = s.angles();
    r.add(relative(e.tip_jacobian(q), ref.tip_jacobian(q)), k);
  }
  return r;
}

// One step of plan.dt from rest with a random torque: the engine's qd1 / dt
// against the analytic model's, stepped by plan.scheme, or against qdd(q0)
// when the plan names none (tolerances.hpp, one_step_plan). `make` builds
// the engine under test with the given dt [s].
inline Residual one_step_residual(const std::function<std::unique_ptr<Engine>(double dt)>& make,
                                  const analytic::Lagrangian& ref, const OneStepPlan& plan) {
  auto e = make(plan.dt);
  States s(e->dof());
  Residual r;
  for (int k = 0; k < kOneStepStates; ++k) {
    const Vector q0 = s.angles(), zero = Vector::Zero(e->dof()), tau = s.uniform(5.0);
    e->set_state(q0, zero);
    e->step(tau);
    const analytic::Acceleration f = [&](const Vector& q, const Vector& qd) {
      return ref.forward_dynamics(q, qd, tau);
    };
    Vector want = f(q0, zero);  // [rad/s²]
    if (!plan.scheme.empty()) {
      Vector q = q0, qd = zero;
      if (plan.scheme == "euler")
        analytic::semi_implicit_euler_step(f, q, qd, plan.dt);
      else if (plan.scheme == "rk4")
        analytic::rk4_step(f, q, qd, plan.dt);
      else
        throw std::invalid_argument("one_step_residual: unknown scheme '" + plan.scheme + "'");
      want = qd / plan.dt;
    }
    r.add(relative(e->qd() / plan.dt, want), k);
  }
  return r;
}

}  // namespace crossdyn::conformance
