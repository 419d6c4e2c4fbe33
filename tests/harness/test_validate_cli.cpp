// crossdyn validate end to end: the CI suite passes and writes JUnit with a
// testcase per engine x check; the handout suite fails and names the wrong
// terms; a crashing, hanging or exiting engine fails alone.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/run_command.hpp"

namespace crossdyn::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kSrc = CROSSDYN_SOURCE_DIR;

class Validate : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-validate-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST_F(Validate, CiSuitePassesAndWritesJunit) {
  const std::string junit = (dir / "junit.xml").string();
  const CommandResult r =
      run_crossdyn("validate " + kSrc + "/suites/ci.yaml --out " + dir.string() + " --junit " + junit);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  ASSERT_TRUE(fs::exists(dir / "results.json"));
  const auto results = nlohmann::json::parse(slurp((dir / "results.json").string()));
  const std::string xml = slurp(junit);
  EXPECT_EQ(count(xml, "<testcase "), static_cast<int>(results["checks"].size()));
  EXPECT_EQ(count(xml, "<failure"), 0);
  // At least one testcase per engine x scenario it runs ("completed").
  for (const auto& e : results["engines"]) {
    EXPECT_TRUE(e["available"].get<bool>()) << e["label"] << ": " << e.value("reason", "");
    EXPECT_GE(count(xml, "classname=\"crossdyn." + e["label"].get<std::string>() + "\""), 5) << e["label"];
  }
  // "unresolved" is used exactly where the engine's error is within 3x the
  // reference's own, never as a silent pass; with ci.yaml's long-double
  // reference (own error <= 8.9e-16 rad) no check is (issue 13).
  int unresolved = 0;
  for (const auto& c : results["checks"]) {
    if (c["status"] != "unresolved") continue;
    ++unresolved;
    for (const auto& s : results["scenarios"])
      for (const auto& run : s["runs"])
        if (s["name"] == c["scenario"] && s["model"] == c["model"] && run["engine"] == c["engine"]) {
          EXPECT_LT(c["measured"].get<double>(), 3.0 * run["metrics"]["reference_error"].get<double>());
        }
  }
  EXPECT_EQ(unresolved, 0) << "the RK4 engines' 1e-12 rad must be resolved by the reference";
  // Convergence orders measured: ~1 for Euler variants and ODE, ~4 for RK4
  // and Simbody's RK-Merson, ~2 for Verlet. The order each engine declares
  // is in the results; check it against the stepper's name too, so an
  // engine declaring the wrong order cannot pass on its own say-so. Only
  // where the suite checks the order: its `none` entries (ode:quickstep on
  // arm3d) are measured disagreements, explained beside them.
  auto order_of = [](const std::string& e) {
    if (e.find("rk4") != std::string::npos || e == "simbody:rkm") return 4.0;
    if (e == "simbody:verlet") return 2.0;
    return 1.0;
  };
  auto checked = [&](const std::string& engine, const std::string& model) {
    for (const auto& c : results["checks"])
      if (c["scenario"] == "timestep_sweep" && c["metric"] == "convergence_order_error" &&
          c["engine"] == engine && c["model"] == model)
        return true;
    return false;
  };
  int sweeps = 0;
  for (const auto& s : results["scenarios"]) {
    if (s["name"] != "timestep_sweep") continue;
    for (const auto& run : s["runs"]) {
      const std::string e = run["engine"];
      if (!checked(e, s["model"])) continue;
      const double order = run["metrics"]["convergence_order"];
      EXPECT_EQ(run["metrics"]["expected_order"].get<double>(), order_of(e)) << e;
      EXPECT_NEAR(order, order_of(e), 0.15) << e << " on " << s["model"];
      ++sweeps;
    }
  }
  EXPECT_GE(sweeps, 20) << "both models' sweeps are checked";
}

TEST_F(Validate, HandoutSuiteFailsOnTheWrongTermsOnly) {
  const CommandResult r = run_crossdyn("validate " + kSrc + "/suites/handout.yaml");
  EXPECT_EQ(r.status, 1) << r.err;
  auto row = [&](const std::string& engine, const std::string& check) {
    const std::regex re(engine + " +inverse_dynamics +" + check + " +\\S+ +\\S+ +(\\S+)");
    std::smatch m;
    return std::regex_search(r.out, m, re) ? m[1].str() : std::string("(missing)");
  };
  EXPECT_EQ(row("analytic:handout", "mass_matrix_max_rel"), "FAIL");
  EXPECT_EQ(row("analytic:handout", "coriolis_max_rel"), "FAIL");
  EXPECT_EQ(row("analytic:handout", "bias_max_rel"), "FAIL");
  EXPECT_EQ(row("analytic:handout", "gravity_max_rel"), "pass");
  for (const char* check : {"torque_max_rel", "mass_matrix_max_rel", "bias_max_rel", "coriolis_max_rel"}) {
    EXPECT_EQ(row("analytic:closed", check), "pass") << check;
    EXPECT_EQ(row("analytic:rnea", check), "pass") << check;
  }
}

