// Resource limits of one suite run (docs/reliability.md, "Limits"),
// checked by run_suite before any job starts, so a typo (dt: 1e-9) is an
// error naming the field, not an hour of computing or an exhausted memory.
// Links are limited by the model loader (kMaxLinks, model/model_file.hpp).
#pragma once

#include <cstdint>

#include "harness/suite.hpp"

namespace crossdyn::harness {

// Random states of one scenario (`states:`).
inline constexpr std::int64_t kMaxStates = 100'000;
// Steps of one run: duration / dt (a sweep: its smallest dt).
inline constexpr std::int64_t kMaxSteps = 10'000'000;
// Samples of one series: duration / max(sample_interval, dt).
inline constexpr std::int64_t kMaxSamples = 100'000;
// Jobs of a suite: scenario x model x engine.
inline constexpr std::int64_t kMaxJobs = 10'000;
// dts of one timestep sweep.
inline constexpr std::int64_t kMaxSweepSteps = 64;
// Rows of every series of a suite together: states, or samples x dts, times
// the engines, summed over scenarios and models. The parent holds them all
// in results.json: one run of 1e5 samples measured 130 MB peak
// (docs/reliability.md, "Limits").
inline constexpr std::int64_t kMaxSuiteRows = 1'000'000;

// Throws InputError "SUITE: scenarios.NAME.KEY: ..." for the first limit a
// suite exceeds.
void check_limits(const Suite& suite);

}  // namespace crossdyn::harness
