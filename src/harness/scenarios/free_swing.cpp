// free_swing: released from q0 (at rest unless qd0 says otherwise) under
// gravity, zero torque; the engine's trajectory and energy against the
// reference's (docs/metrics.md, "Trajectories").
#include "harness/trajectory_scenario.hpp"

namespace crossdyn::harness {

const ScenarioType& free_swing_scenario() {
  static const ScenarioType type = trajectory_base_type("free_swing", "release under gravity, zero torque",
                                                        "{q0: [0.3, -0.2, 0.1], dt: 1.0e-3, duration: 0.2}",
                                                        {}, [](ScenarioInput&, TrajectorySetup&) {});
  return type;
}

}  // namespace crossdyn::harness
