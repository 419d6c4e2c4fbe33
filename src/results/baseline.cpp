#include "results/baseline.hpp"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "crossdyn/engine.hpp"
#include "results/causes.hpp"
#include "results/document.hpp"

namespace crossdyn::results {
namespace {

using Key =
    std::tuple<std::string, std::string, std::string, std::string>;  // engine, model, scenario, metric

std::string s_of(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

Key key_of(const Json& c) {
  return {s_of(c, "engine"), s_of(c, "model"), s_of(c, "scenario"), s_of(c, "metric")};
}

std::string num(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
std::string num(const Json& v) { return v.is_number() ? num(v.get<double>()) : "-"; }

const Json* scenario_of(const Json& r, const std::string& name, const std::string& model) {
  for (const Json& sc : r["scenarios"])
    if (s_of(sc, "name") == name && s_of(sc, "model") == model) return &sc;
  return nullptr;
}
const Json* run_of(const Json* sc, const std::string& engine) {
  if (!sc || !sc->contains("runs") || !(*sc)["runs"].is_array()) return nullptr;
  for (const Json& run : (*sc)["runs"])
    if (s_of(run, "engine") == engine) return &run;
  return nullptr;
}

double roundoff_floor(const Json& r, const std::string& engine) {
  for (const Json& e : r["engines"])
    if (s_of(e, "label") == engine && s_of(e.value("info", Json::object()), "precision") == "float32")
      return 16 * static_cast<double>(FLT_EPSILON);
  return 16 * DBL_EPSILON;
}

// The floor of (engine, model, scenario, metric) in document r.
double floor_in(const Json& r, const Key& k) {
  const auto& [engine, model, scenario, metric] = k;
  double f = roundoff_floor(r, engine);
  const Json* sc = scenario_of(r, scenario, model);
  const Json* run = run_of(sc, engine);
  if (!sc || !run) return f;
  for (const Json& m : sc->value("metric_info", Json::array()))
    if (s_of(m, "name") == metric && m.contains("resolved_by")) {
      const Json v = run->value("metrics", Json::object()).value(s_of(m, "resolved_by"), Json());
      if (v.is_number()) f = std::max(f, 3 * std::fabs(v.get<double>()));
    }
  return f;
}

double ratio_of(double now, double before, double floor) {
  return std::max(std::fabs(now), floor) / std::max(std::fabs(before), floor);
}

void recount(Json& results) {
  Json& s = results["summary"];
  for (const char* k : {"pass", "fail", "skip", "unresolved", "missing"}) s[k] = 0;
  for (const Json& c : results["checks"]) {
    const std::string st = s_of(c, "status");
    if (s.contains(st)) s[st] = s[st].get<int>() + 1;
  }
}

void require_results(const Json& r, const std::string& source) {
  if (!r.is_object() || s_of(r, "format") != kResultsFormat || !r.contains("checks") ||
      !r["checks"].is_array() || !r.contains("scenarios") || !r["scenarios"].is_array() ||
      !r.contains("engines"))
    throw InputError(source + ": not a " + std::string(kResultsFormat) + " results document");
}

}  // namespace

void apply_baseline(Json& results, const Json& baseline_in, double factor, const std::string& source) {
  require_results(baseline_in, source);
  const Json baseline = strip_volatile(baseline_in);  // never compare a clock's figure
  std::map<Key, const Json*> old;
  for (const Json& c : baseline["checks"]) old[key_of(c)] = &c;
  for (Json& c : results["checks"]) {
    const auto it = old.find(key_of(c));
    if (it == old.end() || !c["measured"].is_number() || !(*it->second)["measured"].is_number()) continue;
    const double now = c["measured"].get<double>(), before = (*it->second)["measured"].get<double>();
    const double floor = std::max(floor_in(results, key_of(c)), floor_in(baseline, key_of(c)));
    const double ratio = ratio_of(now, before, floor);
    c["baseline"] = {{"value", before},
                     {"floor", floor},
                     {"ratio", ratio},
                     {"change", ratio > 1.01 ? "worse" : (ratio < 1 / 1.01 ? "better" : "same")}};
    if (ratio > factor && c["status"] != "skip" && c["status"] != "missing") {
      c["status"] = "fail";
      char buf[200];
      std::snprintf(buf, sizeof buf, "regressed: %s times the baseline's %s (%s), more than the factor %s",
                    num(ratio).c_str(), num(before).c_str(), source.c_str(), num(factor).c_str());
      const std::string reason = s_of(c, "reason");
      c["reason"] = std::string(buf) + (reason.empty() ? "" : "; " + reason);
    }
  }
  // Every metric of every run: its ratio (volatile ones are not in `baseline`).
  const Json stripped_now = strip_volatile(results);
  for (std::size_t i = 0; i < results["scenarios"].size(); ++i) {
    Json& sc = results["scenarios"][i];
    const Json* osc = scenario_of(baseline, s_of(sc, "name"), s_of(sc, "model"));
    for (std::size_t j = 0; j < sc["runs"].size(); ++j) {
      Json& run = sc["runs"][j];
      const Json* orun = run_of(osc, s_of(run, "engine"));
      if (!orun || !run.contains("metrics")) continue;
      const Json now_metrics = stripped_now["scenarios"][i]["runs"][j].value("metrics", Json::object());
      const Json old_metrics = orun->value("metrics", Json::object());
      Json ratios = Json::object();
      for (auto m = now_metrics.begin(); m != now_metrics.end(); ++m) {
        if (!m->is_number() || !old_metrics.contains(m.key()) || !old_metrics[m.key()].is_number()) continue;
        const Key k{s_of(run, "engine"), s_of(sc, "model"), s_of(sc, "name"), m.key()};
        const double floor = std::max(floor_in(results, k), floor_in(baseline, k));
        ratios[m.key()] = ratio_of(m->get<double>(), old_metrics[m.key()].get<double>(), floor);
      }
      if (!ratios.empty()) run["baseline_ratios"] = ratios;
    }
  }
  results["baseline"] = {{"file", source},
                         {"factor", factor},
                         {"crossdyn_version", baseline["provenance"].value("crossdyn_version", "")}};
  recount(results);
}

std::vector<Change> diff_checks(const Json& old_results, const Json& new_results) {
  require_results(old_results, "OLD");
  require_results(new_results, "NEW");
  std::map<Key, const Json*> old;
  for (const Json& c : old_results["checks"]) old[key_of(c)] = &c;
  std::vector<Change> out;
  for (const Json& c : new_results["checks"]) {
    const Key k = key_of(c);
    const auto it = old.find(k);
    Change ch{std::get<0>(k),
              std::get<1>(k),
              std::get<2>(k),
              std::get<3>(k),
              it == old.end() ? "absent" : s_of(*it->second, "status"),
              s_of(c, "status"),
              it == old.end() ? Json() : (*it->second)["measured"],
              c["measured"],
              1.0};
    if (ch.old_value.is_number() && ch.new_value.is_number()) {
      const double floor = std::max(floor_in(new_results, k), floor_in(old_results, k));
      ch.ratio = ratio_of(ch.new_value.get<double>(), ch.old_value.get<double>(), floor);
    }
    const bool status_changed = ch.old_status != ch.new_status;
    if (status_changed || ch.ratio > 1.01 || ch.ratio < 1 / 1.01) out.push_back(ch);
  }
  for (const Json& c : old_results["checks"]) {
    const Key k = key_of(c);
    const bool still = std::any_of(new_results["checks"].begin(), new_results["checks"].end(),
                                   [&](const Json& n) { return key_of(n) == k; });
    if (!still)
      out.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), s_of(c, "status"),
                     "absent", c["measured"], Json(), 1.0});
  }
  // Worst first: a new failure, then the largest ratio.
  std::stable_sort(out.begin(), out.end(), [](const Change& a, const Change& b) {
    const bool fa = a.new_status == "fail" && a.old_status != "fail",
               fb = b.new_status == "fail" && b.old_status != "fail";
    if (fa != fb) return fa;
    return a.ratio > b.ratio;
  });
  return out;
}

