#include "harness/scenarios.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "analytic/lagrangian.hpp"
#include "engine/registry.hpp"
#include "harness/metrics.hpp"

namespace crossdyn::harness {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

// The reference's per-step tolerance. Its own error is estimated against a
// second run at a 100x tighter tolerance with steps of at most dt/2, so
// that truncation and round-off both change (docs/metrics.md, "reference").
constexpr double kReferenceTolerance = 1e-13;
constexpr double kReferenceCheckTolerance = 1e-15;

std::unique_ptr<Engine> make_engine(const std::string& id, const std::map<std::string, std::string>& options,
                                    const Arm& arm, double dt) {
  EngineConfig config;
  config.dt = dt;
  config.options = options;
  return Registry::instance().create(EngineId::parse(id), arm, config);
}

Json series(const std::vector<double>& v) { return Json(v); }

// ---- inverse dynamics ------------------------------------------------------

Json run_inverse_dynamics(const Suite& suite, const ScenarioSpec& s, const EngineSpec& e) {
  const Arm& arm = suite.arm;
  const int n = arm.dof();
  auto engine = make_engine(e.id, e.options, arm, 1e-3);
  const Capabilities caps = engine->capabilities();
  const analytic::Lagrangian model(arm);
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3.0, 3.0), accel(-10.0, 10.0);
  auto draw = [&](std::uniform_real_distribution<double>& d) {
    Vector v(n);
    for (auto& x : v) x = d(rng);
    return v;
  };
  ErrorStats tau, mass, bias, gravity, coriolis;
  Json per_state = Json::array();
  for (int k = 0; k < s.states; ++k) {
    const Vector q = draw(angle), qd = draw(rate), qdd = draw(accel);
    Json row{{"state", k}};
    if (caps.inverse_dynamics.offered())
      row["tau"] = tau.add(engine->inverse_dynamics(q, qd, qdd), model.inverse_dynamics(q, qd, qdd));
    if (caps.mass_matrix.offered())
      row["mass_matrix"] = mass.add(engine->mass_matrix(q), model.mass_matrix(q));
    if (caps.bias.offered()) {
      const Vector b = engine->bias(q, qd), g = engine->bias(q, Vector::Zero(n));
      const Vector G = model.gravity_torque(q);
      row["bias"] = bias.add(b, model.bias(q, qd));
      row["gravity"] = gravity.add(g, G);
      row["coriolis"] = coriolis.add(b - g, model.bias(q, qd) - G);
    }
    per_state.push_back(row);
  }
  Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}};
  auto put = [&](const char* term, const ErrorStats& st, const Capability& c) {
    const std::string t = term;
    if (!c.offered()) {
      for (const char* suffix : {"_max_abs", "_max_rel", "_rms_abs"}) out["unsupported"][t + suffix] = c.how;
      return;
    }
    out["metrics"][t + "_max_abs"] = st.max_abs;
    out["metrics"][t + "_max_rel"] = st.max_rel();
    out["metrics"][t + "_rms_abs"] = st.rms_abs();
  };
  put("torque", tau, caps.inverse_dynamics);
  put("mass_matrix", mass, caps.mass_matrix);
  put("bias", bias, caps.bias);
  put("gravity", gravity, caps.bias);
  put("coriolis", coriolis, caps.bias);
  out["series"] = {{"per_state_max_abs", per_state}};
  return out;
}

// ---- trajectories ----------------------------------------------------------

double energy_scale_for(const TrajectorySpec& spec, const Trajectory& reference) {
  const double s = spec.arm.energy_scale();
  if (s > 0.0) return s;
  // No gravity: the initial kinetic energy is the natural scale.
  const double t0 = reference.kinetic.empty() ? 0.0 : reference.kinetic.front();
  return t0 > 0.0 ? t0 : spec.arm.energy_scale_or_kinetic();
}

