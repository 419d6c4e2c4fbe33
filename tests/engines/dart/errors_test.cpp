// DART failures become crossdyn exceptions, never an abort of the process,
// and nothing DART prints reaches stdout (it carries CSV results).
#include <gtest/gtest.h>
#include <pthread.h>
#include <unistd.h>
#include <dart/config.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "dart_support.hpp"
#include "dart_test_support.hpp"
#include "support/run_command.hpp"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace crossdyn::testing {
namespace {

using Vector = Eigen::VectorXd;

// Under LeakSanitizer (scripts/test.sh --sanitize): a DART assertion the
// adapter traps leaves DART's temporaries allocated (the trap jumps out of
// DART past their destructors; dart_support.hpp): 2 x 48 bytes per trapped
// call, seen 2026-12-15. Allocations this thread makes while one of these
// lives are not reported; a leak anywhere else still fails the test.
#if defined(__SANITIZE_ADDRESS__)
using IgnoreTrappedDartLeaks = __lsan::ScopedDisabler;
#else
struct IgnoreTrappedDartLeaks {};
#endif

// Runs f with file descriptor 1 sent to a temporary file; returns what was
// written there.
template <class F>
std::string captured_stdout(F&& f) {
  std::fflush(stdout);
  std::cout.flush();
  char path[] = "/tmp/crossdyn-dart-stdout-XXXXXX";
  const int fd = ::mkstemp(path);
  const int saved = ::dup(1);
  ::dup2(fd, 1);
  f();
  std::cout.flush();
  std::fflush(stdout);
  ::dup2(saved, 1);
  ::close(saved);
  ::close(fd);
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::remove(path);
  return s.str();
}

// DART's dtmsg writes on std::cout (measured: a duplicate body name prints
// "Msg [NameManager::issueNewName] ... is a duplicate" there); inside
// call_dart it goes to stderr instead.
TEST(DartErrors, DartMessagesNeverReachStdout) {
  const auto duplicate_names = [] {
    auto s = dart::dynamics::Skeleton::create("dup");
    dart::dynamics::BodyNode* parent = nullptr;
    for (int i = 0; i < 2; ++i) {
      dart::dynamics::RevoluteJoint::Properties joint;
      joint.mName = "joint";
      dart::dynamics::BodyNode::Properties body;
      body.mName = "link";
      parent = s->createJointAndBodyNodePair<dart::dynamics::RevoluteJoint>(parent, joint, body).second;
    }
  };
  const std::string unguarded = captured_stdout(duplicate_names);
  EXPECT_NE(unguarded.find("is a duplicate"), std::string::npos) << "DART's message: " << unguarded;
  const std::string guarded =
      captured_stdout([&] { dart_adapter::call_dart("duplicate names", [&] { duplicate_names(); }); });
  EXPECT_EQ(guarded, "");
  // And std::cout works again afterwards.
  EXPECT_EQ(captured_stdout([] { std::cout << "after\n"; }), "after\n");
}

// Finite input DART cannot take: its assertions fire inside World::step
// (measured: `!math::isNan(beta)` for a 1e300 N·m torque or a 1e200 rad/s
// rate, `math::verifyTransform(mT)` for an angle of 1e300 rad). Each is an
// EngineError, the engine refuses to go on, and the process lives.
TEST(DartErrors, DartAssertionsBecomeEngineErrors) {
  const Vector zero = Vector::Zero(3);
  struct Case {
    const char* what;
    Vector q, qd, tau;
  };
  const std::vector<Case> cases = {{"huge torque", zero, zero, Vector::Constant(3, 1e300)},
                                   {"huge rate", zero, Vector::Constant(3, 1e200), zero},
                                   {"huge angle", Vector::Constant(3, 1e300), zero, zero}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    auto dart = make_dart(arm3());
    dart->set_state(c.q, c.qd);
    bool threw = false;
    for (int k = 0; k < 50 && !threw; ++k) {
      try {
        [[maybe_unused]] const IgnoreTrappedDartLeaks ignore;
        dart->step(c.tau);
      } catch (const EngineError& e) {
        threw = true;
        std::printf("%s: EngineError after %d steps: %s\n", c.what, k, e.what());
      }
    }
    EXPECT_TRUE(threw);
    EXPECT_THROW(dart->step(zero), EngineError) << "a diverged or aborted engine does not step on";
  }
  // A fresh engine still works.
  auto dart = make_dart(arm3());
  EXPECT_NO_THROW(dart->step(zero));
  EXPECT_TRUE(dart->q().allFinite());
}

TEST(DartErrors, AnAbortedEngineRefusesEveryCall) {
  auto dart = make_dart(arm3());
  const Vector zero = Vector::Zero(3);
  dart->set_state(zero, Vector::Constant(3, 1e200));
  sigset_t before, after;
  pthread_sigmask(SIG_BLOCK, nullptr, &before);
  {
    [[maybe_unused]] const IgnoreTrappedDartLeaks ignore;
    EXPECT_THROW(dart->step(zero), EngineError);
  }
  pthread_sigmask(SIG_BLOCK, nullptr, &after);
  for (int sig = 1; sig < NSIG; ++sig)
    EXPECT_EQ(sigismember(&before, sig), sigismember(&after, sig)) << "signal " << sig << " mask changed";
  try {
    dart->inverse_dynamics(zero, zero, zero);
    FAIL() << "no exception";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("refused"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dart->set_state(zero, zero), EngineError);
  EXPECT_THROW(dart->mass_matrix(zero), EngineError);
  EXPECT_THROW(dart->energy(), EngineError);
}

// The trap is armed only inside call_dart: elsewhere SIGABRT keeps its
// previous meaning (checked in a child process, which must die of it).
TEST(DartErrors, AbortOutsideDartStillAborts) {
  dart_adapter::call_dart("arm the handler", [] {});
  EXPECT_DEATH(std::abort(), "");
}

TEST(DartErrors, ExceptionsInsideCallDartBecomeEngineErrors) {
  EXPECT_THROW(dart_adapter::call_dart("x", [] { throw std::runtime_error("boom"); }), EngineError);
}

// Through the CLI: stdout carries nothing but the CSV, and `crossdyn
// engines` names DART with its version and where the version comes from.
TEST(DartCli, StdoutIsOnlyTheResults) {
  const std::string model = std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3_damped.yaml";
  const CommandResult sim = run_crossdyn("simulate --model " + model +
                                         " --engine dart --dt 1e-3 --duration 0.01 --q0 0.3,-0.2,0.1");
  ASSERT_EQ(sim.status, 0) << sim.err;
  EXPECT_EQ(sim.err, "");
  std::istringstream lines(sim.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t,q1,q2,q3,qd1,qd2,qd3,T,U,E");
  int rows = 0;
  for (; std::getline(lines, line); ++rows) {
    std::istringstream fields(line);
    int n = 0;
    for (std::string f; std::getline(fields, f, ','); ++n) {
      std::size_t used = 0;
      std::stod(f, &used);
      EXPECT_EQ(used, f.size()) << line;
    }
    EXPECT_EQ(n, 10) << line;
  }
  EXPECT_EQ(rows, 11);  // t = 0, 0.001, ..., 0.01
  const std::string input = ::testing::TempDir() + "dart-inverse-input.csv";
  std::ofstream(input) << "q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n0.1,0.2,0.3,0.5,-0.7,0.9,1,2,3\n";
  const CommandResult inv = run_crossdyn("inverse --model " + model + " --engine dart --input " + input);
  ASSERT_EQ(inv.status, 0) << inv.err;
  EXPECT_EQ(inv.out.substr(0, 15), "tau1,tau2,tau3\n");
  EXPECT_EQ(std::count(inv.out.begin(), inv.out.end(), '\n'), 2);
}

TEST(DartCli, EnginesListsDartWithItsVersion) {
  const CommandResult r = run_crossdyn("engines");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("dart:euler *"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DART " DART_VERSION), std::string::npos) << r.out;
  const CommandResult json = run_crossdyn("engines --json");
  EXPECT_NE(json.out.find("\"version_source\": \"build\""), std::string::npos);
}

}  // namespace
}  // namespace crossdyn::testing
