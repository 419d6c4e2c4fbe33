#include "report/content.hpp"

#include "report/overview.hpp"
#include "report/values.hpp"
#include "results/causes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace crossdyn::report {
namespace {

// The members of j[key] (an object), as copies: safe to loop over.
std::vector<std::pair<std::string, Json>> object_items(const Json& j, const char* key) {
  std::vector<std::pair<std::string, Json>> out;
  if (j.is_object() && j.contains(key) && j[key].is_object())
    for (auto it = j[key].begin(); it != j[key].end(); ++it) out.emplace_back(it.key(), it.value());
  return out;
}

double number_of(const Json& v) { return v.is_number() ? v.get<double>() : NAN; }

// The unit a scenario entry declares for one of its metrics or parameters.
std::string unit_in(const Json& sc, const std::string& key) {
  for (const Json& m : sc.value("metric_info", Json::array()))
    if (field_text(m, "name") == key) return field_text(m, "unit");
  const Json units = sc.value("param_units", Json::object());
  return units.contains(key) && units[key].is_string() ? units[key].get<std::string>() : "";
}

std::string with_unit(const std::string& key, const std::string& unit) {
  return unit.empty() ? key : key + " (" + unit + ")";
}

// The scenario entry `name` of `model` ("" matches any), or an empty object.
Json entry_of(const Json& r, const std::string& name, const std::string& model) {
  for (const Json& sc : r["scenarios"])
    if (field_text(sc, "name") == name && (model.empty() || field_text(sc, "model") == model)) return sc;
  return Json::object();
}

std::vector<std::string> model_names(const Json& r) {
  std::vector<std::string> out;
  for (const Json& m : r["models"]) out.push_back(field_text(m, "name"));
  return out;
}

// ---- summary ----------------------------------------------------------------

std::string check_line(const Json& c, bool several) {
  std::string line = field_text(c, "status") + ": " + field_text(c, "engine") + " · " +
                     (several ? field_text(c, "model") + " · " : std::string()) + field_text(c, "scenario") +
                     " · " + field_text(c, "metric");
  if (!c.value("threshold", Json()).is_null())
    line += " = " + short_number(c.value("measured", Json())) + " (threshold " +
            short_number(c["threshold"]) + ")";
  if (!field_text(c, "reason").empty()) line += " — " + field_text(c, "reason");
  return line;
}

// The failed and unresolved checks, one line each (under the overview).
void summary(Document& doc, const Json& r) {
  const bool several = several_models(r);
  std::vector<std::string> bad;
  for (const Json& c : r["checks"]) {
    const std::string status = field_text(c, "status");
    if (status == "fail" || status == "unresolved") bad.push_back(check_line(c, several));
  }
  if (!bad.empty()) {
    doc.heading(3, "Failed and unresolved checks");
    doc.list(bad);
  }
  std::vector<std::string> causes;
  for (const results::Cause& c : results::likely_causes(r))
    causes.push_back(c.engine + " on " + c.model + " (" + c.rule + "): " + c.text);
  if (!causes.empty()) {
    doc.heading(3, "Likely causes");
    doc.paragraph("Derived from the measured figures by rules (docs/results-format.md, \"Likely causes\").");
    doc.list(causes);
  }
}

// Engine x (scenario, metric) checks of one model.
void model_checks(Document& doc, const Json& r, const std::string& model, bool several) {
  doc.heading(3, several ? "Checks on " + model : "Checks");
  std::vector<std::string> engines;
  for (const Json& e : r["engines"]) engines.push_back(field_text(e, "label"));
  std::vector<std::pair<std::string, std::string>> columns;  // (scenario, metric)
  std::vector<const Json*> checks;
  for (const Json& c : r["checks"]) {
    if (c.contains("model") && field_text(c, "model") != model) continue;
    checks.push_back(&c);
    const std::string engine = field_text(c, "engine");
    if (std::find(engines.begin(), engines.end(), engine) == engines.end()) engines.push_back(engine);
    if (field_text(c, "metric") == "completed") continue;
    const std::pair<std::string, std::string> col{field_text(c, "scenario"), field_text(c, "metric")};
    if (std::find(columns.begin(), columns.end(), col) == columns.end()) columns.push_back(col);
  }
  Table t;
  t.header = {"engine", "runs completed"};
  for (const auto& [sc, m] : columns)
    t.header.push_back(sc + ": " + with_unit(m, unit_in(entry_of(r, sc, model), m)));
  for (const std::string& e : engines) {
    std::vector<Cell> row{{e}};
    int runs = 0, done = 0, failed = 0;
    std::string why;
    std::vector<Cell> cells(columns.size(), Cell{""});
    for (const Json* c : checks) {
      if (field_text(*c, "engine") != e) continue;
      const std::string status = field_text(*c, "status");
      if (field_text(*c, "metric") == "completed") {
        ++runs;
        done += status == "pass";
        if (status == "fail")
          ++failed,
              why += (why.empty() ? "" : "; ") + field_text(*c, "scenario") + ": " + field_text(*c, "reason");
        continue;
      }
      const auto it = std::find(columns.begin(), columns.end(),
                                std::pair{field_text(*c, "scenario"), field_text(*c, "metric")});
      const std::string text = short_number(c->value("measured", Json())) + " / ≤ " +
                               short_number(c->value("threshold", Json())) + " " + status;
      cells[static_cast<std::size_t>(it - columns.begin())] = {text, mark_of(status),
                                                               field_text(*c, "reason")};
    }
    if (runs == 0) continue;
    row.push_back({std::to_string(done) + "/" + std::to_string(runs),
                   failed ? Mark::fail : (done == runs ? Mark::pass : Mark::skip), why});
    row.insert(row.end(), cells.begin(), cells.end());
    t.rows.push_back(row);
  }
  doc.paragraph(
      "Each cell is measured / threshold and the verdict; \"unresolved\" means the engine's error is within "
      "3× "
      "the reference's own error, so the reference cannot tell it from zero.");
  if (columns.empty())
    doc.paragraph(
        "No thresholds are set here, so the only checks are that every run completed; the tables and plots "
        "below give the numbers.");
  doc.table(t);
}

// ---- setup ------------------------------------------------------------------

void setup(Document& doc, const Json& r) {
  doc.heading(2, "Setup");
  doc.heading(3, "Engines");
  Table engines;
  engines.header = {"engine",      "library",    "version", "precision",
                    "coordinates", "integrator", "order",   "matched analytic integrator",
                    "options"};
  std::vector<std::string> caps_keys;
  for (const Json& e : r["engines"]) {
    const Json info = e.value("info", Json::object());
    if (!e.value("available", false)) {
      // An engine that refused the arm (unsupported) or is allowed to be
      // missing is greyed; one that failed to start, or is missing without
      // leave, is a failure.
      const std::string status = field_text(e, "status", "missing");
      const bool excused =
          status == "unsupported" || (status == "missing" && e.value("missing_allowed", false));
      engines.rows.push_back({{field_text(e, "label")},
                              {status + ": " + field_text(e, "reason"), excused ? Mark::skip : Mark::fail}});
      continue;
    }
    engines.rows.push_back({{field_text(e, "label")},
                            {field_text(info, "library")},
                            {field_text(info, "version")},
                            {field_text(info, "precision")},
                            {field_text(info, "coordinates")},
                            {field_text(info, "integrator")},
                            {field_text(info, "integrator_order")},
                            {field_text(info, "matched_integrator", "none")},
                            {e.value("options", Json::object()).empty() ? "" : brief(e["options"])}});
    for (const auto& [key, value] : object_items(e, "capabilities"))
      if (std::find(caps_keys.begin(), caps_keys.end(), key) == caps_keys.end()) caps_keys.push_back(key);
  }
  for (auto& row : engines.rows) row.resize(engines.header.size());
  doc.table(engines);

  if (!caps_keys.empty()) {
    doc.heading(3, "Capabilities");
    doc.paragraph(
        "native: the engine computes it; derived: crossdyn computes it from what the engine offers; none: "
        "not offered (n/a in the scenario tables). Hover a cell in the HTML report for how.");
    Table caps;
    caps.header = {"engine"};
    for (const std::string& k : caps_keys) caps.header.push_back(k);
    for (const Json& e : r["engines"]) {
      if (!e.value("available", false)) continue;
      std::vector<Cell> row{{field_text(e, "label")}};
      for (const std::string& k : caps_keys) {
        const Json c = e["capabilities"].value(k, Json::object());
        const std::string support = field_text(c, "support", "—");
        row.push_back({support, support == "none" ? Mark::na : Mark::none, field_text(c, "how")});
      }
      caps.rows.push_back(row);
    }
    doc.table(caps);
  }

  doc.heading(3, "Defaults audit");
  doc.paragraph(
      "Every setting that changes the physics: what crossdyn used, per engine, and \"(default X)\" where "
      "that differs from the engine's own default X, compared as numbers (so 0 0 0 against a default of 0 "
      "is the default). Settings some engine overrides come first; settings every engine leaves at its "
      "default are at the end. Numbers are in the shortest form that reads back exactly. Hover a cell in "
      "the HTML report for why.");
  doc.collapsed_table("Defaults audit: a row per setting, a column per engine", defaults_table(r));
}

// ---- models -----------------------------------------------------------------

// "z", "x", "y", or "[kx, ky, kz]".
std::string axis_text(const Json& axis) {
  if (!axis.is_array() || axis.size() != 3) return "z";
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    bool unit = true;
    for (int j = 0; j < 3; ++j) unit &= number_of(axis[j]) == (j == k ? 1.0 : 0.0);
    if (unit) return names[k];
  }
  return brief(axis);
}

