#include "harness/run_suite.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <set>
#include <thread>

#include "crossdyn/version.hpp"
#include "engine/registry.hpp"
#include "harness/jobs.hpp"

namespace crossdyn::harness {
namespace {

// A trajectory error within this many reference errors cannot be told from
// zero by this reference: such checks are "unresolved", not "pass".
constexpr double kUnresolvedFactor = 3.0;

const std::set<std::string> kTrajectoryErrorMetrics = {"trajectory_max_error", "trajectory_final_error",
                                                       "finest_error"};

std::string now_utc() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

Json provenance(const Suite& suite, const RunOptions& o, int jobs) {
  utsname u{};
  ::uname(&u);
  return {{"crossdyn_version", kVersion},
          {"compiler", kCompiler},
          {"cxx_flags", kCxxFlags},
          {"build_type", kBuildType},
          {"machine", std::string(u.sysname) + " " + u.release + " " + u.machine},
          {"host", u.nodename},
          {"cores", std::thread::hardware_concurrency()},
          {"parallel_jobs", jobs},
          {"date", now_utc()},
          {"suite_file", suite.path},
          {"suite_sha1", suite.fingerprint},
          {"command", o.command_line}};
}

Json model_json(const Suite& suite) {
  Json links = Json::array();
  for (const Link& l : suite.arm.links)
    links.push_back({{"length", l.length},
                     {"width", l.width},
                     {"height", l.height},
                     {"mass", l.mass},
                     {"damping", l.damping},
                     {"izz", l.izz()}});
  return {{"name", suite.arm.name},
          {"file", suite.model_path},
          {"gravity", suite.arm.gravity},
          {"links", links},
          {"energy_scale", suite.arm.energy_scale()}};
}

Json scenario_params(const ScenarioSpec& s) {
  Json p{{"type", to_string(s.type)}};
  if (s.type == ScenarioType::inverse_dynamics) {
    p["states"] = s.states;
    p["seed"] = s.seed;
    return p;
  }
  if (s.base != s.type) p["base"] = to_string(s.base);
  p["q0"] = s.q0;
  p["qd0"] = s.qd0;
  if (s.type == ScenarioType::timestep_sweep)
    p["dts"] = s.dts;
  else
    p["dt"] = s.dt;
  p["duration"] = s.duration;
  p["sample_interval"] = s.sample_interval;
  p["divergence_threshold"] = s.divergence_threshold;
  if (s.base == ScenarioType::driven) {
    p["torque_amplitude"] = s.torque_amplitude;
    p["torque_frequency"] = s.torque_frequency;
    p["torque_phase"] = s.torque_phase;
  }
  return p;
}

Json thresholds_json(const ScenarioSpec& s) {
  Json t = Json::object();
  for (const auto& [metric, by_engine] : s.thresholds) t[metric] = by_engine;
  return t;
}

Json check(const std::string& engine, const std::string& scenario, const std::string& metric,
           const Json& measured, const Json& threshold, const std::string& status,
           const std::string& reason) {
  return {{"engine", engine},       {"scenario", scenario}, {"metric", metric}, {"measured", measured},
          {"threshold", threshold}, {"status", status},     {"reason", reason}};
}

// Run statuses that are not failures of the engine: it declared the run
// unsupported (skip), or it is not in this crossdyn and that is allowed.
constexpr const char* kUnsupported = "unsupported";
constexpr const char* kMissingAllowed = "missing";

// The checks of one engine x scenario run.
void add_checks(const ScenarioSpec& s, const EngineSpec& e, const Json& run, Json& checks) {
  const std::string status = run["status"];
  const std::string name = s.name;
  const std::string reason = run.value("reason", "");
  // Every run is a check of its own: it completed. A missing engine that is
  // allowed to be missing gets that one line and nothing else.
  if (status == kMissingAllowed) {
    checks.push_back(check(e.label, name, "completed", nullptr, nullptr, "missing", reason));
    return;
  }
  if (status == kUnsupported) {
    checks.push_back(check(e.label, name, "completed", nullptr, nullptr, "skip", reason));
  } else if (status != "ok") {
    checks.push_back(check(e.label, name, "completed", nullptr, nullptr, "fail", status + ": " + reason));
  } else {
    checks.push_back(check(e.label, name, "completed", nullptr, nullptr, "pass", ""));
  }
  for (const std::string& metric : known_metrics(s.type)) {
    const std::optional<double> bound = threshold_for(s, metric, e);
    if (!bound) continue;
    if (status == kUnsupported) {
      checks.push_back(check(e.label, name, metric, nullptr, *bound, "skip", reason));
      continue;
    }
    if (status != "ok") {
      checks.push_back(check(e.label, name, metric, nullptr, *bound, "fail",
                             "not measured: the run did not complete (" + status + ")"));
      continue;
    }
    if (run["unsupported"].contains(metric)) {
      checks.push_back(check(e.label, name, metric, nullptr, *bound, "skip", run["unsupported"][metric]));
      continue;
    }
    const Json& m = run["metrics"];
    if (!m.contains(metric)) continue;  // not measured for this scenario's base (e.g. momentum when driven)
    if (m[metric].is_null()) {
      std::string why = "not measurable in this run";
      if (run.contains("notes") && !run["notes"].empty()) why = run["notes"][0];
      checks.push_back(check(e.label, name, metric, nullptr, *bound, "fail", why));
      continue;
    }
    const double value = m[metric];
    std::string verdict = value <= *bound ? "pass" : "fail";
    std::string why;
    if (verdict == "pass" && kTrajectoryErrorMetrics.count(metric) && m.contains("reference_error") &&
        value < kUnresolvedFactor * m["reference_error"].get<double>()) {
      verdict = "unresolved";
      why = "within 3x the reference's own error; the engine agrees at least this well";
    }
    checks.push_back(check(e.label, name, metric, value, *bound, verdict, why));
  }
}

}  // namespace

bool any_failed(const Json& results) {
  for (const auto& c : results["checks"])
    if (c["status"] == "fail") return true;
  return false;
}

Json run_suite(const Suite& suite, const RunOptions& options) {
  int jobs = options.jobs > 0 ? options.jobs : suite.jobs;
  if (jobs <= 0) jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  auto progress = [&](const char* phase) {
    return [phase, &options](std::size_t done, std::size_t total) {
      if (!options.progress) return;
      std::fprintf(stderr, "\r%-12s %zu/%zu", phase, done, total);
      if (done == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  };

  // Phase 0: what each engine is, built on the suite's arm with its
  // options, isolated: an engine that throws, crashes or hangs while it
  // starts is a failure of that engine (its runs are not attempted and fail
  // with the reason), never a skip. `status` is the start's outcome:
  // ok, missing (not in this crossdyn), unsupported (the engine refuses the
  // arm), or the job status of the failure (error, crashed, timeout).
  std::vector<Job> describe;
  std::vector<const EngineSpec*> built;
  Json engines = Json::array();
  for (const EngineSpec& e : suite.engines) {
    if (!Registry::instance().find(e.id.substr(0, e.id.find(':')))) continue;
    describe.push_back({e.label, [&suite, &e] { return describe_engine(suite, e).dump(); }});
    built.push_back(&e);
  }
  const std::vector<JobOutcome> described = run_isolated(describe, jobs, suite.timeout, progress("engines"));
  std::set<std::string> usable;
  std::map<std::string, std::pair<std::string, std::string>> not_usable;  // label -> run status, reason
  for (const EngineSpec& e : suite.engines) {
    Json j{{"label", e.label}, {"id", e.id}, {"options", e.options}};
    if (e.optional) j["optional"] = true;
    const auto it = std::find(built.begin(), built.end(), &e);
    std::string status, reason, run_status;
    if (it == built.end()) {
      const bool allowed = e.optional || options.allow_missing;
      status = "missing";
      run_status = allowed ? kMissingAllowed : "not built";
      j["missing_allowed"] = allowed;
      reason = "engine not built in this crossdyn (configure summary); ";
      reason += allowed ? (e.optional ? "allowed: the suite marks it optional" : "allowed by --allow-missing")
                        : "allow with `optional: true` or --allow-missing";
    } else {
      const JobOutcome& o = described[static_cast<std::size_t>(it - built.begin())];
      status = to_string(o.status);
      if (o.status == JobOutcome::Status::ok) {
        const Json d = Json::parse(o.output);
        j["info"] = d["info"];
        j["capabilities"] = d["capabilities"];
        usable.insert(e.label);
      } else if (o.status == JobOutcome::Status::unsupported) {
        reason = o.reason;
      } else {
        reason = "the engine did not start: " + o.reason;
      }
    }
    j["status"] = status;
    j["available"] = status == "ok";
    if (!reason.empty()) j["reason"] = reason;
    if (status != "ok") not_usable[e.label] = {run_status.empty() ? status : run_status, reason};
    engines.push_back(j);
  }

  // Phase 1: references, in parallel, each isolated too.
  std::vector<Job> ref_jobs;
  const auto needed = needed_references(suite);
  for (const auto& [s, dt] : needed)
    ref_jobs.push_back(
        {s->name, [&suite, s = s, dt = dt] { return to_json(compute_reference(suite, *s, dt)).dump(); }});
  const std::vector<JobOutcome> ref_out = run_isolated(ref_jobs, jobs, suite.timeout, progress("references"));
  References refs;
  for (std::size_t i = 0; i < needed.size(); ++i) {
    if (ref_out[i].status != JobOutcome::Status::ok)
      throw EngineError("the reference for scenario " + needed[i].first->name +
                        " failed: " + ref_out[i].reason);
    refs.by_scenario_dt[{needed[i].first->name, needed[i].second}] =
        reference_from_json(Json::parse(ref_out[i].output));
  }

  // Phase 2: every engine x scenario.
  struct Slot {
    const ScenarioSpec* s;
    const EngineSpec* e;
  };
  std::vector<Slot> slots;
  std::vector<Job> run_jobs;
  for (const ScenarioSpec& s : suite.scenarios)
    for (const EngineSpec& e : suite.engines) {
      if (!s.engines.empty() && std::find(s.engines.begin(), s.engines.end(), e.label) == s.engines.end())
        continue;
      slots.push_back({&s, &e});
      if (usable.count(e.label))
        run_jobs.push_back({e.label + " " + s.name,
                            [&suite, &s, &e, &refs] { return run_scenario(suite, s, e, refs).dump(); }});
    }
  const std::vector<JobOutcome> outcomes = run_isolated(run_jobs, jobs, suite.timeout, progress("runs"));

  Json scenarios = Json::array(), checks = Json::array();
  std::size_t next = 0;
  for (const ScenarioSpec& s : suite.scenarios) {
    Json sj{{"name", s.name},
            {"params", scenario_params(s)},
            {"thresholds", thresholds_json(s)},
            {"runs", Json::array()}};
    Json references = Json::array();
    for (const auto& [key, r] : refs.by_scenario_dt)
      if (key.first == s.name)
        references.push_back({{"dt", key.second},
                              {"engine", "analytic:lagrange"},
                              {"tolerance", r.tolerance},
                              {"self_error", r.self_error},
                              {"t", r.trajectory.t}});
    if (!references.empty()) sj["references"] = references;
    for (const Slot& slot : slots) {
      if (slot.s != &s) continue;
      Json run{{"engine", slot.e->label}};
      if (!usable.count(slot.e->label)) {
        const auto& [status, reason] = not_usable.at(slot.e->label);
        run["status"] = status;
        run["reason"] = reason;
      } else {
        const JobOutcome& o = outcomes[next++];
        run["status"] = to_string(o.status);
        run["wall_seconds"] = o.wall_seconds;
        if (o.status == JobOutcome::Status::ok) {
          const Json parsed = Json::parse(o.output);
          for (auto it = parsed.begin(); it != parsed.end(); ++it) run[it.key()] = it.value();
        } else {
          run["reason"] = o.reason;
        }
      }
      add_checks(s, *slot.e, run, checks);
      sj["runs"].push_back(run);
    }
    scenarios.push_back(sj);
  }
  Json summary{{"pass", 0}, {"fail", 0}, {"skip", 0}, {"unresolved", 0}, {"missing", 0}};
  for (const auto& c : checks)
    summary[c["status"].get<std::string>()] = summary[c["status"].get<std::string>()].get<int>() + 1;
  return {{"format", "crossdyn-results/1"},
          {"suite", {{"name", suite.name}, {"file", suite.path}, {"sha1", suite.fingerprint}}},
          {"provenance", provenance(suite, options, jobs)},
          {"model", model_json(suite)},
          {"engines", engines},
          {"scenarios", scenarios},
          {"checks", checks},
          {"summary", summary}};
}

}  // namespace crossdyn::harness
