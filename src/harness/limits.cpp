#include "harness/limits.hpp"

#include <algorithm>
#include <cmath>

#include "crossdyn/engine.hpp"

namespace crossdyn::harness {
namespace {

std::string count_text(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", n);
  return buf;
}

[[noreturn]] void over(const Suite& suite, const std::string& field, const std::string& what, double value,
                       std::int64_t limit) {
  throw InputError(suite.path + ": " + field + ": " + what + " = " + count_text(value) +
                   ", more than the limit " + count_text(static_cast<double>(limit)) +
                   " (docs/reliability.md, \"Limits\")");
}

double number(const Json& params, const char* key) {
  const auto it = params.find(key);
  return it != params.end() && it->is_number() ? it->get<double>() : NAN;
}

}  // namespace

void check_limits(const Suite& suite) {
  std::int64_t jobs = 0;
  double rows = 0.0;  // kMaxSuiteRows
  for (const ScenarioSpec& s : suite.scenarios) {
    const std::string at = "scenarios." + s.name;
    const std::size_t models = s.models.empty() ? suite.models.size() : s.models.size();
    const std::size_t engines = s.engines.empty() ? suite.engines.size() : s.engines.size();
    jobs += static_cast<std::int64_t>(models * engines);
    for (const SuiteModel& m : suite.models) {
      if (!s.models.empty() && std::find(s.models.begin(), s.models.end(), m.name) == s.models.end())
        continue;
      const Json p = s.scenario->params(m);
      if (const double n = number(p, "states"); n > kMaxStates)
        over(suite, at + ".states", "states", n, kMaxStates);
      if (const double n = number(p, "states"); n > 0) rows += n * static_cast<double>(engines);
      if (const double n = number(p, "steps"); n > kMaxSteps)
        over(suite, at + ".steps", "steps", n, kMaxSteps);
      double dt = number(p, "dt"), runs = 1.0;
      if (const auto it = p.find("dts"); it != p.end() && it->is_array() && !it->empty()) {
        if (static_cast<std::int64_t>(it->size()) > kMaxSweepSteps)
          over(suite, at + ".dts", "steps in the sweep", static_cast<double>(it->size()), kMaxSweepSteps);
        dt = INFINITY, runs = static_cast<double>(it->size());
        for (const Json& d : *it)
          if (d.is_number()) dt = std::min(dt, d.get<double>());
      }
      const double duration = number(p, "duration");
      if (!(duration > 0) || !(dt > 0)) continue;
      const double steps = duration / dt;
      if (steps > kMaxSteps)
        over(suite, at + ".dt", "duration / dt (steps on model " + m.name + ")", steps, kMaxSteps);
      const double interval =
          std::max(dt, std::isfinite(number(p, "sample_interval")) ? number(p, "sample_interval") : dt);
      const double samples = duration / interval;
      if (samples > kMaxSamples)
        over(suite, at + ".sample_interval", "duration / sample_interval (samples on model " + m.name + ")",
             samples, kMaxSamples);
      rows += samples * runs * static_cast<double>(engines);
    }
  }
  if (rows > static_cast<double>(kMaxSuiteRows))
    over(suite, "scenarios", "rows of every series together (states or samples x engines)", rows,
         kMaxSuiteRows);
  if (jobs > kMaxJobs)
    over(suite, "scenarios", "jobs (scenario x model x engine)", static_cast<double>(jobs), kMaxJobs);
}

}  // namespace crossdyn::harness
