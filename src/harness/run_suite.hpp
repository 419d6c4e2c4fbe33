// Runs a whole suite: engines described on each model, references computed,
// every engine x scenario x model job run in isolation and in parallel, and
// the suite's thresholds turned into checks. Returns the results document
// (docs/results-format.md) that validate and report both read.
#pragma once

#include <string>

#include "harness/shard.hpp"
#include "harness/suite.hpp"

namespace crossdyn::harness {

struct RunOptions {
  int jobs = 0;                // 0: the suite's setting, else one per core
  bool progress = false;       // a progress line on stderr
  bool allow_missing = false;  // engines this crossdyn lacks are reported, not failed
  std::string command_line;    // for the provenance block
  Shard shard;                 // the slice of the engine x scenario x model jobs to run (docs/scaling.md)
};

Json run_suite(const Suite& suite, const RunOptions& options);

// How many engine x scenario x model jobs the suite has (what --shard splits).
std::size_t count_slots(const Suite& suite);

// Check statuses (docs/metrics.md, "Checks"): pass; fail; skip (only what
// the engine itself declares it does not offer: a capability, or a whole
// run it refuses as Unsupported); unresolved (the engine's error is within
// the reference's own); missing (the engine is not in this crossdyn and the
// suite or --allow-missing allows that). Exit status of validate: 1 if any
// check failed.
bool any_failed(const Json& results);

}  // namespace crossdyn::harness
