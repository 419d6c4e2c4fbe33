#include "harness/shard.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <optional>

#include "crossdyn/engine.hpp"

namespace crossdyn::harness {
namespace {

using results::Json;

// A whole decimal number, or nothing (no sign, no spaces, no trailing text).
std::optional<long> whole_number(const std::string& s) {
  long v = 0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || p != end || v < 0) return std::nullopt;
  return v;
}

long env_number(const Getenv& getenv, const char* name, const std::string& why) {
  const char* v = getenv(name);
  if (!v) throw InputError("--shard auto: " + std::string(name) + " is not set (" + why + ")");
  const auto n = whole_number(v);
  if (!n) throw InputError("--shard auto: " + std::string(name) + "=" + v + " is not a whole number");
  return *n;
}

Shard checked(long k, long n, const std::string& from) {
  if (n < 1) throw InputError(from + ": the shard count must be at least 1, got " + std::to_string(n));
  if (k < 1 || k > n)
    throw InputError(from + ": shard " + std::to_string(k) + " of " + std::to_string(n) + " is not in 1.." +
                     std::to_string(n));
  return {static_cast<int>(k), static_cast<int>(n)};
}

Shard shard_of(const Json& doc, const std::string& name) {
  const Json& p = doc.at("provenance");
  if (!p.contains("shard")) return {};
  const Json& s = p["shard"];
  if (!s.is_object() || !s.contains("index") || !s.contains("count") || !s["index"].is_number_integer() ||
      !s["count"].is_number_integer())
    throw InputError(name + ": provenance.shard is not {index, count}");
  return checked(s["index"].get<long>(), s["count"].get<long>(), name + ": provenance.shard");
}

void same(const Json& a, const Json& b, const std::string& what, const std::string& name_a,
          const std::string& name_b) {
  if (a != b)
    throw InputError(name_b + ": " + what + " differs from " + name_a +
                     "'s (shards of different suites, models or builds cannot merge)");
}

}  // namespace

