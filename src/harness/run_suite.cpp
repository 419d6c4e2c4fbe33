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
#include "harness/limits.hpp"
#include "io/interrupt.hpp"
#include "results/document.hpp"
#include "results/junit.hpp"

namespace crossdyn::harness {
namespace {

// A trajectory error within this many reference errors cannot be told from
// zero by this reference: such checks are "unresolved", not "pass".
constexpr double kUnresolvedFactor = 3.0;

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

Json shard_json(const Shard& s) { return {{"index", s.index}, {"count", s.count}}; }

Json model_json(const SuiteModel& m) {
  Json links = Json::array();
  for (const Link& l : m.arm.links)
    links.push_back({{"length", l.length},
                     {"width", l.width},
                     {"height", l.height},
                     {"mass", l.mass},
                     {"damping", l.damping},
                     {"axis", l.axis},
                     {"ixx", l.ixx()},
                     {"iyy", l.iyy()},
                     {"izz", l.izz()}});
  return {{"name", m.name},           {"file", m.file},
          {"gravity", m.arm.gravity}, {"planar", m.arm.is_planar()},
          {"links", links},           {"energy_scale", m.arm.energy_scale()}};
}

Json describe_engine(const EngineSpec& e, const Arm& arm) {
  auto engine = registry_engines()(e.id, e.options, arm, 1e-3);
  return {{"info", results::to_json(engine->info())},
          {"capabilities", results::to_json(engine->capabilities())}};
}

// The bounds on one model (its "MODEL/KEY" entries in place of KEY).
Json thresholds_json(const ScenarioSpec& s, const std::string& model) {
  Json t = Json::object();
  for (const auto& [metric, by_engine] : thresholds_on(s, model)) t[metric] = by_engine;
  return t;
}

Json metric_info_json(const ScenarioType& t) {
  Json out = Json::array();
  for (const MetricInfo& m : t.metrics) {
    Json j{{"name", m.name}, {"unit", m.unit}, {"what", m.what}, {"checkable", m.checkable}};
    if (m.timing) j["timing"] = true;
    if (!m.resolved_by.empty()) j["resolved_by"] = m.resolved_by;
    out.push_back(j);
  }
  return out;
}

// The run fields measured on the clock (docs/results-format.md, "volatile").
Json volatile_json(const ScenarioType& t) {
  Json out = Json::array({"wall_seconds"});
  for (const MetricInfo& m : t.metrics)
    if (m.timing) out.push_back("metrics." + m.name);
  for (const std::string& s : t.timing_series) out.push_back("series." + s);
  return out;
}

Json check(const std::string& engine, const std::string& model, const std::string& scenario,
           const std::string& metric, const Json& measured, const Json& threshold, const std::string& status,
           const std::string& reason) {
  return {{"engine", engine},     {"model", model},         {"scenario", scenario}, {"metric", metric},
          {"measured", measured}, {"threshold", threshold}, {"status", status},     {"reason", reason}};
}

// Run statuses that are not failures of the engine: it declared the run
// unsupported (skip), or it is not in this crossdyn and that is allowed.
constexpr const char* kUnsupported = "unsupported";
constexpr const char* kMissingAllowed = "missing";

// The checks of one engine x scenario x model run.
void add_checks(const ScenarioSpec& s, const std::string& model, const EngineSpec& e, const Json& run,
                Json& checks) {
  const std::string status = run["status"];
  const std::string name = s.name;
  const std::string reason = run.value("reason", "");
  auto add = [&](const std::string& metric, const Json& measured, const Json& bound,
                 const std::string& verdict, const std::string& why) {
    checks.push_back(check(e.label, model, name, metric, measured, bound, verdict, why));
  };
  // Every run is a check of its own: it completed. A missing engine that is
  // allowed to be missing gets that one line and nothing else.
  if (status == kMissingAllowed) {
    add("completed", nullptr, nullptr, "missing", reason);
    return;
  }
  if (status == kUnsupported)
    add("completed", nullptr, nullptr, "skip", reason);
  else if (status != "ok")
    add("completed", nullptr, nullptr, "fail", status + ": " + reason);
  else
    add("completed", nullptr, nullptr, "pass", "");
  for (const MetricInfo& info : s.type->metrics) {
    const std::string& metric = info.name;
    if (!info.checkable) continue;
    const std::optional<double> bound = threshold_for(s, metric, e, model);
    if (!bound) continue;
    if (status == kUnsupported) {
      add(metric, nullptr, *bound, "skip", reason);
      continue;
    }
    if (status != "ok") {
      add(metric, nullptr, *bound, "fail", "not measured: the run did not complete (" + status + ")");
      continue;
    }
    if (run["unsupported"].contains(metric)) {
      add(metric, nullptr, *bound, "skip", run["unsupported"][metric]);
      continue;
    }
    const Json& m = run["metrics"];
    if (!m.contains(metric)) continue;  // not measured in this run (joint separation in reduced coordinates)
    if (m[metric].is_null()) {
      std::string why = "not measurable in this run";
      if (run.contains("notes") && !run["notes"].empty()) why = run["notes"][0];
      add(metric, nullptr, *bound, "fail", why);
      continue;
    }
    const double value = m[metric];
    std::string verdict = value <= *bound ? "pass" : "fail";
    std::string why;
    const std::string& own = info.resolved_by;
    if (verdict == "pass" && !own.empty() && m.contains(own) && m[own].is_number() &&
        value < kUnresolvedFactor * m[own].get<double>()) {
      verdict = "unresolved";
      why = "within 3x the reference's own error; the engine agrees at least this well";
    }
    add(metric, value, *bound, verdict, why);
  }
}

// How an engine's start went on one model.
struct Start {
  std::string status;      // ok, missing, unsupported, error, crashed, timeout
  std::string reason;      // why it is not ok
  std::string run_status;  // what its runs on that model say when not ok
};

// Does scenario `s` run engine `e` (its `engines:` list, else every engine)?
bool runs_on(const ScenarioSpec& s, const EngineSpec& e) {
  return s.engines.empty() || std::find(s.engines.begin(), s.engines.end(), e.label) != s.engines.end();
}

}  // namespace

std::size_t count_slots(const Suite& suite) {
  std::size_t n = 0;
  for (const ScenarioSpec& s : suite.scenarios)
    for (const EngineSpec& e : suite.engines)
      if (runs_on(s, e)) n += s.models.size();
  return n;
}

bool any_failed(const Json& results) {
  for (const auto& c : results["checks"])
    if (c["status"] == "fail") return true;
  return false;
}

Json run_suite(const Suite& suite, const RunOptions& options) {
  check_limits(suite);              // before any work (docs/reliability.md, "Limits")
  io::install_interrupt_handler();  // SIGINT/SIGTERM: children killed, no temp file left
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
  const bool several_models = suite.models.size() > 1;

  // Phase 0: what each engine is, built on each model with its options,
  // isolated: an engine that throws, crashes or hangs while it starts is a
  // failure of that engine on that model (its runs there are not attempted
  // and fail with the reason), never a skip. A start's status: ok, missing
  // (not in this crossdyn), unsupported (the engine refuses the arm), or the
  // job status of the failure (error, crashed, timeout).
  std::vector<Job> describe;
  std::vector<std::pair<const EngineSpec*, const SuiteModel*>> described_on;
  for (const EngineSpec& e : suite.engines) {
    if (!Registry::instance().find(e.id.substr(0, e.id.find(':')))) continue;
    for (const SuiteModel& m : suite.models) {
      describe.push_back({e.label + (several_models ? " on " + m.name : ""),
                          [&e, &m] { return describe_engine(e, m.arm).dump(); }});
      described_on.push_back({&e, &m});
    }
  }
  const std::vector<JobOutcome> described = run_isolated(describe, jobs, suite.timeout, progress("engines"));
  std::map<std::pair<std::string, std::string>, Start> starts;  // (label, model) -> start
  Json engines = Json::array();
  for (const EngineSpec& e : suite.engines) {
    Json j{{"label", e.label}, {"id", e.id}, {"options", e.options}};
    if (e.optional) j["optional"] = true;
    const bool built =
        std::any_of(described_on.begin(), described_on.end(), [&e](const auto& d) { return d.first == &e; });
    Json by_model = Json::array();
    Json first_ok;
    const Start* first_bad = nullptr;
    const SuiteModel* first_bad_model = nullptr;
    for (const SuiteModel& m : suite.models) {
      Start st;
      if (!built) {
        const bool allowed = e.optional || options.allow_missing;
        st.status = "missing";
        st.run_status = allowed ? kMissingAllowed : "not built";
        j["missing_allowed"] = allowed;
        st.reason = "engine not built in this crossdyn (configure summary); ";
        st.reason +=
            allowed ? (e.optional ? "allowed: the suite marks it optional" : "allowed by --allow-missing")
                    : "allow with `optional: true` or --allow-missing";
      } else {
        const auto it = std::find(described_on.begin(), described_on.end(), std::pair{&e, &m});
        const JobOutcome& o = described[static_cast<std::size_t>(it - described_on.begin())];
        st.status = to_string(o.status);
        if (o.status == JobOutcome::Status::ok) {
          if (first_ok.is_null()) first_ok = Json::parse(o.output);
        } else if (o.status == JobOutcome::Status::unsupported) {
          st.reason = o.reason;
        } else {
          st.reason = "the engine did not start: " + o.reason;
        }
        st.run_status = st.status;
      }
      Json bm{{"model", m.name}, {"status", st.status}};
      if (!st.reason.empty()) bm["reason"] = st.reason;
      by_model.push_back(bm);
      const Start& stored = starts[{e.label, m.name}] = st;
      if (st.status != "ok" && !first_bad) first_bad = &stored, first_bad_model = &m;
    }
    // The engine's status: ok if it started on every model, else its first
    // model's that did not (named when there are several).
    j["status"] = first_bad ? first_bad->status : "ok";
    j["available"] = !first_ok.is_null();
    if (first_bad && !first_bad->reason.empty())
      j["reason"] =
          (several_models ? "on model " + first_bad_model->name + ": " : std::string()) + first_bad->reason;
    if (!first_ok.is_null()) {
      j["info"] = first_ok["info"];
      j["capabilities"] = first_ok["capabilities"];
    }
    j["by_model"] = by_model;
    engines.push_back(j);
  }

  // The engine x scenario x model jobs, in the suite's order; a shard keeps
  // its block of them (harness/shard.hpp) and computes only the references
  // those need (a scenario x model pair without jobs: shard 1).
  struct Slot {
    const ScenarioSpec* s;
    const SuiteModel* m;
    const EngineSpec* e;
  };
  std::vector<Slot> slots;
  std::set<std::pair<const ScenarioSpec*, std::string>> wanted;  // (scenario, model) needing references
  {
    std::size_t g = 0;
    const auto [first, last] = shard_range(options.shard, count_slots(suite));
    for (const ScenarioSpec& s : suite.scenarios)
      for (const std::string& model : s.models) {
        bool any = false;
        for (const EngineSpec& e : suite.engines) {
          if (!runs_on(s, e)) continue;
          any = true;
          if (g >= first && g < last) {
            slots.push_back({&s, &suite.model(model), &e});
            wanted.insert({&s, model});
          }
          ++g;
        }
        if (!any && options.shard.index == 1) wanted.insert({&s, model});
      }
  }

  // Phases 1 and 2 in one queue, each job isolated: the references (longest
  // first), then every engine x scenario x model run (of this shard), each
  // started as soon as its scenario's references on its model have ended.
  // With phases one after the other, the longest reference ran alone at the
  // end of phase 1 (docs/performance.md, "Parallel jobs"). A reference that
  // cannot be computed (its job threw, crashed or timed out) fails every run
  // of that scenario on that model, with the reason; the other scenarios and
  // models still run.
  struct Needed {
    const ScenarioSpec* s;
    const SuiteModel* m;
    double dt;
    TrajectorySpec spec;  // what the reference follows, built once here
    double steps;         // duration / dt: the cost estimate that orders the queue
  };
  using Key = std::pair<std::string, std::string>;  // (scenario, model)
  std::vector<Needed> needed;
  for (const ScenarioSpec& s : suite.scenarios)
    for (const std::string& model : s.models)
      for (double dt : s.scenario->reference_dts()) {
        if (!wanted.count({&s, model})) continue;
        TrajectorySpec spec = s.scenario->reference_trajectory(suite.model(model), dt);
        const double steps = spec.duration / dt;
        needed.push_back({&s, &suite.model(model), dt, std::move(spec), steps});
      }
  std::stable_sort(needed.begin(), needed.end(),
                   [](const Needed& a, const Needed& b) { return a.steps > b.steps; });
  std::map<Key, ReferenceSet> refs;         // (scenario, model) -> references
  std::map<Key, std::string> no_reference;  // (scenario, model) -> why
  std::map<Key, std::size_t> pending;       // (scenario, model) -> references not ended yet
  std::vector<Job> queue;
  for (const Needed& n : needed) {
    ++pending[{n.s->name, n.m->name}];
    queue.push_back(
        {n.s->name + (several_models ? " on " + n.m->name : ""),
         [&n, settings = suite.reference] { return to_json(compute_reference(n.spec, settings)).dump(); }});
  }
  static const ReferenceSet kNoReferences;
  auto references_of = [&refs](const std::string& s, const std::string& m) -> const ReferenceSet& {
    const auto it = refs.find({s, m});
    return it == refs.end() ? kNoReferences : it->second;
  };

  const EngineFactory factory = registry_engines();
  std::vector<std::size_t> slot_job(slots.size(), 0);  // the job of each slot whose engine started
  std::vector<Key> waits_on(needed.size());            // a run's (scenario, model); unused for references
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const ScenarioSpec& s = *slots[i].s;
    const SuiteModel& m = *slots[i].m;
    const EngineSpec& e = *slots[i].e;
    if (starts.at({e.label, m.name}).status != "ok") continue;
    slot_job[i] = queue.size();
    // Looked up in the child: the parent stores each reference as it ends,
    // before it starts a run that needs it (JobSchedule::done).
    queue.push_back(
        {e.label + " " + s.name + (several_models ? " on " + m.name : ""),
         [&s, &m, &e, &refs, &no_reference, &references_of, &factory]() -> std::string {
           if (no_reference.count({s.name, m.name})) return "{}";  // not run: reported as its reason
           return s.scenario->run(RunContext{m, e, references_of(s.name, m.name), factory}).dump();
         }});
    waits_on.push_back({s.name, m.name});
  }
  JobSchedule schedule;
  schedule.ready = [&](std::size_t j) {
    if (j < needed.size()) return true;
    const auto it = pending.find(waits_on[j]);
    return it == pending.end() || it->second == 0;
  };
  schedule.done = [&](std::size_t j, const JobOutcome& o) {
    if (j >= needed.size()) return;
    const Needed& n = needed[j];
    const Key key{n.s->name, n.m->name};
    --pending[key];
    if (o.status != JobOutcome::Status::ok)
      no_reference.emplace(key, "no reference at dt " + results::short_number(n.dt) + " s (" +
                                    to_string(o.status) + "): " + o.reason);
    else
      refs[key].by_dt[n.dt] = reference_from_json(Json::parse(o.output));
  };
  const std::vector<JobOutcome> outcomes =
      run_isolated(queue, jobs, suite.timeout, progress("jobs"), schedule);