// Metrics of one run against a reference trajectory at the same samples.
void trajectory_metrics(const ScenarioSpec& s, const TrajectorySpec& spec, const Trajectory& run,
                        const Trajectory& ref, double ref_error, Json& metrics, Json& sr) {
  const std::vector<double> err = angle_errors(run, ref);
  const double scale = energy_scale_for(spec, ref);
  std::vector<double> drift(run.t.size()), residual(run.t.size()), momentum(run.t.size());
  const double e0 = run.kinetic[0] + run.potential[0];
  const double l0 = run.momentum[0];
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    const double e = run.kinetic[k] + run.potential[k];
    drift[k] = (e - e0) / scale;
    residual[k] = (e - e0 - run.work[k]) / scale;
    momentum[k] = std::abs(l0) > 0 ? (run.momentum[k] - l0) / std::abs(l0) : run.momentum[k] - l0;
  }
  metrics["trajectory_max_error"] = max_of(err);
  metrics["trajectory_final_error"] = err.back();
  const double t_div = first_time_above(run.t, err, s.divergence_threshold);
  metrics["time_to_divergence"] = std::isnan(t_div) ? Json(nullptr) : Json(t_div);
  metrics["energy_drift_max"] = max_abs_of(drift);
  metrics["energy_drift_rate"] = slope(run.t, drift);
  metrics["reference_error"] = ref_error;
  if (s.base == ScenarioType::driven) metrics["work_energy_residual_max"] = max_abs_of(residual);
  if (s.base == ScenarioType::zero_gravity_spin) metrics["momentum_drift_max"] = max_abs_of(momentum);
  if (!run.separation.empty()) metrics["joint_separation_max"] = max_of(run.separation);
  const double wall = std::max(run.wall_seconds, 1e-9);
  metrics["steps_per_second"] = static_cast<double>(run.steps) / wall;
  metrics["real_time_factor"] = spec.duration / wall;
  sr["t"] = series(run.t);
  sr["error"] = series(err);
  sr["energy_drift"] = series(drift);
  if (s.base == ScenarioType::driven) sr["work_energy_residual"] = series(residual);
  if (s.base == ScenarioType::zero_gravity_spin) sr["momentum_drift"] = series(momentum);
  if (!run.separation.empty()) sr["joint_separation"] = series(run.separation);
}

Json run_trajectory_scenario(const Suite& suite, const ScenarioSpec& s, const EngineSpec& e,
                             const References& refs) {
  const TrajectorySpec spec = trajectory_spec(suite, s, s.dt);
  auto engine = make_engine(e.id, e.options, spec.arm, s.dt);
  const Reference& ref = refs.get(s.name, s.dt);
  const Trajectory run = run_trajectory(*engine, spec);
  Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}, {"series", Json::object()}};
  trajectory_metrics(s, spec, run, ref.trajectory, ref.self_error, out["metrics"], out["series"]);
  out["energy_source"] = run.energy_source;
  if (!engine->capabilities().joint_separation.offered())
    out["unsupported"]["joint_separation_max"] = engine->capabilities().joint_separation.how;
  return out;
}

