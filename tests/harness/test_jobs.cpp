// Isolated jobs: a crash, an exit, a hang or an exception in one job is
// reported with its reason and never takes another job's result with it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <new>
#include <set>
#include <stdexcept>
#include <string>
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

// A counter in memory shared with forked children (MAP_SHARED survives
// fork; a lock-free std::atomic is address-free, so it works across
// processes).
class SharedCounter {
 public:
  SharedCounter() {
    void* p =
        ::mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::runtime_error("mmap failed");
    count_ = new (p) std::atomic<int>(0);
  }
  ~SharedCounter() { ::munmap(count_, sizeof(std::atomic<int>)); }
  SharedCounter(const SharedCounter&) = delete;
  SharedCounter& operator=(const SharedCounter&) = delete;
  std::atomic<int>& operator*() const { return *count_; }

 private:
  static_assert(std::atomic<int>::is_always_lock_free);
  std::atomic<int>* count_ = nullptr;
};

TEST(Jobs, RunInParallel) {
  // A rendezvous: each job checks in, then waits for all four. Only jobs
  // that run at the same time can all meet; run one after another, each
  // waits out its own 3 s patience and reports how few had arrived. No
  // bound on wall time: a slow machine only makes the meeting later.
  constexpr int kJobs = 4;
  const SharedCounter arrived;
  std::vector<Job> jobs;
  for (int i = 0; i < kJobs; ++i)
    jobs.push_back({"rendezvous", [&arrived] {
                      ++*arrived;
                      const auto patience = std::chrono::steady_clock::now() + std::chrono::seconds(3);
                      while (*arrived < kJobs && std::chrono::steady_clock::now() < patience)
                        std::this_thread::sleep_for(std::chrono::milliseconds(1));
                      const int seen = *arrived;
                      return (seen == kJobs ? "met"
                                            : "alone: " + std::to_string(seen) + " of 4 had started") +
                             std::string(" pid ") + std::to_string(::getpid());
                    }});
  const auto out = run_isolated(jobs, kJobs, /*timeout=*/30.0, {});
  ASSERT_EQ(out.size(), jobs.size());
  std::set<std::string> pids;
  for (const auto& o : out) {
    ASSERT_EQ(o.status, S::ok) << o.reason;
    EXPECT_THAT(o.output, ::testing::StartsWith("met")) << "the jobs did not run in parallel";
    pids.insert(o.output.substr(o.output.find(" pid ")));
  }
  EXPECT_EQ(pids.size(), 4u) << "each job runs in its own process";
}

// JobSchedule (harness/jobs.hpp): a job that waits is started only after
// the jobs it needs have ended and their `done` has run in the parent, so
// it sees what `done` stored; jobs that need nothing start first, in list
// order, around it. run_suite starts each run after its references this way.
TEST(JobSchedule, AWaitingJobSeesWhatDoneStored) {
  std::string stored = "(not yet)";
  std::vector<Job> jobs = {
      {"needs 2", [&stored] { return "saw " + stored; }},
      {"free", [] { return std::string("free"); }},
      {"input", [] { return std::string("the input"); }},
  };
  std::vector<std::size_t> ended;
  JobSchedule schedule;
  schedule.ready = [&ended](std::size_t i) {
    return i != 0 || std::find(ended.begin(), ended.end(), 2u) != ended.end();
  };
  schedule.done = [&](std::size_t i, const JobOutcome& o) {
    ended.push_back(i);
    if (i == 2) stored = o.output;
  };
  const auto out = run_isolated(jobs, 1, /*timeout=*/30.0, {}, schedule);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].output, "saw the input");
  EXPECT_EQ(out[1].output, "free");
  // One at a time: the free jobs in list order, then the one that waited.
  EXPECT_EQ(ended, (std::vector<std::size_t>{1, 2, 0}));
}

TEST(JobSchedule, JobsThatCanNeverStartAreAnError) {
  const std::vector<Job> jobs = {{"ok", [] { return std::string("x"); }},
                                 {"waits forever", [] { return std::string("y"); }}};
  JobSchedule schedule;
  schedule.ready = [](std::size_t i) { return i == 0; };
  try {
    run_isolated(jobs, 2, /*timeout=*/30.0, {}, schedule);
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("waits forever"));
  }
}

}  // namespace
}  // namespace crossdyn::harness
