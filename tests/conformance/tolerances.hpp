// The conformance suite's tolerance policy, in one place. Every bound is
// relative to the size of the quantity compared (max |entry|, at least 1)
// and says where it comes from. Set CROSSDYN_TOLERANCE_SCALE=0 to make every
// check fail and print its measured residual (as MuJoCo's test fixture does).
#pragma once

#include <cstdlib>
#include <string>

#include "crossdyn/engine.hpp"

namespace crossdyn::conformance {

inline double tolerance_scale() {
  const char* s = std::getenv("CROSSDYN_TOLERANCE_SCALE");
  return s ? std::atof(s) : 1.0;
}

// A native routine (RNEA, CRBA, ABA in the engine) against the analytic
// model: both evaluate the same exact expression in double precision, so the
// difference is round-off, tens of eps of the largest term for 2-3 links
// (measured: MuJoCo and Bullet ~1e-15..1e-14 relative). 1e-12 leaves 100x.
inline constexpr double kNativeRelative = 1e-12;
// Derived exactly from other routines (inverse dynamics from n + 1 forward
// solves): adds one solve with M, whose condition number on these arms is
// below ~1e3, so round-off grows by up to that factor.
inline constexpr double kDerivedRelative = 1e-10;
// Single-precision builds: float eps 1.2e-7 times the same factors.
inline constexpr double kFloat32Relative = 1e-4;

inline double dynamics_tolerance(const Capability& c, const EngineInfo& info) {
  if (info.precision == "float32") return kFloat32Relative * tolerance_scale();
  return (c.support == Support::native ? kNativeRelative : kDerivedRelative) * tolerance_scale();
}

// State written and read back: reduced-coordinate engines store q, qd as
// given; maximal-coordinate engines turn them into body poses and back
// (a few trigonometric round trips per link).
inline double state_tolerance(const EngineInfo& info) {
  return (info.precision == "float32" ? 1e-5 : 1e-12) * tolerance_scale();
}

// One step from rest at dt = 1e-4, velocity change / dt against the analytic
// acceleration: exact for semi-implicit Euler (qd1 = dt qdd0), O(dt) relative
// for RK4 and for maximal-coordinate steppers (first-order in dt; the CFM
// bias of ODE is CFM/dt = 1e-6). With |d qdd / dt| / |qdd| ≤ ~10 1/s on the
// default arm, the O(dt) error is ≤ 1e-3 relative: the bound is 5e-3.
inline constexpr double kStepDt = 1e-4;
inline double one_step_tolerance() { return 5e-3 * tolerance_scale(); }

// Energy reported by the engine against the analytic energy of the same
// state, relative to the arm's energy_scale: round-off for every engine that
// computes it from its own state (for float32, float eps).
inline double energy_tolerance(const EngineInfo& info) {
  return (info.precision == "float32" ? 1e-5 : 1e-12) * tolerance_scale();
}

}  // namespace crossdyn::conformance
