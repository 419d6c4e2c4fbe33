// Baselines (issue 16): validate --baseline fails a check that got worse by
// more than the suite's factor, never on round-off or the reference's own
// error, never on a volatile field; diff lists what changed; --summary
// writes Markdown.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "results/baseline.hpp"
#include "support/run_command.hpp"

namespace fs = std::filesystem;
using crossdyn::results::Json;
using crossdyn::testing::run_crossdyn;
using crossdyn::testing::slurp;

namespace {

const std::string kData = std::string(CROSSDYN_SOURCE_DIR) + "/tests/report/data/";

// A results document with one engine, one trajectory scenario, and checks
// on the given (metric, measured) pairs.
Json document(const std::vector<std::pair<std::string, double>>& checks, double reference_error,
              double steps_per_second) {
  Json r = {{"format", "crossdyn-results/2"},
            {"suite", {{"name", "t"}}},
            {"provenance", {{"crossdyn_version", "v"}, {"date", "d"}}},
            {"models", Json::array({{{"name", "arm3"}, {"links", Json::array()}}})},
            {"engines", Json::array({{{"label", "e"}, {"info", {{"precision", "float64"}}}}})},
            {"summary", {{"pass", 0}, {"fail", 0}, {"skip", 0}, {"unresolved", 0}, {"missing", 0}}}};
  Json metrics = {{"reference_error", reference_error}, {"steps_per_second", steps_per_second}};
  Json out = Json::array();
  for (const auto& [m, v] : checks) {
    metrics[m] = v;
    out.push_back({{"engine", "e"},
                   {"model", "arm3"},
                   {"scenario", "s"},
                   {"metric", m},
                   {"measured", v},
                   {"threshold", 1.0},
                   {"status", "pass"},
                   {"reason", ""}});
  }
  r["checks"] = out;
  r["scenarios"] = Json::array(
      {{{"name", "s"},
        {"model", "arm3"},
        {"params", {{"type", "free_swing"}}},
        {"metric_info",
         Json::array({{{"name", "trajectory_max_error"}, {"resolved_by", "reference_error"}}})},
        {"volatile", Json::array({"wall_seconds", "metrics.steps_per_second"})},
        {"runs",
         Json::array({{{"engine", "e"}, {"status", "ok"}, {"wall_seconds", 1.0}, {"metrics", metrics}}})}}});
  return r;
}

const Json& check(const Json& r, const std::string& metric) {
  for (const Json& c : r["checks"])
    if (c["metric"] == metric) return c;
  throw std::runtime_error("no check " + metric);
}

}  // namespace

TEST(Baseline, FailsACheckWorseByMoreThanTheFactor) {
  const Json old = document({{"torque_max_rel", 1e-3}, {"energy_drift_max", 1e-3}}, 0, 1e4);
  Json now = document({{"torque_max_rel", 3e-3}, {"energy_drift_max", 1.5e-3}}, 0, 1e4);
  crossdyn::results::apply_baseline(now, old, 2.0, "OLD");
  EXPECT_EQ(check(now, "torque_max_rel")["status"], "fail");
  EXPECT_DOUBLE_EQ(check(now, "torque_max_rel")["baseline"]["ratio"].get<double>(), 3.0);
  EXPECT_NE(check(now, "torque_max_rel")["reason"].get<std::string>().find("regressed: 3 times"),
            std::string::npos);
  // 1.5x worse: within the factor, but said.
  EXPECT_EQ(check(now, "energy_drift_max")["status"], "pass");
  EXPECT_EQ(check(now, "energy_drift_max")["baseline"]["change"], "worse");
  EXPECT_EQ(now["summary"]["fail"], 1);
  EXPECT_EQ(now["summary"]["pass"], 1);
  // The factor is the suite's.
  Json lenient = document({{"torque_max_rel", 3e-3}}, 0, 1e4);
  crossdyn::results::apply_baseline(lenient, old, 4.0, "OLD");
  EXPECT_EQ(check(lenient, "torque_max_rel")["status"], "pass");
}

TEST(Baseline, RoundOffAndTheReferencesOwnErrorAreNoRegression) {
  // 0 against 1e-16: both below the round-off floor (16 eps = 3.6e-15).
  const Json old = document({{"torque_max_rel", 0.0}, {"trajectory_max_error", 1e-13}}, 1e-12, 1e4);
  // 2e-12 against 1e-13: 20x, but both within 3x the reference's own error (1e-12).
  Json now = document({{"torque_max_rel", 1e-16}, {"trajectory_max_error", 2e-12}}, 1e-12, 1e4);
  crossdyn::results::apply_baseline(now, old, 2.0, "OLD");
  EXPECT_EQ(check(now, "torque_max_rel")["status"], "pass");
  EXPECT_DOUBLE_EQ(check(now, "torque_max_rel")["baseline"]["ratio"].get<double>(), 1.0);
  EXPECT_EQ(check(now, "trajectory_max_error")["status"], "pass");
  EXPECT_DOUBLE_EQ(check(now, "trajectory_max_error")["baseline"]["ratio"].get<double>(), 1.0);
}

