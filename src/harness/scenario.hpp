// A scenario type is one unit (docs/architecture.md, "A scenario is one
// unit"): one file under src/harness/scenarios/ that reads its own keys of a
// suite entry, runs on one engine for one model, names its metrics (with
// units) and offers its figures as plain data for results.json. The suite
// parser, the job runner and the report ask it; none of them knows a
// scenario by name. A new type is its file plus one line in
// src/harness/scenarios/registry.cpp (docs/suites.md, "Adding a scenario").
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "crossdyn/engine.hpp"
#include "harness/references.hpp"
#include "harness/suite_reader.hpp"
#include "results/engine_json.hpp"

namespace crossdyn::harness {

using Json = results::Json;

struct EngineSpec {
  std::string id;                              // canonical NAME:VARIANT
  std::map<std::string, std::string> options;  // engine options
  std::string label;                           // unique display name (id, or id + options)
  // `optional: true`: if this crossdyn lacks the engine, say so without
  // failing the suite. Otherwise a missing engine fails its checks.
  bool optional = false;
};

// One metric a scenario type measures (results.json "metric_info").
struct MetricInfo {
  MetricInfo(std::string name_, std::string unit_, std::string what_, bool checkable_ = true,
             bool timing_ = false, std::string resolved_by_ = "")
      : name(std::move(name_)),
        unit(std::move(unit_)),
        what(std::move(what_)),
        checkable(checkable_),
        timing(timing_),
        resolved_by(std::move(resolved_by_)) {}
  std::string name;
  std::string unit;         // SI: "rad", "m", "N·m", "1" for a ratio, "1/s", "count"
  std::string what;         // one line: what it is
  bool checkable = true;    // a suite may set a threshold on it
  bool timing = false;      // measured on the wall clock: a volatile field (docs/results-format.md)
  std::string resolved_by;  // a metric of the same run: a passing check within 3x it is "unresolved"
};

// Builds an engine: (id, options, arm, dt). The suite runner builds through
// the plugin registry; tests may build their own.
using EngineFactory = std::function<std::unique_ptr<Engine>(
    const std::string& id, const std::map<std::string, std::string>& options, const Arm& arm, double dt)>;
EngineFactory registry_engines();

// What one run (one engine, one model) of a scenario is given.
struct RunContext {
  const SuiteModel& model;
  const EngineSpec& engine;
  const ReferenceSet& references;  // this scenario's references for this model, by dt
  EngineFactory factory;
  // The engine under test, built on `arm` with step `dt`.
  std::unique_ptr<Engine> make(const Arm& arm, double dt) const {
    return factory(engine.id, engine.options, arm, dt);
  }
};

// One scenario of a suite, its keys read.
class Scenario {
 public:
  virtual ~Scenario() = default;
  // Its parameters for `model`, as results.json "params" (the type is added
  // by the caller).
  virtual Json params(const SuiteModel& model) const = 0;
  // Units of those parameters ("q0" -> "rad"), for the report.
  virtual Json param_units() const = 0;
  // The steps [s] at which it needs a reference trajectory; none by default.
  virtual std::vector<double> reference_dts() const { return {}; }
  // The trajectory that the reference at `dt` follows.
  virtual TrajectorySpec reference_trajectory(const SuiteModel& model, double dt) const;
  // Runs on one engine: {"metrics": {...}, "unsupported": {metric: reason},
  // "series": {name: [numbers]}, "notes"?: [...], ...}. Throws on engine
  // failure (Unsupported when the engine declines the whole run).
  virtual Json run(const RunContext& ctx) const = 0;
  // The plots it offers for `model` (docs/results-format.md, "figures").
  virtual Json figures(const SuiteModel& model) const = 0;
};

struct TrajectorySetup;

// A scenario type: what the registry knows about one unit.
struct ScenarioType {
  std::string name;     // the `type:` of a suite entry
  std::string summary;  // one line, for docs and messages
  // The keys of a valid entry for the 3-link arm (models/arm3.yaml), one
  // YAML mapping: the registry test parses and runs it.
  std::string example;
  std::vector<MetricInfo> metrics;         // every metric its runs report, in check order
  std::vector<std::string> timing_series;  // series measured on the wall clock (volatile fields)
  std::string headline;                    // the metric the report's overview shows
  // The report's table columns: [{"title", "metrics": [m] or [m, m_in_brackets]}];
  // null: one column per metric.
  Json table;
  std::function<std::unique_ptr<Scenario>(ScenarioInput&)> parse;
  // Set for trajectory bases (free_swing, driven, ...): reads the trajectory
  // an entry describes, for the types built on a base (timestep_sweep,
  // integrator_matched).
  std::function<std::shared_ptr<const TrajectorySetup>(ScenarioInput&)> trajectory;

  const MetricInfo* metric(const std::string& name) const;
};

// Every registered type, in registration order (src/harness/scenarios/registry.cpp).
const std::vector<const ScenarioType*>& scenario_types();
// nullptr if no type has that name.
const ScenarioType* find_scenario_type(const std::string& name);
// "a, b, c": the registered names, those with a trajectory only if asked.
std::string scenario_type_names(bool trajectory_bases_only = false);

}  // namespace crossdyn::harness
