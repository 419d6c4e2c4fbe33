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

// An engine's colour is its index in the results' engine list, so it is the
// same in every plot of a report.
struct Palette {
  const std::vector<std::string>& engines;
  int of(const std::string& engine) const {
    const auto it = std::find(engines.begin(), engines.end(), engine);
    return static_cast<int>(it - engines.begin());  // engines.size() for an unknown one
  }
};

bool ok_run(const Json& run) { return run.value("status", "") == "ok" && run.contains("series"); }

// One CSV of the columns `keys` of `series` (each an array of equal length).
// Returns false if any column is missing or empty.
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

bool has_finite(const Json& column) {
  if (!column.is_array()) return false;
  for (const Json& v : column)
    if (std::isfinite(number_or_nan(v))) return true;
  return false;
}

// The numeric array columns of a run's series, `first` leading.
std::vector<std::string> columns(const Json& series, const std::string& first) {
  std::vector<std::string> keys{first};
  for (auto it = series.begin(); it != series.end(); ++it)
    if (it.key() != first && it.value().is_array()) keys.push_back(it.key());
  return keys;
}

int column_of(const std::vector<std::string>& keys, const std::string& k) {
  const auto it = std::find(keys.begin(), keys.end(), k);
  return it == keys.end() ? 0 : static_cast<int>(it - keys.begin()) + 1;
}

// Per-run CSVs of a scenario whose series share an x column (t or dt).
struct RunData {
  std::string engine, file;
  std::vector<std::string> keys;
  const Json* run;
  int colour;
};

std::vector<RunData> write_runs(const Json& sc, const std::string& stem, const std::string& x, Names& names,
                                const Palette& palette, ScenarioFigures& out) {
  std::vector<RunData> runs;
  for (const Json& run : sc["runs"]) {
    if (!ok_run(run) || !run["series"].contains(x)) continue;
    const std::string engine = run.value("engine", "?");
    RunData d{engine, "data/" + names.unique(stem + "__" + file_stem(engine)) + ".csv",
              columns(run["series"], x), &run, palette.of(engine)};
    out.data.push_back({d.file, series_csv(run["series"], d.keys)});
    runs.push_back(std::move(d));
  }
  return runs;
}

// One curve per run that has a finite value in column `key`.
void add_curves(Plot& p, const std::vector<RunData>& runs, const std::string& x, const std::string& key,
                bool abs_y, bool points) {
  for (const RunData& r : runs) {
    if (!has_finite((*r.run)["series"][key])) continue;
    p.curves.push_back(
        {r.engine, r.file, column_of(r.keys, x), column_of(r.keys, key), abs_y, points, r.colour});
  }
}

std::string energy_scale_note(const Json& model) {
  return "energy scale = " + short_number(model.value("energy_scale", Json())) +
         " J (the arm's potential energy pointing straight up; without gravity, the initial kinetic energy)";
}

std::string energy_sources(const std::vector<RunData>& runs) {
  std::string s;
  for (const RunData& r : runs)
    if (r.run->contains("energy_source"))
      s += (s.empty() ? "" : ", ") + r.engine + ": " + (*r.run)["energy_source"].get<std::string>();
  return s.empty() ? "" : " Energy taken from — " + s + ".";
}

double reference_self_error(const Json& sc) {
  if (!sc.contains("references") || sc["references"].empty()) return NAN;
  const Json& refs = sc["references"];
  const double dt = number_or_nan(sc["params"].value("dt", Json()));
  for (const Json& r : refs)
    if (number_or_nan(r.value("dt", Json())) == dt) return number_or_nan(r.value("self_error", Json()));
  return number_or_nan(refs[0].value("self_error", Json()));
}

