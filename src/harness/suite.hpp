// A validation suite: a model, the engines to run, the scenarios, and the
// thresholds that turn measured metrics into pass/fail checks. Read from
// suites/*.yaml (format: docs/suites.md).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "crossdyn/arm.hpp"

namespace crossdyn::harness {

struct EngineSpec {
  std::string id;                              // canonical NAME:VARIANT
  std::map<std::string, std::string> options;  // engine options
  std::string label;                           // unique display name (id, or id + options)
  // `optional: true`: if this crossdyn lacks the engine, say so without
  // failing the suite. Otherwise a missing engine fails its checks.
  bool optional = false;
};

// metric -> engine key -> bound. Engine keys are tried in the order: label,
// canonical id, engine name, "default". A check passes when measured <= bound.
using Thresholds = std::map<std::string, std::map<std::string, double>>;

enum class ScenarioType {
  inverse_dynamics,    // K random states: tau, M, bias, G against the analytic model
  free_swing,          // release from rest under gravity, zero torque
  driven,              // prescribed sum-of-sines torques
  zero_gravity_spin,   // no gravity, initial rates: energy and momentum conserved
  timestep_sweep,      // a trajectory scenario over several dt: order and speed
  integrator_matched,  // each engine against the analytic model with its own scheme
};
const char* to_string(ScenarioType t);

struct ScenarioSpec {
  std::string name;
  ScenarioType type = ScenarioType::free_swing;
  // Trajectory scenarios (free_swing, driven, zero_gravity_spin, and the
  // base of timestep_sweep / integrator_matched).
  ScenarioType base = ScenarioType::free_swing;  // sweep/matched: which trajectory
  std::vector<double> q0, qd0;                   // [rad], [rad/s]
  double dt = 1e-3;                              // [s]
  std::vector<double> dts;                       // sweep: the steps [s]
  double duration = 1.0;                         // [s]
  double sample_interval = 0.01;                 // [s] between recorded samples
  double divergence_threshold = 1e-3;            // [rad], for time_to_divergence
  std::vector<double> torque_amplitude;          // driven: A_i [N·m]
  std::vector<double> torque_frequency;          // driven: f_i [Hz]
  std::vector<double> torque_phase;              // driven: φ_i [rad]
  // inverse_dynamics
  int states = 50;
  std::uint64_t seed = 1;
  // Engines this scenario runs on (labels); empty: every engine of the suite.
  std::vector<std::string> engines;
  Thresholds thresholds;
};

struct Suite {
  std::string name;
  std::string path;         // the suite file
  std::string fingerprint;  // SHA-1 of the suite file's bytes
  std::string model_path;   // resolved relative to the suite file
  Arm arm;
  std::vector<EngineSpec> engines;
  std::vector<ScenarioSpec> scenarios;
  double timeout = 300.0;  // [s] per engine x scenario job
  int jobs = 0;            // parallel jobs; 0: one per core
};

// Parses and validates a suite file; engine ids are checked against the
// registry (unknown engine or variant is an InputError naming the line).
// Engines of this project (or `optional: true` ones) that this crossdyn does
// not have are kept: the run reports them missing.
Suite load_suite(const std::string& path);

// The threshold for (metric, engine), if the suite sets one.
std::optional<double> threshold_for(const ScenarioSpec& s, const std::string& metric, const EngineSpec& e);

}  // namespace crossdyn::harness
