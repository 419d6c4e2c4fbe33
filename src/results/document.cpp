#include "results/document.hpp"

#include <regex>
#include <string>

namespace crossdyn::results {

const std::vector<std::string>& volatile_provenance_fields() {
  static const std::vector<std::string> fields = {"compiler", "cxx_flags", "build_type",    "machine",
                                                  "host",     "cores",     "parallel_jobs", "date",
                                                  "command",  "shard"};
  return fields;
}

namespace {

// Erases `path` ("wall_seconds", "metrics.steps_per_second") from `j`.
void erase_path(Json& j, const std::string& path) {
  const auto dot = path.find('.');
  if (!j.is_object()) return;
  if (dot == std::string::npos) {
    j.erase(path);
    return;
  }
  const std::string head = path.substr(0, dot);
  if (j.contains(head)) erase_path(j[head], path.substr(dot + 1));
}

}  // namespace

Json strip_volatile(Json results) {
  if (results.contains("provenance") && results["provenance"].is_object())
    for (const std::string& f : volatile_provenance_fields()) results["provenance"].erase(f);
  if (results.contains("scenarios") && results["scenarios"].is_array())
    for (Json& sc : results["scenarios"]) {
      if (!sc.is_object() || !sc.contains("volatile") || !sc.contains("runs")) continue;
      for (const Json& path : sc["volatile"])
        for (Json& run : sc["runs"]) erase_path(run, path.get<std::string>());
    }
  return results;
}

std::string strip_volatile_junit(const std::string& junit_xml) {
  // write_junit emits time only as an attribute, ` time="seconds"`.
  static const std::regex time_attribute(R"( time="[^"]*")");
  return std::regex_replace(junit_xml, time_attribute, "");
}

}  // namespace crossdyn::results
