#include "report/content.hpp"

#include <algorithm>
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

std::string str(const Json& j, const char* key, const std::string& fallback = "") {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return fallback;
  return j[key].is_string() ? j[key].get<std::string>() : brief(j[key]);
}

// Units of metrics and scenario parameters (SI, docs/contract.md).
std::string unit_of(const std::string& key) {
  static const std::map<std::string, std::string> units = {{"trajectory_max_error", "rad"},
                                                           {"trajectory_final_error", "rad"},
                                                           {"time_to_divergence", "s"},
                                                           {"energy_drift_max", "1"},
                                                           {"energy_drift_rate", "1/s"},
                                                           {"reference_error", "rad"},
                                                           {"work_energy_residual_max", "1"},
                                                           {"momentum_drift_max", "1"},
                                                           {"joint_separation_max", "m"},
                                                           {"steps_per_second", "1/s"},
                                                           {"real_time_factor", "1"},
                                                           {"expected_order", "1"},
                                                           {"convergence_order", "1"},
                                                           {"convergence_order_error", "1"},
                                                           {"points_fitted", "count"},
                                                           {"finest_error", "rad"},
                                                           {"matched_trajectory_max_error", "rad"},
                                                           {"matched_energy_max", "1"},
                                                           {"q0", "rad"},
                                                           {"qd0", "rad/s"},
                                                           {"dt", "s"},
                                                           {"dts", "s"},
                                                           {"duration", "s"},
                                                           {"sample_interval", "s"},
                                                           {"divergence_threshold", "rad"},
                                                           {"torque_amplitude", "N·m"},
                                                           {"torque_frequency", "Hz"},
                                                           {"torque_phase", "rad"}};
  if (const auto it = units.find(key); it != units.end()) return it->second;
  if (key.ends_with("_rel")) return "1";
  if (key.starts_with("mass_matrix")) return "kg·m²";
  for (const char* t : {"torque", "bias", "gravity", "coriolis"})
    if (key.starts_with(t)) return "N·m";
  return "";
}

std::string with_unit(const std::string& key) {
  const std::string u = unit_of(key);
  return u.empty() ? key : key + " (" + u + ")";
}

Mark mark_of(const std::string& status) {
  if (status == "pass") return Mark::pass;
  if (status == "fail") return Mark::fail;
  if (status == "skip" || status == "missing") return Mark::skip;
  if (status == "unresolved") return Mark::unresolved;
  return Mark::none;
}

// ---- summary ----------------------------------------------------------------

void summary(Document& doc, const Json& r) {
  doc.heading(2, "Summary");
  const Json& checks = r["checks"];
  std::vector<std::string> engines;
  for (const Json& e : r["engines"]) engines.push_back(str(e, "label"));
  std::vector<std::pair<std::string, std::string>> columns;  // (scenario, metric)
  for (const Json& c : checks) {
    const std::string engine = str(c, "engine");
    if (std::find(engines.begin(), engines.end(), engine) == engines.end()) engines.push_back(engine);
    if (str(c, "metric") == "completed") continue;
    const std::pair<std::string, std::string> col{str(c, "scenario"), str(c, "metric")};
    if (std::find(columns.begin(), columns.end(), col) == columns.end()) columns.push_back(col);
  }
  Table t;
  t.header = {"engine", "runs completed"};
  for (const auto& [s, m] : columns) t.header.push_back(s + ": " + with_unit(m));
  for (const std::string& e : engines) {
    std::vector<Cell> row{{e}};
    int runs = 0, done = 0, failed = 0;
    std::string why;
    std::vector<Cell> cells(columns.size(), Cell{""});
    for (const Json& c : checks) {
      if (str(c, "engine") != e) continue;
      const std::string status = str(c, "status");
      if (str(c, "metric") == "completed") {
        ++runs;
        done += status == "pass";
        if (status == "fail")
          ++failed, why += (why.empty() ? "" : "; ") + str(c, "scenario") + ": " + str(c, "reason");
        continue;
      }
      const auto it =
          std::find(columns.begin(), columns.end(), std::pair{str(c, "scenario"), str(c, "metric")});
      std::string text = short_number(c.value("measured", Json())) + " / ≤ " +
                         short_number(c.value("threshold", Json())) + " " + status;
      cells[static_cast<std::size_t>(it - columns.begin())] = {text, mark_of(status), str(c, "reason")};
    }
    row.push_back({std::to_string(done) + "/" + std::to_string(runs),
                   failed ? Mark::fail : (done == runs ? Mark::pass : Mark::skip), why});
    row.insert(row.end(), cells.begin(), cells.end());
    t.rows.push_back(row);
  }
  const Json& s = r["summary"];
  doc.paragraph("Checks: " + str(s, "pass", "0") + " pass, " + str(s, "fail", "0") + " fail, " +
                str(s, "unresolved", "0") + " unresolved, " + str(s, "skip", "0") + " skip" +
                (str(s, "missing", "0") != "0" ? ", " + str(s, "missing") + " missing (allowed)" : "") +
                ". Each cell is measured / threshold and the verdict; \"unresolved\" means the engine's "
                "error is within 3× the reference's own error, so the reference cannot tell it from zero.");
  if (columns.empty())
    doc.paragraph(
        "This suite sets no thresholds, so the only checks are that every run completed; the tables and "
        "plots "
        "below give the numbers.");
  doc.table(t);
  std::vector<std::string> bad;
  for (const Json& c : checks) {
    const std::string status = str(c, "status");
    if (status != "fail" && status != "unresolved") continue;
    std::string line =
        status + ": " + str(c, "engine") + " · " + str(c, "scenario") + " · " + str(c, "metric");
    if (!c.value("threshold", Json()).is_null())
      line += " = " + short_number(c.value("measured", Json())) + " (threshold " +
              short_number(c["threshold"]) + ")";
    if (!str(c, "reason").empty()) line += " — " + str(c, "reason");
    bad.push_back(line);
  }
  if (!bad.empty()) {
    doc.heading(3, "Failed and unresolved checks");
    doc.list(bad);
  }
}

