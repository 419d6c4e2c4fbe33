// Resource limits (src/harness/limits.hpp, docs/reliability.md "Limits"):
// a suite beyond one is refused before any job starts, exit 2, with an
// error naming the suite, the field and the limit; one at the limit is not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "harness/limits.hpp"
#include "harness/suite.hpp"
#include "support/run_command.hpp"

namespace crossdyn::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class Limits : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-limits-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  std::string suite(const std::string& scenario, const std::string& engines = "[analytic:rk4]") {
    const fs::path p = dir / "s.yaml";
    std::ofstream(p) << "model: " << CROSSDYN_SOURCE_DIR << "/models/arm3.yaml\nengines: " << engines
                     << "\nscenarios:\n  - " << scenario << "\n";
    return p.string();
  }
  // The refusal: exit 2, the message, and no work done (fast, no results).
  void expect_refused(const std::string& path, const std::string& field) {
    const auto start = std::chrono::steady_clock::now();
    const auto r = crossdyn::testing::run_crossdyn("validate " + path + " --out " + (dir / "out").string());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(path + ": " + field + ": "));
    EXPECT_THAT(r.err, HasSubstr("more than the limit"));
    EXPECT_FALSE(fs::exists(dir / "out" / "results.json"));
    // Start-up plus loading the plugins takes ~0.2 s here; a run that had
    // started the work would take minutes.
    EXPECT_LT(seconds, 20.0);
  }
};

TEST_F(Limits, TooManyStates) {
  expect_refused(suite("{name: id, type: inverse_dynamics, states: 100001}"), "scenarios.id.states");
}

TEST_F(Limits, TooManySteps) {
  expect_refused(suite("{name: swing, type: free_swing, q0: [0, 0, 0], dt: 1.0e-7, duration: 1.5}"),
                 "scenarios.swing.dt");
}

TEST_F(Limits, TooManyStepsInASweepAtItsSmallestDt) {
  expect_refused(suite("{name: sweep, type: timestep_sweep, base: free_swing, q0: [0, 0, 0], "
                       "dts: [1.0e-2, 1.0e-8], duration: 1.0}"),
                 "scenarios.sweep.dt");
}

TEST_F(Limits, TooManySamples) {
  expect_refused(suite("{name: swing, type: free_swing, q0: [0, 0, 0], dt: 1.0e-5, duration: 2.0, "
                       "sample_interval: 1.0e-5}"),
                 "scenarios.swing.sample_interval");
}

TEST_F(Limits, TooManyDivergenceSteps) {
  expect_refused(suite("{name: boom, type: divergence, steps: 10000001}"), "scenarios.boom.steps");
}

TEST_F(Limits, TooManyJobs) {
  std::string scenarios = "{name: s0, type: inverse_dynamics, states: 1}";
  for (int i = 1; i <= kMaxJobs / 3; ++i)
    scenarios += "\n  - {name: s" + std::to_string(i) + ", type: inverse_dynamics, states: 1}";
  expect_refused(suite(scenarios, "[analytic:rk4, analytic:euler, analytic:rnea]"), "scenarios");
}

TEST_F(Limits, TooManyRowsInTheWholeSuite) {
  // 11 scenarios of 1e5 samples (each at the limit) on one engine: 1.1e6 rows.
  std::string scenarios =
      "{name: s0, type: free_swing, q0: [0, 0, 0], dt: 1.0e-5, duration: 1.0, sample_interval: 1.0e-5}";
  for (int i = 1; i < 11; ++i)
    scenarios += "\n  - {name: s" + std::to_string(i) +
                 ", type: free_swing, q0: [0, 0, 0], dt: 1.0e-5, duration: 1.0, sample_interval: 1.0e-5}";
  expect_refused(suite(scenarios), "scenarios");
}

TEST_F(Limits, AtTheLimitIsAccepted) {
  const Suite s =
      load_suite(suite("{name: swing, type: free_swing, q0: [0, 0, 0], dt: 1.0e-6, duration: 10.0, "
                       "sample_interval: 1.0e-4}"));
  EXPECT_NO_THROW(check_limits(s));  // 1e7 steps, 1e5 samples: exactly the limits
}

// The limits leave room for every committed suite.
TEST_F(Limits, EveryCommittedSuiteIsWithinThem) {
  for (const auto& e : fs::directory_iterator(fs::path(CROSSDYN_SOURCE_DIR) / "suites")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(check_limits(load_suite(e.path().string()))) << e.path();
  }
}

TEST_F(Limits, TooManyLinksNamesTheField) {
  std::ofstream m(dir / "big.yaml");
  m << "links:\n";
  for (int i = 0; i < Arm::kMaxLinks + 1; ++i)
    m << "  - {length: 0.1, width: 0.01, height: 0.01, mass: 0.1}\n";
  m.close();
  const auto r =
      crossdyn::testing::run_crossdyn("export --model " + (dir / "big.yaml").string() + " --format mjcf");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("links: 65 links, at most 64 allowed"));
}

}  // namespace
}  // namespace crossdyn::harness