Shard parse_shard(const std::string& spec, int shard_count, const Getenv& getenv) {
  if (spec == "auto") {
    if (getenv("SLURM_ARRAY_TASK_ID")) {
      const std::string why = "a Slurm array task sets it";
      const long id = env_number(getenv, "SLURM_ARRAY_TASK_ID", why);
      const long min = env_number(getenv, "SLURM_ARRAY_TASK_MIN", why);
      const long count = env_number(getenv, "SLURM_ARRAY_TASK_COUNT", why);
      return checked(id - min + 1, count,
                     "--shard auto (Slurm: SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of "
                     "SLURM_ARRAY_TASK_COUNT; the array must be contiguous, step 1)");
    }
    if (getenv("JOB_COMPLETION_INDEX")) {
      const long index = env_number(getenv, "JOB_COMPLETION_INDEX", "a Kubernetes indexed Job sets it");
      const long count = shard_count > 0
                             ? shard_count
                             : env_number(getenv, kShardCountVariable,
                                          "give --shard-count N, or set it to the Job's completions");
      return checked(index + 1, count, "--shard auto (Kubernetes: JOB_COMPLETION_INDEX + 1 of N)");
    }
    throw InputError(
        "--shard auto: neither SLURM_ARRAY_TASK_ID (a Slurm array) nor JOB_COMPLETION_INDEX (a Kubernetes "
        "indexed Job) is set; give --shard K/N");
  }
  const auto slash = spec.find('/');
  const auto k = whole_number(spec.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : whole_number(spec.substr(slash + 1));
  if (!k || !n) throw InputError("--shard " + spec + ": expected K/N (shard K of N, 1 <= K <= N) or auto");
  if (shard_count > 0 && shard_count != *n)
    throw InputError("--shard " + spec + " and --shard-count " + std::to_string(shard_count) + " disagree");
  return checked(*k, *n, "--shard " + spec);
}

std::pair<std::size_t, std::size_t> shard_range(const Shard& s, std::size_t total) {
  const auto k = static_cast<std::size_t>(s.index), n = static_cast<std::size_t>(s.count);
  return {(k - 1) * total / n, k * total / n};
}

Json merge_shards(const std::vector<Json>& docs, const std::vector<std::string>& names) {
  if (docs.empty()) throw InputError("merge: no results to merge");
  std::map<int, std::size_t> by_index;  // shard index -> document
  int count = 0;
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const Json& d = docs[i];
    if (!d.is_object() || d.value("format", "") != results::kResultsFormat || !d.contains("provenance") ||
        !d.contains("scenarios") || !d.contains("checks"))
      throw InputError(names[i] + ": not a " + std::string(results::kResultsFormat) + " results document");
    const Shard s = shard_of(d, names[i]);
    if (count == 0) count = s.count;
    if (s.count != count)
      throw InputError(names[i] + ": shard " + s.str() + ", but " + names[by_index.begin()->second] +
                       " is one of " + std::to_string(count));
    if (const auto it = by_index.find(s.index); it != by_index.end())
      throw InputError(names[i] + ": shard " + s.str() + " again (also " + names[it->second] + ")");
    by_index[s.index] = i;
  }
  for (int k = 1; k <= count; ++k)
    if (!by_index.count(k))
      throw InputError("merge: shard " + std::to_string(k) + "/" + std::to_string(count) +
                       " is missing (give every shard's results)");

  const std::size_t first = by_index.begin()->second;
  Json merged = docs[first];
  const std::string& first_name = names[first];
  for (Json& sc : merged["scenarios"]) {
    sc["runs"] = Json::array();
    sc.erase("references");
  }
  merged["checks"] = Json::array();
  for (const auto& [k, i] : by_index) {
    const Json& d = docs[i];
    for (const char* key : {"suite", "models", "engines"})
      same(merged.value(key, Json()), d.value(key, Json()), key, first_name, names[i]);
    same(merged["provenance"].value("suite_sha1", ""), d["provenance"].value("suite_sha1", ""),
         "the suite file's SHA-1", first_name, names[i]);
    if (d["scenarios"].size() != merged["scenarios"].size())
      throw InputError(names[i] + ": " + std::to_string(d["scenarios"].size()) + " scenario entries, " +
                       first_name + " has " + std::to_string(merged["scenarios"].size()));
    for (std::size_t j = 0; j < d["scenarios"].size(); ++j) {
      const Json& sc = d["scenarios"][j];
      Json& into = merged["scenarios"][j];
      Json meta = sc, into_meta = into;  // the entry without what shards split
      for (Json* m : {&meta, &into_meta}) m->erase("runs"), m->erase("references");
      same(into_meta, meta,
           "scenario entry " + sc.value("name", "?") + " on " + sc.value("model", "?") + " (its parameters)",
           first_name, names[i]);
      for (const Json& run : sc["runs"]) into["runs"].push_back(run);
      if (!sc.contains("references")) continue;
      if (!into.contains("references"))
        into["references"] = sc["references"];
      else
        same(into["references"], sc["references"],
             "the references of " + sc.value("name", "?") + " on " + sc.value("model", "?"), first_name,
             names[i]);
    }
    for (const Json& c : d["checks"]) merged["checks"].push_back(c);
  }
  Json summary{{"pass", 0}, {"fail", 0}, {"skip", 0}, {"unresolved", 0}, {"missing", 0}};
  for (const Json& c : merged["checks"]) {
    const std::string status = c.value("status", "");
    if (!summary.contains(status))
      throw InputError(first_name + ": a check with status '" + status + "' (not a " +
                       std::string(results::kResultsFormat) + " status)");
    summary[status] = summary[status].get<int>() + 1;
  }
  merged["summary"] = summary;
  // Keys in run_suite's order: "references" just before "runs".
  for (Json& sc : merged["scenarios"]) {
    Json ordered = Json::object();
    for (auto it = sc.begin(); it != sc.end(); ++it) {
      if (it.key() == "references") continue;
      if (it.key() == "runs" && sc.contains("references")) ordered["references"] = sc["references"];
      ordered[it.key()] = it.value();
    }
    sc = ordered;
  }
  merged["provenance"]["shard"] = {{"merged", count}};
  return merged;
}

}  // namespace crossdyn::harness
