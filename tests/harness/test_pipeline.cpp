// run_suite's one queue of references and runs (docs/performance.md,
// "Parallel jobs"): a run starts only once its references have ended; a
// reference that cannot be computed fails the runs that need it, with its
// reason, while every other scenario runs as usual.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness/run_suite.hpp"
#include "harness/suite.hpp"

namespace crossdyn::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class Pipeline : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-pipeline-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

// The reference of a 1000 s swing takes far longer than the suite's 1 s
// job timeout, so its job is killed.
TEST_F(Pipeline, AReferenceThatTimesOutFailsOnlyTheRunsThatNeedIt) {
  std::ofstream(dir / "s.yaml")
      << "name: p\nmodel: " << CROSSDYN_SOURCE_DIR << "/models/arm3.yaml\n"
      << "timeout: 1\nengines: [analytic:rk4, analytic:euler]\nscenarios:\n"
      << "  - {name: long_swing, type: free_swing, q0: [0.3, -0.2, 0.1], duration: 1000,"
      << " sample_interval: 0.1}\n"
      << "  - {name: id, type: inverse_dynamics, states: 5}\n";
  RunOptions options;
  options.jobs = 2;
  const Json results = run_suite(load_suite((dir / "s.yaml").string()), options);
  ASSERT_EQ(results["scenarios"].size(), 2u);
  const Json& swing = results["scenarios"][0];
  const Json& id = results["scenarios"][1];
  ASSERT_EQ(swing["runs"].size(), 2u);
  for (const Json& run : swing["runs"]) {
    EXPECT_EQ(run["status"], "error") << run.dump();
    EXPECT_THAT(run.value("reason", ""), HasSubstr("no reference at dt 0.001 s (timeout)"));
  }
  ASSERT_EQ(id["runs"].size(), 2u);
  for (const Json& run : id["runs"]) EXPECT_EQ(run["status"], "ok") << run.dump();
}

}  // namespace
}  // namespace crossdyn::harness
