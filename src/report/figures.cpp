#include "report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace crossdyn::report {
namespace {

const std::string kFloorNote = "Log axis: values below " + short_number(kLogFloor) +
                               " (exact zeros included) are drawn at " + short_number(kLogFloor) + ".";

double number_or_nan(const Json& v) {
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  if (v.is_number()) return v.get<double>();
  return NAN;
}

std::string text_of(const Json& spec, const char* key) {
  return spec.contains(key) && spec[key].is_string() ? spec[key].get<std::string>() : "";
}
bool flag_of(const Json& spec, const char* key, bool fallback) {
  return spec.contains(key) && spec[key].is_boolean() ? spec[key].get<bool>() : fallback;
}

// Each engine's colour is its place in its family's panel, so it is the
// same in every plot of a report.
struct Palette {
  const EngineGroups& groups;
  int of(const std::string& engine) const { return groups.color_of(engine); }
};

bool has_finite(const Json& column) {
  if (!column.is_array()) return false;
  for (const Json& v : column)
    if (std::isfinite(number_or_nan(v))) return true;
  return false;
}

// One ok run's series, written as one CSV of its array columns.
struct RunData {
  std::string engine, file;
  std::vector<std::string> keys;  // CSV columns, in series order
  const Json* run;
  int colour;
  const Json& series() const { return (*run)["series"]; }
  int column(const std::string& k) const {
    const auto it = std::find(keys.begin(), keys.end(), k);
    return it == keys.end() ? 0 : static_cast<int>(it - keys.begin()) + 1;
  }
  bool finite(const std::string& k) const { return column(k) > 0 && has_finite(series()[k]); }
};

std::string series_csv(const Json& series, const std::vector<std::string>& keys) {
  std::ostringstream s;
  std::size_t rows = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    s << (i ? "," : "") << csv_field(keys[i]);
    rows = std::max(rows, series[keys[i]].size());
  }
  s << "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const Json& col = series[keys[i]];
      s << (i ? "," : "") << (r < col.size() ? exact_number(number_or_nan(col[r])) : "nan");
    }
    s << "\n";
  }
  return s.str();
}

std::vector<RunData> write_runs(const Json& sc, const std::string& stem, Names& names, const Palette& palette,
                                ScenarioFigures& out) {
  std::vector<RunData> runs;
  for (const Json& run : sc["runs"]) {
    if (run.value("status", "") != "ok" || !run.contains("series") || !run["series"].is_object()) continue;
    std::vector<std::string> keys;
    for (auto it = run["series"].begin(); it != run["series"].end(); ++it)
      if (it.value().is_array()) keys.push_back(it.key());
    if (keys.empty()) continue;
    const std::string engine = run.value("engine", "?");
    RunData d{engine, "data/" + names.unique(stem + "__" + file_stem(engine)) + ".csv", keys, &run,
              palette.of(engine)};
    out.data.push_back({d.file, series_csv(run["series"], keys)});
    runs.push_back(std::move(d));
  }
  return runs;
}

// "{engine}" and "{METRIC}" (a metric of the run) replaced; null is "none".
std::string legend(const std::string& templ, const RunData& r) {
  if (templ.empty()) return r.engine;
  std::string out;
  for (std::size_t i = 0; i < templ.size();) {
    const std::size_t open = templ.find('{', i),
                      close = templ.find('}', open == std::string::npos ? i : open);
    if (open == std::string::npos || close == std::string::npos) {
      out += templ.substr(i);
      break;
    }
    out += templ.substr(i, open - i);
    const std::string key = templ.substr(open + 1, close - open - 1);
    const Json metrics = r.run->value("metrics", Json::object());
    if (key == "engine")
      out += r.engine;
    else if (metrics.contains(key) && !metrics[key].is_null())
      out += short_number(metrics[key]);
    else
      out += "none";
    i = close + 1;
  }
  return out;
}

// The value of a reference field at the scenario's dt (or its first reference).
double reference_value(const Json& sc, const std::string& key) {
  if (!sc.contains("references") || sc["references"].empty()) return NAN;
  const Json& refs = sc["references"];
  const double dt = number_or_nan(sc.value("params", Json::object()).value("dt", Json()));
  for (const Json& r : refs)
    if (number_or_nan(r.value("dt", Json())) == dt) return number_or_nan(r.value(key, Json()));
  return number_or_nan(refs[0].value(key, Json()));
}

