// timestep_sweep: a trajectory base run at every step of `dts`, each against
// a reference at that step: error and speed per dt (the speed–accuracy
// data) and the fitted convergence order against the engine's declared one
// (docs/metrics.md, "Convergence"). Speed is the real-time factor
// (simulated seconds per wall-clock second, which a smaller dt lowers) and
// steps per second, both from the fastest of `timing_repetitions` runs of
// the stepping loop (each on a fresh engine), so that a point does not move
// with one run's scheduling noise.
#include <algorithm>
#include <cmath>

#include "harness/figure_spec.hpp"
#include "harness/metrics.hpp"
#include "harness/trajectory_scenario.hpp"

namespace crossdyn::harness {
namespace {

class TimestepSweep final : public Scenario {
 public:
  TimestepSweep(std::shared_ptr<const TrajectorySetup> setup, std::vector<double> dts, int repetitions)
      : setup_(std::move(setup)), dts_(std::move(dts)), repetitions_(repetitions) {}

  Json params(const SuiteModel& m) const override {
    Json p{{"base", setup_->base}, {"timing_repetitions", repetitions_}};
    p.update(setup_->params(m, "dts", dts_));
    return p;
  }
  Json param_units() const override {
    Json u = trajectory_param_units();
    u["timing_repetitions"] = "count";
    return u;
  }
  std::vector<double> reference_dts() const override { return dts_; }
  TrajectorySpec reference_trajectory(const SuiteModel& m, double dt) const override {
    return setup_->spec(m, dt);
  }

  Json run(const RunContext& ctx) const override {
    std::vector<double> errors, speeds, rtfs, drifts, ref_errors;
    std::vector<bool> resolved;
    int expected = 0;
    bool single_precision = false;
    for (double dt : dts_) {
      const TrajectorySpec spec = setup_->spec(ctx.model, dt);
      auto engine = ctx.make(spec.arm, dt);
      expected = engine->info().integrator_order;
      single_precision = engine->info().precision == "float32";
      const Reference& ref = ctx.references.at(dt);
      Trajectory run = run_trajectory(*engine, spec);
      // The same run again on fresh engines, for the clock only: the fastest
      // stepping loop is the speed (errors are those of the first run; a
      // deterministic engine repeats them).
      for (int r = 1; r < repetitions_; ++r) {
        auto again = ctx.make(spec.arm, dt);
        run.wall_seconds = std::min(run.wall_seconds, run_trajectory(*again, spec).wall_seconds);
      }
      Json m = Json::object(), unused = Json::object();
      trajectory_metrics(*setup_, ctx.model, spec, run, ref, m, unused);
      errors.push_back(m["trajectory_max_error"]);
      speeds.push_back(m["steps_per_second"]);
      rtfs.push_back(m["real_time_factor"]);
      drifts.push_back(m["energy_drift_max"]);
      ref_errors.push_back(ref.self_error);
    }
    // Fit log(error) = p log(dt) + c over the points in the asymptotic range:
    // error well above the reference's own (100x) and the engine's round-off
    // floor (1e-14 rad in float64; 1e-4 rad in float32, ~1000 float eps, as
    // its round-off grows with the number of steps), and below 0.1 rad.
    const double floor = single_precision ? 1e-4 : 1e-14;
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < dts_.size(); ++i) {
      const bool ok = errors[i] > 100.0 * ref_errors[i] && errors[i] < 0.1 && errors[i] > floor;
      resolved.push_back(ok);
      if (ok) lx.push_back(std::log(dts_[i])), ly.push_back(std::log(errors[i]));
    }
    Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}};
    out["metrics"]["expected_order"] = expected;
    if (lx.size() >= 2) {
      const double order = slope(lx, ly);
      out["metrics"]["convergence_order"] = order;
      out["metrics"]["convergence_order_error"] = std::abs(order - expected);
    } else {
      out["metrics"]["convergence_order"] = nullptr;
      out["metrics"]["convergence_order_error"] = nullptr;
      out["notes"] = Json::array(
          {"fewer than 2 steps gave errors in the asymptotic range (above 100x the reference's own error and "
           "the engine's round-off floor, below 0.1 rad): no order fitted"});
    }
    out["metrics"]["points_fitted"] = lx.size();
    out["metrics"]["finest_error"] = errors.back();
    out["metrics"]["finest_reference_error"] = ref_errors.back();
    out["timing"] = {{"statistic", "min"},
                     {"repetitions", repetitions_},
                     {"clock", "std::chrono::steady_clock"},
                     {"timed", "the stepping loop only (no recording), each repetition on a fresh engine"}};
    out["series"] = {{"dt", dts_},
                     {"error", errors},
                     {"real_time_factor", rtfs},
                     {"steps_per_second", speeds},
                     {"energy_drift_max", drifts},
                     {"reference_error", ref_errors},
                     {"fitted", resolved}};
    return out;
  }

  Json figures(const SuiteModel&) const override {
    Json speed = curves_figure(
        "speed_accuracy", "speed against accuracy", "real_time_factor", "error",
        "real-time factor (simulated seconds per wall-clock second)",
        "max joint-angle error over the run (rad)",
        "One point per time step of the sweep (dt = " + caption_numbers(dts_) +
            " s): a smaller step is slower (left) and, in the asymptotic range, more accurate (down). Each "
            "speed is the fastest of " +
            std::to_string(repetitions_) +
            " runs of the stepping loop, a wall-clock figure of this machine (see Reproducibility); steps "
            "per second are in the data.");
    speed["logx"] = true;
    speed["points"] = true;
    Json conv = curves_figure(
        "convergence", "convergence with the time step", "dt", "error", "time step dt (s)",
        "max joint-angle error over the run (rad)",
        "Error against time step, log–log: a slope p means error ∝ dt^p. The fitted order (legend) is the "
        "least-squares slope over the points in the asymptotic range (above 100× the reference's own error, "
        "below 0.1 rad); the dotted guides have the expected order's slope, drawn through twice the coarsest "
        "fitted error.");
    conv["logx"] = true;
    conv["points"] = true;
    conv["legend"] = "{engine}: fitted order {convergence_order} (expected {expected_order})";
    conv["reference_series"] = {{"key", "reference_error"}, {"label", "reference's own error"}};
    conv["slope_guides"] = {{"order_metric", "expected_order"}, {"fitted_series", "fitted"}};
    conv["x_margin"] = 1.3;
    return Json::array({speed, conv});
  }

 private:
  std::shared_ptr<const TrajectorySetup> setup_;
  std::vector<double> dts_;
  int repetitions_;  // runs per dt; the fastest is the speed
};

