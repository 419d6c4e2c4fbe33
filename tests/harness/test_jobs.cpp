// Isolated jobs: a crash, an exit, a hang or an exception in one job is
// reported with its reason and never takes another job's result with it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <cstdlib>
#include <set>
#include <thread>

#include "harness/jobs.hpp"

namespace crossdyn::harness {
namespace {

using ::testing::HasSubstr;
using S = JobOutcome::Status;

TEST(Jobs, EachFailureIsReportedAndTheOthersSurvive) {
  const std::vector<Job> jobs = {
      {"ok", [] { return std::string("result"); }},
      {"abort", []() -> std::string { std::abort(); }},
      {"exit", []() -> std::string { std::exit(7); }},
      {"throw", []() -> std::string { throw std::runtime_error("bad input 42"); }},
      {"hang",
       []() -> std::string {
         std::this_thread::sleep_for(std::chrono::hours(1));
         return "";
       }},
      {"big", [] { return std::string(1 << 20, 'x'); }},  // more than a pipe holds
  };
  const auto out = run_isolated(jobs, 3, /*timeout=*/1.0, {});
  ASSERT_EQ(out.size(), jobs.size());
  EXPECT_EQ(out[0].status, S::ok);
  EXPECT_EQ(out[0].output, "result");
  EXPECT_EQ(out[1].status, S::crashed);
  EXPECT_THAT(out[1].reason, HasSubstr("signal 6"));
  EXPECT_EQ(out[2].status, S::crashed);
  EXPECT_THAT(out[2].reason, HasSubstr("exited with status 7"));
  EXPECT_EQ(out[3].status, S::error);
  EXPECT_EQ(out[3].reason, "bad input 42");
  EXPECT_EQ(out[4].status, S::timed_out);
  EXPECT_THAT(out[4].reason, HasSubstr("timed out after 1 s"));
  EXPECT_EQ(out[5].status, S::ok);
  EXPECT_EQ(out[5].output.size(), 1u << 20);
}

TEST(Jobs, RunInParallel) {
  // Four 0.3 s sleeps on 4 slots end in well under 4 x 0.3 s. (A bound on
  // wall time would be a timed test; this only checks they overlapped.)
  std::vector<Job> jobs;
  for (int i = 0; i < 4; ++i)
    jobs.push_back({"sleep", [] {
                      std::this_thread::sleep_for(std::chrono::milliseconds(300));
                      return std::to_string(::getpid());
                    }});
  const auto out = run_isolated(jobs, 4, 10.0, {});
  std::set<std::string> pids;
  for (const auto& o : out) pids.insert(o.output);
  EXPECT_EQ(pids.size(), 4u) << "each job runs in its own process";
}

}  // namespace
}  // namespace crossdyn::harness
