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

// An engine's colour is its index in the results' engine list, so it is the
// same in every plot of a report.
struct Palette {
  const std::vector<std::string>& engines;
  int of(const std::string& engine) const {
    const auto it = std::find(engines.begin(), engines.end(), engine);
    return static_cast<int>(it - engines.begin());  // engines.size() for an unknown one
  }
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
  const bool abs_y = flag_of(spec, "abs_y", false), points = flag_of(spec, "points", false);
  double xmin = INFINITY, xmax = -INFINITY;
  for (const RunData& r : runs) {
    if (!r.finite(x) || !r.finite(y)) continue;
    p.curves.push_back(
        {legend(text_of(spec, "legend"), r), r.file, r.column(x), r.column(y), abs_y, points, r.colour});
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
                            false, points, -1});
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

}  // namespace

std::string Names::unique(const std::string& wanted) {
  std::string name = file_stem(wanted);
  for (int i = 2; used_.count(name); ++i) name = file_stem(wanted) + "_" + std::to_string(i);
  used_.insert(name);
  return name;
}

ScenarioFigures scenario_figures(const Json& scenario, const std::string& label, const std::string& stem,
                                 const std::vector<std::string>& engines, Names& names) {
  ScenarioFigures out;
  const Palette palette{engines};
  const std::vector<RunData> runs = write_runs(scenario, stem, names, palette, out);
  for (const Json& spec : scenario.value("figures", Json::array())) {
    const std::string kind = text_of(spec, "kind");
    if (kind == "curves")
      out.plots.push_back(curves_plot(scenario, spec, label, stem, runs, names));
    else if (kind == "bars")
      out.plots.push_back(bars_plot(scenario, spec, label, stem, names, palette, out));
  }
  // Drop plots with nothing to draw (gnuplot refuses an empty plot).
  std::erase_if(out.plots, [](const Plot& p) { return p.curves.empty() && p.bars.columns.empty(); });
  return out;
}

}  // namespace crossdyn::report