ScenarioType make_timestep_sweep_type() {
  ScenarioType t;
  t.name = "timestep_sweep";
  t.summary = "a trajectory scenario (base) at every dt of dts: convergence order and speed";
  t.example = "{base: free_swing, q0: [0.3, -0.2, 0.1], dts: [4.0e-3, 2.0e-3], duration: 0.1}";
  t.metrics = {
      {"convergence_order_error", "1", "|fitted order − the engine's declared order|"},
      {"finest_error", "rad", "trajectory_max_error at the finest dt", true, false, "finest_reference_error"},
      {"expected_order", "1", "the order the engine declares for its stepper", false},
      {"convergence_order", "1", "least-squares slope of log error on log dt, asymptotic points", false},
      {"points_fitted", "count", "steps in the asymptotic range", false},
      {"finest_reference_error", "rad", "the reference's own error at the finest dt", false}};
  t.timing_series = {"real_time_factor", "steps_per_second"};
  t.headline = "convergence_order";
  t.parse = [](ScenarioInput& in) -> std::unique_ptr<Scenario> {
    std::shared_ptr<const TrajectorySetup> setup = read_base_trajectory(in);
    const std::vector<double> dts = in.positives("dts", 2);
    for (double dt : dts) check_steps(in, *setup, dt);
    // 3 by default: the spread it leaves between two runs is in docs/performance.md.
    const int repetitions = in.count("timing_repetitions", 3);
    return std::make_unique<TimestepSweep>(setup, dts, repetitions);
  };
  return t;
}

}  // namespace

const ScenarioType& timestep_sweep_scenario() {
  static const ScenarioType type = make_timestep_sweep_type();
  return type;
}

}  // namespace crossdyn::harness
