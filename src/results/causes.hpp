// Likely causes of failed checks, derived from the measured figures by
// rules (docs/results-format.md, "Likely causes"), one line per engine,
// model and rule that fires. Each rule reads only the results document:
//  - inertia: the mass matrix disagrees while gravity agrees (masses and
//    centres of mass right, so a moment of inertia or its axes is wrong);
//  - velocity-dependent force: M and G agree, Coriolis or bias disagree
//    (damping acting inside the dynamics, e.g. Bullet's default link damping
//    inside the forward dynamics its derived inverse dynamics uses);
//  - stepping: inverse dynamics agrees but a trajectory check fails
//    (damping applied in the step, or a velocity clamp);
//  - order: the sweep's fitted order is 1.5 or more below a declared order
//    of 3 or more (forces held over the step).
#pragma once

#include <string>
#include <vector>

#include "results/engine_json.hpp"

namespace crossdyn::results {

struct Cause {
  std::string engine, model, rule, text;
};

// "Agrees": the check on that metric passed (or is unresolved); with no
// check, the figure is at most 1e-9 relative (1e-4 for a float32 engine).
std::vector<Cause> likely_causes(const Json& results);

}  // namespace crossdyn::results
