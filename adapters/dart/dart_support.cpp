#include "dart_support.hpp"

#include <dart/config.hpp>

#include <csetjmp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <mutex>

namespace crossdyn::dart_adapter {
namespace {

// One armed trap per nested `call_guarded` on this thread.
struct Trap {
  sigjmp_buf env;
};
thread_local Trap* active_trap = nullptr;

struct sigaction previous_abort_action;  // what SIGABRT did before the first call_guarded

void on_abort(int sig) {
  if (Trap* t = active_trap) siglongjmp(t->env, 1);
  // Not ours: hand the signal to the previous disposition (by default the
  // process ends, as abort() intends), then take it back should that return.
  struct sigaction ours;
  sigaction(sig, &previous_abort_action, &ours);
  raise(sig);
  sigaction(sig, &ours, nullptr);
}

void install_abort_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action {};
    action.sa_handler = &on_abort;
    sigemptyset(&action.sa_mask);
    // SA_NODEFER: SIGABRT is not blocked while the handler runs, so the
    // signal mask needs no restoring after the siglongjmp, and the re-raise
    // above reaches the previous disposition at once.
    action.sa_flags = SA_NODEFER;
    sigaction(SIGABRT, &action, &previous_abort_action);
  });
}

// std::cout sent to std::cerr's buffer for the lifetime of the object.
class StdoutToStderr {
 public:
  StdoutToStderr() : saved_(std::cout.rdbuf(std::cerr.rdbuf())) {}
  ~StdoutToStderr() { std::cout.rdbuf(saved_); }
  StdoutToStderr(const StdoutToStderr&) = delete;
  StdoutToStderr& operator=(const StdoutToStderr&) = delete;

 private:
  std::streambuf* saved_;
};

}  // namespace

namespace detail {

bool call_guarded(void (*fn)(void*), void* context, std::string& message) {
  install_abort_handler();
  StdoutToStderr quiet;
  Trap trap;
  Trap* volatile previous = active_trap;  // nested traps restore the outer one
  active_trap = &trap;
  // The signal mask is not saved (that is a system call, measured at 1.1 µs
  // a call here): SA_NODEFER leaves it untouched while the handler runs, so
  // it is the same after a siglongjmp (errors_test.cpp checks).
  if (sigsetjmp(trap.env, 0) == 0) {
    try {
      fn(context);
    } catch (const std::exception& e) {
      active_trap = previous;
      message = std::string("DART threw: ") + e.what();
      return false;
    } catch (...) {
      active_trap = previous;
      message = "DART threw an exception that is not a std::exception";
      return false;
    }
    active_trap = previous;
    return true;
  }
  active_trap = previous;
  std::fflush(stderr);
  message =
      "DART aborted (an internal assertion failed; DART's message is on stderr above); "
      "this engine's DART objects are no longer trusted";
  return false;
}

}  // namespace detail

std::string build_version() { return DART_VERSION; }

std::string format_exact(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace crossdyn::dart_adapter
