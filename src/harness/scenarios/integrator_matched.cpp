// integrator_matched: each engine against analytic:lagrange stepped with the
// scheme the engine declares it uses (EngineInfo::matched_integrator), same
// dt, same start: what is left is the engine's dynamics, not its integrator
// (docs/metrics.md, "Same scheme"). Engines whose stepper no analytic
// integrator reproduces are unsupported, with that reason.
#include "harness/figure_spec.hpp"
#include "harness/metrics.hpp"
#include "harness/trajectory_scenario.hpp"

namespace crossdyn::harness {
namespace {

class IntegratorMatched final : public Scenario {
 public:
  IntegratorMatched(std::shared_ptr<const TrajectorySetup> setup, double dt)
      : setup_(std::move(setup)), dt_(dt) {}

  Json params(const SuiteModel& m) const override {
    Json p{{"base", setup_->base}};
    p.update(setup_->params(m, "dt", dt_));
    return p;
  }
  Json param_units() const override { return trajectory_param_units(); }

  Json run(const RunContext& ctx) const override {
    const TrajectorySpec spec = setup_->spec(ctx.model, dt_);
    auto engine = ctx.make(spec.arm, dt_);
    const EngineInfo info = engine->info();
    Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}, {"series", Json::object()}};
    if (info.matched_integrator.empty()) {
      const std::string why =
          "no analytic integrator reproduces this engine's stepper (" + info.integrator + ")";
      for (const char* m : {"matched_trajectory_max_error", "matched_energy_max"})
        out["unsupported"][m] = why;
      return out;
    }
    auto twin = ctx.factory("analytic:lagrange", {{"integrator", info.matched_integrator}}, spec.arm, dt_);
    const Trajectory run = run_trajectory(*engine, spec);
    const Trajectory ref = run_trajectory(*twin, spec);
    const std::vector<double> err = angle_errors(run, ref);
    const double scale = setup_->energy_scale(ctx.model);
    std::vector<double> de(run.t.size());
    for (std::size_t k = 0; k < de.size(); ++k)
      de[k] = (run.kinetic[k] + run.potential[k] - ref.kinetic[k] - ref.potential[k]) / scale;
    out["metrics"]["matched_trajectory_max_error"] = max_of(err);
    out["metrics"]["matched_energy_max"] = max_abs_of(de);
    out["twin"] = "analytic:lagrange integrator=" + info.matched_integrator;
    out["notes"] = Json::array({"matched against " + out["twin"].get<std::string>()});
    out["series"] = {{"t", run.t}, {"error", err}, {"energy_difference", de}};
    return out;
  }

  Json figures(const SuiteModel& m) const override {
    Json err =
        curves_figure("error", "error against the same integrator in the analytic model", "t", "error",
                      "time t (s)", "max over joints |q_i − q_twin,i| (rad)",
                      "Each engine against an analytic twin stepping the same integrator at the same dt: "
                      "differences left are the engine's dynamics, not its integrator.");
    Json de = curves_figure("energy_difference", "energy against the matched twin", "t", "energy_difference",
                            "time t (s)", "|E(t) − E_twin(t)| / energy scale (1)",
                            "Energy difference to the matched analytic twin; energy scale = " +
                                setup_->energy_scale_text(m) + ".");
    de["abs_y"] = true;
    return Json::array({err, de});
  }

 private:
  std::shared_ptr<const TrajectorySetup> setup_;
  double dt_;
};

ScenarioType make_integrator_matched_type() {
  ScenarioType t;
  t.name = "integrator_matched";
  t.summary = "each engine against the analytic model stepped with the engine's own scheme";
  t.example = "{base: free_swing, q0: [0.3, -0.2, 0.1], dt: 1.0e-3, duration: 0.1}";
  t.metrics = {{"matched_trajectory_max_error", "rad", "max over samples and joints of |q − q_twin|"},
               {"matched_energy_max", "1", "max |E − E_twin| / energy scale"}};
  t.headline = "matched_trajectory_max_error";
  t.parse = [](ScenarioInput& in) -> std::unique_ptr<Scenario> {
    std::shared_ptr<const TrajectorySetup> setup = read_base_trajectory(in);
    const double dt = read_step(in, *setup);
    return std::make_unique<IntegratorMatched>(setup, dt);
  };
  return t;
}

}  // namespace

const ScenarioType& integrator_matched_scenario() {
  static const ScenarioType type = make_integrator_matched_type();
  return type;
}

}  // namespace crossdyn::harness
