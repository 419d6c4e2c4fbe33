// divergence: drives the engine until it blows up (huge constant torques, or
// a step dt far too large) and locates the blow-up: the first step, its time
// t = step·dt [s], and the quantity that went non-finite or ran away
// (docs/reliability.md, "Divergence"). A blow-up is one of:
//   - the engine threw from step() (adapters throw EngineError on a
//     non-finite state); the quantity is the one its message names (MuJoCo:
//     "QACC at DOF 0" is qdd1), else the entry of (q, qd) that grew the most
//     over the last step the engine returned, else (at step 1) "state";
//   - q_i or qd_i came back non-finite without the engine saying so;
//   - |q_i| > runaway [rad] or |qd_i| > runaway [rad/s] ("ran away").
// The check `blowup_missed` is 0 when a blow-up was found within `steps`
// steps and 1 when the engine returned bounded numbers throughout, as if
// nothing had happened. The series stop at the last finite state, so no
// non-finite number is ever plotted.
#include <cmath>
#include <regex>

#include "harness/figure_spec.hpp"
#include "harness/scenario.hpp"

namespace crossdyn::harness {
namespace {

using Vector = Eigen::VectorXd;

struct Blowup {
  bool found = false;
  int step = 0;
  double time = 0.0;
  std::string quantity;  // "qd2"
  std::string how;       // "non-finite", "ran away", "engine error"
  std::string detail;
};

// The quantity an engine's error message names: "QACC at DOF 0" (MuJoCo's
// warning, quoted by its adapter) is "qdd1"; "" when it names none.
std::string named_in(const std::string& message) {
  static const std::regex dof("(QACC|QVEL|QPOS) at DOF ([0-9]+)");
  std::smatch m;
  if (!std::regex_search(message, m, dof)) return "";
  const std::string prefix = m[1] == "QACC" ? "qdd" : m[1] == "QVEL" ? "qd" : "q";
  return prefix + std::to_string(std::stoi(m[2]) + 1);
}

// The entry of (q, qd) whose |value| grew the most from (q0, qd0), as "q2"
// or "qd3".
std::string fastest(const Vector& q0, const Vector& qd0, const Vector& q, const Vector& qd) {
  std::string name = "q1";
  double grew = -1.0;
  for (int i = 0; i < q.size(); ++i) {
    const double dq = std::abs(q[i]) - std::abs(q0[i]), dqd = std::abs(qd[i]) - std::abs(qd0[i]);
    if (dq > grew) grew = dq, name = "q" + std::to_string(i + 1);
    if (dqd > grew) grew = dqd, name = "qd" + std::to_string(i + 1);
  }
  return name;
}

// The entry of (q, qd) with the largest |value|, as "q2" or "qd3", and that value.
std::pair<std::string, double> largest(const Vector& q, const Vector& qd) {
  std::string name = "q1";
  double v = 0.0;
  for (int i = 0; i < q.size(); ++i) {
    if (!(std::abs(q[i]) <= std::abs(v))) v = q[i], name = "q" + std::to_string(i + 1);
    if (!(std::abs(qd[i]) <= std::abs(v))) v = qd[i], name = "qd" + std::to_string(i + 1);
  }
  return {name, v};
}

class Divergence final : public Scenario {
 public:
  Divergence(JointValues q0, JointValues qd0, JointValues torque, double dt, int steps, double runaway)
      : q0_(std::move(q0)),
        qd0_(std::move(qd0)),
        torque_(std::move(torque)),
        dt_(dt),
        steps_(steps),
        runaway_(runaway) {}

  Json params(const SuiteModel& m) const override {
    return {{"q0", q0_.of(m)}, {"qd0", qd0_.of(m)}, {"torque", torque_.of(m)},
            {"dt", dt_},       {"steps", steps_},   {"runaway", runaway_}};
  }
  Json param_units() const override {
    return {{"q0", "rad"}, {"qd0", "rad/s"},   {"torque", "N·m"},
            {"dt", "s"},   {"steps", "count"}, {"runaway", "rad, rad/s"}};
  }