// ---- setup ------------------------------------------------------------------

void setup(Document& doc, const Json& r) {
  doc.heading(2, "Setup");
  const Json& m = r["model"];
  doc.heading(3, "Model");
  doc.paragraph("Arm " + str(m, "name") + " (" + str(m, "file") + "): " + std::to_string(m["links"].size()) +
                " links, revolute joints about +z, moving in the x-y plane. Gravity " + str(m, "gravity") +
                " m/s². Energy scale " + short_number(m.value("energy_scale", Json())) +
                " J (potential energy of the arm pointing straight up; drifts are relative to it).");
  Table links;
  links.header = {"link",        "length a (m)",        "width w (m)",          "height h (m)",
                  "mass m (kg)", "damping (N·m·s/rad)", "Izz about COM (kg·m²)"};
  int i = 1;
  for (const Json& l : m["links"])
    links.rows.push_back({{std::to_string(i++)},
                          {brief(l.value("length", Json()))},
                          {brief(l.value("width", Json()))},
                          {brief(l.value("height", Json()))},
                          {brief(l.value("mass", Json()))},
                          {brief(l.value("damping", Json()))},
                          {brief(l.value("izz", Json()))}});
  doc.table(links);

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
      const std::string status = str(e, "status", "missing");
      const bool excused =
          status == "unsupported" || (status == "missing" && e.value("missing_allowed", false));
      engines.rows.push_back(
          {{str(e, "label")}, {status + ": " + str(e, "reason"), excused ? Mark::skip : Mark::fail}});
      continue;
    }
    engines.rows.push_back({{str(e, "label")},
                            {str(info, "library")},
                            {str(info, "version")},
                            {str(info, "precision")},
                            {str(info, "coordinates")},
                            {str(info, "integrator")},
                            {str(info, "integrator_order")},
                            {str(info, "matched_integrator", "none")},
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
      std::vector<Cell> row{{str(e, "label")}};
      for (const std::string& k : caps_keys) {
        const Json c = e["capabilities"].value(k, Json::object());
        const std::string support = str(c, "support", "—");
        row.push_back({support, support == "none" ? Mark::na : Mark::none, str(c, "how")});
      }
      caps.rows.push_back(row);
    }
    doc.table(caps);
  }

  doc.heading(3, "Defaults audit");
  doc.paragraph(
      "Every setting that changes the physics, per engine: the engine's own default, what crossdyn used, and "
      "why. \"overridden\" marks a value crossdyn changed from the engine's default.");
  for (const Json& e : r["engines"]) {
    if (!e.contains("info") || !e["info"].contains("settings")) continue;
    doc.heading(4, str(e, "label") + " — " + str(e["info"], "library") + " " + str(e["info"], "version"));
    Table t;
    t.header = {"setting", "crossdyn used", "engine default", "overridden", "note"};
    for (const Json& s : e["info"]["settings"]) {
      const bool over = s.value("overridden", false);
      t.rows.push_back({{str(s, "name")},
                        {str(s, "value")},
                        {str(s, "engine_default")},
                        {over ? "overridden" : "default", over ? Mark::overridden : Mark::none},
                        {str(s, "note")}});
    }
    doc.table(t);
  }
}