void trajectory_figures(const Json& sc, const Json& model, const std::string& stem, Names& names,
                        const Palette& palette, ScenarioFigures& out) {
  const std::vector<RunData> runs = write_runs(sc, stem, "t", names, palette, out);
  const std::string name = sc.value("name", "?");
  Plot drift{names.unique(stem + "__energy_drift"), name + ": relative energy drift", "time t (s)",
             "|E(t) − E(0)| / energy scale (1)"};
  add_curves(drift, runs, "t", "energy_drift", true, false);
  drift.caption = "Energy drift against time, one curve per engine/variant; " + energy_scale_note(model) +
                  "." + energy_sources(runs) + " " + kFloorNote;
  out.plots.push_back(drift);

  Plot err{names.unique(stem + "__error"), name + ": joint-angle error against the reference", "time t (s)",
           "max over joints |q_i − q_ref,i| (rad)"};
  add_curves(err, runs, "t", "error", false, false);
  const double self = reference_self_error(sc);
  if (std::isfinite(self))
    err.hlines.push_back({"reference's own error (" + short_number(self) + " rad)", self});
  err.caption =
      "Largest joint-angle error against the analytic reference at each sample. The dashed line is the "
      "reference's own error estimate: errors near it cannot be told from zero. " +
      kFloorNote;
  out.plots.push_back(err);

  struct Extra {
    const char* key;
    const char* what;
    const char* ylabel;
  };
  for (const Extra& e : {Extra{"work_energy_residual", "work–energy residual",
                               "|E(t) − E(0) − W(t)| / energy scale (1), W = work of the applied torques"},
                         Extra{"momentum_drift", "angular momentum drift",
                               "|L(t) − L(0)| / |L(0)| (1), L about the base axis"},
                         Extra{"joint_separation", "joint separation", "largest joint gap (m)"}}) {
    Plot p{names.unique(stem + "__" + e.key), name + ": " + e.what, "time t (s)", e.ylabel};
    add_curves(p, runs, "t", e.key, true, false);
    if (p.curves.empty()) continue;
    p.caption =
        std::string("The ") + e.what + " against time, for the engines that measure it. " + kFloorNote;
    out.plots.push_back(p);
  }
}