// " Energy taken from — a: x, b: y." from a string field of each run.
std::string run_field_note(const Json& spec, const std::vector<RunData>& runs) {
  if (!spec.contains("run_field")) return "";
  const std::string key = text_of(spec["run_field"], "key"), label = text_of(spec["run_field"], "label");
  std::string s;
  for (const RunData& r : runs)
    if (r.run->contains(key) && (*r.run)[key].is_string())
      s += (s.empty() ? "" : ", ") + r.engine + ": " + (*r.run)[key].get<std::string>();
  return s.empty() ? "" : " " + label + " — " + s + ".";
}

Plot curves_plot(const Json& sc, const Json& spec, const std::string& label, const std::string& stem,
                 const std::vector<RunData>& runs, Names& names) {
  const std::string x = text_of(spec, "x"), y = text_of(spec, "y");
  Plot p{names.unique(stem + "__" + text_of(spec, "name")), label + ": " + text_of(spec, "title"),
         text_of(spec, "xlabel"), text_of(spec, "ylabel")};
  p.logx = flag_of(spec, "logx", false);
  p.logy = flag_of(spec, "logy", true);
  p.xticks_plain = flag_of(spec, "xticks_plain", false);
  const bool abs_y = flag_of(spec, "abs_y", false), points = flag_of(spec, "points", false);
  double xmin = INFINITY, xmax = -INFINITY;
  for (const RunData& r : runs) {
    if (!r.finite(x) || !r.finite(y)) continue;
    p.curves.push_back({legend(text_of(spec, "legend"), r), r.file, r.column(x), r.column(y), abs_y, points,
                        r.colour, r.engine});
    for (const Json& v : r.series()[x])
      if (std::isfinite(number_or_nan(v)))
        xmin = std::min(xmin, number_or_nan(v)), xmax = std::max(xmax, number_or_nan(v));
  }
  if (spec.contains("reference_line")) {
    const Json& rl = spec["reference_line"];
    const double v = reference_value(sc, text_of(rl, "key"));
    if (std::isfinite(v))
      p.hlines.push_back(
          {text_of(rl, "label") + " (" + short_number(v) + " " + text_of(rl, "unit") + ")", v});
  }
  if (spec.contains("reference_series") && !p.curves.empty()) {
    const std::string key = text_of(spec["reference_series"], "key");
    for (const RunData& r : runs)
      if (r.finite(x) && r.finite(key)) {
        p.curves.push_back({text_of(spec["reference_series"], "label"), r.file, r.column(x), r.column(key),
                            false, points, -1, ""});
        break;
      }
  }
  if (spec.contains("slope_guides")) {
    // A dotted line of each expected order, through twice the largest error
    // at the coarsest step fitted with that order.
    const std::string order_metric = text_of(spec["slope_guides"], "order_metric"),
                      fitted = text_of(spec["slope_guides"], "fitted_series");
    std::map<int, std::pair<double, double>> anchors;  // order -> (x, largest fitted y there)
    for (const RunData& r : runs) {
      if (!r.finite(x) || !r.finite(y) || r.column(fitted) == 0) continue;
      const Json m = r.run->value("metrics", Json::object());
      const int order =
          m.contains(order_metric) && m[order_metric].is_number() ? m[order_metric].get<int>() : 0;
      if (order <= 0) continue;
      const Json& s = r.series();
      for (std::size_t i = 0; i < s[x].size() && i < s[y].size() && i < s[fitted].size(); ++i) {
        if (s[fitted][i] != true) continue;
        const double xv = number_or_nan(s[x][i]), yv = number_or_nan(s[y][i]);
        auto& a = anchors[order];
        if (xv > a.first || (xv == a.first && yv > a.second)) a = {xv, yv};
      }
    }
    for (const auto& [order, a] : anchors)
      p.slopes.push_back(
          {"slope " + std::to_string(order) + " guide (expected order " + std::to_string(order) + ")",
           a.first, 2.0 * a.second, static_cast<double>(order)});
  }
  if (spec.contains("x_margin") && xmax > 0 && std::isfinite(xmin)) {
    const double m = number_or_nan(spec["x_margin"]);
    p.xmin = xmin / m, p.xmax = xmax * m;
  }
  p.caption = text_of(spec, "caption") + run_field_note(spec, runs) + (p.logy ? " " + kFloorNote : "");
  return p;
}

