// The conformance suite, as data: every check by name, run on one engine
// variant and one model against the analytic model, with the bounds of
// tolerances.hpp. One source of truth for both ways of running it:
//
//   - tests/conformance/ (ctest): every in-tree plugin's every variant, on
//     every conformance model, one gtest per engine x model x check;
//   - `crossdyn conformance --plugin PATH.so`: any plugin, in or out of
//     crossdyn's tree, with the same checks and bounds.
//
// A check the engine declares it cannot do (a capability `none`, or an arm
// it refuses as Unsupported) is a skip carrying the engine's own reason;
// anything else it throws is a failure with the message.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "crossdyn/engine.hpp"

namespace crossdyn::conformance {

// The engine under test: its id (for messages) and how to build it with a
// given dt [s]. The arm it is built on is the caller's business (the
// catches tests build it on a deliberately wrong arm).
struct Subject {
  std::string id;
  std::function<std::unique_ptr<Engine>(double dt)> make;
};

struct CheckResult {
  std::string name;          // one of check_names()
  std::string status;        // "pass", "fail" or "skip"
  double residual = NAN;     // worst measured, as tolerances.hpp defines it
  int state = -1;            // which of the check's random states gave it
  double bound = NAN;        // the bound it is held to
  std::string engine_class;  // reduced float64, float32 or maximal
  std::string kind;          // round-off, truncation, solver convergence; empty for yes/no checks
  std::string detail;        // the skip reason, or what failed
};

// Every check, in the order they run.
const std::vector<std::string>& check_names();

// Runs one check of `subject` against the analytic model of `nominal` (the
// arm the engine should have been built on). Never throws for an engine's
// failure: that is a "fail" result with the message.
CheckResult run_check(const std::string& name, const Subject& subject, const Arm& nominal);

// The models the suite runs on, by stem (models/<stem>.yaml): planar and
// spatial, damped and undamped.
const std::vector<std::string>& conformance_models();

// Variants that are wrong on purpose (the handout's printed equations) are
// not held to the suite; tests show the suite failing them instead.
bool deliberately_wrong(const std::string& engine_id);

}  // namespace crossdyn::conformance