void model_table(Document& doc, const Json& m) {
  const Json links = m.value("links", Json::array());
  std::string axes;
  for (const Json& l : links) axes += (axes.empty() ? "" : ", ") + axis_text(l.value("axis", Json()));
  const bool planar = m.value("planar", true);
  doc.paragraph(
      "Arm " + field_text(m, "name") + " (" + field_text(m, "file") + "): " + std::to_string(links.size()) +
      " links, " +
      (planar ? "revolute joints about +z, moving in the x-y plane."
              : "spatial: joint axes " + axes + " (each in its link's frame).") +
      " Gravity " + field_text(m, "gravity") + " m/s². Energy scale " +
      short_number(m.value("energy_scale", Json())) +
      " J (potential energy of the arm pointing straight up; drifts are relative to it unless a figure "
      "says otherwise).");
  Table t;
  t.header = {"link",
              "length a (m)",
              "width w (m)",
              "height h (m)",
              "mass m (kg)",
              "damping (N·m·s/rad)",
              "joint axis k",
              "Ixx about COM (kg·m²)",
              "Iyy about COM (kg·m²)",
              "Izz about COM (kg·m²)"};
  int i = 1;
  for (const Json& l : links)
    t.rows.push_back({{std::to_string(i++)},
                      {brief(l.value("length", Json()))},
                      {brief(l.value("width", Json()))},
                      {brief(l.value("height", Json()))},
                      {brief(l.value("mass", Json()))},
                      {brief(l.value("damping", Json()))},
                      {axis_text(l.value("axis", Json()))},
                      {brief(l.value("ixx", Json()))},
                      {brief(l.value("iyy", Json()))},
                      {brief(l.value("izz", Json()))}});
  doc.table(t);
}