TEST(Baseline, VolatileFieldsAreNeverBaselined) {
  const Json old = document({{"torque_max_rel", 1e-3}}, 0, 1e6);
  Json now = document({{"torque_max_rel", 1e-3}}, 0, 1e2);  // 10^4 times slower
  crossdyn::results::apply_baseline(now, old, 2.0, "OLD");
  const Json ratios = now["scenarios"][0]["runs"][0]["baseline_ratios"];
  EXPECT_TRUE(ratios.contains("torque_max_rel"));
  EXPECT_FALSE(ratios.contains("steps_per_second"));
  EXPECT_EQ(now["summary"]["fail"], 0);
}

// End to end: Bullet with its joint rates clamped at 4 rad/s passes the
// suite's loose thresholds but fails against the baseline of the same suite
// unclamped, with its ratio; its inverse dynamics (no stepping) does not.
TEST(Baseline, ADegradedBulletOptionFailsWithItsRatio) {
  const fs::path dir = fs::temp_directory_path() / ("crossdyn-baseline-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto good = run_crossdyn("validate " + kData + "baseline_good.yaml --out " + (dir / "good").string());
  ASSERT_EQ(good.status, 0) << good.err;
  const std::string base = (dir / "good" / "results.json").string();
  const auto bad =
      run_crossdyn("validate " + kData + "baseline_degraded.yaml --out " + (dir / "bad").string() +
                   " --baseline " + base + " --summary " + (dir / "summary.md").string());
  EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("regressed:"), std::string::npos) << bad.out;
  const Json r = Json::parse(slurp((dir / "bad" / "results.json").string()));
  for (const Json& c : r["checks"]) {
    if (c["engine"] != "bullet" || !c.contains("baseline")) continue;
    const double ratio = c["baseline"]["ratio"];
    if (c["scenario"] == "free_swing") {
      EXPECT_EQ(c["status"], "fail") << c.dump();
      EXPECT_GT(ratio, 1e6) << c.dump();  // measured 1.6e8 (trajectory), 2.3e9 (energy)
    } else {
      EXPECT_EQ(c["status"], "pass") << c.dump();
      EXPECT_LT(ratio, 2.0) << c.dump();  // inverse dynamics does not step: unchanged
    }
  }
  const std::string md = slurp((dir / "summary.md").string());
  EXPECT_NE(md.find("failed"), std::string::npos) << md;
  EXPECT_NE(md.find("| bullet | arm3 | free_swing | energy_drift_max |"), std::string::npos) << md;

  // diff lists the two free-swing checks, worst first, and nothing else.
  const auto d = run_crossdyn("diff " + base + " " + (dir / "bad" / "results.json").string() +
                              " --markdown " + (dir / "diff.md").string());
  EXPECT_EQ(d.status, 0) << d.err;
  EXPECT_NE(d.out.find("2 checks changed"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("pass -> fail"), std::string::npos) << d.out;
  EXPECT_EQ(d.out.find("inverse_dynamics"), std::string::npos) << d.out;
  EXPECT_NE(slurp((dir / "diff.md").string()).find("| bullet | arm3 | free_swing |"), std::string::npos);

  // The suite's baseline_factor: at 1e10 the same run passes.
  std::string text = slurp(kData + "baseline_degraded.yaml");
  text.replace(text.find("../../../models"), 15, std::string(CROSSDYN_SOURCE_DIR) + "/models");
  text.replace(text.find("name: baseline"), 14, "name: baseline\nbaseline_factor: 1.0e10");
  std::ofstream((dir / "lenient.yaml").string()) << text;
  const auto lenient = run_crossdyn("validate " + (dir / "lenient.yaml").string() + " --baseline " + base);
  EXPECT_EQ(lenient.status, 0) << lenient.out << lenient.err;
  // A factor below 1 is an error naming the line (line 7: after the 5 comment lines and the name).
  text.replace(text.find("1.0e10"), 6, "0.5");
  std::ofstream((dir / "bad_factor.yaml").string()) << text;
  const auto refused = run_crossdyn("validate " + (dir / "bad_factor.yaml").string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("bad_factor.yaml:7: baseline_factor: must be at least 1"), std::string::npos)
      << refused.err;
  fs::remove_all(dir);
}
