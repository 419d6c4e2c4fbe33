// One scenario on one engine: runs it, measures the metrics of
// docs/metrics.md, and returns them as plain data (JSON), with the series
// the report plots. Runs inside an isolated job.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "harness/suite.hpp"
#include "harness/trajectory.hpp"
#include "results/engine_json.hpp"

namespace crossdyn::harness {

using Json = results::Json;

// The high-accuracy reference for one trajectory scenario at one dt: the
// analytic model (analytic:lagrange, adaptive RKF78) with the same held
// torques, and its own error estimated against a run at 100x tighter
// tolerance.
struct Reference {
  Trajectory trajectory;
  double tolerance = 1e-13;  // abs and rel per-step tolerance used
  double self_error = 0.0;   // max |q(tol) − q(tol/100)| over the samples [rad]
};

struct References {
  std::map<std::pair<std::string, double>, Reference> by_scenario_dt;
  const Reference& get(const std::string& scenario, double dt) const;
};

// (scenario, dt) pairs that need a reference.
std::vector<std::pair<const ScenarioSpec*, double>> needed_references(const Suite& suite);
Reference compute_reference(const Suite& suite, const ScenarioSpec& s, double dt);
Json to_json(const Reference& r);
Reference reference_from_json(const Json& j);

// Metric names a scenario type measures (thresholds must name one of them).
const std::vector<std::string>& known_metrics(ScenarioType t);

// Runs `s` on `e`: {"metrics": {...}, "unsupported": {metric: reason},
// "series": {...}, "notes": [...]}. Throws on engine failure.
Json run_scenario(const Suite& suite, const ScenarioSpec& s, const EngineSpec& e, const References& refs);

// Info and capabilities of `e` (built on the suite's arm), or throws.
Json describe_engine(const Suite& suite, const EngineSpec& e);

}  // namespace crossdyn::harness
