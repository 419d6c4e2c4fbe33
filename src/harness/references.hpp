// The high-accuracy reference of a trajectory scenario at one dt: the
// analytic model (analytic:lagrange, adaptive RKF78) with the same held
// torques, and its own error estimated against a second run at 100x tighter
// tolerance with steps of at most dt/2 (docs/metrics.md, "The reference").
#pragma once

#include <map>
#include <string>

#include "harness/trajectory.hpp"
#include "results/engine_json.hpp"

namespace crossdyn::harness {

struct Reference {
  Trajectory trajectory;
  double tolerance = 1e-13;     // abs and rel per-step tolerance used
  double self_error = 0.0;      // max |q(tol) − q(tol/100)| over the samples and joints [rad]
  double self_tip_error = 0.0;  // max |tip(q(tol)) − tip(q(tol/100))| over the samples [m]
};

// One scenario's references for one model, by dt.
struct ReferenceSet {
  std::map<double, Reference> by_dt;
  const Reference& at(double dt) const;
};

Reference compute_reference(const TrajectorySpec& spec);
results::Json to_json(const Reference& r);
Reference reference_from_json(const results::Json& j);

}  // namespace crossdyn::harness
