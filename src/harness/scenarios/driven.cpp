// driven: joint torques τ_i(t) = A_i sin(2π f_i t + φ_i), held over each
// step; besides the trajectory metrics, the work–energy residual
// |E(t) − E(0) − W(t)| / S, W the work the held torques did (exact for a
// zero-order hold: Σ τ_kᵀ (q_{k+1} − q_k)).
#include <cmath>

#include "harness/figure_spec.hpp"
#include "harness/metrics.hpp"
#include "harness/trajectory_scenario.hpp"

namespace crossdyn::harness {
namespace {

TrajectoryExtra work_energy() {
  TrajectoryExtra x;
  x.metrics = {{"work_energy_residual_max", "1", "max |E(t) − E(0) − W(t)| / energy scale, W the work done"}};
  x.measure = [](const TrajectoryRun& r, Json& metrics, Json& series) {
    const Trajectory& run = r.run;
    std::vector<double> residual(run.t.size());
    const double e0 = run.kinetic[0] + run.potential[0];
    for (std::size_t k = 0; k < run.t.size(); ++k)
      residual[k] = (run.kinetic[k] + run.potential[k] - e0 - run.work[k]) / r.energy_scale;
    metrics["work_energy_residual_max"] = max_abs_of(residual);
    series["work_energy_residual"] = residual;
  };
  x.figures = [](const SuiteModel&) {
    Json f = curves_figure("work_energy_residual", "work–energy residual", "t", "work_energy_residual",
                           "time t (s)",
                           "|E(t) − E(0) − W(t)| / energy scale (1), W = work of the applied torques",
                           "The work–energy residual against time, for the engines that measure it.");
    f["abs_y"] = true;
    return Json::array({f});
  };
  return x;
}

}  // namespace

const ScenarioType& driven_scenario() {
  static const ScenarioType type = trajectory_base_type(
      "driven", "prescribed sum-of-sines joint torques, held over each step",
      "{q0: [0.0, 0.5, -0.5], dt: 1.0e-3, duration: 0.2, torque_amplitude: [20.0, 8.0, 3.0], "
      "torque_frequency: [0.7, 1.3, 2.1]}",
      {work_energy()}, [](ScenarioInput& in, TrajectorySetup& s) {
        s.torque_amplitude = in.joints("torque_amplitude");
        s.torque_frequency = in.joints("torque_frequency");
        s.torque_phase = in.joints("torque_phase", 0.0);
      });
  return type;
}

}  // namespace crossdyn::harness
