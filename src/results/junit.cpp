#include "results/junit.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

namespace crossdyn::results {
namespace {

// The shortest decimal that reads back exactly; "-" for null.
std::string full_number(const Json& v) {
  if (!v.is_number()) return "-";
  const double d = v.get<double>();
  if (!std::isfinite(d)) return std::isnan(d) ? "nan" : (d > 0 ? "inf" : "-inf");
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

// The unit a check's metric is measured in, from its scenario entry's metric_info.
std::string unit_of(const Json& results, const Json& check) {
  for (const Json& sc : results["scenarios"]) {
    if (sc.value("name", "") != check.value("scenario", "") ||
        sc.value("model", "") != check.value("model", ""))
      continue;
    for (const Json& m : sc.value("metric_info", Json::array()))
      if (m.value("name", "") == check.value("metric", "")) return m.value("unit", "");
  }
  return "";
}

// Wall-clock seconds of every run of `engine` (its jobs, all scenarios and models).
double wall_seconds_of(const Json& results, const std::string& engine) {
  double total = 0;
  for (const Json& sc : results["scenarios"])
    for (const Json& run : sc.value("runs", Json::array()))
      if (run.value("engine", "") == engine && run.contains("wall_seconds") &&
          run["wall_seconds"].is_number())
        total += run["wall_seconds"].get<double>();
  return total;
}

// More than one model: testcases and table rows name theirs.
bool several_models(const Json& results) {
  return results.contains("models") && results["models"].is_array() && results["models"].size() > 1;
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t')
          o += ' ';
        else
          o += c;
    }
  }
  return o;
}

std::string short_number(const Json& v) {
  if (v.is_null()) return "-";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3g", v.get<double>());
  return buf;
}

void write_junit(const Json& results, std::ostream& out) {
  // One <testsuite> per engine, one <testcase> per scenario x check
  // ("model/scenario.metric" when the suite has several models).
  const bool several = several_models(results);
  std::map<std::string, std::vector<const Json*>> by_engine;
  for (const auto& c : results["checks"]) by_engine[c["engine"]].push_back(&c);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  const Json& sum = results["summary"];
  out << "<testsuites name=\"crossdyn." << xml_escape(results["suite"]["name"]) << "\" tests=\""
      << results["checks"].size() << "\" failures=\"" << sum["fail"] << "\" skipped=\""
      << sum["skip"].get<int>() + sum.value("missing", 0) << "\">\n";
  for (const auto& [engine, checks] : by_engine) {
    int failures = 0, skipped = 0;
    for (const Json* c : checks)
      failures += (*c)["status"] == "fail",
          skipped += (*c)["status"] == "skip" || (*c)["status"] == "missing";
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3f", wall_seconds_of(results, engine));
    // time: the wall-clock seconds of the engine's jobs (a volatile figure).
    out << "  <testsuite name=\"" << xml_escape(engine) << "\" tests=\"" << checks.size() << "\" failures=\""
        << failures << "\" errors=\"0\" skipped=\"" << skipped << "\" time=\"" << seconds << "\">\n";
    for (const Json* c : checks) {
      const std::string name = (several ? (*c).value("model", "?") + "/" : std::string()) +
                               (*c)["scenario"].get<std::string>() + "." + (*c)["metric"].get<std::string>();
      const std::string unit = unit_of(results, *c);
      const std::string reason = (*c)["reason"].get<std::string>();
      const bool completed = (*c)["metric"] == "completed";
      const std::string shown_unit = unit.empty() || unit == "1" ? "" : " " + unit;  // "1": dimensionless
      const std::string detail =
          (completed
               ? std::string((*c)["status"] == "fail" ? "the run did not complete" : "the run completed")
               : "measured " + full_number((*c)["measured"]) + shown_unit + ", threshold " +
                     full_number((*c)["threshold"]) + shown_unit) +
          (reason.empty() ? "" : ": " + reason);
      const std::string status = (*c)["status"];
      out << "    <testcase classname=\"crossdyn." << xml_escape(engine) << "\" name=\"" << xml_escape(name)
          << "\">\n      <properties>\n";
      auto property = [&out](const std::string& k, const std::string& v) {
        out << "        <property name=\"" << k << "\" value=\"" << xml_escape(v) << "\"/>\n";
      };
      property("measured", full_number((*c)["measured"]));
      property("threshold", full_number((*c)["threshold"]));
      property("unit", unit);
      property("status", status);
      if (c->contains("baseline") && (*c)["baseline"].is_object()) {
        const Json& b = (*c)["baseline"];
        property("baseline", full_number(b.value("value", Json())));
        property("baseline_ratio", full_number(b.value("ratio", Json())));
      }
      out << "      </properties>\n";
      if (status == "fail")
        out << "      <failure message=\"" << xml_escape(detail) << "\"/>\n";
      else if (status == "skip" || status == "missing")
        out << "      <skipped message=\"" << xml_escape(detail) << "\"/>\n";
      out << "      <system-out>" << xml_escape(status + ": " + detail) << "</system-out>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
}

void write_table(const Json& results, std::ostream& out) {
  const bool several = several_models(results);
  std::size_t model_width = 5;
  if (several)
    for (const auto& m : results["models"]) model_width = std::max(model_width, m.value("name", "").size());
  char line[640];
  auto model_cell = [&](const std::string& m) {
    return several ? m + std::string(model_width + 1 - std::min(model_width, m.size()), ' ') : std::string();
  };
  std::snprintf(line, sizeof line, "%-32s %s%-20s %-30s %-11s %-11s %s\n", "engine",
                model_cell("model").c_str(), "scenario", "check", "measured", "threshold", "status");
  out << line;
  for (const auto& c : results["checks"]) {
    if (c["metric"] == "completed" && c["status"] == "pass") continue;  // implied by the rows below
    std::string status = c["status"];
    if (status == "fail") status = "FAIL";
    const std::string reason = c["reason"];
    std::snprintf(line, sizeof line, "%-32s %s%-20s %-30s %-11s %-11s %s%s\n",
                  c["engine"].get<std::string>().c_str(), model_cell(c.value("model", "")).c_str(),
                  c["scenario"].get<std::string>().c_str(), c["metric"].get<std::string>().c_str(),
                  short_number(c["measured"]).c_str(), short_number(c["threshold"]).c_str(), status.c_str(),
                  reason.empty() ? "" : ("  (" + reason.substr(0, 120) + ")").c_str());
    out << line;
  }
  const Json& s = results["summary"];
  out << "\n"
      << s["pass"] << " passed, " << s["fail"] << " failed, " << s["skip"] << " skipped, " << s["unresolved"]
      << " unresolved";
  if (s.value("missing", 0) > 0) out << ", " << s["missing"] << " missing (allowed)";
  out << "\n";
}

}  // namespace crossdyn::results
