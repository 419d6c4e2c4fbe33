#include "report/overview.hpp"

#include <algorithm>
#include <cmath>

#include "report/values.hpp"

namespace crossdyn::report {
namespace {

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
  const std::string name = field_text(sc, "name", "scenario");
  const std::string label = several(r) ? name + " on " + field_text(sc, "model") : name;
  return label + " (" + field_text(sc.value("params", Json::object()), "type") + ")";
}

Table verdict_matrix(const Json& r) {
  Table t;
  t.compact = true;
  t.header = {"engine"};
  const bool many = several(r);
  for (const Json& sc : r["scenarios"])
    t.header.push_back(many ? field_text(sc, "name") + " · " + field_text(sc, "model")
                            : field_text(sc, "name"));
  for (const Json& e : r["engines"]) {
    const std::string label = field_text(e, "label");
    std::vector<Cell> row{{label}};
    bool any = false;
    for (const Json& sc : r["scenarios"]) {
      const Json* worst = nullptr;
      int checks = 0;
      for (const Json& c : r["checks"]) {
        if (field_text(c, "engine") != label || field_text(c, "scenario") != field_text(sc, "name") ||
            (c.contains("model") && field_text(c, "model") != field_text(sc, "model")))
          continue;
        ++checks;
        if (!worst) {
          worst = &c;
          continue;
        }
        const int a = rank(field_text(c, "status")), b = rank(field_text(*worst, "status"));
        if (a > b || (a == b && closeness(c) > closeness(*worst))) worst = &c;
      }
      if (!worst) {
        row.push_back({"—", Mark::none, "not run on this scenario"});
        continue;
      }
      any = true;
      const std::string status = field_text(*worst, "status"), metric = field_text(*worst, "metric");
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
      if (!field_text(*worst, "reason").empty()) note += " — " + field_text(*worst, "reason");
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
      if (std::find(names.begin(), names.end(), field_text(s, "name")) == names.end())
        names.push_back(field_text(s, "name"));
  std::vector<std::vector<Cell>> changed, same;
  for (const std::string& name : names) {
    std::vector<Cell> row{{name}};
    bool any = false;
    for (const Json* e : engines) {
      Cell cell{"—", Mark::na, "not a setting of this engine"};
      for (const Json& s : (*e)["info"]["settings"]) {
        if (field_text(s, "name") != name) continue;
        const std::string used = tidy_numbers(field_text(s, "value")),
                          def = tidy_numbers(field_text(s, "engine_default"));
        const bool over = overridden_by_value(field_text(s, "value"), field_text(s, "engine_default"),
                                              s.value("overridden", false));
        any |= over;
        cell = over ? Cell{used + " (default " + def + ")", Mark::overridden, field_text(s, "note")}
                    : Cell{used, Mark::none, field_text(s, "note")};
      }
      row.push_back(cell);
    }
    (any ? changed : same).push_back(row);
  }
  Table t;
  t.header = {"setting"};
  for (const Json* e : engines) t.header.push_back(field_text(*e, "label"));
  t.rows = changed;
  t.rows.insert(t.rows.end(), same.begin(), same.end());
  return t;
}

}  // namespace crossdyn::report