void sweep_figures(const Json& sc, const std::string& stem, Names& names, const Palette& palette,
                   ScenarioFigures& out) {
  const std::vector<RunData> runs = write_runs(sc, stem, "dt", names, palette, out);
  const std::string name = sc.value("name", "?");
  Plot speed{names.unique(stem + "__speed_accuracy"), name + ": speed against accuracy",
             "speed (steps per second of wall-clock time, 1/s)", "max joint-angle error over the run (rad)"};
  speed.logx = true;
  for (const RunData& r : runs) {
    const Json& s = (*r.run)["series"];
    if (!has_finite(s["error"]) || !has_finite(s.value("steps_per_second", Json()))) continue;
    speed.curves.push_back({r.engine, r.file, column_of(r.keys, "steps_per_second"),
                            column_of(r.keys, "error"), false, true, r.colour});
  }
  speed.caption =
      "One point per time step of the sweep (dt = " + brief(sc["params"].value("dts", Json())) +
      " s); up and to the left is slow and inaccurate, down and to the right fast and accurate. Speeds are "
      "wall-clock figures of this machine (see Reproducibility). " +
      kFloorNote;
  if (!speed.curves.empty()) out.plots.push_back(speed);

  Plot conv{names.unique(stem + "__convergence"), name + ": convergence with the time step",
            "time step dt (s)", "max joint-angle error over the run (rad)"};
  conv.logx = true;
  double dmin = INFINITY, dmax = 0;
  std::map<int, std::pair<double, double>> anchors;  // expected order -> (dt, largest fitted error there)
  for (const RunData& r : runs) {
    const Json& s = (*r.run)["series"];
    const Json& m = (*r.run).value("metrics", Json::object());
    if (!has_finite(s["error"])) continue;
    const Json order = m.value("convergence_order", Json());
    const int expected = m.value("expected_order", 0);
    std::string title = r.engine + ": ";
    title += order.is_number() ? "fitted order " + short_number(order) : std::string("no order fitted");
    if (expected > 0) title += " (expected " + std::to_string(expected) + ")";
    conv.curves.push_back(
        {title, r.file, column_of(r.keys, "dt"), column_of(r.keys, "error"), false, true, r.colour});
    for (std::size_t i = 0; i < s["dt"].size(); ++i) {
      const double dt = number_or_nan(s["dt"][i]);
      dmin = std::min(dmin, dt), dmax = std::max(dmax, dt);
      const bool fitted = s.contains("fitted") && i < s["fitted"].size() && s["fitted"][i] == true;
      if (!fitted || expected <= 0) continue;
      auto& a = anchors[expected];
      const double e = number_or_nan(s["error"][i]);
      if (dt > a.first || (dt == a.first && e > a.second)) a = {dt, e};
    }
  }
  if (!runs.empty() && has_finite((*runs[0].run)["series"].value("reference_error", Json())))
    conv.curves.push_back({"reference's own error", runs[0].file, column_of(runs[0].keys, "dt"),
                           column_of(runs[0].keys, "reference_error"), false, true, -1});
  for (const auto& [order, a] : anchors)
    conv.slopes.push_back(
        {"slope " + std::to_string(order) + " guide (expected order " + std::to_string(order) + ")", a.first,
         2.0 * a.second, static_cast<double>(order)});
  if (dmax > 0) conv.xmin = dmin / 1.3, conv.xmax = dmax * 1.3;
  conv.caption =
      "Error against time step, log–log: a slope p means error ∝ dt^p. The fitted order (legend) is the "
      "least-squares slope over the points in the asymptotic range (above 100× the reference's own error, "
      "below 0.1 rad); the dotted guides have the expected order's slope, drawn through twice the coarsest "
      "fitted error. " +
      kFloorNote;
  if (!conv.curves.empty()) out.plots.push_back(conv);
}

void matched_figures(const Json& sc, const Json& model, const std::string& stem, Names& names,
                     const Palette& palette, ScenarioFigures& out) {
  const std::vector<RunData> runs = write_runs(sc, stem, "t", names, palette, out);
  const std::string name = sc.value("name", "?");
  Plot err{names.unique(stem + "__error"), name + ": error against the same integrator in the analytic model",
           "time t (s)", "max over joints |q_i − q_twin,i| (rad)"};
  add_curves(err, runs, "t", "error", false, false);
  err.caption =
      "Each engine against an analytic twin stepping the same integrator at the same dt: differences left "
      "are the engine's dynamics, not its integrator. " +
      kFloorNote;
  if (!err.curves.empty()) out.plots.push_back(err);
  Plot de{names.unique(stem + "__energy_difference"), name + ": energy against the matched twin",
          "time t (s)", "|E(t) − E_twin(t)| / energy scale (1)"};
  add_curves(de, runs, "t", "energy_difference", true, false);
  de.caption =
      "Energy difference to the matched analytic twin; " + energy_scale_note(model) + ". " + kFloorNote;
  if (!de.curves.empty()) out.plots.push_back(de);
}

// The inverse-dynamics terms: metric prefix, series key, display name.
struct Term {
  const char* metric;
  const char* key;
  const char* label;
};
const Term kTerms[] = {{"torque", "tau", "tau (N·m)"},
                       {"mass_matrix", "mass_matrix", "M (kg·m²)"},
                       {"bias", "bias", "bias C·qd+G (N·m)"},
                       {"gravity", "gravity", "G (N·m)"},
                       {"coriolis", "coriolis", "Coriolis C·qd (N·m)"}};

