// A validation suite: the models, the engines to run, the scenarios, and the
// thresholds that turn measured metrics into pass/fail checks. Read from
// suites/*.yaml (format: docs/suites.md). Each scenario's own keys are read
// by its unit (harness/scenario.hpp); this parser knows none by name.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/scenario.hpp"

namespace crossdyn::harness {

// metric -> engine key -> bound. Engine keys are tried in the order: label,
// canonical id, engine name, "default"; each first as "MODEL/KEY" (a bound
// for that model only, MODEL one of the scenario's models), then as KEY.
// A check passes when measured <= bound.
using Thresholds = std::map<std::string, std::map<std::string, double>>;

struct ScenarioSpec {
  std::string name;
  const ScenarioType* type = nullptr;
  std::shared_ptr<const Scenario> scenario;  // its parameters, read by its unit
  // Engines (labels) and models (names) this scenario runs on; every one of
  // the suite's when the entry does not say.
  std::vector<std::string> engines;
  std::vector<std::string> models;
  Thresholds thresholds;
};

struct Suite {
  std::string name;
  std::string path;         // the suite file
  std::string fingerprint;  // SHA-1 of the suite file's bytes
  std::vector<SuiteModel> models;
  std::vector<EngineSpec> engines;
  std::vector<ScenarioSpec> scenarios;
  double timeout = 300.0;       // [s] per job
  int jobs = 0;                 // parallel jobs; 0: one per core
  ReferenceSettings reference;  // precision and tolerance of every reference (key `reference`)
  // validate --baseline: a check this many times worse than the baseline fails
  double baseline_factor = 2.0;

  const SuiteModel& model(const std::string& model_name) const;
};

// Parses and validates a suite file; engine ids are checked against the
// registry (unknown engine or variant is an InputError naming the line).
// Engines of this project (or `optional: true` ones) that this crossdyn does
// not have are kept: the run reports them missing.
Suite load_suite(const std::string& path);

// The threshold for (metric, engine) on `model`, if the suite sets one.
std::optional<double> threshold_for(const ScenarioSpec& s, const std::string& metric, const EngineSpec& e,
                                    const std::string& model);
// The bounds that apply on `model`: metric -> engine key -> bound, the
// model's "MODEL/KEY" entries in place of the plain KEY ones (NaN: none).
Thresholds thresholds_on(const ScenarioSpec& s, const std::string& model);

}  // namespace crossdyn::harness