Plot bars_plot(const Json& sc, const Json& spec, const std::string& label, const std::string& stem,
               Names& names, const Palette& palette, ScenarioFigures& out) {
  std::vector<const Json*> runs;
  for (const Json& run : sc["runs"])
    if (run.value("status", "") == "ok") runs.push_back(&run);
  const Json bars = spec.value("bars", Json::array());
  auto value = [](const Json& run, const Json& bar) {
    return number_or_nan(run.value("metrics", Json::object()).value(text_of(bar, "metric"), Json()));
  };
  Plot p{names.unique(stem + "__" + text_of(spec, "name")), label + ": " + text_of(spec, "title"),
         text_of(spec, "xlabel"), text_of(spec, "ylabel")};
  p.logy = flag_of(spec, "logy", true);
  // Rows = categories, columns = engines.
  std::ostringstream s;
  s << "category";
  std::vector<std::string> none;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string engine = runs[i]->value("engine", "?");
    s << "," << csv_field(engine);
    bool any = false;
    for (const Json& bar : bars) any |= std::isfinite(value(*runs[i], bar));
    if (any) {
      p.bars.columns.push_back(static_cast<int>(i) + 2);
      p.bars.titles.push_back(engine);
      p.bars.colors.push_back(palette.of(engine));
    } else {
      none.push_back(engine);
    }
  }
  s << "\n";
  for (const Json& bar : bars) {
    s << csv_field(text_of(bar, "label"));
    for (const Json* run : runs) s << "," << exact_number(value(*run, bar));
    s << "\n";
  }
  p.bars.data = "data/" + names.unique(p.name + "_bars") + ".csv";
  out.data.push_back({p.bars.data, s.str()});
  std::string missing;
  for (const std::string& m : none) missing += (missing.empty() ? "" : ", ") + m;
  p.caption = text_of(spec, "caption") + (missing.empty() ? "" : " No values at all from: " + missing + ".") +
              (p.logy ? " " + kFloorNote : "");
  return p;
}

// One plot per engine family that has something in `full`.
std::vector<Plot> panels(const Plot& full, const EngineGroups& groups, Names& names) {
  if (groups.panels.size() <= 1) {
    return {full};
  }
  std::vector<Plot> out;
  for (std::size_t k = 0; k < groups.panels.size(); ++k) {
    const int panel = static_cast<int>(k);
    Plot p = full;
    p.panel = groups.panels[k];
    p.name = names.unique(full.name + "__" + std::to_string(k + 1));
    p.title = full.title + " — " + groups.panels[k];
    p.width = 720, p.height = 460;
    std::erase_if(p.curves,
                  [&](const Curve& c) { return !c.engine.empty() && groups.panel_of(c.engine) != panel; });
    Bars b = full.bars;
    b.columns.clear(), b.titles.clear(), b.colors.clear();
    for (std::size_t i = 0; i < full.bars.columns.size(); ++i)
      if (groups.panel_of(full.bars.titles[i]) == panel) {
        b.columns.push_back(full.bars.columns[i]);
        b.titles.push_back(full.bars.titles[i]);
        b.colors.push_back(full.bars.colors[i]);
      }
    p.bars = b;
    const bool any =
        std::any_of(p.curves.begin(), p.curves.end(), [](const Curve& c) { return !c.engine.empty(); });
    if (any || !p.bars.columns.empty()) out.push_back(std::move(p));
  }
  return out;
}

std::string family_of(const Json& e) {
  const Json info = e.value("info", Json::object());
  if (info.value("precision", "") == "float32") return "single precision";
  if (info.value("coordinates", "") == "maximal") return "maximal coordinates";
  const Json order = info.value("integrator_order", Json());
  if (order.is_number() && order.get<double>() >= 3) return "reduced coordinates, order ≥ 3";
  return "reduced coordinates, order ≤ 2";
}

}  // namespace

int EngineGroups::panel_of(const std::string& engine) const {
  for (const auto& [e, p] : engine_panel)
    if (e == engine) return p;
  return -1;
}
int EngineGroups::color_of(const std::string& engine) const {
  for (const auto& [e, c] : engine_color)
    if (e == engine) return c;
  return static_cast<int>(engine_color.size());
}