void inverse_figures(const Json& sc, const std::string& stem, Names& names, const Palette& palette,
                     ScenarioFigures& out) {
  std::vector<const Json*> runs;
  for (const Json& run : sc["runs"])
    if (run.value("status", "") == "ok") runs.push_back(&run);
  // Per-state errors, one CSV per engine.
  for (const Json* run : runs) {
    const Json rows =
        run->contains("series") ? (*run)["series"].value("per_state_max_abs", Json::array()) : Json::array();
    std::ostringstream s;
    s << "state,tau,mass_matrix,bias,gravity,coriolis\n";
    for (const Json& r : rows) {
      s << r.value("state", -1);
      for (const Term& t : kTerms) s << "," << exact_number(number_or_nan(r.value(t.key, Json())));
      s << "\n";
    }
    out.data.push_back(
        {"data/" + names.unique(stem + "__" + file_stem(run->value("engine", "?"))) + ".csv", s.str()});
  }
  // Max abs error per term: rows = terms, columns = engines.
  std::ostringstream s;
  s << "term";
  Plot p{names.unique(stem + "__torque_terms"),
         sc.value("name", "?") + ": dynamics terms against the analytic model",
         "term of tau = M(q) qdd + C(q,qd) qd + G(q)", "max abs error over the states (N·m; M in kg·m²)"};
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string engine = runs[i]->value("engine", "?");
    s << "," << csv_field(engine);
    bool any = false;
    for (const Term& t : kTerms)
      any |= std::isfinite(number_or_nan(
          (*runs[i]).value("metrics", Json::object()).value(std::string(t.metric) + "_max_abs", Json())));
    if (any) {
      p.bars.columns.push_back(static_cast<int>(i) + 2);
      p.bars.titles.push_back(engine);
      p.bars.colors.push_back(palette.of(engine));
    } else {
      missing.push_back(engine);
    }
  }
  s << "\n";
  for (const Term& t : kTerms) {
    s << csv_field(t.label);
    for (const Json* run : runs)
      s << ","
        << exact_number(number_or_nan(
               run->value("metrics", Json::object()).value(std::string(t.metric) + "_max_abs", Json())));
    s << "\n";
  }
  p.bars.data = "data/" + names.unique(stem + "__terms") + ".csv";
  out.data.push_back({p.bars.data, s.str()});
  std::string none;
  for (const std::string& m : missing) none += (none.empty() ? "" : ", ") + m;
  p.caption =
      "Largest absolute error of each term over " + brief(sc["params"].value("states", Json())) +
      " random states (seed " + brief(sc["params"].value("seed", Json())) +
      "), grouped by term, one bar per engine. A missing bar is a term the engine does not offer (n/a "
      "in the table)." +
      (none.empty() ? "" : " No terms at all from: " + none + ".") + " " + kFloorNote;
  if (!p.bars.columns.empty()) out.plots.push_back(p);
}

}  // namespace

std::string Names::unique(const std::string& wanted) {
  std::string name = file_stem(wanted);
  for (int i = 2; used_.count(name); ++i) name = file_stem(wanted) + "_" + std::to_string(i);
  used_.insert(name);
  return name;
}

ScenarioFigures scenario_figures(const Json& scenario, const Json& model,
                                 const std::vector<std::string>& engines, Names& names) {
  ScenarioFigures out;
  const Palette palette{engines};
  const std::string type = scenario["params"].value("type", "");
  const std::string stem = file_stem(scenario.value("name", "scenario"));
  if (type == "inverse_dynamics")
    inverse_figures(scenario, stem, names, palette, out);
  else if (type == "timestep_sweep")
    sweep_figures(scenario, stem, names, palette, out);
  else if (type == "integrator_matched")
    matched_figures(scenario, model, stem, names, palette, out);
  else if (type == "free_swing" || type == "driven" || type == "zero_gravity_spin")
    trajectory_figures(scenario, model, stem, names, palette, out);
  // Drop plots with nothing to draw (gnuplot refuses an empty plot).
  std::erase_if(out.plots, [](const Plot& p) { return p.curves.empty() && p.bars.columns.empty(); });
  return out;
}

}  // namespace crossdyn::report
