#include "report/gnuplot.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "io/interrupt.hpp"

namespace crossdyn::report {
namespace {

bool executable(const std::string& path) { return !path.empty() && ::access(path.c_str(), X_OK) == 0; }

struct Outcome {
  int status = -1;  // exit status, or 128 + signal
  std::string output;
};

// fork/exec of argv[0] with stdout and stderr captured, stdin from /dev/null.
Outcome run(const std::vector<std::string>& args, const std::string& dir) {
  int fds[2];
  if (::pipe(fds) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  {
    // Registered before a signal can arrive, so SIGINT/SIGTERM kill this
    // gnuplot too (io/interrupt.hpp) instead of leaving it drawing.
    io::InterruptGuard guard;
    pid = ::fork();
    if (pid > 0) io::register_child(pid);
  }
  if (pid < 0) throw std::runtime_error(std::string("cannot start gnuplot: ") + std::strerror(errno));
  if (pid == 0) {
    io::reset_interrupt_in_child();
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    if (!dir.empty() && ::chdir(dir.c_str()) != 0) _exit(126);
    ::execv(argv[0], argv.data());
    _exit(127);
  }
  ::close(fds[1]);
  Outcome o;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n > 0) {
      o.output.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  ::close(fds[0]);
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
  }
  io::unregister_child(pid);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return o;
}

}  // namespace

std::string find_gnuplot() {
  if (const char* env = std::getenv("CROSSDYN_GNUPLOT"); env && *env) {
    if (!executable(env))
      throw std::runtime_error(std::string("CROSSDYN_GNUPLOT=") + env + " is not an executable gnuplot");
    return env;
  }
  const char* path = std::getenv("PATH");
  std::string rest = path ? path : "/usr/bin:/bin";
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string d = rest.substr(0, colon);
    if (!d.empty() && executable(d + "/gnuplot")) return d + "/gnuplot";
    if (colon == std::string::npos) break;
    rest = rest.substr(colon + 1);
  }
  throw std::runtime_error(
      "gnuplot not found on PATH: the report draws its plots with gnuplot "
      "(Debian/Ubuntu: apt-get install gnuplot-nox), or set CROSSDYN_GNUPLOT to its path");
}

std::string gnuplot_version(const std::string& exe) {
  Outcome o = run({exe, "--version"}, "");
  while (!o.output.empty() && (o.output.back() == '\n' || o.output.back() == '\r')) o.output.pop_back();
  return o.status == 0 ? o.output : "unknown";
}

void run_gnuplot(const std::string& exe, const std::string& dir, const std::string& script) {
  const Outcome o = run({exe, script}, dir);
  if (o.status == 127) throw std::runtime_error("cannot run " + exe);
  if (o.status != 0)
    throw std::runtime_error("gnuplot failed on " + dir + "/" + script + " (exit " +
                             std::to_string(o.status) + "): " + o.output);
}

}  // namespace crossdyn::report