void write_diff_table(const std::vector<Change>& changes, std::ostream& out) {
  char line[400];
  std::snprintf(line, sizeof line, "%-32s %-6s %-20s %-30s %-11s %-11s %-9s %s\n", "engine", "model",
                "scenario", "check", "old", "new", "new/old", "status");
  out << line;
  for (const Change& c : changes) {
    const std::string status =
        c.old_status == c.new_status ? c.new_status : c.old_status + " -> " + c.new_status;
    std::snprintf(line, sizeof line, "%-32s %-6s %-20s %-30s %-11s %-11s %-9s %s\n", c.engine.c_str(),
                  c.model.c_str(), c.scenario.c_str(), c.metric.c_str(), num(c.old_value).c_str(),
                  num(c.new_value).c_str(), num(c.ratio).c_str(), status.c_str());
    out << line;
  }
  out << "\n"
      << changes.size() << (changes.size() == 1 ? " check changed" : " checks changed")
      << " (status, or the measured value by more than 1%; values below their floor count as the floor)\n";
}

void write_diff_markdown(const std::vector<Change>& changes, const Json& old_results, const Json& new_results,
                         std::ostream& out) {
  int worse = 0, better = 0, newly_failing = 0;
  for (const Change& c : changes) {
    worse += c.ratio > 1.01, better += c.ratio < 1 / 1.01;
    newly_failing += c.new_status == "fail" && c.old_status != "fail";
  }
  out << "### crossdyn diff: " << s_of(old_results["provenance"], "crossdyn_version") << " → "
      << s_of(new_results["provenance"], "crossdyn_version") << "\n\n"
      << changes.size() << " checks changed: " << newly_failing << " newly failing, " << worse << " worse, "
      << better << " better (ratio new/old, each value at least its floor).\n\n";
  if (changes.empty()) return;
  out << "| engine | model | scenario | check | old | new | new/old | status "
         "|\n|---|---|---|---|---|---|---|---|\n";
  for (const Change& c : changes) {
    const std::string status =
        c.old_status == c.new_status ? c.new_status : c.old_status + " → **" + c.new_status + "**";
    out << "| " << c.engine << " | " << c.model << " | " << c.scenario << " | " << c.metric << " | "
        << num(c.old_value) << " | " << num(c.new_value) << " | " << num(c.ratio) << " | " << status
        << " |\n";
  }
  out << "\n";
}