// Engines that did not start on this model (when they did on another).
void model_starts(Document& doc, const Json& r, const std::string& model) {
  std::vector<std::string> lines;
  for (const Json& e : r["engines"])
    for (const Json& b : e.value("by_model", Json::array()))
      if (field_text(b, "model") == model && field_text(b, "status") != "ok" && e.value("available", false))
        lines.push_back(field_text(e, "label") + ": " + field_text(b, "status") + " — " +
                        field_text(b, "reason"));
  if (lines.empty()) return;
  doc.paragraph("Engines that did not start on " + model + ":");
  doc.list(lines);
}

// Engine x scenario, the headline metric of each scenario.
void at_a_glance(Document& doc, const Json& r, const std::string& model) {
  std::vector<const Json*> entries;
  for (const Json& sc : r["scenarios"])
    if (field_text(sc, "model", model) == model && !field_text(sc, "headline").empty())
      entries.push_back(&sc);
  if (entries.empty()) return;
  doc.heading(3, "At a glance");
  doc.paragraph(
      "The headline figure of each scenario (its metric and unit in the column header); the sections "
      "below give every metric.");
  Table t;
  t.header = {"engine"};
  for (const Json* sc : entries) {
    const std::string h = field_text(*sc, "headline");
    t.header.push_back(field_text(*sc, "name") + ": " + with_unit(h, unit_in(*sc, h)));
  }
  for (const Json& e : r["engines"]) {
    const std::string label = field_text(e, "label");
    std::vector<Cell> row{{label}};
    bool any = false;
    for (const Json* sc : entries) {
      const std::string h = field_text(*sc, "headline");
      Cell cell{"—"};
      for (const Json& run : (*sc)["runs"]) {
        if (field_text(run, "engine") != label) continue;
        any = true;
        const Json metrics = run.value("metrics", Json::object()),
                   unsupported = run.value("unsupported", Json::object());
        if (field_text(run, "status") != "ok")
          cell = {field_text(run, "status"),
                  field_text(run, "status") == "unsupported" || field_text(run, "status") == "missing"
                      ? Mark::skip
                      : Mark::fail,
                  field_text(run, "reason")};
        else if (unsupported.contains(h))
          cell = {"n/a", Mark::na, field_text(unsupported, h.c_str())};
        else if (metrics.contains(h))
          cell = {short_number(metrics[h])};
      }
      row.push_back(cell);
    }
    if (any) t.rows.push_back(row);
  }
  doc.table(t);
}

