#include "harness/trajectory_scenario.hpp"

#include <cmath>

#include "analytic/lagrangian.hpp"
#include "harness/figure_spec.hpp"
#include "harness/kinematics.hpp"
#include "harness/metrics.hpp"

namespace crossdyn::harness {

TrajectorySpec TrajectorySetup::spec(const SuiteModel& m, double dt) const {
  TrajectorySpec t;
  t.arm = m.arm;
  if (zero_gravity) t.arm.gravity = {0.0, 0.0, 0.0};
  t.q0 = q0.vector(m);
  t.qd0 = qd0.vector(m);
  t.dt = dt;
  t.duration = duration;
  t.sample_interval = sample_interval;
  if (!torque_amplitude.empty())
    t.torque = {torque_amplitude.of(m), torque_frequency.of(m), torque_phase.of(m)};
  return t;
}

double TrajectorySetup::energy_scale(const SuiteModel& m) const {
  const TrajectorySpec s = spec(m, 1.0);
  const double scale = s.arm.energy_scale();
  if (scale > 0.0) return scale;
  // No gravity: the initial kinetic energy is the natural scale (the
  // reference's, which starts from the same state through the same model).
  const double t0 = analytic::Lagrangian(s.arm).energy(s.q0, s.qd0).kinetic;
  return t0 > 0.0 ? t0 : s.arm.energy_scale_or_kinetic();
}

std::string TrajectorySetup::energy_scale_text(const SuiteModel& m) const {
  return caption_number(energy_scale(m)) + " J";
}

Json TrajectorySetup::params(const SuiteModel& m, const std::string& step_key, const Json& step) const {
  Json p{{"q0", q0.of(m)}, {"qd0", qd0.of(m)}};
  p[step_key] = step;
  p["duration"] = duration;
  p["sample_interval"] = sample_interval;
  p["divergence_threshold"] = divergence_threshold;
  if (!torque_amplitude.empty()) {
    p["torque_amplitude"] = torque_amplitude.of(m);
    p["torque_frequency"] = torque_frequency.of(m);
    p["torque_phase"] = torque_phase.of(m);
  }
  return p;
}

TrajectorySetup read_trajectory(ScenarioInput& in, const std::string& base) {
  TrajectorySetup s;
  s.base = base;
  s.q0 = in.joints("q0");
  s.qd0 = in.joints("qd0", 0.0);
  s.duration = in.positive("duration", s.duration);
  s.sample_interval = in.positive("sample_interval", s.sample_interval);
  s.divergence_threshold = in.positive("divergence_threshold", s.divergence_threshold);
  return s;
}

void check_steps(ScenarioInput& in, const TrajectorySetup& setup, double dt) {
  if (setup.duration / dt > 1e9) in.fail("duration", "more than 1e9 steps of dt");
}

std::shared_ptr<const TrajectorySetup> read_base_trajectory(ScenarioInput& in) {
  const std::string base = in.text("base", "free_swing");
  const ScenarioType* b = find_scenario_type(base);
  if (!b || !b->trajectory)
    in.fail("base", "must be a trajectory scenario (" + scenario_type_names(true) + ")");
  return b->trajectory(in);
}

double read_step(ScenarioInput& in, const TrajectorySetup& setup) {
  const double dt = in.positive("dt", 1e-3);
  check_steps(in, setup, dt);
  return dt;
}

Json trajectory_param_units() {
  return {{"q0", "rad"},
          {"qd0", "rad/s"},
          {"dt", "s"},
          {"dts", "s"},
          {"duration", "s"},
          {"sample_interval", "s"},
          {"divergence_threshold", "rad"},
          {"torque_amplitude", "N·m"},
          {"torque_frequency", "Hz"},
          {"torque_phase", "rad"}};
}

std::vector<MetricInfo> trajectory_metric_info(const std::vector<MetricInfo>& extras) {
  std::vector<MetricInfo> m = {
      {"trajectory_max_error", "rad", "max over samples and joints of |q − q_ref| (mod 2π)", true, false,
       "reference_error"},
      {"trajectory_final_error", "rad", "the same at the last sample", true, false, "reference_error"},
      {"time_to_divergence", "s", "first sample time with error above divergence_threshold (null: never)",
       false},
      {"energy_drift_max", "1", "max |E(t) − E(0)| / energy scale"},
      {"energy_drift_rate", "1/s", "least-squares slope of (E − E0) / energy scale against t"},
      {"reference_error", "rad", "the reference's own error, against a 100x tighter run"}};
  m.insert(m.end(), extras.begin(), extras.end());
  const std::vector<MetricInfo> tail = {
      {"joint_separation_max", "m", "largest gap between two bodies' copies of a joint anchor"},
      {"tip_max_error", "m", "max over samples of |tip(q) − tip(q_ref)|, analytic forward kinematics", true,
       false, "reference_tip_error"},
      {"reference_tip_error", "m", "the reference's own tip error, against a 100x tighter run"},
      {"steps_per_second", "1/s", "steps / wall time of the stepping loop", false, true},
      {"real_time_factor", "1", "simulated time / wall time", false, true}};
  m.insert(m.end(), tail.begin(), tail.end());
  return m;
}

void trajectory_metrics(const TrajectorySetup& setup, const SuiteModel& m, const TrajectorySpec& spec,
                        const Trajectory& run, const Reference& ref, Json& metrics, Json& series) {
  const std::vector<double> err = angle_errors(run, ref.trajectory);
  const std::vector<double> tip = tip_distances(analytic::Lagrangian(spec.arm), run, ref.trajectory);
  const double scale = setup.energy_scale(m);
  std::vector<double> drift(run.t.size());
  const double e0 = run.kinetic[0] + run.potential[0];
  for (std::size_t k = 0; k < run.t.size(); ++k) drift[k] = (run.kinetic[k] + run.potential[k] - e0) / scale;
  metrics["trajectory_max_error"] = max_of(err);
  metrics["trajectory_final_error"] = err.back();
  const double t_div = first_time_above(run.t, err, setup.divergence_threshold);
  metrics["time_to_divergence"] = std::isnan(t_div) ? Json(nullptr) : Json(t_div);
  metrics["energy_drift_max"] = max_abs_of(drift);
  metrics["energy_drift_rate"] = slope(run.t, drift);
  metrics["reference_error"] = ref.self_error;
  series["t"] = run.t;
  series["error"] = err;
  series["energy_drift"] = drift;
  for (const TrajectoryExtra& extra : setup.extras) extra.measure({run, spec, scale}, metrics, series);
  if (!run.separation.empty()) {
    metrics["joint_separation_max"] = max_of(run.separation);
    series["joint_separation"] = run.separation;
  }
  metrics["tip_max_error"] = max_of(tip);
  metrics["reference_tip_error"] = ref.self_tip_error;
  series["tip_error"] = tip;
  // The joint angles themselves [rad], q1..qN, for the report's arm animation.
  for (int j = 0; j < spec.arm.dof(); ++j) {
    std::vector<double> qj(run.q.size());
    for (std::size_t k = 0; k < qj.size(); ++k) qj[k] = run.q[k][j];
    series["q" + std::to_string(j + 1)] = qj;
  }
  const double wall = std::max(run.wall_seconds, 1e-9);
  metrics["steps_per_second"] = static_cast<double>(run.steps) / wall;
  metrics["real_time_factor"] = spec.duration / wall;
}

Json TrajectoryScenario::run(const RunContext& ctx) const {
  const TrajectorySpec spec = setup_->spec(ctx.model, dt_);
  auto engine = ctx.make(spec.arm, dt_);
  const Reference& ref = ctx.references.at(dt_);
  const Trajectory run = run_trajectory(*engine, spec);
  Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}, {"series", Json::object()}};
  trajectory_metrics(*setup_, ctx.model, spec, run, ref, out["metrics"], out["series"]);
  out["energy_source"] = run.energy_source;
  if (!engine->capabilities().joint_separation.offered())
    out["unsupported"]["joint_separation_max"] = engine->capabilities().joint_separation.how;
  return out;
}

