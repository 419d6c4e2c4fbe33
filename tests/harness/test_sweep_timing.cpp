// timestep_sweep's speed (docs/metrics.md, "Convergence"): the real-time
// factor per dt (simulated seconds per wall-clock second) beside steps per
// second, from the fastest of timing_repetitions runs, the method written in
// results.json, both series volatile, and the speed–accuracy plot on the
// real-time factor, which a smaller dt lowers.
#include <gtest/gtest.h>

#include <filesystem>

#include "results/document.hpp"
#include "support/run_command.hpp"

namespace crossdyn::testing {
namespace {

namespace fs = std::filesystem;
using Json = results::Json;

const Json& sweep_entry() {
  static const Json entry = [] {
    const fs::path dir = fs::temp_directory_path() / ("crossdyn-sweep-timing-" + std::to_string(::getpid()));
    const CommandResult r = run_crossdyn("validate " + std::string(CROSSDYN_SOURCE_DIR) +
                                         "/tests/harness/data/shard_sweep.yaml --out " + dir.string());
    EXPECT_EQ(r.status, 0) << r.err;
    const Json results = Json::parse(slurp((dir / "results.json").string()));
    fs::remove_all(dir);
    for (const Json& sc : results["scenarios"])
      if (sc["name"] == "sweep" && sc["model"] == "arm3") return sc;
    return Json();
  }();
  return entry;
}

TEST(SweepTiming, RealTimeFactorBesideStepsPerSecond) {
  const Json& sc = sweep_entry();
  ASSERT_FALSE(sc.is_null());
  EXPECT_EQ(sc["params"]["timing_repetitions"], 3);
  const Json& run = sc["runs"].at(0);
  ASSERT_EQ(run["status"], "ok");
  EXPECT_EQ(run["timing"]["statistic"], "min");
  EXPECT_EQ(run["timing"]["repetitions"], 3);
  const Json& s = run["series"];
  ASSERT_EQ(s["real_time_factor"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    // One wall time per point: rtf = duration / wall, steps/s = (duration / dt) / wall.
    const double rtf = s["real_time_factor"][i], sps = s["steps_per_second"][i], dt = s["dt"][i];
    EXPECT_NEAR(rtf / (sps * dt), 1.0, 1e-9) << i;  // round-off of duration / dt steps
  }
  // dts 4e-3 and 1e-3: 4x the steps for the same simulated time. The fastest
  // of 3 runs is not noisy by 4x; steps/s alone would not move.
  EXPECT_GT(s["real_time_factor"][0].get<double>(), 1.5 * s["real_time_factor"][2].get<double>());
}

TEST(SweepTiming, BothSpeedSeriesAreVolatileAndThePlotUsesTheRealTimeFactor) {
  const Json& sc = sweep_entry();
  ASSERT_FALSE(sc.is_null());
  const Json v = sc["volatile"];
  EXPECT_NE(std::find(v.begin(), v.end(), "series.real_time_factor"), v.end());
  EXPECT_NE(std::find(v.begin(), v.end(), "series.steps_per_second"), v.end());
  bool found = false;
  for (const Json& f : sc["figures"])
    if (f["name"] == "speed_accuracy") {
      found = true;
      EXPECT_EQ(f["x"], "real_time_factor") << f.dump();
    }
  EXPECT_TRUE(found) << sc["figures"].dump();
}

}  // namespace
}  // namespace crossdyn::testing
