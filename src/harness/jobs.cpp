#include "harness/jobs.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "crossdyn/engine.hpp"
#include "io/interrupt.hpp"

namespace crossdyn::harness {
namespace {

using Clock = std::chrono::steady_clock;

// First byte of a child's message: what kind of result follows.
constexpr char kMessageOk = 'O', kMessageError = 'E', kMessageUnsupported = 'U';

void write_all(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;
    done += static_cast<std::size_t>(w);
  }
}

struct Running {
  std::size_t index;
  pid_t pid;
  int fd;
  Clock::time_point start;
  std::string data;
  bool killed = false;
};

[[noreturn]] void child_main(const Job& job, int fd) {
  // SIGINT/SIGTERM kill a job outright; the parent's handler cleans up.
  io::reset_interrupt_in_child();
  const sigset_t none = [] {
    sigset_t s;
    sigemptyset(&s);
    return s;
  }();
  ::pthread_sigmask(SIG_SETMASK, &none, nullptr);
  // Engines may print to stdout; the parent's stdout is for results.
  ::dup2(STDERR_FILENO, STDOUT_FILENO);
  std::string message;
  try {
    message = kMessageOk + job.run();
  } catch (const Unsupported& e) {
    message = kMessageUnsupported + std::string(e.what());
  } catch (const std::exception& e) {
    message = kMessageError + std::string(e.what());
  } catch (...) {
    message = kMessageError + std::string("unknown exception");
  }
  write_all(fd, message);
  ::close(fd);
  ::_exit(0);  // no atexit handlers or static destructors of engine libraries
}

void finish(Running& r, JobOutcome& out) {
  int status = 0;
  while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
  }
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
  if (r.killed) {
    out.status = JobOutcome::Status::timed_out;
    return;  // reason set when killed
  }
  if (WIFSIGNALED(status)) {
    out.status = JobOutcome::Status::crashed;
    out.reason = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                 ::strsignal(WTERMSIG(status)) + ")";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    out.status = JobOutcome::Status::crashed;
    out.reason = "exited with status " + std::to_string(WEXITSTATUS(status)) + " (an engine called exit)";
  } else if (r.data.empty()) {
    out.status = JobOutcome::Status::crashed;
    out.reason = "ended without a result";
  } else if (r.data[0] == kMessageOk) {
    out.status = JobOutcome::Status::ok;
    out.output = r.data.substr(1);
  } else {
    out.status =
        r.data[0] == kMessageUnsupported ? JobOutcome::Status::unsupported : JobOutcome::Status::error;
    out.reason = r.data.substr(1);
  }
}

}  // namespace

const char* to_string(JobOutcome::Status s) {
  switch (s) {
    case JobOutcome::Status::ok: return "ok";
    case JobOutcome::Status::error: return "error";
    case JobOutcome::Status::unsupported: return "unsupported";
    case JobOutcome::Status::crashed: return "crashed";
    case JobOutcome::Status::timed_out: return "timeout";
  }
  return "?";
}

std::vector<JobOutcome> run_isolated(const std::vector<Job>& jobs, int parallel, double timeout,
                                     const std::function<void(std::size_t, std::size_t)>& progress,
                                     const JobSchedule& schedule) {
  std::vector<JobOutcome> outcomes(jobs.size());
  std::vector<Running> running;
  std::vector<bool> started(jobs.size(), false);
  std::size_t first = 0, done = 0;  // first: no job before it is waiting to start
  if (parallel < 1) parallel = 1;
  // SIGINT/SIGTERM kill the running children and end crossdyn (io/interrupt.hpp).
  io::install_interrupt_handler();
  std::fflush(nullptr);  // a child must not inherit unflushed parent output
  while (done < jobs.size()) {
    for (std::size_t next = first; next < jobs.size() && static_cast<int>(running.size()) < parallel;
         ++next) {
      if (started[next] || (schedule.ready && !schedule.ready(next))) continue;
      started[next] = true;
      int fds[2];
      if (::pipe(fds) != 0) throw std::runtime_error("pipe() failed");
      pid_t pid = 0;
      {
        // Signals wait until the child is registered: none is left running.
        io::InterruptGuard guard;
        pid = ::fork();
        if (pid < 0) throw std::runtime_error("fork() failed");
        if (pid == 0) {
          ::close(fds[0]);
          child_main(jobs[next], fds[1]);
        }
        io::register_child(pid);
      }
      ::close(fds[1]);
      running.push_back({next, pid, fds[0], Clock::now(), {}});
    }
    while (first < jobs.size() && started[first]) ++first;
    if (running.empty())
      throw std::logic_error("run_isolated: " + std::to_string(jobs.size() - done) +
                             " jobs wait for jobs that never end (first: " + jobs[first].label + ")");
    std::vector<pollfd> polls;
    for (const Running& r : running) polls.push_back({r.fd, POLLIN, 0});
    ::poll(polls.data(), polls.size(), 100);
    for (std::size_t i = 0; i < running.size();) {
      Running& r = running[i];
      bool closed = false;
      if (polls[i].revents & (POLLIN | POLLHUP | POLLERR)) {
        char buf[65536];
        const ssize_t n = ::read(r.fd, buf, sizeof buf);
        if (n > 0)
          r.data.append(buf, static_cast<std::size_t>(n));
        else if (n == 0 || errno != EINTR)
          closed = true;
      }
      const double age = std::chrono::duration<double>(Clock::now() - r.start).count();
      if (!closed && age > timeout) {
        ::kill(r.pid, SIGKILL);
        r.killed = true;
        outcomes[r.index].reason =
            "timed out after " + std::to_string(static_cast<int>(timeout)) + " s (killed)";
        closed = true;
      }
      if (closed) {
        ::close(r.fd);
        io::unregister_child(r.pid);
        finish(r, outcomes[r.index]);
        if (schedule.done) schedule.done(r.index, outcomes[r.index]);
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
        polls.erase(polls.begin() + static_cast<std::ptrdiff_t>(i));
        ++done;
        if (progress) progress(done, jobs.size());
      } else {
        ++i;
      }
    }
  }
  return outcomes;
}

}  // namespace crossdyn::harness
