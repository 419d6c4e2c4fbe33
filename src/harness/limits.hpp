// Resource limits of one suite run (docs/reliability.md, "Limits"),
// checked by run_suite before any job starts, so a typo (dt: 1e-9) is an
// error naming the field, not an hour of computing or an exhausted memory.
// Links are limited by the model loader (kMaxLinks, model/model_file.hpp).
#pragma once

#include <cstdint>

#include "harness/suite.hpp"

namespace crossdyn::harness {

inline constexpr std::int64_t kMaxStates = 100'000;  // random states of one scenario (`states:`)
inline constexpr std::int64_t kMaxSteps =
    10'000'000;  // steps of one run: duration / dt (smallest dt of a sweep)
inline constexpr std::int64_t kMaxSamples =
    100'000;  // samples of one series: duration / max(sample_interval, dt)
inline constexpr std::int64_t kMaxJobs = 10'000;    // jobs of a suite: scenario x model x engine
inline constexpr std::int64_t kMaxSweepSteps = 64;  // dts of one timestep sweep

// Throws InputError "SUITE: scenarios.NAME.KEY: ..." for the first limit a
// suite exceeds.
void check_limits(const Suite& suite);

}  // namespace crossdyn::harness
