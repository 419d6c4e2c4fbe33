// MuJoCo errors become C++ exceptions and the process lives on.
//
// Without a handler MuJoCo 2.2.2's mju_error exits the process; with one that
// returns, MuJoCo carries on past the error. crossdyn's handler longjmps back
// into `trapped` (the technique of MuJoCo's own Python bindings) or, outside
// it, throws.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "mjcf.hpp"
#include "model/model_file.hpp"
#include "mujoco_support.hpp"

namespace crossdyn::mujoco {
namespace {

TEST(MujocoErrors, BadMjcfIsInputErrorWithMuJoCosMessage) {
  try {
    load_mjcf("<mujoco><worldbody><body><joint type=\"nonsense\"/></body></worldbody></mujoco>");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("MuJoCo rejected the model"), std::string::npos) << what;
    EXPECT_NE(what.find("nonsense"), std::string::npos) << what;  // MuJoCo names the bad value
  }
  EXPECT_THROW(load_mjcf("this is not XML"), InputError);
  EXPECT_THROW(load_mjcf(""), InputError);
}

TEST(MujocoErrors, TrappedErrorBecomesEngineError) {
  try {
    trapped("test", [] { mju_error_i("deliberate error %d", 42); });
    FAIL() << "no exception";
  } catch (const EngineError& e) {
    EXPECT_STREQ(e.what(), "test: MuJoCo error: deliberate error 42");
  }
  // The process and MuJoCo both carry on.
  ModelPtr m = load_mjcf(make_mjcf(default_arm()));
  DataPtr d = make_data(m.get());
  trapped("step", [&] { mj_step(m.get(), d.get()); });
  EXPECT_EQ(d->time, m->opt.timestep);
}

TEST(MujocoErrors, NestedTrapsReportToTheInnermost) {
  int reached = 0;
  trapped("outer", [&] {
    try {
      trapped("inner", [] { mju_error("inner error"); });
    } catch (const EngineError&) {
      reached = 1;
    }
  });
  EXPECT_EQ(reached, 1);
  EXPECT_THROW(trapped("outer", [] { mju_error("outer error"); }), EngineError);
}

TEST(MujocoErrors, EngineErrorFromARealFailure) {
  // A real engine error: a 16-mjtNum stack cannot hold mj_forward's
  // temporaries, so mj_stackAlloc calls mju_error. (Given as <size nstack>,
  // the compiler's own trial mj_forward catches it: InputError.)
  std::string xml = make_mjcf(default_arm());
  xml.replace(xml.find("<worldbody>"), 0, "<size nstack=\"16\"/>\n  ");
  EXPECT_THROW(load_mjcf(xml), InputError);
  ModelPtr m = load_mjcf(make_mjcf(default_arm()));
  m->nstack = 16;
  DataPtr d = make_data(m.get());
  try {
    trapped("mujoco: mj_forward", [&] { mj_forward(m.get(), d.get()); });
    FAIL() << "no exception";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("Stack overflow"), std::string::npos) << e.what();
  }
}

TEST(MujocoErrors, UntrappedErrorStillThrows) {
  // Fallback: the handler throws through MuJoCo's C frames (Debian's
  // libmujoco has unwind tables for them).
  install_handlers();
  EXPECT_THROW(mju_error("untrapped error"), EngineError);
}

TEST(MujocoErrors, WarningsGoToStderrNotStdout) {
  // Unhandled, MuJoCo prints warnings on stdout, into crossdyn's CSV.
  install_handlers();
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  mju_warning("a deliberate warning");
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_NE(err.find("MuJoCo warning: a deliberate warning"), std::string::npos) << err;
  EXPECT_EQ(last_warning(), "a deliberate warning");
}

int returned_calls = 0;
void returning_handler(const char*) { ++returned_calls; }

TEST(MujocoErrorsDeathTest, WithoutAHandlerMuJoCoEndsTheProcess) {
  // MuJoCo's default: print "ERROR: ...", wait for Enter on stdin, exit(1).
  // Run in a child, with stdin at end of file so it cannot wait.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        if (!std::freopen("/dev/null", "r", stdin)) std::exit(8);
        // MuJoCo also appends the error to MUJOCO_LOG.TXT in the working directory.
        std::filesystem::current_path(std::filesystem::temp_directory_path());
        mju_user_error = nullptr;
        mju_error("no handler");
        std::exit(7);
      },
      ::testing::ExitedWithCode(1), "");
}

TEST(MujocoErrors, AHandlerThatReturnsLetsMuJoCoCarryOn) {
  // Debian's 2.2.2 returns from mju_error when the handler returns, and the
  // caller then goes on with an invalid result (e.g. mj_stackAlloc past the
  // end of its stack): why crossdyn's handler never returns.
  mju_user_error = &returning_handler;
  mju_error("returning");
  EXPECT_EQ(returned_calls, 1);
  install_handlers();
  EXPECT_THROW(trapped("again", [] { mju_error("trapped"); }), EngineError);
}

}  // namespace
}  // namespace crossdyn::mujoco
