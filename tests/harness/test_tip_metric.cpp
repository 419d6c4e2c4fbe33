// tip_max_error by hand (docs/metrics.md, "Trajectories"): the `prescribed`
// test engine (tests/harness/prescribed.hpp) follows the reference's rigid
// rotation on joint 1 and bends joint 2 by offset(t); both tips go through
// the analytic forward kinematics, so the tip distance is the chord of link
// 2's turn: |tip − tip_ref| = 2 a_2 |sin(offset(t) / 2)|, whatever joint 1
// does (it is reported wrapped into (−π, π] after t = 1.32 s: no error).
// Largest at t_p = 1.25 s: 2 · 0.5 · sin(0.0625 / 2) = 0.0312449 m.
//
// Tolerance: round-off of the reference. Its joint 1 is off the exact
// rotation by up to 6.1e-13 rad (test_metrics_by_hand), which moves its tip
// by up to 1.5 m times that; measured: the tip distance is off the closed
// form by 9.2e-13 m at worst (1.7e-13 m at the peak), and the reference's
// own tip error is 6.7e-13 m. kTipAbs = 1e-11 m is ~11x the worst.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "harness/prescribed.hpp"
#include "results/document.hpp"
#include "support/run_command.hpp"

namespace crossdyn::testing {
namespace {

namespace fs = std::filesystem;
using Json = results::Json;
namespace p = prescribed;

constexpr double kTipAbs = 1e-11;  // [m], see above
constexpr double kLink2 = 0.5;     // a_2 of prescribed_arm2_no_gravity.yaml [m]

double chord(double t) { return 2.0 * kLink2 * std::abs(std::sin(p::offset(t) / 2.0)); }

TEST(TipMetric, IsTheDistanceBetweenTheTwoTipsByHand) {
  const fs::path dir = fs::temp_directory_path() / ("crossdyn-tip-" + std::to_string(::getpid()));
  ::setenv("CROSSDYN_PLUGIN_PATH", CROSSDYN_TEST_PLUGIN_DIR, 1);
  const CommandResult r =
      run_crossdyn("validate " + std::string(CROSSDYN_SOURCE_DIR) +
                   "/tests/harness/data/prescribed_trajectory.yaml --out " + dir.string());
  ::unsetenv("CROSSDYN_PLUGIN_PATH");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const Json results = Json::parse(slurp((dir / "results.json").string()));
  fs::remove_all(dir);
  const Json* run = nullptr;
  for (const Json& sc : results["scenarios"])
    if (sc["name"] == "free_swing") run = &sc["runs"][0];
  ASSERT_NE(run, nullptr);
  const Json& m = (*run)["metrics"];
  EXPECT_NEAR(m["tip_max_error"].get<double>(), chord(p::kPeak), kTipAbs) << "2 a_2 sin(α t_p² / 2)";
  EXPECT_LT(m["reference_tip_error"].get<double>(), kTipAbs);
  const std::vector<double> t = (*run)["series"]["t"], tip = (*run)["series"]["tip_error"];
  ASSERT_EQ(tip.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(tip[k], chord(t[k]), kTipAbs) << "t = " << t[k];
}

}  // namespace
}  // namespace crossdyn::testing