void write_summary_markdown(const Json& r, std::ostream& out) {
  const Json& s = r["summary"];
  const bool failed = s.value("fail", 0) > 0;
  out << "### crossdyn " << s_of(r["suite"], "name") << ": " << (failed ? "❌ failed" : "✅ passed") << "\n\n"
      << s.value("pass", 0) << " pass, " << s.value("fail", 0) << " fail, " << s.value("unresolved", 0)
      << " unresolved, " << s.value("skip", 0) << " skip";
  if (r.contains("baseline"))
    out << "; against baseline " << s_of(r["baseline"], "file") << " ("
        << s_of(r["baseline"], "crossdyn_version") << "), factor "
        << num(r["baseline"].value("factor", Json()));
  out << ". crossdyn " << s_of(r["provenance"], "crossdyn_version") << ".\n\n";
  std::vector<const Json*> fails, worse, better;
  for (const Json& c : r["checks"]) {
    if (s_of(c, "status") == "fail") fails.push_back(&c);
    if (c.contains("baseline")) {
      if (s_of(c["baseline"], "change") == "worse") worse.push_back(&c);
      if (s_of(c["baseline"], "change") == "better") better.push_back(&c);
    }
  }
  auto ratio = [](const Json* c) {
    return c->contains("baseline") ? (*c)["baseline"]["ratio"].get<double>() : 1.0;
  };
  auto row = [&](const Json* c) {
    out << "| " << s_of(*c, "engine") << " | " << s_of(*c, "model") << " | " << s_of(*c, "scenario") << " | "
        << s_of(*c, "metric") << " | " << num((*c)["measured"]) << " | " << num((*c)["threshold"]) << " | "
        << (c->contains("baseline") ? num((*c)["baseline"]["value"]) + " (×" + num(ratio(c)) + ")" : "-")
        << " |\n";
  };
  const char* header =
      "| engine | model | scenario | check | measured | threshold | baseline (ratio) "
      "|\n|---|---|---|---|---|---|---|\n";
  constexpr std::size_t kRows = 10;
  if (!fails.empty()) {
    out << "**Failed checks** (" << fails.size() << ")\n\n" << header;
    for (std::size_t i = 0; i < fails.size() && i < kRows; ++i) row(fails[i]);
    if (fails.size() > kRows) out << "\n… and " << fails.size() - kRows << " more (results.json has all).\n";
    out << "\n";
  }
  if (const auto causes = likely_causes(r); !causes.empty()) {
    out << "**Likely causes**\n\n";
    for (const Cause& c : causes) out << "- " << c.engine << " on " << c.model << ": " << c.text << "\n";
    out << "\n";
  }
  if (r.contains("baseline")) {
    std::sort(worse.begin(), worse.end(), [&](auto a, auto b) { return ratio(a) > ratio(b); });
    std::sort(better.begin(), better.end(), [&](auto a, auto b) { return ratio(a) < ratio(b); });
    out << "**Worse than the baseline** (" << worse.size() << ", largest first)\n\n";
    if (!worse.empty()) {
      out << header;
      for (std::size_t i = 0; i < worse.size() && i < kRows; ++i) row(worse[i]);
    }
    out << "\n**Better than the baseline**: " << better.size() << " checks.\n";
  }
}

}  // namespace crossdyn::results
