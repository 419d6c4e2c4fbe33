// zero_gravity_spin: gravity off, initial joint rates qd0, zero torque. Energy
// and the component of angular momentum about the base axis z_1 are
// conserved (docs/conventions.md, "Spatial arms"); the other components are
// not (the base bearing takes torque), so only L·z_1 is measured.
#include <cmath>

#include "harness/figure_spec.hpp"
#include "harness/metrics.hpp"
#include "harness/trajectory_scenario.hpp"

namespace crossdyn::harness {
namespace {

TrajectoryExtra momentum() {
  TrajectoryExtra x;
  x.metrics = {{"momentum_drift_max", "1", "max |L(t) − L(0)| / |L(0)|, L the angular momentum about z_1"}};
  x.measure = [](const TrajectoryRun& r, Json& metrics, Json& series) {
    const Trajectory& run = r.run;
    std::vector<double> drift(run.t.size());
    const double l0 = run.momentum[0];
    for (std::size_t k = 0; k < run.t.size(); ++k)
      drift[k] = std::abs(l0) > 0 ? (run.momentum[k] - l0) / std::abs(l0) : run.momentum[k] - l0;
    metrics["momentum_drift_max"] = max_abs_of(drift);
    series["momentum_drift"] = drift;
  };
  x.figures = [](const SuiteModel&) {
    Json f = curves_figure("momentum_drift", "angular momentum drift", "t", "momentum_drift", "time t (s)",
                           "|L(t) − L(0)| / |L(0)| (1), L about the base axis z_1",
                           "The drift of the angular momentum about the base axis z_1 (the component "
                           "conserved without gravity, torque or damping) against time.");
    f["abs_y"] = true;
    return Json::array({f});
  };
  return x;
}

}  // namespace

const ScenarioType& zero_gravity_spin_scenario() {
  static const ScenarioType type = trajectory_base_type(
      "zero_gravity_spin", "gravity off, initial joint rates: energy and momentum about z_1 conserved",
      "{q0: [0.0, 0.4, -0.3], qd0: [1.0, -0.5, 2.0], dt: 1.0e-3, duration: 0.2}", {momentum()},
      [](ScenarioInput&, TrajectorySetup& s) { s.zero_gravity = true; });
  return type;
}

}  // namespace crossdyn::harness
