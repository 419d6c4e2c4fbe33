// What the trajectory scenarios share: their parameters (start state,
// duration, sampling, held torques, gravity), the metrics of a run against
// its reference, and the figures every trajectory offers. Each trajectory
// base (free_swing, driven, zero_gravity_spin: src/harness/scenarios/) is a
// TrajectorySetup plus what only it measures; timestep_sweep and
// integrator_matched run any base (their `base:` key).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "harness/scenario.hpp"
#include "harness/trajectory.hpp"

namespace crossdyn::harness {

// What a run measured, for a base's own metrics.
struct TrajectoryRun {
  const Trajectory& run;
  const TrajectorySpec& spec;
  double energy_scale;  // S [J]
};

// A metric (or several) only some bases measure: driven's work–energy
// residual, zero_gravity_spin's momentum drift.
struct TrajectoryExtra {
  std::vector<MetricInfo> metrics;
  // Adds its metrics and series for one run.
  std::function<void(const TrajectoryRun&, Json& metrics, Json& series)> measure;
  // Its figures (curves against "t"), for the model.
  std::function<Json(const SuiteModel&)> figures;
};

struct TrajectorySetup {
  std::string base;                    // the base's type name
  JointValues q0, qd0;                 // [rad], [rad/s], per model
  double duration = 1.0;               // [s]
  double sample_interval = 0.01;       // [s] between recorded samples
  double divergence_threshold = 1e-3;  // [rad], for time_to_divergence
  // Joint torques A_i sin(2π f_i t + φ_i) held over each step [N·m], [Hz],
  // [rad]; empty: zero torque.
  JointValues torque_amplitude, torque_frequency, torque_phase;
  bool zero_gravity = false;
  std::vector<TrajectoryExtra> extras;

  // The run at step `dt` on `m`'s arm (gravity off if zero_gravity).
  TrajectorySpec spec(const SuiteModel& m, double dt) const;
  // S [J]: the arm's energy_scale(); without gravity, the initial kinetic
  // energy; failing both, Arm::energy_scale_or_kinetic().
  double energy_scale(const SuiteModel& m) const;
  // The same for a caption ("51 J").
  std::string energy_scale_text(const SuiteModel& m) const;
  // q0, qd0, `step_key`: step, duration, sample_interval,
  // divergence_threshold, torques (results.json "params").
  Json params(const SuiteModel& m, const std::string& step_key, const Json& step) const;
};

// Reads the keys every base shares: q0 (required), qd0 (default 0),
// duration, sample_interval, divergence_threshold. The step (dt, or a
// sweep's dts) is read by the scenario that runs the base.
TrajectorySetup read_trajectory(ScenarioInput& in, const std::string& base);
// The trajectory setup of the scenario named by key `base` (default
// free_swing), for scenarios that rerun a base (timestep_sweep,
// integrator_matched); a name that is not a trajectory base is an input
// error on that key.
std::shared_ptr<const TrajectorySetup> read_base_trajectory(ScenarioInput& in);
// Reads `dt` (default 1e-3 s) and checks duration / dt <= 1e9.
double read_step(ScenarioInput& in, const TrajectorySetup& setup);
// Checks that `duration / dt` is at most 1e9 steps.
void check_steps(ScenarioInput& in, const TrajectorySetup& setup, double dt);

// Units of TrajectorySetup::params.
Json trajectory_param_units();

// The metrics every trajectory measures, a base's extras in the middle (in
// check order: docs/metrics.md, "Trajectories").
std::vector<MetricInfo> trajectory_metric_info(const std::vector<MetricInfo>& extras);

// Metrics and series of `run` against its reference (same samples).
void trajectory_metrics(const TrajectorySetup& setup, const SuiteModel& m, const TrajectorySpec& spec,
                        const Trajectory& run, const Reference& ref, Json& metrics, Json& series);

// A base run on its own at one dt, against the reference at that dt.
class TrajectoryScenario final : public Scenario {
 public:
  TrajectoryScenario(std::shared_ptr<const TrajectorySetup> setup, double dt)
      : setup_(std::move(setup)), dt_(dt) {}
  Json params(const SuiteModel& m) const override { return setup_->params(m, "dt", dt_); }
  Json param_units() const override { return trajectory_param_units(); }
  std::vector<double> reference_dts() const override { return {dt_}; }
  TrajectorySpec reference_trajectory(const SuiteModel& m, double dt) const override {
    return setup_->spec(m, dt);
  }
  Json run(const RunContext& ctx) const override;
  Json figures(const SuiteModel& m) const override;

 private:
  std::shared_ptr<const TrajectorySetup> setup_;
  double dt_;
};

// A trajectory base as a scenario type: `read` reads the base's own keys
// (and switches gravity off, say) into a setup that read_trajectory filled
// with the shared ones; `extras` are what only this base measures.
ScenarioType trajectory_base_type(std::string name, std::string summary, std::string example,
                                  std::vector<TrajectoryExtra> extras,
                                  std::function<void(ScenarioInput&, TrajectorySetup&)> read);

}  // namespace crossdyn::harness
