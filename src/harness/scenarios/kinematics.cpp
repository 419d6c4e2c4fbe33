// kinematics: K seeded random joint states; the engine's tip position
// p_{N+1}(q) and 6 x N geometric tip Jacobian against the analytic forward
// kinematics (docs/conventions.md, "Spatial arms"; docs/metrics.md,
// "Kinematics"). An engine that offers neither reports both unsupported,
// with its own reason.
#include "harness/kinematics.hpp"
#include "harness/figure_spec.hpp"
#include "harness/metrics.hpp"
#include "harness/random_states.hpp"
#include "harness/scenario.hpp"

namespace crossdyn::harness {
namespace {

class Kinematics final : public Scenario {
 public:
  Kinematics(int states, std::uint64_t seed) : states_(states), seed_(seed) {}

  Json params(const SuiteModel&) const override { return {{"states", states_}, {"seed", seed_}}; }
  Json param_units() const override { return {{"states", "count"}, {"seed", ""}}; }

  Json run(const RunContext& ctx) const override {
    const Arm& arm = ctx.model.arm;
    auto engine = ctx.make(arm, 1e-3);
    const Capabilities caps = engine->capabilities();
    const analytic::Lagrangian model(arm);
    RandomStates draw(seed_, arm.dof());
    double position = 0.0;  // max |p − p_ref| [m]
    ErrorStats jacobian;
    Json columns{{"state", Json::array()}, {"tip_position", Json::array()}, {"tip_jacobian", Json::array()}};
    for (int k = 0; k < states_; ++k) {
      const Eigen::VectorXd q = draw.angles();
      Json p = nullptr, j = nullptr;
      if (caps.tip_position.offered()) {
        const double d = (engine->tip_position(q) - tip_position(model, q)).norm();
        position = std::max(position, d);
        p = d;
      }
      if (caps.tip_jacobian.offered()) j = jacobian.add(engine->tip_jacobian(q), tip_jacobian(model, q));
      columns["state"].push_back(k);
      columns["tip_position"].push_back(p);
      columns["tip_jacobian"].push_back(j);
    }
    Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}, {"series", columns}};
    if (caps.tip_position.offered())
      out["metrics"]["tip_position_max_abs"] = position;
    else
      out["unsupported"]["tip_position_max_abs"] = caps.tip_position.how;
    for (const char* m : {"tip_jacobian_max_abs", "tip_jacobian_max_rel"})
      if (!caps.tip_jacobian.offered()) out["unsupported"][m] = caps.tip_jacobian.how;
    if (caps.tip_jacobian.offered()) {
      out["metrics"]["tip_jacobian_max_abs"] = jacobian.max_abs;
      out["metrics"]["tip_jacobian_max_rel"] = jacobian.max_rel();
    }
    return out;
  }

  Json figures(const SuiteModel&) const override {
    const std::string over = std::to_string(states_) + " random states (seed " + std::to_string(seed_) + ")";
    Json bars = bars_figure("tip", "tip against the analytic forward kinematics",
                            {{"tip position (m)", "tip_position_max_abs"},
                             {"tip Jacobian (m/rad; angular rows 1)", "tip_jacobian_max_abs"}},
                            "quantity compared (unit in its label)",
                            "largest error over the states (m; Jacobian entries m/rad or 1)",
                            "Largest distance between the engine's tip and the analytic one, and largest "
                            "entry error of the 6 x N tip Jacobian, over " +
                                over +
                                ", one bar per engine. A missing bar is a quantity the engine does not "
                                "offer (n/a in the table).");
    Json per_state =
        curves_figure("tip_per_state", "tip distance at each state", "state", "tip_position", "state (index)",
                      "|p_tip − p_tip,analytic| (m)",
                      "Distance between the engine's tip and the analytic one at each of the " + over + ".");
    per_state["points"] = true;
    return Json::array({bars, per_state});
  }

 private:
  int states_;
  std::uint64_t seed_;
};

ScenarioType make_kinematics_type() {
  ScenarioType t;
  t.name = "kinematics";
  t.summary = "K seeded random states; tip position and 6 x N tip Jacobian against the analytic kinematics";
  t.example = "{states: 5, seed: 3}";
  t.metrics = {
      {"tip_position_max_abs", "m", "max over states of |p_tip − p_tip,ref|"},
      {"tip_jacobian_max_abs", "m/rad", "max over states and entries of |J − J_ref| (angular rows: 1)"},
      {"tip_jacobian_max_rel", "1", "tip_jacobian_max_abs / max over states and entries of |J_ref|"}};
  t.headline = "tip_position_max_abs";
  t.table = Json::array(
      {{{"title", "tip position (m): max distance"}, {"metrics", Json::array({"tip_position_max_abs"})}},
       {{"title", "tip Jacobian (m/rad): max abs (max rel)"},
        {"metrics", Json::array({"tip_jacobian_max_abs", "tip_jacobian_max_rel"})}}});
  t.parse = [](ScenarioInput& in) -> std::unique_ptr<Scenario> {
    const int states = in.count("states", 50);
    const std::uint64_t seed = in.seed("seed", 1);
    return std::make_unique<Kinematics>(states, seed);
  };
  return t;
}

}  // namespace

const ScenarioType& kinematics_scenario() {
  static const ScenarioType type = make_kinematics_type();
  return type;
}

}  // namespace crossdyn::harness