// ---- scenarios --------------------------------------------------------------

std::string params_text(const Json& sc) {
  const Json p = sc.value("params", Json::object());
  std::string s;
  for (auto it = p.begin(); it != p.end(); ++it) {
    const std::string u = unit_in(sc, it.key());
    s += (s.empty() ? "" : "; ") + it.key() + " = " + brief(*it) +
         (u.empty() || u == "1" || u == "count" ? "" : " " + u);
  }
  return s;
}

Cell status_cell(const Json& run) {
  const std::string status = field_text(run, "status");
  return {status,
          status == "ok" ? Mark::none
                         : (status == "unsupported" || status == "missing" ? Mark::skip : Mark::fail),
          field_text(run, "reason")};
}

// Columns from the entry's "table" spec: "m" or "m (m2)" per cell.
Table spec_table(const Json& sc) {
  Table t;
  t.header = {"engine", "status"};
  const Json spec = sc["table"];
  for (const Json& col : spec) t.header.push_back(field_text(col, "title"));
  for (const Json& run : sc["runs"]) {
    std::vector<Cell> row{{field_text(run, "engine")}, status_cell(run)};
    const Json metrics = run.value("metrics", Json::object()),
               unsupported = run.value("unsupported", Json::object());
    for (const Json& col : spec) {
      const Json ms = col.value("metrics", Json::array());
      const std::string first = ms.empty() ? "" : ms[0].get<std::string>();
      if (unsupported.contains(first))
        row.push_back({"n/a", Mark::na, field_text(unsupported, first.c_str())});
      else if (metrics.contains(first)) {
        std::string text = short_number(metrics[first]);
        for (std::size_t k = 1; k < ms.size(); ++k)
          text += " (" + short_number(metrics.value(ms[k].get<std::string>(), Json())) + ")";
        row.push_back({text});
      } else {
        row.push_back({"—"});
      }
    }
    t.rows.push_back(row);
  }
  return t;
}

