// The results document (docs/results-format.md): its format name, and the
// one function that strips the fields that legitimately differ from run to
// run (docs/contract "Results that must repeat"). Determinism tests and any
// comparison of two runs use strip_volatile, so the list lives here only.
#pragma once

#include <string>

#include "results/engine_json.hpp"

namespace crossdyn::results {

// The format this crossdyn writes and reads.
inline constexpr const char* kResultsFormat = "crossdyn-results/2";

// The provenance fields that are volatile (host, date, invocation, build
// flags). The rest of provenance (crossdyn version, suite file and SHA-1)
// must repeat.
const std::vector<std::string>& volatile_provenance_fields();

// `results` without its volatile fields: the provenance fields above, and
// in every run of every scenario the paths its scenario entry lists under
// "volatile" (wall_seconds, timing metrics and series, such as
// metrics.steps_per_second). No check is ever made on a timing metric (a
// scenario type declares them not checkable), so checks and summary have
// nothing volatile. Everything left must be equal, byte for byte, between
// two runs of the same suite, seeds, models and build.
Json strip_volatile(Json results);

// A JUnit document (write_junit) without its volatile attributes: the wall
// time `time="..."` of each testsuite and testcase. Everything else must be
// equal, byte for byte, between two runs, as for strip_volatile.
std::string strip_volatile_junit(const std::string& junit_xml);

}  // namespace crossdyn::results