  Json scenarios = Json::array(), checks = Json::array();
  for (const ScenarioSpec& s : suite.scenarios)
    for (const std::string& model : s.models) {
      const SuiteModel& m = suite.model(model);
      Json params{{"type", s.type->name}};
      params.update(s.scenario->params(m));
      Json sj{{"name", s.name},
              {"model", model},
              {"params", params},
              {"param_units", s.scenario->param_units()},
              {"thresholds", thresholds_json(s, model)},
              {"metric_info", metric_info_json(*s.type)},
              {"headline", s.type->headline},
              {"volatile", volatile_json(*s.type)},
              {"figures", s.scenario->figures(m)}};
      if (!s.type->table.is_null()) sj["table"] = s.type->table;
      Json references = Json::array();
      for (const auto& [dt, r] : references_of(s.name, model).by_dt) {
        Json ref{{"dt", dt},
                 {"engine", reference_engine_name(r)},
                 {"precision", r.precision},
                 {"tolerance", r.tolerance},
                 {"check_precision", r.check_precision},
                 {"self_error", r.self_error},
                 {"self_tip_error", r.self_tip_error},
                 {"t", r.trajectory.t}};
        // The reference's joint angles q1..qN [rad] at t, for the report's arm animation.
        for (int j = 0; j < m.arm.dof(); ++j) {
          std::vector<double> qj(r.trajectory.q.size());
          for (std::size_t k = 0; k < qj.size(); ++k) qj[k] = r.trajectory.q[k][j];
          ref["q" + std::to_string(j + 1)] = qj;
        }
        references.push_back(std::move(ref));
      }
      if (!references.empty()) sj["references"] = references;
      sj["runs"] = Json::array();
      for (std::size_t i = 0; i < slots.size(); ++i) {
        const Slot& slot = slots[i];
        if (slot.s != &s || slot.m != &m) continue;
        Json run{{"engine", slot.e->label}};
        const Start& st = starts.at({slot.e->label, model});
        const auto missing_ref = no_reference.find({s.name, model});
        if (st.status != "ok") {
          run["status"] = st.run_status;
          run["reason"] = st.reason;
        } else if (missing_ref != no_reference.end()) {
          run["status"] = "error";
          run["reason"] = missing_ref->second;
        } else {
          const JobOutcome& o = outcomes[slot_job[i]];
          run["status"] = to_string(o.status);
          run["wall_seconds"] = o.wall_seconds;
          if (o.status == JobOutcome::Status::ok) {
            const Json parsed = Json::parse(o.output);
            for (auto it = parsed.begin(); it != parsed.end(); ++it) run[it.key()] = it.value();
          } else {
            run["reason"] = o.reason;
          }
        }
        add_checks(s, model, *slot.e, run, checks);
        sj["runs"].push_back(run);
      }
      scenarios.push_back(sj);
    }
  Json summary{{"pass", 0}, {"fail", 0}, {"skip", 0}, {"unresolved", 0}, {"missing", 0}};
  for (const auto& c : checks)
    summary[c["status"].get<std::string>()] = summary[c["status"].get<std::string>()].get<int>() + 1;
  Json models = Json::array();
  for (const SuiteModel& m : suite.models) models.push_back(model_json(m));
  Json prov = provenance(suite, options, jobs);
  if (!options.shard.whole()) prov["shard"] = shard_json(options.shard);
  return {{"format", results::kResultsFormat},
          {"suite", {{"name", suite.name}, {"file", suite.path}, {"sha1", suite.fingerprint}}},
          {"provenance", prov},
          {"models", models},
          {"engines", engines},
          {"scenarios", scenarios},
          {"checks", checks},
          {"summary", summary}};
}

}  // namespace crossdyn::harness