EngineGroups engine_groups(const Json& engines) {
  EngineGroups g;
  std::vector<std::string> labels;
  for (const Json& e : engines)
    if (e.contains("label") && e["label"].is_string()) labels.push_back(e["label"].get<std::string>());
  if (labels.size() <= kMaxCurves) {
    g.panels = {"all engines"};
    for (std::size_t i = 0; i < labels.size(); ++i) {
      g.engine_panel.emplace_back(labels[i], 0);
      g.engine_color.emplace_back(labels[i], static_cast<int>(i));
    }
    return g;
  }
  // Families in the order their first engine appears.
  std::vector<std::pair<std::string, std::vector<std::string>>> families;
  for (const Json& e : engines) {
    if (!e.contains("label") || !e["label"].is_string()) continue;
    const std::string f = family_of(e);
    auto it = std::find_if(families.begin(), families.end(), [&](const auto& x) { return x.first == f; });
    if (it == families.end()) families.push_back({f, {}}), it = families.end() - 1;
    it->second.push_back(e["label"].get<std::string>());
  }
  // Cut a family too large for one plot into even parts.
  std::vector<std::pair<std::string, std::vector<std::string>>> parts;
  for (const auto& [name, members] : families) {
    const std::size_t n = (members.size() + kMaxCurves - 1) / kMaxCurves;
    const std::size_t each = (members.size() + n - 1) / n;
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<std::string> part(
          members.begin() + static_cast<std::ptrdiff_t>(k * each),
          members.begin() + static_cast<std::ptrdiff_t>(std::min(members.size(), (k + 1) * each)));
      parts.push_back(
          {n > 1 ? name + " (" + std::to_string(k + 1) + " of " + std::to_string(n) + ")" : name, part});
    }
  }
  // Merge the smallest neighbours while they fit together.
  for (bool merged = true; merged;) {
    merged = false;
    std::size_t best = parts.size();
    for (std::size_t i = 0; i + 1 < parts.size(); ++i)
      if (parts[i].second.size() + parts[i + 1].second.size() <= kMaxCurves &&
          (best == parts.size() || parts[i].second.size() + parts[i + 1].second.size() <
                                       parts[best].second.size() + parts[best + 1].second.size()))
        best = i;
    if (best < parts.size()) {
      parts[best].first += " · " + parts[best + 1].first;
      parts[best].second.insert(parts[best].second.end(), parts[best + 1].second.begin(),
                                parts[best + 1].second.end());
      parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(best) + 1);
      merged = true;
    }
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    g.panels.push_back(parts[k].first);
    for (std::size_t i = 0; i < parts[k].second.size(); ++i) {
      g.engine_panel.emplace_back(parts[k].second[i], static_cast<int>(k));
      g.engine_color.emplace_back(parts[k].second[i], static_cast<int>(i));
    }
  }
  return g;
}

std::string Names::unique(const std::string& wanted) {
  std::string name = file_stem(wanted);
  for (int i = 2; used_.count(name); ++i) name = file_stem(wanted) + "_" + std::to_string(i);
  used_.insert(name);
  return name;
}

ScenarioFigures scenario_figures(const Json& scenario, const std::string& label, const std::string& stem,
                                 const EngineGroups& groups, Names& names) {
  ScenarioFigures out;
  const Palette palette{groups};
  const std::vector<RunData> runs = write_runs(scenario, stem, names, palette, out);
  const Json specs = scenario.value("figures", Json::array());
  bool work_energy = false;
  for (const Json& spec : specs) work_energy |= text_of(spec, "y") == "work_energy_residual";
  for (const Json& spec : specs) {
    const std::string kind = text_of(spec, "kind");
    if (work_energy && text_of(spec, "y") == "energy_drift") continue;
    std::vector<Plot> plots;
    if (kind != "curves" && kind != "bars") continue;
    Plot full = kind == "curves" ? curves_plot(scenario, spec, label, stem, runs, names)
                                 : bars_plot(scenario, spec, label, stem, names, palette, out);
    full.figure = text_of(spec, "name");
    plots = panels(full, groups, names);
    for (Plot& p : plots) out.plots.push_back(std::move(p));
  }
  // Drop plots with nothing to draw (gnuplot refuses an empty plot).
  std::erase_if(out.plots, [](const Plot& p) { return p.curves.empty() && p.bars.columns.empty(); });
  return out;
}

}  // namespace crossdyn::report
