// results_match OLD NEW: do two results.json documents measure the same?
//
// Both are first stripped of their volatile fields by the one function that
// does that (results::strip_volatile, docs/results-format.md). Then every
// check of OLD must be in NEW, in the same order and equal field by field,
// and every metric, unsupported entry, series column and parameter of every
// run of OLD must be equal in NEW (NEW may add metrics, series and fields).
// An OLD document may be of the previous format (crossdyn-results/1): its
// scenario entries are matched by name to NEW's entries of NEW's first
// model, take NEW's list of volatile fields, and its inverse-dynamics
// series `per_state_max_abs` (rows) is compared column by column.
//
// Prints what it compared and every difference; exit 0 when there is none,
// 1 when there is, 2 on bad input. Used to show that a change of the
// harness left suites/ci.yaml's figures alone (docs/results-format.md).
#include <fstream>
#include <iostream>
#include <sstream>

#include "results/document.hpp"

using crossdyn::results::Json;

namespace {

Json load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return Json::parse(s.str());
}

int differences = 0;
void differ(const std::string& what) {
  ++differences;
  if (differences <= 50) std::cout << "DIFFERS: " << what << "\n";
}

// Every member of `old` equal in `now`; returns how many were compared.
int compare_members(const Json& old, const Json& now, const std::string& where) {
  int n = 0;
  if (!old.is_object()) return 0;
  for (auto it = old.begin(); it != old.end(); ++it, ++n) {
    if (!now.is_object() || !now.contains(it.key()))
      differ(where + "." + it.key() + ": missing in NEW");
    else if (now[it.key()] != it.value())
      differ(where + "." + it.key() + ": " + it.value().dump().substr(0, 80) + " vs " +
             now[it.key()].dump().substr(0, 80));
  }
  return n;
}

// The /1 inverse-dynamics rows [{state, tau, ...}] as columns {state: [...], tau: [...]}.
Json rows_to_columns(const Json& rows, const Json& like) {
  Json cols = Json::object();
  for (auto it = like.begin(); it != like.end(); ++it) cols[it.key()] = Json::array();
  for (const Json& r : rows)
    for (auto it = like.begin(); it != like.end(); ++it)
      cols[it.key()].push_back(r.contains(it.key()) ? r[it.key()] : Json(nullptr));
  return cols;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: results_match OLD/results.json NEW/results.json\n";
    return 2;
  }
  Json old, now;
  try {
    old = load(argv[1]);
    now = load(argv[2]);
  } catch (const std::exception& e) {
    std::cerr << "results_match: " << e.what() << "\n";
    return 2;
  }
  const bool old_format = old.value("format", "") != now.value("format", "");
  const std::string first_model = now["models"].at(0).value("name", "");
  auto entry_in_now = [&](const Json& sc) -> Json* {
    const std::string model = sc.value("model", first_model);
    for (Json& n : now["scenarios"])
      if (n.value("name", "") == sc.value("name", "") && n.value("model", "") == model) return &n;
    return nullptr;
  };
  // OLD's entries take NEW's volatile lists (a /1 document has none).
  for (Json& sc : old["scenarios"])
    if (Json* n = entry_in_now(sc); n && !sc.contains("volatile") && n->contains("volatile"))
      sc["volatile"] = (*n)["volatile"];
  old = crossdyn::results::strip_volatile(old);
  now = crossdyn::results::strip_volatile(now);

  // Checks: same order, same fields (NEW's model aside when OLD has none).
  const Json& oc = old["checks"];
  const Json& nc = now["checks"];
  if (oc.size() != nc.size())
    differ("checks: " + std::to_string(oc.size()) + " in OLD, " + std::to_string(nc.size()) + " in NEW");
  for (std::size_t i = 0; i < std::min(oc.size(), nc.size()); ++i) {
    Json n = nc[i];
    if (!oc[i].contains("model")) n.erase("model");
    if (n != oc[i]) differ("checks[" + std::to_string(i) + "]: " + oc[i].dump() + " vs " + nc[i].dump());
  }
  if (compare_members(old["summary"], now["summary"], "summary") == 0) differ("summary: none in OLD");

  // Runs: metrics, unsupported, series, status; parameters; references.
  int runs = 0, metrics = 0, columns = 0, params = 0;
  for (const Json& sc : old["scenarios"]) {
    const std::string name = sc.value("name", "?");
    const Json* n = entry_in_now(sc);
    if (!n) {
      differ("scenario " + name + ": not in NEW");
      continue;
    }
    params += compare_members(sc["params"], (*n)["params"], name + ".params");
    for (std::size_t r = 0; r < sc.value("references", Json::array()).size(); ++r)
      for (const char* k : {"dt", "tolerance", "self_error", "t"})
        if (sc["references"][r][k] != (*n)["references"].at(r)[k])
          differ(name + ".references[" + std::to_string(r) + "]." + k);
    for (const Json& run : sc["runs"]) {
      const std::string where = name + "/" + run.value("engine", "?");
      const Json* nr = nullptr;
      for (const Json& x : (*n)["runs"])
        if (x.value("engine", "") == run.value("engine", "")) nr = &x;
      if (!nr) {
        differ(where + ": no run in NEW");
        continue;
      }
      ++runs;
      for (const char* k : {"status", "reason", "energy_source", "notes", "twin"})
        if (run.contains(k) && (!nr->contains(k) || (*nr)[k] != run[k])) {
          // A /1 matched run's twin is in NEW's notes as well as its twin field.
          if (std::string(k) == "notes" && old_format) continue;
          differ(where + "." + k);
        }
      metrics += compare_members(run.value("metrics", Json::object()), nr->value("metrics", Json::object()),
                                 where + ".metrics");
      compare_members(run.value("unsupported", Json::object()), nr->value("unsupported", Json::object()),
                      where + ".unsupported");
      Json series = run.value("series", Json::object());
      const Json nseries = nr->value("series", Json::object());
      if (old_format && series.contains("per_state_max_abs")) {
        Json like = Json::object();
        like["state"] = nullptr;
        for (const char* k : {"tau", "mass_matrix", "bias", "gravity", "coriolis"}) like[k] = nullptr;
        series = rows_to_columns(series["per_state_max_abs"], like);
      }
      columns += compare_members(series, nseries, where + ".series");
    }
  }
  std::cout << "compared (volatile fields stripped by results::strip_volatile): " << oc.size() << " checks, "
            << runs << " runs, " << metrics << " metrics, " << columns << " series columns, " << params
            << " parameters\n"
            << (differences ? std::to_string(differences) + " differences" : std::string("no differences"))
            << "\n";
  return differences ? 1 : 0;
}