// One column per metric measured (or declared unsupported) by some run, in
// the order of the entry's metric_info.
Table metrics_table(const Json& sc) {
  std::vector<std::string> seen;
  for (const Json& run : sc["runs"])
    for (const char* part : {"metrics", "unsupported"})
      for (const auto& [key, value] : object_items(run, part))
        if (std::find(seen.begin(), seen.end(), key) == seen.end()) seen.push_back(key);
  std::vector<std::string> keys;
  for (const Json& m : sc.value("metric_info", Json::array()))
    if (std::find(seen.begin(), seen.end(), field_text(m, "name")) != seen.end())
      keys.push_back(field_text(m, "name"));
  for (const std::string& k : seen)
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  Table t;
  t.header = {"engine", "status"};
  for (const std::string& k : keys) t.header.push_back(with_unit(k, unit_in(sc, k)));
  for (const Json& run : sc["runs"]) {
    std::vector<Cell> row{{field_text(run, "engine")}, status_cell(run)};
    const Json metrics = run.value("metrics", Json::object()),
               unsupported = run.value("unsupported", Json::object());
    for (const std::string& k : keys) {
      if (unsupported.contains(k))
        row.push_back({"n/a", Mark::na, field_text(unsupported, k.c_str())});
      else if (metrics.contains(k))
        row.push_back({short_number(metrics[k])});
      else
        row.push_back({"—"});
    }
    t.rows.push_back(row);
  }
  return t;
}

// Why cells are n/a, and the runs' notes, one line per engine and reason.
std::vector<std::string> notes(const Json& sc) {
  std::vector<std::string> out;
  for (const Json& run : sc["runs"]) {
    const std::string e = field_text(run, "engine");
    if (field_text(run, "status") != "ok" && !field_text(run, "reason").empty())
      out.push_back(e + ": " + field_text(run, "status") + " — " + field_text(run, "reason"));
    std::map<std::string, std::vector<std::string>> by_reason;
    for (const auto& [key, value] : object_items(run, "unsupported"))
      by_reason[value.is_string() ? value.get<std::string>() : value.dump()].push_back(key);
    for (const auto& [reason, metrics] : by_reason) {
      std::string list;
      for (const std::string& m : metrics) list += (list.empty() ? "" : ", ") + m;
      out.push_back(e + ": n/a " + list + " — " + reason);
    }
    for (const Json& n : run.value("notes", Json::array())) out.push_back(e + ": " + brief(n));
  }
  return out;
}

// A scenario's plots as figures: the panels of one figure spec together.
struct NamedFigure {
  std::string name, title;  // the spec's name, its title
  Figure figure;
};

std::vector<NamedFigure> figure_blocks(const ScenarioFigures& figures) {
  std::vector<NamedFigure> out;
  for (const Plot& p : figures.plots) {
    if (out.empty() || out.back().name != p.figure || p.panel.empty()) {
      std::string title = p.title;
      if (!p.panel.empty()) title = title.substr(0, title.rfind(" — "));
      out.push_back({p.figure, title, Figure{title, p.caption, {}, {}, {}}});
      if (!p.panel.empty())
        out.back().figure.caption += " One panel per engine family (" + std::to_string(kMaxCurves) +
                                     " engines at most in each), so every curve can be told apart.";
    }
    Figure& f = out.back().figure;
    f.images.push_back(image_path(p));
    f.scripts.push_back(script_path(p));
    for (const Curve& c : p.curves)
      if (std::find(f.data.begin(), f.data.end(), c.data) == f.data.end()) f.data.push_back(c.data);
    if (!p.bars.data.empty() && std::find(f.data.begin(), f.data.end(), p.bars.data) == f.data.end())
      f.data.push_back(p.bars.data);
  }
  return out;
}

// The entry of `type` on the first model whose figure `name` the overview shows.
bool is_headline(const Json& r, const Json& sc, const std::string& name) {
  const std::string first = r["models"].empty() ? "" : field_text(r["models"][0], "name");
  if (field_text(sc, "model", first) != first) return false;
  const std::string type = field_text(sc.value("params", Json::object()), "type");
  for (const auto& [t, n] : headline_figures())
    if (t == type && n == name) {
      // Only the first entry of that type on the first model.
      for (const Json& other : r["scenarios"])
        if (field_text(other, "model", first) == first &&
            field_text(other.value("params", Json::object()), "type") == type)
          return &other == &sc;
    }
  return false;
}

