// scaling: the cost of one step and of one inverse-dynamics call against the
// arm's size (docs/performance.md, "Cost against the arm's size"). For each
// N of `links` the engine is built on an N-link arm as `crossdyn model
// --links N` writes it (src/model/generate.hpp: equal cuboids, 2 m of arm
// in all): `arms: planar` (every joint about z), `spatial` (axes y, z, x
// cycled), or by default the kind of the suite's model, whose own links
// are not used otherwise. Each time
// is the fastest of `repetitions` blocks of `steps` steps (every block from
// q = 0.1 rad per joint at rest, zero torque) or `steps` inverse calls, on
// the wall clock, so the exponent of t ∝ N^p, fitted by least squares on
// log t against log N, is a volatile figure of this machine, shown but
// never checked.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "harness/figure_spec.hpp"
#include "harness/metrics.hpp"
#include "harness/scenario.hpp"
#include "model/generate.hpp"

namespace crossdyn::harness {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kQ0 = 0.1;  // [rad] every joint: away from the hanging rest, as bench_engine_scaling

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class Scaling final : public Scenario {
 public:
  Scaling(std::vector<int> links, std::string arms, int steps, int repetitions, double dt)
      : links_(std::move(links)), arms_(std::move(arms)), steps_(steps), repetitions_(repetitions), dt_(dt) {}

  Json params(const SuiteModel& m) const override {
    return {{"links", links_},
            {"arms", planar(m) ? "planar" : "spatial"},
            {"steps", steps_},
            {"repetitions", repetitions_},
            {"dt", dt_}};
  }
  Json param_units() const override {
    return {{"links", "count"}, {"arms", ""}, {"steps", "count"}, {"repetitions", "count"}, {"dt", "s"}};
  }

  Json run(const RunContext& ctx) const override {
    const bool planar_arms = planar(ctx.model);
    std::vector<double> ns, step_s, inverse_s;  // inverse_s: one per size while the engine offers it
    bool inverse_offered = true;
    std::string inverse_why;
    for (int n : links_) {
      GeneratedArm g;
      g.links = n;
      g.axes = planar_arms ? std::vector<std::string>{"z"} : std::vector<std::string>{"y", "z", "x"};
      const Arm arm = generated_arm(g);
      auto engine = ctx.make(arm, dt_);
      const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(n, kQ0), zero = Eigen::VectorXd::Zero(n);
      double best = INFINITY;
      for (int r = 0; r < repetitions_; ++r) {
        engine->set_state(q0, zero);
        const Clock::time_point t0 = Clock::now();
        for (int k = 0; k < steps_; ++k) engine->step(zero);
        best = std::min(best, seconds_since(t0) / steps_);
      }
      ns.push_back(n);
      step_s.push_back(best);
      const Capability& inv = engine->capabilities().inverse_dynamics;
      if (!inv.offered()) {
        inverse_offered = false, inverse_why = inv.how;
        continue;
      }
      const Eigen::VectorXd qd = Eigen::VectorXd::Constant(n, 0.5), qdd = Eigen::VectorXd::Constant(n, 1.0);
      best = INFINITY;
      double sink = 0.0;  // the torques are used, so no call is optimised away
      for (int r = 0; r < repetitions_; ++r) {
        const Clock::time_point t0 = Clock::now();
        for (int k = 0; k < steps_; ++k) sink += engine->inverse_dynamics(q0, qd, qdd)(0);
        best = std::min(best, seconds_since(t0) / steps_);
      }
      if (!std::isfinite(sink))
        throw EngineError(engine->info().id() + ": non-finite inverse-dynamics torques");
      inverse_s.push_back(best);
    }
    Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}};
    out["metrics"]["step_cost_exponent"] = exponent(ns, step_s);
    out["metrics"]["step_seconds_largest"] = step_s.back();
    if (inverse_offered) {
      out["metrics"]["inverse_cost_exponent"] = exponent(ns, inverse_s);
      out["metrics"]["inverse_seconds_largest"] = inverse_s.back();
    } else {
      out["unsupported"]["inverse_cost_exponent"] = inverse_why;
      out["unsupported"]["inverse_seconds_largest"] = inverse_why;
    }
    out["timing"] = {
        {"statistic", "min"},
        {"repetitions", repetitions_},
        {"clock", "std::chrono::steady_clock"},
        {"timed", "blocks of " + std::to_string(steps_) +
                      " steps (from rest, zero torque) or inverse-dynamics calls, per arm size"}};
    // Null at every size when the engine offers no inverse dynamics.
    out["series"] = {
        {"links", ns},
        {"step_seconds", step_s},
        {"inverse_seconds", inverse_offered ? Json(inverse_s) : Json(std::vector<Json>(ns.size()))}};
    return out;
  }

  Json figures(const SuiteModel& m) const override {
    const std::string arms = std::string(planar(m) ? "planar" : "spatial") + " arms of N = " +
                             caption_numbers(std::vector<double>(links_.begin(), links_.end())) + " links";
    const std::string how =
        "Each point is the fastest of " + std::to_string(repetitions_) + " blocks of " +
        std::to_string(steps_) +
        " calls, a wall-clock figure of this machine (see Reproducibility); the legend gives "
        "the least-squares exponent p of t ∝ N^p.";
    Json step =
        curves_figure("step_cost", "step time against the number of links", "links", "step_seconds",
                      "links N (count)", "wall-clock time per step (s)",
                      "One step of dt = " + caption_number(dt_) + " s on " + arms + ", log–log. " + how);
    Json inverse =
        curves_figure("inverse_cost", "inverse-dynamics time against the number of links", "links",
                      "inverse_seconds", "links N (count)", "wall-clock time per inverse-dynamics call (s)",
                      "One inverse-dynamics call on " + arms + ", log–log. " + how);
    step["legend"] = "{engine}: p = {step_cost_exponent}";
    inverse["legend"] = "{engine}: p = {inverse_cost_exponent}";
    for (Json* f : {&step, &inverse}) {
      (*f)["logx"] = true;
      (*f)["xticks_plain"] = true;
      (*f)["points"] = true;
    }
    return Json::array({step, inverse});
  }

 private:
  bool planar(const SuiteModel& m) const { return arms_ == "model" ? m.arm.is_planar() : arms_ == "planar"; }
  // p of t ∝ N^p over every size (none non-finite: timings are positive).
  static double exponent(const std::vector<double>& n, const std::vector<double>& t) {
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < n.size(); ++i) lx.push_back(std::log(n[i])), ly.push_back(std::log(t[i]));
    return slope(lx, ly);
  }

  std::vector<int> links_;
  std::string arms_;  // planar, spatial, or model (the suite model's kind)
  int steps_;
  int repetitions_;
  double dt_;
};