// ---- scenarios --------------------------------------------------------------

std::string params_text(const Json& p) {
  std::string s;
  for (auto it = p.begin(); it != p.end(); ++it) {
    const std::string u = unit_of(it.key());
    s += (s.empty() ? "" : "; ") + it.key() + " = " + brief(*it) + (u.empty() || u == "1" ? "" : " " + u);
  }
  return s;
}

const std::pair<const char*, const char*> kInverseTerms[] = {{"torque", "tau (N·m)"},
                                                             {"mass_matrix", "M (kg·m²)"},
                                                             {"bias", "bias (N·m)"},
                                                             {"gravity", "G (N·m)"},
                                                             {"coriolis", "Coriolis (N·m)"}};

Table inverse_table(const Json& sc) {
  Table t;
  t.header = {"engine", "status"};
  for (const auto& [m, label] : kInverseTerms) t.header.push_back(std::string(label) + ": max abs (max rel)");
  for (const Json& run : sc["runs"]) {
    const std::string status = str(run, "status");
    std::vector<Cell> row{{str(run, "engine")},
                          {status, status == "ok" ? Mark::none : Mark::fail, str(run, "reason")}};
    const Json metrics = run.value("metrics", Json::object()),
               unsupported = run.value("unsupported", Json::object());
    for (const auto& [m, label] : kInverseTerms) {
      const std::string abs = std::string(m) + "_max_abs", rel = std::string(m) + "_max_rel";
      if (unsupported.contains(abs))
        row.push_back({"n/a", Mark::na, str(unsupported, abs.c_str())});
      else if (metrics.contains(abs))
        row.push_back({short_number(metrics[abs]) + " (" + short_number(metrics.value(rel, Json())) + ")"});
      else
        row.push_back({"—"});
    }
    t.rows.push_back(row);
  }
  return t;
}

