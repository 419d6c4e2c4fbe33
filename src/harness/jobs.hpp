// Runs jobs in parallel, each in its own forked process, so that an engine
// that crashes, aborts, exits or hangs takes only its own job with it.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace crossdyn::harness {

struct Job {
  std::string label;                 // for progress and messages
  std::function<std::string()> run;  // runs in the child; its result crosses a pipe
};

struct JobOutcome {
  // unsupported: run() threw crossdyn::Unsupported (the engine declares it
  // cannot do this); error: it threw anything else.
  enum class Status { ok, error, unsupported, crashed, timed_out };
  Status status = Status::ok;
  std::string output;  // what run() returned (ok)
  std::string reason;  // the exception message, the signal, the exit status or the timeout
  double wall_seconds = 0.0;
};

const char* to_string(JobOutcome::Status s);

// Order constraints between the jobs of one run_isolated call. A job is
// started only once `ready(i)` holds (say, the jobs it needs have ended);
// `done(i, outcome)` runs in the parent as job i ends, before any other job
// is started, so what it stores is in the memory every later child forks
// with. Either may be empty (no constraint, nothing to do).
struct JobSchedule {
  std::function<bool(std::size_t index)> ready;
  std::function<void(std::size_t index, const JobOutcome& outcome)> done;
};

// At most `parallel` children at once, started in list order among the
// ready jobs; a child still running `timeout` seconds after it started is
// killed. `progress` (may be empty) is called in the parent after each job
// ends. Throws std::logic_error if jobs are left that no end can make ready.
std::vector<JobOutcome> run_isolated(const std::vector<Job>& jobs, int parallel, double timeout,
                                     const std::function<void(std::size_t done, std::size_t total)>& progress,
                                     const JobSchedule& schedule = {});

}  // namespace crossdyn::harness