TEST_F(Validate, ACrashingEngineFailsAloneWithItsReason) {
  ::setenv("CROSSDYN_PLUGIN_PATH", CROSSDYN_TEST_PLUGIN_DIR, 1);
  // Under AddressSanitizer (scripts/test.sh --sanitize) the job's SIGSEGV
  // would be caught by ASan's handler, reported and turned into an abort
  // (signal 6); handle_segv=0 leaves the signal to the kernel, as in a
  // normal build, so the reason under test is the same in both builds.
  // Ignored when the binary has no ASan runtime.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string saved = asan ? asan : "";
  ::setenv("ASAN_OPTIONS", (saved + (saved.empty() ? "" : ":") + "handle_segv=0").c_str(), 1);
  const CommandResult r =
      run_crossdyn("validate " + kSrc + "/tests/harness/data/crashy.yaml --out " + dir.string());
  ::unsetenv("CROSSDYN_PLUGIN_PATH");
  if (asan)
    ::setenv("ASAN_OPTIONS", saved.c_str(), 1);
  else
    ::unsetenv("ASAN_OPTIONS");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("crashed: killed by signal 6"));
  EXPECT_THAT(r.out, HasSubstr("crashed: killed by signal 11"));
  EXPECT_THAT(r.out, HasSubstr("crashed: exited with status 3"));
  EXPECT_THAT(r.out, HasSubstr("timeout: timed out after 3 s"));
  EXPECT_THAT(r.out, HasSubstr("error: crashy: thrown on purpose"));
  const std::regex ok("analytic:rk4 +free_swing +trajectory_max_error +\\S+ +1e-08 +pass");
  EXPECT_TRUE(std::regex_search(r.out, ok)) << r.out;
}

// The CI gate (docs/metrics.md, "Checks"): an engine that does not start is
// a failure with its reason, in the table, results.json, JUnit and report.
TEST_F(Validate, EnginesThatFailToStartFailTheSuite) {
  ::setenv("CROSSDYN_PLUGIN_PATH", CROSSDYN_TEST_PLUGIN_DIR, 1);
  const std::string junit = (dir / "junit.xml").string();
  const CommandResult r = run_crossdyn("validate " + kSrc + "/tests/harness/data/failing_start.yaml --out " +
                                       dir.string() + " --junit " + junit);
  ::unsetenv("CROSSDYN_PLUGIN_PATH");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  // The table names each engine's reason on its `completed` line.
  auto completed = [&](const std::string& label) {
    const std::regex re(std::regex_replace(label, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                        R"( +free_swing +completed +- +- +(\S+) +\((.*)\))");
    std::smatch m;
    return std::regex_search(r.out, m, re) ? m[1].str() + " " + m[2].str() : std::string("(no line)");
  };
  EXPECT_THAT(completed("mujoco:euler bogus=1"), HasSubstr("FAIL error: the engine did not start: mujoco: "
                                                           "unknown option 'bogus'"));
  EXPECT_THAT(completed("ode:quickstep iterations=-5"), HasSubstr("FAIL error: the engine did not start"));
  EXPECT_THAT(completed("ode:quickstep iterations=-5"), HasSubstr("iterations"));
  EXPECT_THAT(completed("crashy:build_throw"),
              HasSubstr("FAIL error: the engine did not start: crashy: the engine rejected the model"));
  // Declining the arm is the engine's declaration, not a failure.
  EXPECT_THAT(completed("crashy:build_unsupported"), HasSubstr("skip crashy: declines every arm on purpose"));
  // Thresholds of an engine that did not run are failures too, not skips.
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex(R"(mujoco:euler bogus=1 +free_swing +trajectory_max_error +- +1e-08 +FAIL)")));
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex(R"(analytic:rk4 +free_swing +trajectory_max_error +\S+ +1e-08 +pass)")))
      << r.out;

  const auto results = nlohmann::json::parse(slurp((dir / "results.json").string()));
  std::map<std::string, std::string> status;
  for (const auto& e : results["engines"]) status[e["label"]] = e["status"];
  EXPECT_EQ(status["mujoco:euler bogus=1"], "error");
  EXPECT_EQ(status["ode:quickstep iterations=-5"], "error");
  EXPECT_EQ(status["crashy:build_throw"], "error");
  EXPECT_EQ(status["crashy:build_unsupported"], "unsupported");
  EXPECT_EQ(status["analytic:rk4"], "ok");
  EXPECT_EQ(results["summary"]["fail"].get<int>(), 6) << "3 engines x (completed + 1 threshold)";
  EXPECT_EQ(results["summary"]["skip"].get<int>(), 2) << "the declining engine's two checks";

  const std::string xml = slurp(junit);
  EXPECT_EQ(count(xml, "<failure"), 6);
  EXPECT_THAT(xml, HasSubstr("the engine did not start: mujoco: unknown option &apos;bogus&apos;"));

  // The report shows it too.
  const std::string rep = (dir / "report").string();
  const CommandResult rr =
      run_crossdyn("report --out " + rep + " --results " + (dir / "results.json").string());
  EXPECT_EQ(rr.status, 0) << rr.err;
  const std::string md = slurp(rep + "/report.md");
  EXPECT_THAT(md, HasSubstr("the engine did not start: crashy: the engine rejected the model"));
  EXPECT_THAT(slurp(rep + "/index.html"), HasSubstr("the engine did not start: mujoco: unknown option"));
}

