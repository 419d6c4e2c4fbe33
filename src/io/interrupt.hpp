// SIGINT and SIGTERM: what crossdyn does when it is told to stop
// (docs/reliability.md, "Interruption"). The handler kills the child
// processes registered here (suite jobs) and waits for them, removes the
// temporary files registered here (write_file_atomic's), then dies of the
// same signal, so the caller sees the conventional status (128 + signal in
// a shell: 130 for SIGINT, 143 for SIGTERM). Files already renamed into
// place stay whole; no half-written or temporary file is left behind.
#pragma once

#include <sys/types.h>

#include <string>

namespace crossdyn::io {

// Installs the handler for SIGINT and SIGTERM (once; later calls do nothing).
void install_interrupt_handler();

// Blocks SIGINT and SIGTERM for the lifetime of the guard (the signal stays
// pending and is handled when the guard ends): for fork() and for the
// bookkeeping below, which the handler reads.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  unsigned long saved_[16];  // the previous sigset_t (glibc's is 128 bytes)
};

// In a freshly forked child: the default action for SIGINT and SIGTERM and
// an empty registry (the parent's children are not its children).
void reset_interrupt_in_child();

// Children the handler kills (at most 256 at once; more are not tracked).
void register_child(pid_t pid);
void unregister_child(pid_t pid);

// Temporary files the handler removes (at most 16 at once, paths under 4 kB).
void register_temp_file(const std::string& path);
void unregister_temp_file(const std::string& path);

}  // namespace crossdyn::io
