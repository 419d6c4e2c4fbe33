// The conformance suite's tolerance policy, in one place. Every bound is
// relative to the size of the quantity compared (max |entry|, at least 1),
// depends on the engine's class (below), and names the figure it was set
// from: round-off bounds are ~100x the worst residual measured, truncation
// and solver bounds 2-3x. Set CROSSDYN_TOLERANCE_SCALE=0 to make every check
// fail and print its measured residual (as MuJoCo's test fixture does):
//
//   CROSSDYN_TOLERANCE_SCALE=0 ./conformance_tests --gtest_filter='Engines/Conformance.*'
//
// "Measured" below is the worst residual of that command over every engine
// variant of the class and the models arm3, arm2 and arm3_damped (MuJoCo
// 2.2.2, Bullet 3.24, ODE 0.16.2, GCC 12 RelWithDebInfo). The smallest
// gravity and inertia errors each bound catches are measured by
// test_conformance_catches.cpp (ConformanceSensitivity).
#pragma once

#include <cstdlib>
#include <string>

#include "crossdyn/engine.hpp"

namespace crossdyn::conformance {

inline double tolerance_scale() {
  const char* s = std::getenv("CROSSDYN_TOLERANCE_SCALE");
  return s ? std::atof(s) : 1.0;
}

// The classes the policy tells apart, read from EngineInfo.
enum class EngineClass {
  reduced_float64,  // joint coordinates, double: analytic, MuJoCo, Bullet btMultiBody
  float32,          // single precision: bullet-f32
  maximal,          // bodies joined by constraints: ODE, Bullet rigid bodies
};

inline EngineClass engine_class(const EngineInfo& info) {
  if (info.precision == "float32") return EngineClass::float32;
  if (info.coordinates == "maximal") return EngineClass::maximal;
  return EngineClass::reduced_float64;
}

inline const char* to_string(EngineClass c) {
  switch (c) {
    case EngineClass::reduced_float64: return "reduced float64";
    case EngineClass::float32: return "float32";
    case EngineClass::maximal: return "maximal";
  }
  return "?";
}

// --- Dynamics: an engine routine (native, or derived exactly from other
// routines) against the analytic model at 20 random states. Both sides
// evaluate the same exact expressions, so the difference is round-off.
// Derived quantities (Bullet's inverse dynamics, mass matrix and bias from
// n + 1 forward solves; analytic:rnea's forward dynamics) measured no worse
// than native ones on these arms, so one bound covers both.
enum class Quantity { inverse_dynamics, forward_dynamics, mass_matrix, bias };

inline double dynamics_tolerance(Quantity quantity, const EngineInfo& info) {
  double bound = 0.0;
  if (engine_class(info) == EngineClass::float32) {
    switch (quantity) {
      case Quantity::inverse_dynamics: bound = 1e-4; break;  // measured 1.1e-6 (derived): 90x
      case Quantity::forward_dynamics: bound = 3e-5; break;  // measured 3.3e-7: 90x
      case Quantity::mass_matrix: bound = 1e-4; break;       // measured 9.4e-7 (derived): 110x
      case Quantity::bias: bound = 1e-4; break;              // measured 3.6e-6 (derived): 28x, not loosened
    }
  } else {
    // Reduced float64 (maximal-coordinate engines offer none of these; one
    // that did would be held to the same round-off).
    switch (quantity) {
      case Quantity::inverse_dynamics: bound = 3e-13; break;  // measured 2.3e-15 (Bullet, derived): 130x
      case Quantity::forward_dynamics: bound = 5e-13; break;  // measured 4.1e-15 (MuJoCo): 120x
      case Quantity::mass_matrix: bound = 2e-13; break;       // measured 1.5e-15 (Bullet, derived): 130x
      case Quantity::bias: bound = 5e-13; break;              // measured 4.1e-15 (Bullet, derived): 120x
    }
  }
  return bound * tolerance_scale();
}

// --- State written and read back. q is compared absolutely [rad], modulo
// 2π; qd relative. Reduced-coordinate engines store q, qd as given
// (measured 0 exactly; the bound allows two ulps of an angle near π).
// Maximal-coordinate engines turn them into body poses and back, a few
// trigonometric round trips per link.
inline double state_q_tolerance(const EngineInfo& info) {
  switch (engine_class(info)) {
    case EngineClass::reduced_float64: return 1e-15 * tolerance_scale();  // measured 0
    case EngineClass::float32: return 1e-5 * tolerance_scale();           // measured 1.1e-7: 90x
    case EngineClass::maximal: return 2e-13 * tolerance_scale();          // measured 1.8e-15: 110x
  }
  return 0.0;
}
inline double state_qd_tolerance(const EngineInfo& info) {
  switch (engine_class(info)) {
    case EngineClass::reduced_float64: return 1e-15 * tolerance_scale();  // measured 0
    case EngineClass::float32: return 5e-6 * tolerance_scale();           // measured 4.7e-8: 110x
    case EngineClass::maximal: return 2e-14 * tolerance_scale();          // measured 1.9e-16: 110x
  }
  return 0.0;
}

// --- Energy reported by the engine (T and U) against the analytic energy
// of the same state, relative to the arm's energy_scale: round-off for
// every engine that computes it from its own state.
inline double energy_tolerance(const EngineInfo& info) {
  switch (engine_class(info)) {
    case EngineClass::reduced_float64: return 5e-14 * tolerance_scale();  // measured 4.1e-16: 120x
    case EngineClass::float32: return 1e-5 * tolerance_scale();           // measured 1.8e-7: 55x
    case EngineClass::maximal: return 1e-13 * tolerance_scale();          // measured 7.3e-16: 140x
  }
  return 0.0;
}

// --- Kinematics: the tip position [m] and the tip Jacobian against the
// analytic forward kinematics at 20 random angles, relative to max(1, the
// largest entry). Both sides compose the same rotations in double, so the
// difference is round-off of link-length sized coordinates.
inline double kinematics_tolerance(const EngineInfo& info) {
  switch (engine_class(info)) {
    // measured 5.0e-16 (the out-of-tree example's own kinematics, arm4_oblique): 100x
    case EngineClass::reduced_float64: return 5e-14 * tolerance_scale();
    case EngineClass::float32: return 1e-4 * tolerance_scale();
    case EngineClass::maximal: return 1e-12 * tolerance_scale();
  }
  return 0.0;
}

// --- Joints of a maximal-coordinate engine right after set_state [m]: the
// bodies are posed exactly, so the anchor gap is round-off of link-length
// sized coordinates (measured 4.6e-16, ODE).
inline double joint_separation_tolerance() { return 5e-14 * tolerance_scale(); }  // 110x

// --- One step from rest against the analytic model, five random states
// with random torques. How depends on the class:
//
//  - An engine whose stepper the analytic model reproduces
//    (EngineInfo::matched_integrator "euler" or "rk4") is compared with one
//    step of that scheme on the analytic model: nothing but round-off is
//    left, RK4 included. Reduced float64: measured 1.9e-15 (MuJoCo RK4,
//    arm3_damped). float32: measured 2.7e-7 (bullet-f32:rk4).
//  - Any other reduced-coordinate engine (MuJoCo implicit; MuJoCo Euler and
//    Bullet RK4 on a damped arm; the analytic RKF78 variants) is compared
//    through qd1 / dt with qdd(q0). From rest qd1 = dt qdd(q0) + O(dt²)
//    with no cancellation, so round-off stays at eps however short the
//    step, while the scheme's own O(dt) term (from rest only the damping's:
//    implicit damping, damping frozen over RK4 stages) shrinks with dt.
//    At dt = 1e-8 s measured 1.7e-8 (MuJoCo implicit and Euler,
//    arm3_damped; linear in dt from 1e-4 to 1e-9) and ≤ 1.5e-15 undamped.
//    bullet-f32 takes no step at all at dt = 1e-7 (the adapter reports 0
//    internal steps), so float32 keeps dt = 1e-4 (measured 3.3e-7
//    unmatched, of which 1.5e-7 is RK4's O(dt²) from rest: round-off
//    dominates).
//  - Maximal-coordinate engines enforce joints at velocity level, compared
//    through qd1 / dt with qdd(q0) at dt = 1e-3 s. Bullet rigid bodies:
//    measured 6.7e-4 (arm3), the same from dt = 1e-3 to 1e-7: the
//    sequential-impulse solver's 10 default iterations do not converge
//    (50 iterations with erp = 0 give 3e-12, 100 give 2e-15: not an adapter
//    error, see tests/engines/bullet/rigid_test.cpp). ODE: measured 2.7e-6
//    (arm2), CFM's bias ~CFM/dt (it grows as dt shrinks, hence 1e-3). The
//    class bound is set by Bullet and is too coarse to catch a 0.1% gravity
//    error in either engine; tests/engines/ode and tests/engines/bullet
//    catch it with trajectories and with converged solver settings.
struct OneStepPlan {
  double dt = 0.0;     // [s]
  std::string scheme;  // "euler" or "rk4": compare with that scheme; empty: with dt qdd(q0)
  double tolerance = 0.0;
  const char* kind = "";  // "round-off", "truncation" or "solver convergence"
};

inline OneStepPlan one_step_plan(const EngineInfo& info) {
  const double s = tolerance_scale();
  const std::string& matched = info.matched_integrator;
  switch (engine_class(info)) {
    case EngineClass::reduced_float64:
      if (!matched.empty()) return {1e-4, matched, 2e-13 * s, "round-off"};  // 1.9e-15: 110x
      return {1e-8, "", 5e-8 * s, "truncation"};                             // 1.7e-8: 3x
    case EngineClass::float32:
      return {1e-4, matched, 3e-5 * s, "round-off"};  // 2.7e-7 matched, 3.3e-7 not: 90x
    case EngineClass::maximal:
      return {1e-3, "", 2e-3 * s, "solver convergence"};  // 6.7e-4 (Bullet rigid): 3x
  }
  return {};
}

// --- What each bound catches. The smallest relative error, by decade, that
// fails the check on arm3 when the engine's arm has g, link 2's mass or
// link 3's width scaled by (1 + eps) and the analytic model keeps the
// nominal arm (test_conformance_catches.cpp, ConformanceSensitivity, prints
// these for every variant). n/a: the quantity cannot depend on it (M on g;
// C and G on Izz). A width error eps moves Izz_3 by 0.014 eps.
//
//   check             class             bound   g       mass 2  width 3
//   inverse dynamics  reduced float64   3e-13   1e-12   1e-12   1e-8
//                     float32           1e-4    1e-4    1e-3    none
//   forward dynamics  reduced float64   5e-13   1e-11   1e-12   1e-10
//                     float32           3e-5    1e-3    1e-4    1e-2
//   mass matrix       reduced float64   2e-13   n/a     1e-12   1e-9
//                     float32           1e-4    n/a     1e-3    none
//   bias              reduced float64   5e-13   1e-12   1e-12   n/a
//                     float32           1e-4    1e-4    1e-4    n/a
//   energy            reduced float64   5e-14   1e-13   1e-12   1e-9
//                     float32           1e-5    1e-4    1e-4    1e-1
//                     maximal           1e-13   1e-12   1e-12   1e-9
//   one step          reduced, matched  2e-13   1e-12   1e-12   1e-10
//                     reduced, other    5e-8    1e-7    1e-6    1e-5
//                     float32           3e-5    1e-4    1e-4    1e-2
//                     maximal           2e-3    1e-2    1e-2    none
//
// The energy check sees formula errors only: an engine computes T and U
// from its own arm, so an error in what it integrates (the gravity handed
// to the solver, say) passes it. For maximal coordinates the one-step bound
// misses 0.1% of g on arm3 (on arm2, where g dominates qdd, 0.1% fails it);
// tests/engines/ode and tests/engines/bullet/rigid_test.cpp catch 0.1% of g
// with a 0.5 s trajectory against analytic:euler, and converged solver
// settings (ODE cfm = erp = 0; Bullet 100 iterations, erp 0) make one step
// exact to round-off.

}  // namespace crossdyn::conformance
