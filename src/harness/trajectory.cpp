#include "harness/trajectory.hpp"

#include <chrono>
#include <cmath>

#include "analytic/lagrangian.hpp"
#include "harness/kinematics.hpp"

namespace crossdyn::harness {

Eigen::VectorXd TorqueProfile::at(double t, int n) const {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n && i < static_cast<int>(amplitude.size()); ++i)
    tau[i] = amplitude[i] * std::sin(2.0 * M_PI * frequency[i] * t + phase[i]);
  return tau;
}

long TrajectorySpec::steps() const { return std::lround(duration / dt); }
long TrajectorySpec::stride() const { return std::max(1L, std::lround(sample_interval / dt)); }

Trajectory run_trajectory(Engine& engine, const TrajectorySpec& spec) {
  const int n = spec.arm.dof();
  const analytic::Lagrangian model(spec.arm);
  const bool engine_energy = engine.capabilities().energy.offered();
  const bool separation = engine.capabilities().joint_separation.offered();
  Trajectory out;
  // Maximal-coordinate engines compute energy from their bodies, which can
  // differ from the energy of their joint angles by the anchor gap.
  const bool maximal = engine.info().coordinates == "maximal";
  out.energy_source = !engine_energy ? "analytic energy of the engine's joint state"
                      : maximal      ? "engine, from its bodies' poses and velocities"
                                     : "engine, from its joint state";
  engine.set_state(spec.q0, spec.qd0);
  double work = 0.0;
  auto record = [&](long k) {
    const Eigen::VectorXd q = engine.q(), qd = engine.qd();
    const Energy e = engine_energy ? engine.energy() : model.energy(q, qd);
    out.t.push_back(static_cast<double>(k) * spec.dt);
    out.q.push_back(q);
    out.qd.push_back(qd);
    out.kinetic.push_back(e.kinetic);
    out.potential.push_back(e.potential);
    out.work.push_back(work);
    out.momentum.push_back(angular_momentum(model, q, qd));
    if (separation) out.separation.push_back(engine.joint_separation());
  };
  record(0);
  const long steps = spec.steps(), stride = spec.stride();
  const bool driven = !spec.torque.amplitude.empty();
  Eigen::VectorXd q_before = spec.q0;
  using Clock = std::chrono::steady_clock;
  Clock::duration stepping{0};
  for (long k = 0; k < steps; ++k) {
    const Eigen::VectorXd tau = spec.torque.at(static_cast<double>(k) * spec.dt, n);
    const auto start = Clock::now();
    engine.step(tau);
    stepping += Clock::now() - start;
    if (driven) {
      // Held torque: the work over the step is exactly tauᵀ (q_{k+1} − q_k).
      const Eigen::VectorXd q_after = engine.q();
      // (Differences wrapped: maximal-coordinate engines read angles mod 2π.)
      const Eigen::VectorXd dq =
          (q_after - q_before).unaryExpr([](double x) { return std::remainder(x, 2 * M_PI); });
      work += tau.dot(dq);
      q_before = q_after;
    }
    if ((k + 1) % stride == 0 || k + 1 == steps) record(k + 1);
  }
  out.wall_seconds = std::chrono::duration<double>(stepping).count();
  out.steps = steps;
  return out;
}

}  // namespace crossdyn::harness