Json run_sweep(const Suite& suite, const ScenarioSpec& s, const EngineSpec& e, const References& refs) {
  std::vector<double> dts, errors, speeds, drifts, ref_errors;
  std::vector<bool> resolved;
  int expected = 0;
  bool single_precision = false;
  for (double dt : s.dts) {
    const TrajectorySpec spec = trajectory_spec(suite, s, dt);
    auto engine = make_engine(e.id, e.options, spec.arm, dt);
    expected = engine->info().integrator_order;
    single_precision = engine->info().precision == "float32";
    const Reference& ref = refs.get(s.name, dt);
    const Trajectory run = run_trajectory(*engine, spec);
    Json m = Json::object(), unused = Json::object();
    trajectory_metrics(s, spec, run, ref.trajectory, ref.self_error, m, unused);
    dts.push_back(dt);
    errors.push_back(m["trajectory_max_error"]);
    speeds.push_back(m["steps_per_second"]);
    drifts.push_back(m["energy_drift_max"]);
    ref_errors.push_back(ref.self_error);
  }
  // Fit log(error) = p log(dt) + c over the points in the asymptotic range:
  // error well above the reference's own (100x) and the engine's round-off
  // floor (1e-14 rad in float64; 1e-4 rad in float32, ~1000 float eps, as
  // its round-off grows with the number of steps), and below 0.1 rad.
  const double floor = single_precision ? 1e-4 : 1e-14;
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < dts.size(); ++i) {
    const bool ok = errors[i] > 100.0 * ref_errors[i] && errors[i] < 0.1 && errors[i] > floor;
    resolved.push_back(ok);
    if (ok) lx.push_back(std::log(dts[i])), ly.push_back(std::log(errors[i]));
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
    out["notes"] =
        Json::array({"fewer than 2 steps gave errors in the asymptotic range (above 100x the "
                     "reference's own error and the engine's round-off floor, below 0.1 rad): "
                     "no order fitted"});
  }
  out["metrics"]["points_fitted"] = lx.size();
  out["metrics"]["finest_error"] = errors.back();
  out["series"] = {{"dt", dts},
                   {"error", errors},
                   {"steps_per_second", speeds},
                   {"energy_drift_max", drifts},
                   {"reference_error", ref_errors},
                   {"fitted", resolved}};
  return out;
}

Json run_matched(const Suite& suite, const ScenarioSpec& s, const EngineSpec& e) {
  const TrajectorySpec spec = trajectory_spec(suite, s, s.dt);
  auto engine = make_engine(e.id, e.options, spec.arm, s.dt);
  const EngineInfo info = engine->info();
  Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}, {"series", Json::object()}};
  if (info.matched_integrator.empty()) {
    const std::string why =
        "no analytic integrator reproduces this engine's stepper (" + info.integrator + ")";
    for (const char* m : {"matched_trajectory_max_error", "matched_energy_max"}) out["unsupported"][m] = why;
    return out;
  }
  auto twin = make_engine("analytic:lagrange", {{"integrator", info.matched_integrator}}, spec.arm, s.dt);
  const Trajectory run = run_trajectory(*engine, spec);
  const Trajectory ref = run_trajectory(*twin, spec);
  const std::vector<double> err = angle_errors(run, ref);
  const double scale = energy_scale_for(spec, ref);
  std::vector<double> de(run.t.size());
  for (std::size_t k = 0; k < de.size(); ++k)
    de[k] = (run.kinetic[k] + run.potential[k] - ref.kinetic[k] - ref.potential[k]) / scale;
  out["metrics"]["matched_trajectory_max_error"] = max_of(err);
  out["metrics"]["matched_energy_max"] = max_abs_of(de);
  out["twin"] = "analytic:lagrange integrator=" + info.matched_integrator;
  out["series"] = {{"t", run.t}, {"error", err}, {"energy_difference", de}};
  return out;
}

}  // namespace

const Reference& References::get(const std::string& scenario, double dt) const {
  const auto it = by_scenario_dt.find({scenario, dt});
  if (it == by_scenario_dt.end()) throw std::logic_error("no reference for " + scenario);
  return it->second;
}

std::vector<std::pair<const ScenarioSpec*, double>> needed_references(const Suite& suite) {
  std::vector<std::pair<const ScenarioSpec*, double>> out;
  for (const ScenarioSpec& s : suite.scenarios) {
    if (s.type == ScenarioType::free_swing || s.type == ScenarioType::driven ||
        s.type == ScenarioType::zero_gravity_spin)
      out.push_back({&s, s.dt});
    if (s.type == ScenarioType::timestep_sweep)
      for (double dt : s.dts) out.push_back({&s, dt});
  }
  return out;
}

