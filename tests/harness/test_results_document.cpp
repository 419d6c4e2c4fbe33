// results::strip_volatile, the one function that strips the fields that
// legitimately differ from run to run (docs/results-format.md): provenance
// of the host and invocation, and the run fields each scenario entry lists
// as volatile. Everything else must be left exactly as it was.
#include <gtest/gtest.h>

#include "results/document.hpp"

namespace crossdyn::results {
namespace {

Json sample() {
  return Json::parse(R"({
    "format": "crossdyn-results/2",
    "provenance": {"crossdyn_version": "v1", "compiler": "GNU 12", "cxx_flags": "-O2", "build_type": "Release",
                   "machine": "Linux", "host": "vm", "cores": 2, "parallel_jobs": 2,
                   "date": "2026-12-14T00:00:00Z", "suite_file": "suites/ci.yaml", "suite_sha1": "abc",
                   "command": "crossdyn validate suites/ci.yaml"},
    "scenarios": [
      {"name": "swing", "model": "arm3", "volatile": ["wall_seconds", "metrics.steps_per_second", "series.speed"],
       "runs": [{"engine": "e", "status": "ok", "wall_seconds": 0.5,
                 "metrics": {"trajectory_max_error": 1e-12, "steps_per_second": 12345.0},
                 "series": {"t": [0, 1], "speed": [1, 2]}}]},
      {"name": "inverse", "model": "arm3",
       "runs": [{"engine": "e", "status": "ok", "wall_seconds": 0.1, "metrics": {"steps_per_second": 7.0}}]}],
    "checks": [{"engine": "e", "model": "arm3", "scenario": "swing", "metric": "trajectory_max_error",
                "measured": 1e-12, "status": "pass"}],
    "summary": {"pass": 1}
  })");
}

TEST(StripVolatile, RemovesHostAndInvocationKeepsWhatMustRepeat) {
  const Json p = strip_volatile(sample())["provenance"];
  for (const char* gone : {"compiler", "cxx_flags", "build_type", "machine", "host", "cores", "parallel_jobs",
                           "date", "command"})
    EXPECT_FALSE(p.contains(gone)) << gone;
  EXPECT_EQ(
      p, Json::parse(R"({"crossdyn_version": "v1", "suite_file": "suites/ci.yaml", "suite_sha1": "abc"})"));
}

TEST(StripVolatile, RemovesTheRunFieldsItsEntryListsAndNothingElse) {
  const Json in = sample(), out = strip_volatile(in);
  const Json& run = out["scenarios"][0]["runs"][0];
  EXPECT_FALSE(run.contains("wall_seconds"));
  EXPECT_EQ(run["metrics"], Json::parse(R"({"trajectory_max_error": 1e-12})"));
  EXPECT_EQ(run["series"], Json::parse(R"({"t": [0, 1]})"));
  // An entry without a "volatile" list is left whole; so are checks and summary.
  EXPECT_EQ(out["scenarios"][1], in["scenarios"][1]);
  EXPECT_EQ(out["checks"], in["checks"]);
  EXPECT_EQ(out["summary"], in["summary"]);
  EXPECT_EQ(out["scenarios"][0]["volatile"], in["scenarios"][0]["volatile"]);
}

TEST(StripVolatile, TwoRunsThatDifferOnlyInVolatileFieldsAreEqual) {
  Json a = sample(), b = sample();
  b["provenance"]["date"] = "2027-01-01T00:00:00Z";
  b["provenance"]["host"] = "other";
  b["scenarios"][0]["runs"][0]["wall_seconds"] = 9.0;
  b["scenarios"][0]["runs"][0]["metrics"]["steps_per_second"] = 1.0;
  b["scenarios"][0]["runs"][0]["series"]["speed"] = Json::array({5, 6});
  EXPECT_EQ(strip_volatile(a).dump(), strip_volatile(b).dump());
  b["scenarios"][0]["runs"][0]["metrics"]["trajectory_max_error"] = 2e-12;  // a real difference stays
  EXPECT_NE(strip_volatile(a).dump(), strip_volatile(b).dump());
}

}  // namespace
}  // namespace crossdyn::results
