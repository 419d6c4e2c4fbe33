// Every scenario type, registered in one place. A type is one file in this
// folder (the build picks up every *.cpp here) defining
// `const ScenarioType& NAME_scenario()`; adding one is that file and one
// line in the list below. The order is the order of `crossdyn` messages and
// of docs/suites.md.
#include <stdexcept>

#include "harness/scenario.hpp"

#define CROSSDYN_SCENARIO_TYPES(X) \
  X(inverse_dynamics)              \
  X(kinematics)                    \
  X(free_swing)                    \
  X(driven)                        \
  X(zero_gravity_spin)             \
  X(timestep_sweep)                \
  X(integrator_matched)            \
  X(divergence)                    \
  X(scaling)

namespace crossdyn::harness {

#define CROSSDYN_DECLARE_SCENARIO(name) const ScenarioType& name##_scenario();
CROSSDYN_SCENARIO_TYPES(CROSSDYN_DECLARE_SCENARIO)
#undef CROSSDYN_DECLARE_SCENARIO

const std::vector<const ScenarioType*>& scenario_types() {
#define CROSSDYN_LIST_SCENARIO(name) &name##_scenario(),
  static const std::vector<const ScenarioType*> all = {CROSSDYN_SCENARIO_TYPES(CROSSDYN_LIST_SCENARIO)};
#undef CROSSDYN_LIST_SCENARIO
  return all;
}

}  // namespace crossdyn::harness