Json TrajectoryScenario::figures(const SuiteModel& m) const {
  Json f = Json::array();
  const std::string scale = "energy scale = " + setup_->energy_scale_text(m) +
                            (setup_->zero_gravity ? " (the initial kinetic energy: this run has no gravity)"
                                                  : " (the arm's potential energy pointing straight up)");
  Json drift = curves_figure("energy_drift", "relative energy drift", "t", "energy_drift", "time t (s)",
                             "|E(t) − E(0)| / energy scale (1)",
                             "Energy drift against time, one curve per engine/variant; " + scale + ".");
  drift["abs_y"] = true;
  drift["run_field"] = {{"key", "energy_source"}, {"label", "Energy taken from"}};
  f.push_back(drift);

  Json err =
      curves_figure("error", "joint-angle error against the reference", "t", "error", "time t (s)",
                    "max over joints |q_i − q_ref,i| (rad)",
                    "Largest joint-angle error against the analytic reference at each sample. The dashed "
                    "line is the reference's own error estimate: errors near it cannot be told from zero.");
  err["reference_line"] = {{"key", "self_error"}, {"label", "reference's own error"}, {"unit", "rad"}};
  f.push_back(err);

  Json tip = curves_figure(
      "tip_error", "tip distance from the reference's tip", "t", "tip_error", "time t (s)",
      "|p_tip − p_tip,ref| (m)",
      "Distance between the tip (the far end of the last link) at the engine's joint angles and at the "
      "reference's, both through the analytic forward kinematics: the joint-angle error in metres at the end "
      "effector. The dashed line is the reference's own tip error.");
  tip["reference_line"] = {{"key", "self_tip_error"}, {"label", "reference's own tip error"}, {"unit", "m"}};
  f.push_back(tip);

  for (const TrajectoryExtra& extra : setup_->extras)
    for (const Json& e : extra.figures(m)) f.push_back(e);

  Json sep = curves_figure("joint_separation", "joint separation", "t", "joint_separation", "time t (s)",
                           "largest joint gap (m)",
                           "The joint separation against time, for the engines that measure it (maximal "
                           "coordinates).");
  sep["abs_y"] = true;
  f.push_back(sep);
  return f;
}

