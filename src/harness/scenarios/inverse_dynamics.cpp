// inverse_dynamics: K seeded random states; the engine's torque τ, mass
// matrix M, bias C q̇ + G, gravity G = bias(q, 0) and Coriolis bias − G
// against the analytic model's (docs/metrics.md, "Torques and dynamics
// terms"). Terms the engine does not offer are unsupported, with its reason.
#include "analytic/lagrangian.hpp"
#include "harness/figure_spec.hpp"
#include "harness/metrics.hpp"
#include "harness/random_states.hpp"
#include "harness/scenario.hpp"

namespace crossdyn::harness {
namespace {

using Vector = Eigen::VectorXd;

// Metric prefix, series column, unit, label in tables and plots.
struct Term {
  const char* metric;
  const char* column;
  const char* unit;
  const char* label;
};
const Term kTerms[] = {{"torque", "tau", "N·m", "tau (N·m)"},
                       {"mass_matrix", "mass_matrix", "kg·m²", "M (kg·m²)"},
                       {"bias", "bias", "N·m", "bias C·qd+G (N·m)"},
                       {"gravity", "gravity", "N·m", "G (N·m)"},
                       {"coriolis", "coriolis", "N·m", "Coriolis C·qd (N·m)"}};

class InverseDynamics final : public Scenario {
 public:
  InverseDynamics(int states, std::uint64_t seed) : states_(states), seed_(seed) {}

  Json params(const SuiteModel&) const override { return {{"states", states_}, {"seed", seed_}}; }
  Json param_units() const override { return {{"states", "count"}, {"seed", ""}}; }

  Json run(const RunContext& ctx) const override {
    const Arm& arm = ctx.model.arm;
    const int n = arm.dof();
    auto engine = ctx.make(arm, 1e-3);
    const Capabilities caps = engine->capabilities();
    const analytic::Lagrangian model(arm);
    RandomStates draw(seed_, n);
    ErrorStats tau, mass, bias, gravity, coriolis;
    Json columns{{"state", Json::array()}};
    for (const Term& t : kTerms) columns[t.column] = Json::array();
    for (int k = 0; k < states_; ++k) {
      const Vector q = draw.angles(), qd = draw.rates(), qdd = draw.accelerations();
      Json row{{"tau", nullptr},
               {"mass_matrix", nullptr},
               {"bias", nullptr},
               {"gravity", nullptr},
               {"coriolis", nullptr}};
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
      columns["state"].push_back(k);
      for (const Term& t : kTerms) columns[t.column].push_back(row[t.column]);
    }
    Json out{{"metrics", Json::object()}, {"unsupported", Json::object()}};
    auto put = [&](const char* term, const ErrorStats& st, const Capability& c) {
      const std::string t = term;
      if (!c.offered()) {
        for (const char* suffix : {"_max_abs", "_max_rel", "_rms_abs"})
          out["unsupported"][t + suffix] = c.how;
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
    out["series"] = columns;
    return out;
  }

  Json figures(const SuiteModel&) const override {
    std::vector<std::pair<std::string, std::string>> bars;
    for (const Term& t : kTerms) bars.push_back({t.label, std::string(t.metric) + "_max_abs"});
    return Json::array({bars_figure("torque_terms", "dynamics terms against the analytic model", bars,
                                    "term of tau = M(q) qdd + C(q,qd) qd + G(q)",
                                    "max abs error over the states (N·m; M in kg·m²)",
                                    "Largest absolute error of each term over " + std::to_string(states_) +
                                        " random states (seed " + std::to_string(seed_) +
                                        "), grouped by term, one bar per engine. A missing bar is a term the "
                                        "engine does not offer (n/a in the table).")});
  }

 private:
  int states_;
  std::uint64_t seed_;
};

ScenarioType make_inverse_dynamics_type() {
  ScenarioType t;
  t.name = "inverse_dynamics";
  t.summary = "K seeded random states; τ, M, bias, G, Coriolis against the analytic model";
  t.example = "{states: 5, seed: 3}";
  for (const Term& term : kTerms) {
    const std::string m = term.metric;
    t.metrics.push_back({m + "_max_abs", term.unit, "max over states and entries of |X − X_ref|"});
    t.metrics.push_back({m + "_max_rel", "1", "X_max_abs / max over states and entries of |X_ref|"});
    t.metrics.push_back({m + "_rms_abs", term.unit, "RMS over states and entries of X − X_ref"});
  }
  t.headline = "torque_max_rel";
  t.table = Json::array();
  for (const Term& term : kTerms)
    t.table.push_back({{"title", std::string(term.label) + ": max abs (max rel)"},
                       {"metrics", Json::array({std::string(term.metric) + "_max_abs",
                                                std::string(term.metric) + "_max_rel"})}});
  t.parse = [](ScenarioInput& in) -> std::unique_ptr<Scenario> {
    const int states = in.count("states", 50);
    const std::uint64_t seed = in.seed("seed", 1);
    return std::make_unique<InverseDynamics>(states, seed);
  };
  return t;
}

}  // namespace

const ScenarioType& inverse_dynamics_scenario() {
  static const ScenarioType type = make_inverse_dynamics_type();
  return type;
}

}  // namespace crossdyn::harness