  Json run(const RunContext& ctx) const override {
    const SuiteModel& m = ctx.model;
    auto engine = ctx.make(m.arm, dt_);
    engine->set_state(q0_.vector(m), qd0_.vector(m));
    const Vector tau = torque_.vector(m);
    Json t = Json::array(), q_max = Json::array(), qd_max = Json::array();
    auto record = [&](int k, const Vector& q, const Vector& qd) {
      t.push_back(k * dt_);
      q_max.push_back(q.cwiseAbs().maxCoeff());
      qd_max.push_back(qd.cwiseAbs().maxCoeff());
    };
    Vector q = engine->q(), qd = engine->qd();
    Vector q_before = q, qd_before = qd;  // the state one step earlier
    record(0, q, qd);
    Blowup b;
    for (int k = 1; k <= steps_ && !b.found; ++k) {
      auto mark = [&](std::string quantity, std::string how, std::string detail) {
        b = {true, k, k * dt_, std::move(quantity), std::move(how), std::move(detail)};
      };
      try {
        engine->step(tau);
      } catch (const EngineError& e) {
        std::string name = named_in(e.what()), why = "named by the engine";
        if (name.empty() && k > 1)
          name = fastest(q_before, qd_before, q, qd), why = "grew the most in the last step";
        if (name.empty()) name = "state", why = "the engine did not say which entry";
        mark(name, "engine error", std::string(e.what()) + "; " + name + ": " + why);
        break;
      }
      const Vector qn = engine->q(), qdn = engine->qd();
      for (int i = 0; i < qn.size() && !b.found; ++i) {
        const std::string j = std::to_string(i + 1);
        if (!std::isfinite(qn[i]))
          mark("q" + j, "non-finite",
               "the engine returned q" + j + " = " + std::to_string(qn[i]) + " silently");
        else if (!std::isfinite(qdn[i]))
          mark("qd" + j, "non-finite",
               "the engine returned qd" + j + " = " + std::to_string(qdn[i]) + " silently");
      }
      if (b.found) break;
      q_before = q, qd_before = qd;
      q = qn, qd = qdn;
      record(k, q, qd);
      const auto [name, v] = largest(q, qd);
      if (std::abs(v) > runaway_)
        mark(name, "ran away",
             "|" + name + "| = " + caption_number(std::abs(v)) + " > " + caption_number(runaway_));
    }
    Json out{{"metrics",
              {{"blowup_missed", b.found ? 0 : 1},
               {"blowup_step", b.found ? Json(b.step) : Json(nullptr)},
               {"blowup_time", b.found ? Json(b.time) : Json(nullptr)}}},
             {"unsupported", Json::object()},
             {"series", {{"t", t}, {"q_max_abs", q_max}, {"qd_max_abs", qd_max}}}};
    if (b.found) {
      out["blowup"] = {{"step", b.step}, {"time", b.time}, {"quantity", b.quantity}, {"how", b.how}};
      out["notes"] =
          Json::array({"blew up at step " + std::to_string(b.step) + " (t = " + caption_number(b.time) +
                       " s): " + b.quantity + " " + b.how + " (" + b.detail + ")"});
    } else {
      out["notes"] = Json::array({"no blow-up in " + std::to_string(steps_) + " steps: the engine returned " +
                                  "bounded numbers (largest |q|, |qd| " +
                                  caption_number(largest(q, qd).second) + ") as if nothing happened"});
    }
    return out;
  }

  Json figures(const SuiteModel&) const override {
    Json f = curves_figure("divergence", "largest joint rate until the blow-up", "t", "qd_max_abs",
                           "time t (s)", "max_i |qd_i| (rad/s)",
                           "The largest joint rate against time, up to the last finite state each engine "
                           "returned; the curve ends where the blow-up was detected (runaway bound " +
                               caption_number(runaway_) + ").");
    f["abs_y"] = true;
    return Json::array({f});
  }

 private:
  JointValues q0_, qd0_, torque_;
  double dt_;
  int steps_;
  double runaway_;
};

ScenarioType make_divergence_type() {
  ScenarioType t;
  t.name = "divergence";
  t.summary = "drive the engine to blow up (huge torque or dt): the blow-up's step, time and quantity";
  t.example = "{torque: [1.0e9, 1.0e9, 1.0e9], dt: 1.0e-3, steps: 100}";
  t.metrics = {{"blowup_missed", "count", "1 when no blow-up was detected in `steps` steps, else 0"},
               {"blowup_step", "count", "the first step at which the blow-up was detected", false},
               {"blowup_time", "s", "that step's time, step · dt", false}};
  t.headline = "blowup_missed";
  t.parse = [](ScenarioInput& in) -> std::unique_ptr<Scenario> {
    JointValues q0 = in.joints("q0", 0.0);
    JointValues qd0 = in.joints("qd0", 0.0);
    JointValues torque = in.joints("torque", 0.0);
    const double dt = in.positive("dt", 1e-3);
    const int steps = in.count("steps", 1000);
    // [rad, rad/s] far beyond any physical motion of these arms (|qd| of
    // the committed scenarios stays below 100 rad/s) and far below overflow.
    const double runaway = in.positive("runaway", 1e6);
    return std::make_unique<Divergence>(std::move(q0), std::move(qd0), std::move(torque), dt, steps, runaway);
  };
  return t;
}

}  // namespace

const ScenarioType& divergence_scenario() {
  static const ScenarioType type = make_divergence_type();
  return type;
}

}  // namespace crossdyn::harness