ScenarioType trajectory_base_type(std::string name, std::string summary, std::string example,
                                  std::vector<TrajectoryExtra> extras,
                                  std::function<void(ScenarioInput&, TrajectorySetup&)> read) {
  std::vector<MetricInfo> extra_metrics;
  for (const TrajectoryExtra& e : extras)
    extra_metrics.insert(extra_metrics.end(), e.metrics.begin(), e.metrics.end());
  auto setup = [name, extras, read](ScenarioInput& in) {
    auto s = std::make_shared<TrajectorySetup>(read_trajectory(in, name));
    read(in, *s);
    s->extras = extras;
    return s;
  };
  ScenarioType t;
  t.name = std::move(name);
  t.summary = std::move(summary);
  t.example = std::move(example);
  t.metrics = trajectory_metric_info(extra_metrics);
  t.headline = "tip_max_error";
  t.trajectory = [setup](ScenarioInput& in) -> std::shared_ptr<const TrajectorySetup> { return setup(in); };
  t.parse = [setup](ScenarioInput& in) -> std::unique_ptr<Scenario> {
    std::shared_ptr<const TrajectorySetup> s = setup(in);
    const double dt = read_step(in, *s);
    return std::make_unique<TrajectoryScenario>(s, dt);
  };
  return t;
}

}  // namespace crossdyn::harness
