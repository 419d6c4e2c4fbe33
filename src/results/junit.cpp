#include "results/junit.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace crossdyn::results {
namespace {

std::string full_number(const Json& v) {
  if (v.is_null()) return "-";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
  return buf;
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
    out << "  <testsuite name=\"" << xml_escape(engine) << "\" tests=\"" << checks.size() << "\" failures=\""
        << failures << "\" skipped=\"" << skipped << "\">\n";
    for (const Json* c : checks) {
      const std::string name = (several ? (*c).value("model", "?") + "/" : std::string()) +
                               (*c)["scenario"].get<std::string>() + "." + (*c)["metric"].get<std::string>();
      const std::string detail =
          "measured " + full_number((*c)["measured"]) + ", threshold " + full_number((*c)["threshold"]) +
          ((*c)["reason"].get<std::string>().empty() ? "" : ": " + (*c)["reason"].get<std::string>());
      out << "    <testcase classname=\"crossdyn." << xml_escape(engine) << "\" name=\"" << xml_escape(name)
          << "\"";
      const std::string status = (*c)["status"];
      if (status == "pass") {
        out << "/>\n";
      } else if (status == "fail") {
        out << ">\n      <failure message=\"" << xml_escape(detail) << "\"/>\n    </testcase>\n";
      } else if (status == "skip" || status == "missing") {
        out << ">\n      <skipped message=\"" << xml_escape(detail) << "\"/>\n    </testcase>\n";
      } else {  // unresolved: passes, with the reason kept
        out << ">\n      <system-out>" << xml_escape("unresolved: " + detail)
            << "</system-out>\n    </testcase>\n";
      }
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