Reference compute_reference(const Suite& suite, const ScenarioSpec& s, double dt) {
  const TrajectorySpec spec = trajectory_spec(suite, s, dt);
  auto tol = [](double t, int substeps) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", t);
    return std::map<std::string, std::string>{
        {"abs_tol", buf}, {"rel_tol", buf}, {"substeps", std::to_string(substeps)}};
  };
  Reference r;
  r.tolerance = kReferenceTolerance;
  auto engine = make_engine("analytic:lagrange", tol(kReferenceTolerance, 1), spec.arm, dt);
  r.trajectory = run_trajectory(*engine, spec);
  auto tight = make_engine("analytic:lagrange", tol(kReferenceCheckTolerance, 2), spec.arm, dt);
  r.self_error = max_of(angle_errors(r.trajectory, run_trajectory(*tight, spec)));
  return r;
}

Json to_json(const Reference& r) {
  const Trajectory& t = r.trajectory;
  Json q = Json::array(), qd = Json::array();
  for (std::size_t k = 0; k < t.t.size(); ++k) {
    q.push_back(std::vector<double>(t.q[k].data(), t.q[k].data() + t.q[k].size()));
    qd.push_back(std::vector<double>(t.qd[k].data(), t.qd[k].data() + t.qd[k].size()));
  }
  return {{"tolerance", r.tolerance},
          {"self_error", r.self_error},
          {"t", t.t},
          {"q", q},
          {"qd", qd},
          {"kinetic", t.kinetic},
          {"potential", t.potential},
          {"work", t.work},
          {"momentum", t.momentum},
          {"wall_seconds", t.wall_seconds},
          {"steps", t.steps}};
}

Reference reference_from_json(const Json& j) {
  Reference r;
  r.tolerance = j["tolerance"];
  r.self_error = j["self_error"];
  Trajectory& t = r.trajectory;
  t.t = j["t"].get<std::vector<double>>();
  for (const auto& row : j["q"]) {
    const auto v = row.get<std::vector<double>>();
    t.q.push_back(Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  for (const auto& row : j["qd"]) {
    const auto v = row.get<std::vector<double>>();
    t.qd.push_back(Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  t.kinetic = j["kinetic"].get<std::vector<double>>();
  t.potential = j["potential"].get<std::vector<double>>();
  t.work = j["work"].get<std::vector<double>>();
  t.momentum = j["momentum"].get<std::vector<double>>();
  t.wall_seconds = j["wall_seconds"];
  t.steps = j["steps"];
  t.energy_source = "engine, from its joint state";  // analytic:lagrange
  return r;
}

const std::vector<std::string>& known_metrics(ScenarioType t) {
  static const std::vector<std::string> inverse = [] {
    std::vector<std::string> m;
    for (const char* term : {"torque", "mass_matrix", "bias", "gravity", "coriolis"})
      for (const char* suffix : {"_max_abs", "_max_rel", "_rms_abs"}) m.push_back(std::string(term) + suffix);
    return m;
  }();
  static const std::vector<std::string> trajectory = {
      "trajectory_max_error", "trajectory_final_error",   "energy_drift_max",   "energy_drift_rate",
      "reference_error",      "work_energy_residual_max", "momentum_drift_max", "joint_separation_max"};
  static const std::vector<std::string> sweep = {"convergence_order_error", "finest_error"};
  static const std::vector<std::string> matched = {"matched_trajectory_max_error", "matched_energy_max"};
  switch (t) {
    case ScenarioType::inverse_dynamics: return inverse;
    case ScenarioType::timestep_sweep: return sweep;
    case ScenarioType::integrator_matched: return matched;
    default: return trajectory;
  }
}

Json run_scenario(const Suite& suite, const ScenarioSpec& s, const EngineSpec& e, const References& refs) {
  switch (s.type) {
    case ScenarioType::inverse_dynamics: return run_inverse_dynamics(suite, s, e);
    case ScenarioType::timestep_sweep: return run_sweep(suite, s, e, refs);
    case ScenarioType::integrator_matched: return run_matched(suite, s, e);
    default: return run_trajectory_scenario(suite, s, e, refs);
  }
}

Json describe_engine(const Suite& suite, const EngineSpec& e) {
  auto engine = make_engine(e.id, e.options, suite.arm, 1e-3);
  return {{"info", results::to_json(engine->info())},
          {"capabilities", results::to_json(engine->capabilities())}};
}

}  // namespace crossdyn::harness