ScenarioType make_scaling_type() {
  ScenarioType t;
  t.name = "scaling";
  t.summary = "step and inverse-dynamics time on generated arms of N links: the cost exponent p of t ∝ N^p";
  t.example = "{links: [2, 4], steps: 20, repetitions: 2}";
  // Not checkable: wall-clock figures are volatile (docs/results-format.md),
  // and a check's verdict must repeat between runs as the suite's other
  // checks do. The report shows them; bench/run_scaling.sh fits them too.
  t.metrics = {
      {"step_cost_exponent", "1", "least-squares p of step time ∝ N^p", false, true},
      {"inverse_cost_exponent", "1", "least-squares p of inverse-dynamics time ∝ N^p", false, true},
      {"step_seconds_largest", "s", "time per step on the largest arm", false, true},
      {"inverse_seconds_largest", "s", "time per inverse-dynamics call on the largest arm", false, true}};
  t.timing_series = {"step_seconds", "inverse_seconds"};
  t.headline = "step_cost_exponent";
  t.table = Json::array({{{"title", "step: exponent p (s per step at the largest N)"},
                          {"metrics", Json::array({"step_cost_exponent", "step_seconds_largest"})}},
                         {{"title", "inverse dynamics: exponent p (s per call at the largest N)"},
                          {"metrics", Json::array({"inverse_cost_exponent", "inverse_seconds_largest"})}}});
  t.parse = [](ScenarioInput& in) -> std::unique_ptr<Scenario> {
    std::vector<int> links{2, 4, 8, 16, 32, 64};
    if (in.has("links")) {
      links.clear();
      for (double v : in.positives("links", 2)) {
        if (v != std::floor(v) || v > Arm::kMaxLinks)
          in.fail("links", "every entry must be a whole number of links in 1.." +
                               std::to_string(Arm::kMaxLinks) + " (got " + caption_number(v) + ")");
        links.push_back(static_cast<int>(v));
      }
      if (!std::is_sorted(links.begin(), links.end()) ||
          std::adjacent_find(links.begin(), links.end()) != links.end())
        in.fail("links", "must be increasing, each size once");
    }
    const std::string arms = in.text("arms", "model");
    if (arms != "model" && arms != "planar" && arms != "spatial")
      in.fail("arms", "must be planar, spatial or model (the kind of the suite's model), not '" + arms + "'");
    const int steps = in.count("steps", 200);
    const int repetitions = in.count("repetitions", 3);
    const double dt = in.positive("dt", 1e-4);  // [s], as bench_engine_scaling
    return std::make_unique<Scaling>(links, arms, steps, repetitions, dt);
  };
  return t;
}

}  // namespace

const ScenarioType& scaling_scenario() {
  static const ScenarioType type = make_scaling_type();
  return type;
}

}  // namespace crossdyn::harness