void overview(Document& doc, const Json& r, const std::vector<ScenarioFigures>& figures) {
  doc.heading(2, "Overview");
  const Json& s = r["summary"];
  doc.paragraph(
      "Checks: " + field_text(s, "pass", "0") + " pass, " + field_text(s, "fail", "0") + " fail, " +
      field_text(s, "unresolved", "0") + " unresolved, " + field_text(s, "skip", "0") + " skip" +
      (field_text(s, "missing", "0") != "0" ? ", " + field_text(s, "missing") + " missing (allowed)" : "") +
      ".");
  doc.paragraph(
      "Each cell is an engine's worst verdict on that scenario" +
      std::string(several_models(r) ? " and model" : "") +
      ", with its figure: measured / threshold of the check that failed, or of the passing check closest to "
      "its bound. ✓ pass, ✗ fail, ? unresolved (within 3× the reference's own error: it cannot tell the "
      "engine from exact), – skip. \"ran\": no threshold, the run "
      "completed. Click a cell for the scenario's details; hover it for the metric.");
  doc.table(verdict_matrix(r));
  bool heading = false;
  for (const auto& [type, name] : headline_figures())
    for (std::size_t i = 0; i < r["scenarios"].size() && i < figures.size(); ++i) {
      const Json& sc = r["scenarios"][i];
      if (field_text(sc.value("params", Json::object()), "type") != type || !is_headline(r, sc, name))
        continue;
      for (const NamedFigure& f : figure_blocks(figures[i]))
        if (f.name == name) {
          if (!heading) doc.heading(3, "Headline plots"), heading = true;
          doc.figure(f.figure);
        }
      break;
    }
}

void scenario_section(Document& doc, const Json& r, const Json& sc, const ScenarioFigures* figures) {
  const Json params = sc.value("params", Json::object());
  doc.heading(3, scenario_heading(r, sc));
  doc.paragraph("Parameters: " + params_text(sc) + ".");
  std::string th;
  for (const auto& [key, value] : object_items(sc, "thresholds"))
    th += (th.empty() ? "" : "; ") + key + " ≤ " + brief(value);
  if (!th.empty()) doc.paragraph("Thresholds (by engine key): " + th + ".");
  if (sc.contains("references") && !sc["references"].empty()) {
    std::string refs;
    for (const Json& ref : sc["references"]) {
      refs += (refs.empty() ? "" : "; ") + std::string("dt ") + brief(ref.value("dt", Json())) +
              " s: own error " + short_number(ref.value("self_error", Json())) + " rad";
      if (ref.contains("self_tip_error"))
        refs += ", " + short_number(ref["self_tip_error"]) + " m at the tip";
      refs += " (tolerance " + short_number(ref.value("tolerance", Json())) + ")";
    }
    doc.paragraph("Reference (" + field_text(sc["references"][0], "engine", "analytic") + "): " + refs + ".");
  }
  doc.table(sc.contains("table") && sc["table"].is_array() ? spec_table(sc) : metrics_table(sc));
  if (const auto n = notes(sc); !n.empty()) doc.list(n);
  if (figures)
    for (const NamedFigure& f : figure_blocks(*figures)) {
      if (is_headline(r, sc, f.name)) {
        doc.paragraph("Plot \"" + f.title + "\": in the overview at the top.");
        continue;
      }
      doc.figure(f.figure);
    }
  if (figures)
    for (const auto& [animation, svg] : figures->animations) doc.figure(animation);
}

void model_section(Document& doc, const Json& r, const Json& m, const std::vector<ScenarioFigures>& figures) {
  const std::string model = field_text(m, "name");
  const bool several = several_models(r);
  doc.heading(2, "Model " + model);
  model_table(doc, m);
  if (several) model_starts(doc, r, model);
  at_a_glance(doc, r, model);
  model_checks(doc, r, model, several);
  for (std::size_t i = 0; i < r["scenarios"].size(); ++i) {
    const Json& sc = r["scenarios"][i];
    if (field_text(sc, "model", model) != model) continue;
    scenario_section(doc, r, sc, i < figures.size() ? &figures[i] : nullptr);
  }
}

// ---- reproducibility ----------------------------------------------------------

