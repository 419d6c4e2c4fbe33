// Interruption, in process (docs/reliability.md): the SIGINT/SIGTERM
// handler of io/interrupt.hpp kills the registered children, removes the
// registered temporary files (an OutputFile's, write_file_atomic's) and
// dies of the signal. tests/reliability/interrupt.sh does the same to a
// running `crossdyn validate` and `crossdyn report`.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/csv.hpp"
#include "io/interrupt.hpp"

namespace crossdyn::io {
namespace {

namespace fs = std::filesystem;

class Interrupt : public ::testing::TestWithParam<int> {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-interrupt-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

// A child process: an OutputFile half written, a grandchild job running,
// then the signal. It must die of that signal with neither left behind.
TEST_P(Interrupt, KillsChildrenRemovesTemporaryFilesAndDiesOfTheSignal) {
  const int sig = GetParam();
  const fs::path out = dir / "table.csv";
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(fds[0]);
    install_interrupt_handler();
    OutputFile file(out.string());
    file.write_row(std::vector<std::string>{"q1", "q2"});
    pid_t job = 0;
    {
      InterruptGuard guard;
      job = ::fork();
      if (job == 0) {
        reset_interrupt_in_child();
        for (;;) ::pause();
      }
      register_child(job);
    }
    (void)!::write(fds[1], &job, sizeof job);
    ::kill(::getpid(), sig);
    ::_exit(0);  // not reached: the handler re-raises the signal
  }
  ::close(fds[1]);
  pid_t job = 0;
  ASSERT_EQ(::read(fds[0], &job, sizeof job), static_cast<ssize_t>(sizeof job));
  ::close(fds[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exited normally with " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), sig) << "a shell reports 128 + " << sig;
  EXPECT_NE(::kill(job, 0), 0) << "the job " << job << " outlived the interrupted parent";
  if (::kill(job, 0) == 0) ::kill(job, SIGKILL);
  EXPECT_FALSE(fs::exists(out)) << "a half-written output was committed";
  for (const auto& e : fs::directory_iterator(dir)) ADD_FAILURE() << "left behind: " << e.path();
}

std::string signal_name(const ::testing::TestParamInfo<int>& p) {
  return p.param == SIGINT ? "SIGINT" : "SIGTERM";
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, ::testing::Values(SIGINT, SIGTERM), signal_name);

}  // namespace
}  // namespace crossdyn::io
