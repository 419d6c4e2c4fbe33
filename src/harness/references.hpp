// The high-accuracy reference of a trajectory scenario at one dt: the
// analytic fast dynamics integrated by error-controlled RKF78 in the
// suite's precision and tolerance (analytic/reference_integrator.hpp), with
// the same held torques, and its own error estimated against a second run in
// the next higher precision at a 100x tighter tolerance (docs/metrics.md,
// "The reference").
#pragma once

#include <map>
#include <string>

#include "analytic/reference_integrator.hpp"
#include "harness/trajectory.hpp"
#include "results/engine_json.hpp"

namespace crossdyn::harness {

// What a suite asks of its references (suite key `reference:`).
struct ReferenceSettings {
  analytic::Precision precision = analytic::Precision::long_double;
  double tolerance = 1e-18;  // abs and rel, per RKF78 step
  // Each interval (a held torque, or sample to sample) split in this many
  // equal parts: 2 for the own-error check, so that its steps differ from
  // the reference's even where the interval, not the tolerance, limits them.
  int splits = 1;
};

struct Reference {
  Trajectory trajectory;
  std::string precision = "long double";  // the scalar type it was integrated in
  double tolerance = 1e-18;               // abs and rel per-step tolerance used
  std::string check_precision;            // the own-error check's type, at tolerance / 100
  long evaluations = 0;                   // right-hand sides (fast forward dynamics) it took
  double self_error = 0.0;                // max |q − q_check| over the samples and joints [rad]
  double self_tip_error = 0.0;            // max |tip(q) − tip(q_check)| over the samples [m]
};

// One scenario's references for one model, by dt.
struct ReferenceSet {
  std::map<double, Reference> by_dt;
  const Reference& at(double dt) const;
};

// The run alone, without the own-error check.
Trajectory reference_trajectory(const TrajectorySpec& spec, const ReferenceSettings& settings,
                                long* evaluations);
Reference compute_reference(const TrajectorySpec& spec, const ReferenceSettings& settings = {});
// "analytic RKF78 (fast dynamics, long double)": results.json's `engine`.
std::string reference_engine_name(const Reference& r);
results::Json to_json(const Reference& r);
Reference reference_from_json(const results::Json& j);

}  // namespace crossdyn::harness