Table metrics_table(const Json& sc) {
  std::vector<std::string> keys;
  for (const Json& run : sc["runs"])
    for (const char* part : {"metrics", "unsupported"})
      for (const auto& [key, value] : object_items(run, part))
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  Table t;
  t.header = {"engine", "status"};
  for (const std::string& k : keys) t.header.push_back(with_unit(k));
  for (const Json& run : sc["runs"]) {
    const std::string status = str(run, "status");
    std::vector<Cell> row{
        {str(run, "engine")},
        {status,
         status == "ok" ? Mark::none
                        : (status == "unsupported" || status == "missing" ? Mark::skip : Mark::fail),
         str(run, "reason")}};
    const Json metrics = run.value("metrics", Json::object()),
               unsupported = run.value("unsupported", Json::object());
    for (const std::string& k : keys) {
      if (unsupported.contains(k))
        row.push_back({"n/a", Mark::na, str(unsupported, k.c_str())});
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
    const std::string e = str(run, "engine");
    if (str(run, "status") != "ok" && !str(run, "reason").empty())
      out.push_back(e + ": " + str(run, "status") + " — " + str(run, "reason"));
    std::map<std::string, std::vector<std::string>> by_reason;
    for (const auto& [key, value] : object_items(run, "unsupported"))
      by_reason[value.is_string() ? value.get<std::string>() : value.dump()].push_back(key);
    for (const auto& [reason, metrics] : by_reason) {
      std::string list;
      for (const std::string& m : metrics) list += (list.empty() ? "" : ", ") + m;
      out.push_back(e + ": n/a " + list + " — " + reason);
    }
    for (const Json& n : run.value("notes", Json::array())) out.push_back(e + ": " + brief(n));
    if (run.contains("twin")) out.push_back(e + ": matched against " + str(run, "twin"));
  }
  return out;
}

void scenarios(Document& doc, const Json& r, const std::vector<ScenarioFigures>& figures) {
  doc.heading(2, "Scenarios");
  for (std::size_t i = 0; i < r["scenarios"].size(); ++i) {
    const Json& sc = r["scenarios"][i];
    const Json params = sc.value("params", Json::object());
    doc.heading(3, str(sc, "name") + " (" + str(params, "type") + ")");
    doc.paragraph("Parameters: " + params_text(params) + ".");
    std::string th;
    for (const auto& [key, value] : object_items(sc, "thresholds"))
      th += (th.empty() ? "" : "; ") + key + " ≤ " + brief(value);
    if (!th.empty()) doc.paragraph("Thresholds (by engine key): " + th + ".");
    if (sc.contains("references") && !sc["references"].empty()) {
      std::string refs;
      for (const Json& ref : sc["references"])
        refs += (refs.empty() ? "" : "; ") + std::string("dt ") + brief(ref.value("dt", Json())) +
                " s: own error " + short_number(ref.value("self_error", Json())) + " rad (tolerance " +
                short_number(ref.value("tolerance", Json())) + ")";
      doc.paragraph("Reference (" + str(sc["references"][0], "engine", "analytic") + "): " + refs + ".");
    }
    doc.table(str(params, "type") == "inverse_dynamics" ? inverse_table(sc) : metrics_table(sc));
    if (const auto n = notes(sc); !n.empty()) doc.list(n);
    if (i < figures.size())
      for (const Plot& p : figures[i].plots) {
        Figure f{p.title, p.caption, image_path(p), {}, script_path(p)};
        for (const Curve& c : p.curves)
          if (std::find(f.data.begin(), f.data.end(), c.data) == f.data.end()) f.data.push_back(c.data);
        if (!p.bars.data.empty()) f.data.push_back(p.bars.data);
        doc.figure(f);
      }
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
    versions.insert(str(e["info"], "library") + " " + str(e["info"], "version") + " (" +
                    str(e["info"], "precision") + ")");
    for (const Json& s : e["info"].value("settings", Json::array()))
      if (str(s, "name").find("seed") != std::string::npos)
        seeds.push_back(str(e, "label") + " " + str(s, "name") + " = " + str(s, "value"));
  }
  for (const Json& sc : r["scenarios"])
    if (sc.contains("params") && sc["params"].contains("seed"))
      seeds.insert(seeds.begin(), str(sc, "name") + " seed = " + brief(sc["params"]["seed"]));
  std::string v;
  for (const std::string& s : versions) v += (v.empty() ? "" : ", ") + s;
  std::string sd;
  for (const std::string& s : seeds) sd += (sd.empty() ? "" : "; ") + s;
  Table t;
  t.header = {"item", "value"};
  auto add = [&t](const std::string& k, const std::string& val) { t.rows.push_back({{k}, {val}}); };
  add("crossdyn version (git describe)", str(p, "crossdyn_version"));
  add("compiler", str(p, "compiler"));
  add("C++ flags", str(p, "cxx_flags"));
  add("build type", str(p, "build_type"));
  add("engine libraries", v);
  add("suite file", str(p, "suite_file"));
  add("suite SHA-1", str(p, "suite_sha1"));
  add("model file", str(r["model"], "file"));
  add("seeds", sd.empty() ? "none" : sd);
  add("machine", str(p, "machine") + ", host " + str(p, "host") + ", " + str(p, "cores") + " cores, " +
                     str(p, "parallel_jobs") + " parallel jobs");
  add("date (UTC)", str(p, "date"));
  add("command", str(p, "command"));
  add("results", info.results_source + " (format " + str(r, "format") + ")");
  add("report command", info.report_command);
  add("plots drawn by", info.gnuplot_version);
  doc.table(t);
  doc.paragraph("To run the same suite again (from the repository root, with the same build):");
  doc.code(str(p, "command"));
  doc.paragraph(
      "Each plot's data is a CSV in data/ and its gnuplot script in plots/; 'gnuplot plots/NAME.gp', run in "
      "the "
      "report directory, redraws it.");
}

}  // namespace

Document build_document(const Json& results, const std::vector<ScenarioFigures>& figures,
                        const RenderInfo& info) {
  Document doc;
  doc.title = "crossdyn report: suite " + str(results["suite"], "name");
  doc.heading(1, doc.title);
  const Json& p = results["provenance"];
  doc.paragraph("Engines cross-validated against the analytic model of the arm " +
                str(results["model"], "name") + ". Suite " + str(p, "suite_file") + " (SHA-1 " +
                str(p, "suite_sha1") + "), crossdyn " + str(p, "crossdyn_version") + ", run " +
                str(p, "date") + ".");
  setup(doc, results);
  summary(doc, results);
  scenarios(doc, results, figures);
  reproducibility(doc, results, info);
  return doc;
}

}  // namespace crossdyn::report
