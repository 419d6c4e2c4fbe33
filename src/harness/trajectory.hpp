// Stepping an engine through a scenario and recording what the metrics
// need. One code path for every engine, the reference included.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "analytic/lagrangian.hpp"
#include "crossdyn/engine.hpp"

namespace crossdyn::harness {

// Joint torques as a function of time, held constant over each step at
// their value at the step's start (zero-order hold, as engines apply them).
struct TorqueProfile {
  std::vector<double> amplitude, frequency, phase;  // [N·m], [Hz], [rad]; empty: zero torque
  Eigen::VectorXd at(double t, int n) const;
};

// What a scenario prescribes for one run.
struct TrajectorySpec {
  Arm arm;  // gravity already set for the scenario (zero for zero_gravity_spin)
  Eigen::VectorXd q0, qd0;
  double dt = 1e-3;
  double duration = 1.0;
  double sample_interval = 0.01;
  TorqueProfile torque;
  long steps() const;
  long stride() const;  // steps between samples (>= 1)
};

struct Trajectory {
  std::vector<double> t;                   // sample times [s], t = k dt exactly
  std::vector<Eigen::VectorXd> q, qd;      // joint state at t
  std::vector<double> kinetic, potential;  // energy at t [J] (see energy_source)
  std::vector<double> work;                // ∫ qdᵀ tau dt from 0 to t [J] (exact for held torques)
  std::vector<double> momentum;            // angular momentum about z_1, from the joint state [kg·m²/s]
  std::vector<double> separation;          // largest joint-anchor gap [m] (empty unless offered)
  std::string energy_source;               // "engine" or "analytic energy of the engine's joint state"
  double wall_seconds = 0.0;               // stepping only, no recording
  long steps = 0;
};

// Runs `engine` (built with spec.dt) from spec.q0, spec.qd0.
Trajectory run_trajectory(Engine& engine, const TrajectorySpec& spec);

}  // namespace crossdyn::harness