void reproducibility(Document& doc, const Json& r, const RenderInfo& info) {
  doc.heading(2, "Reproducibility");
  const Json& p = r["provenance"];
  std::set<std::string> versions;
  std::vector<std::string> seeds;
  for (const Json& e : r["engines"]) {
    if (!e.contains("info")) continue;
    versions.insert(field_text(e["info"], "library") + " " + field_text(e["info"], "version") + " (" +
                    field_text(e["info"], "precision") + ")");
    for (const Json& s : e["info"].value("settings", Json::array()))
      if (field_text(s, "name").find("seed") != std::string::npos)
        seeds.push_back(field_text(e, "label") + " " + field_text(s, "name") + " = " +
                        field_text(s, "value"));
  }
  for (const Json& sc : r["scenarios"])
    if (sc.contains("params") && sc["params"].contains("seed"))
      seeds.insert(seeds.begin(), field_text(sc, "name") + " seed = " + brief(sc["params"]["seed"]));
  std::string v;
  for (const std::string& s : versions) v += (v.empty() ? "" : ", ") + s;
  std::string sd;
  for (const std::string& s : seeds) sd += (sd.empty() ? "" : "; ") + s;
  Table t;
  t.header = {"item", "value"};
  auto add = [&t](const std::string& k, const std::string& val) { t.rows.push_back({{k}, {val}}); };
  add("crossdyn version (git describe)", field_text(p, "crossdyn_version"));
  add("compiler", field_text(p, "compiler"));
  add("C++ flags", field_text(p, "cxx_flags"));
  add("build type", field_text(p, "build_type"));
  add("engine libraries", v);
  add("suite file", field_text(p, "suite_file"));
  add("suite SHA-1", field_text(p, "suite_sha1"));
  std::string files;
  for (const Json& m : r["models"]) files += (files.empty() ? "" : ", ") + field_text(m, "file");
  add(several_models(r) ? "model files" : "model file", files);
  add("seeds", sd.empty() ? "none" : sd);
  add("machine", field_text(p, "machine") + ", host " + field_text(p, "host") + ", " +
                     field_text(p, "cores") + " cores, " + field_text(p, "parallel_jobs") + " parallel jobs");
  add("date (UTC)", field_text(p, "date"));
  add("command", field_text(p, "command"));
  add("results", info.results_source + " (format " + field_text(r, "format") + ")");
  add("report command", info.report_command);
  add("plots drawn by", info.gnuplot_version);
  doc.table(t);
  doc.paragraph("To run the same suite again (from the repository root, with the same build):");
  doc.code(field_text(p, "command"));
  doc.paragraph(
      "To check that a run repeats, run it again into another directory (any --jobs), strip both with "
      "'crossdyn merge DIR --strip-volatile --out DIR.stripped' and compare the two results.json with cmp: "
      "it "
      "prints nothing (docs/reliability.md, \"Determinism\").");
  doc.paragraph(
      "Each plot's data is a CSV in data/ and its gnuplot script in plots/; 'gnuplot plots/NAME.gp', run in "
      "the "
      "report directory, redraws it.");
}

}  // namespace

bool several_models(const Json& results) {
  return results.contains("models") && results["models"].is_array() && results["models"].size() > 1;
}

std::string scenario_label(const Json& results, const Json& scenario) {
  const std::string name = field_text(scenario, "name", "scenario");
  return several_models(results) ? name + " on " + field_text(scenario, "model") : name;
}

Document build_document(const Json& results, const std::vector<ScenarioFigures>& figures,
                        const RenderInfo& info) {
  Document doc;
  doc.title = "crossdyn report: suite " + field_text(results["suite"], "name");
  doc.heading(1, doc.title);
  const Json& p = results["provenance"];
  std::string arms;
  for (const std::string& m : model_names(results)) arms += (arms.empty() ? "" : ", ") + m;
  doc.paragraph("Engines cross-validated against the analytic model of the arm" +
                std::string(several_models(results) ? "s " : " ") + arms + ". Suite " +
                field_text(p, "suite_file") + " (SHA-1 " + field_text(p, "suite_sha1") + "), crossdyn " +
                field_text(p, "crossdyn_version") + ", run " + field_text(p, "date") + ".");
  overview(doc, results, figures);
  summary(doc, results);
  setup(doc, results);
  for (const Json& m : results["models"]) model_section(doc, results, m, figures);
  reproducibility(doc, results, info);
  return doc;
}

}  // namespace crossdyn::report
