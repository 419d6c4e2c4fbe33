#include "results/causes.hpp"

#include <cmath>
#include <cstdio>
#include <set>

namespace crossdyn::results {
namespace {

std::string s_of(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

// One engine on one model: its metrics and checks, by scenario type.
struct View {
  const Json& r;
  std::string engine, model;
  bool float32 = false;

  // The run of the first entry of `type` on the model, or null.
  const Json* run(const std::string& type) const {
    for (const Json& sc : r["scenarios"]) {
      if (s_of(sc, "model") != model || s_of(sc.value("params", Json::object()), "type") != type) continue;
      for (const Json& run : sc["runs"])
        if (s_of(run, "engine") == engine && s_of(run, "status") == "ok") return &run;
    }
    return nullptr;
  }
  double metric(const std::string& type, const std::string& m) const {
    const Json* x = run(type);
    if (!x || !x->contains("metrics") || !(*x)["metrics"].contains(m) || !(*x)["metrics"][m].is_number())
      return NAN;
    return (*x)["metrics"][m].get<double>();
  }
  // The check's status for (scenario type, metric), "" without one.
  std::string status(const std::string& type, const std::string& m) const {
    for (const Json& sc : r["scenarios"]) {
      if (s_of(sc, "model") != model || s_of(sc.value("params", Json::object()), "type") != type) continue;
      for (const Json& c : r["checks"])
        if (s_of(c, "engine") == engine && s_of(c, "model") == model &&
            s_of(c, "scenario") == s_of(sc, "name") && s_of(c, "metric") == m)
          return s_of(c, "status");
    }
    return "";
  }
  // true agrees, false disagrees; nullopt-like: measured nothing -> false for both below.
  bool agrees(const std::string& m) const {
    const std::string st = status("inverse_dynamics", m);
    if (st == "pass" || st == "unresolved") return true;
    if (st == "fail") return false;
    const double v = metric("inverse_dynamics", m);
    return std::isfinite(v) && v <= (float32 ? 1e-4 : 1e-9);
  }
  bool disagrees(const std::string& m) const {
    const std::string st = status("inverse_dynamics", m);
    if (st == "fail") return true;
    if (st == "pass" || st == "unresolved") return false;
    const double v = metric("inverse_dynamics", m);
    return std::isfinite(v) && v > (float32 ? 1e-4 : 1e-9);
  }
};

}  // namespace

std::vector<Cause> likely_causes(const Json& r) {
  std::vector<Cause> out;
  // Engine x model pairs with a failed check.
  std::set<std::pair<std::string, std::string>> failing;
  for (const Json& c : r["checks"])
    if (s_of(c, "status") == "fail") failing.insert({s_of(c, "engine"), s_of(c, "model")});
  for (const auto& pair : failing) {
    // Named copies, not a structured binding: clang 14 (the sanitizer tree)
    // cannot capture a binding in the lambda below.
    const std::string& engine = pair.first;
    const std::string& model = pair.second;
    View v{r, engine, model};
    for (const Json& e : r["engines"])
      if (s_of(e, "label") == engine)
        v.float32 = s_of(e.value("info", Json::object()), "precision") == "float32";
    auto add = [&](const char* rule, const std::string& text) { out.push_back({engine, model, rule, text}); };
    const double M = v.metric("inverse_dynamics", "mass_matrix_max_rel"),
                 G = v.metric("inverse_dynamics", "gravity_max_rel"),
                 C = v.metric("inverse_dynamics", "coriolis_max_rel"),
                 B = v.metric("inverse_dynamics", "bias_max_rel"),
                 T = v.metric("inverse_dynamics", "torque_max_rel");
    if (v.disagrees("mass_matrix_max_rel") && v.agrees("gravity_max_rel"))
      add("inertia",
          "the mass matrix differs (" + num(M) + " relative) while gravity agrees (" + num(G) +
              "): masses and centres of mass are right, so a moment of inertia (or its axes) is wrong");
    else if (v.agrees("mass_matrix_max_rel") && v.agrees("gravity_max_rel") &&
             (v.disagrees("coriolis_max_rel") || v.disagrees("bias_max_rel")))
      add("velocity-dependent force",
          "only the velocity-dependent terms differ (Coriolis " + num(C) + ", bias " + num(B) +
              " relative; M " + num(M) + " and G " + num(G) +
              " agree): a velocity-dependent force the model does not have acts inside the dynamics, such as "
              "damping (Bullet's default link damping acts in the forward dynamics its derived inverse "
              "dynamics "
              "uses)");
    // Trajectory checks failing with the dynamics right.
    if (v.agrees("torque_max_rel")) {
      std::string failed;
      for (const Json& c : r["checks"]) {
        if (s_of(c, "engine") != engine || s_of(c, "model") != model || s_of(c, "status") != "fail") continue;
        const std::string m = s_of(c, "metric");
        if (m.find("trajectory") == std::string::npos && m.find("energy") == std::string::npos &&
            m.find("momentum") == std::string::npos)
          continue;
        failed += (failed.empty() ? "" : ", ") + s_of(c, "scenario") + " " + m + " " +
                  (c["measured"].is_number() ? num(c["measured"].get<double>()) : "-");
      }
      if (!failed.empty())
        add("stepping",
            "inverse dynamics agrees (torque " + num(T) + " relative) but the trajectories do not (" +
                failed +
                "): the step loses or adds what the dynamics does not: damping applied in the step, or "
                "a velocity clamp (Bullet's max_coordinate_velocity)");
    }
    const double p = v.metric("timestep_sweep", "convergence_order"),
                 q = v.metric("timestep_sweep", "expected_order");
    if (std::isfinite(p) && std::isfinite(q) && q >= 3 && p < q - 1.5)
      add("order", "the error falls with order " + num(p) + " where the engine declares " + num(q) +
                       ": forces held over the step (evaluated once, not at each stage)");
  }
  return out;
}

}  // namespace crossdyn::results
