// DART failures become crossdyn exceptions, never an abort of the process,
// and nothing DART prints reaches stdout (it carries CSV results).
#include <gtest/gtest.h>
#include <pthread.h>
#include <unistd.h>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "dart_support.hpp"
#include "dart_test_support.hpp"

namespace crossdyn::testing {
namespace {

using Vector = Eigen::VectorXd;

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
  EXPECT_THROW(dart->step(zero), EngineError);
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

}  // namespace
}  // namespace crossdyn::testing
