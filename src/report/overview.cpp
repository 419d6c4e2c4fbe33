#include "report/overview.hpp"

#include <algorithm>
#include <cmath>

#include "report/values.hpp"

namespace crossdyn::report {
namespace {

std::string str(const Json& j, const char* key, const std::string& fallback = "") {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return fallback;
  return j[key].is_string() ? j[key].get<std::string>() : brief(j[key]);
}

bool several(const Json& r) { return r.contains("models") && r["models"].size() > 1; }

// Worse first: a failure, then a pass the reference cannot resolve, then a
// skip, then a pass.
int rank(const std::string& status) {
  if (status == "fail") return 4;
  if (status == "unresolved") return 3;
  if (status == "skip" || status == "missing") return 1;
  if (status == "pass") return 2;
  return 0;
}

// How close a check came to its bound (measured / threshold), -1 without one.
double closeness(const Json& c) {
  const Json m = c.value("measured", Json()), t = c.value("threshold", Json());
  if (!m.is_number() || !t.is_number() || t.get<double>() == 0) return -1;
  return std::fabs(m.get<double>()) / t.get<double>();
}

}  // namespace

std::string scenario_heading(const Json& r, const Json& sc) {
  const std::string name = str(sc, "name", "scenario");
  const std::string label = several(r) ? name + " on " + str(sc, "model") : name;
  return label + " (" + str(sc.value("params", Json::object()), "type") + ")";
}

Table verdict_matrix(const Json& r) {
  Table t;
  t.compact = true;
  t.header = {"engine"};
  const bool many = several(r);
  for (const Json& sc : r["scenarios"])
    t.header.push_back(many ? str(sc, "name") + " · " + str(sc, "model") : str(sc, "name"));
  for (const Json& e : r["engines"]) {
    const std::string label = str(e, "label");
    std::vector<Cell> row{{label}};
    bool any = false;
    for (const Json& sc : r["scenarios"]) {
      const Json* worst = nullptr;
      int checks = 0;
      for (const Json& c : r["checks"]) {
        if (str(c, "engine") != label || str(c, "scenario") != str(sc, "name") ||
            (c.contains("model") && str(c, "model") != str(sc, "model")))
          continue;
        ++checks;
        if (!worst) {
          worst = &c;
          continue;
        }
        const int a = rank(str(c, "status")), b = rank(str(*worst, "status"));
        if (a > b || (a == b && closeness(c) > closeness(*worst))) worst = &c;
      }
      if (!worst) {
        row.push_back({"—", Mark::none, "not run on this scenario"});
        continue;
      }
      any = true;
      const std::string status = str(*worst, "status"), metric = str(*worst, "metric");
      std::string text, note;
      if (closeness(*worst) >= 0) {
        text = short_number(worst->value("measured", Json())) + " / " +
               short_number(worst->value("threshold", Json()));
        note = status + ": " + metric + " = " + short_number(worst->value("measured", Json())) +
               " against a bound of " + short_number(worst->value("threshold", Json())) + " (" +
               (status == "pass" ? "the closest to its bound of " : "the worst of ") +
               std::to_string(checks) + " checks)";
      } else {
        text = status == "pass" ? "ran" : status;
        note = status + ": " + metric;
      }
      if (!str(*worst, "reason").empty()) note += " — " + str(*worst, "reason");
      row.push_back({text, mark_of(status), note, scenario_heading(r, sc)});
    }
    if (any) t.rows.push_back(row);
  }
  return t;
}

const std::vector<std::pair<std::string, std::string>>& headline_figures() {
  static const std::vector<std::pair<std::string, std::string>> k = {{"inverse_dynamics", "torque_terms"},
                                                                     {"free_swing", "error"},
                                                                     {"free_swing", "energy_drift"},
                                                                     {"timestep_sweep", "speed_accuracy"}};
  return k;
}

Table defaults_table(const Json& r) {
  std::vector<const Json*> engines;
  for (const Json& e : r["engines"])
    if (e.contains("info") && e["info"].contains("settings") && e["info"]["settings"].is_array())
      engines.push_back(&e);
  std::vector<std::string> names;
  for (const Json* e : engines)
    for (const Json& s : (*e)["info"]["settings"])
      if (std::find(names.begin(), names.end(), str(s, "name")) == names.end())
        names.push_back(str(s, "name"));
  std::vector<std::vector<Cell>> changed, same;
  for (const std::string& name : names) {
    std::vector<Cell> row{{name}};
    bool any = false;
    for (const Json* e : engines) {
      Cell cell{"—", Mark::na, "not a setting of this engine"};
      for (const Json& s : (*e)["info"]["settings"]) {
        if (str(s, "name") != name) continue;
        const std::string used = tidy_numbers(str(s, "value")), def = tidy_numbers(str(s, "engine_default"));
        const bool over =
            overridden_by_value(str(s, "value"), str(s, "engine_default"), s.value("overridden", false));
        any |= over;
        cell = over ? Cell{used + " (default " + def + ")", Mark::overridden, str(s, "note")}
                    : Cell{used, Mark::none, str(s, "note")};
      }
      row.push_back(cell);
    }
    (any ? changed : same).push_back(row);
  }
  Table t;
  t.header = {"setting"};
  for (const Json* e : engines) t.header.push_back(str(*e, "label"));
  t.rows = changed;
  t.rows.insert(t.rows.end(), same.begin(), same.end());
  return t;
}

}  // namespace crossdyn::report