// A crossdyn whose plugins folder lacks an engine the suite lists: a copy of
// the executable beside a plugins/ folder holding only the analytic plugin.
class MissingEngine : public Validate {
 protected:
  void SetUp() override {
    Validate::SetUp();
    fs::create_directories(dir / "bin" / "plugins");
    fs::copy_file(CROSSDYN_EXE, dir / "bin" / "crossdyn");
    const fs::path plugins = fs::path(CROSSDYN_EXE).parent_path() / "plugins";
    fs::create_symlink(plugins / "crossdyn-analytic.so", dir / "bin" / "plugins" / "crossdyn-analytic.so");
  }
  CommandResult run(const std::string& args) {
    const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
    const int raw =
        std::system(((dir / "bin" / "crossdyn").string() + " " + args + " >" + out + " 2>" + err).c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw), slurp(out), slurp(err)};
  }
};

TEST_F(MissingEngine, FailsUnlessAllowed) {
  const std::string suite = kSrc + "/tests/harness/data/missing_engine.yaml";
  const CommandResult r = run("validate " + suite + " --out " + dir.string());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex(R"(mujoco:rk4 +free_swing +completed +- +- +FAIL +\(not built: engine not built)")))
      << r.out;
  EXPECT_THAT(r.out, HasSubstr("--allow-missing"));
  const auto results = nlohmann::json::parse(slurp((dir / "results.json").string()));
  EXPECT_EQ(results["engines"][1]["status"], "missing");
  EXPECT_FALSE(results["engines"][1]["missing_allowed"].get<bool>());

  const CommandResult allowed =
      run("validate " + suite + " --allow-missing --junit " + (dir / "j.xml").string());
  EXPECT_EQ(allowed.status, 0) << allowed.out << allowed.err;
  EXPECT_TRUE(std::regex_search(
      allowed.out,
      std::regex(
          R"(mujoco:rk4 +free_swing +completed +- +- +missing +\(engine not built.*allowed by --allow-missing)")))
      << allowed.out;
  EXPECT_THAT(allowed.out, HasSubstr("1 missing (allowed)"));
  EXPECT_THAT(slurp((dir / "j.xml").string()),
              HasSubstr("<skipped message=\"the run completed: engine not built"));
}

TEST_F(MissingEngine, OptionalEntryIsReportedNotFailed) {
  const CommandResult r = run("validate " + kSrc + "/tests/harness/data/missing_optional.yaml");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(std::regex_search(
      r.out,
      std::regex(R"(mujoco:rk4 +free_swing +completed +- +- +missing +\(.*the suite marks it optional)")))
      << r.out;
}

TEST_F(Validate, DampedSuitePasses) {
  // Every adapter maps joint damping faithfully (suites/damped.yaml).
  const CommandResult r = run_crossdyn("validate " + kSrc + "/suites/damped.yaml");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
}

TEST_F(Validate, BadSuiteExitsTwoNamingTheFile) {
  const CommandResult r = run_crossdyn("validate /nonexistent/suite.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/suite.yaml: cannot open suite file"));
}

}  // namespace
}  // namespace crossdyn::testing
