#include "io/interrupt.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace crossdyn::io {
namespace {

// Fixed-size tables: the handler may only touch memory that needs no
// allocation, and may only call async-signal-safe functions (kill, waitpid,
// unlink, signal, raise). Writers change them with the signals blocked.
constexpr int kMaxChildren = 256;
constexpr int kMaxTemps = 16;
constexpr std::size_t kMaxPath = 4096;

volatile pid_t g_children[kMaxChildren];
char g_temps[kMaxTemps][kMaxPath];
std::atomic<bool> g_installed{false};

sigset_t interrupt_signals() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  return s;
}

extern "C" void on_interrupt(int sig) {
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] > 0) ::kill(g_children[i], SIGKILL);
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] > 0) {
      int status = 0;
      while (::waitpid(g_children[i], &status, 0) < 0 && errno == EINTR) {
      }
      g_children[i] = 0;
    }
  for (int i = 0; i < kMaxTemps; ++i)
    if (g_temps[i][0] != '\0') {
      ::unlink(g_temps[i]);
      g_temps[i][0] = '\0';
    }
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // pending until the handler returns (the signal is masked), then fatal
}

}  // namespace

void install_interrupt_handler() {
  if (g_installed.exchange(true)) return;
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigfillset(&sa.sa_mask);  // nothing else runs inside the handler
  sa.sa_flags = 0;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

InterruptGuard::InterruptGuard() {
  static_assert(sizeof(saved_) >= sizeof(sigset_t));
  const sigset_t block = interrupt_signals();
  ::pthread_sigmask(SIG_BLOCK, &block, reinterpret_cast<sigset_t*>(saved_));
}

InterruptGuard::~InterruptGuard() {
  ::pthread_sigmask(SIG_SETMASK, reinterpret_cast<sigset_t*>(saved_), nullptr);
}

void reset_interrupt_in_child() {
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  for (int i = 0; i < kMaxChildren; ++i) g_children[i] = 0;
  for (int i = 0; i < kMaxTemps; ++i) g_temps[i][0] = '\0';
}

void register_child(pid_t pid) {
  InterruptGuard guard;
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] == 0) {
      g_children[i] = pid;
      return;
    }
}

void unregister_child(pid_t pid) {
  InterruptGuard guard;
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] == pid) g_children[i] = 0;
}

void register_temp_file(const std::string& path) {
  if (path.size() >= kMaxPath) return;
  InterruptGuard guard;
  for (int i = 0; i < kMaxTemps; ++i)
    if (g_temps[i][0] == '\0') {
      std::memcpy(g_temps[i], path.c_str(), path.size() + 1);
      return;
    }
}

void unregister_temp_file(const std::string& path) {
  InterruptGuard guard;
  for (int i = 0; i < kMaxTemps; ++i)
    if (path == g_temps[i]) g_temps[i][0] = '\0';
}

}  // namespace crossdyn::io
