// Suite files: bad input gets one clear error naming the file, line and
// field; thresholds resolve by label, id, engine name, default.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "crossdyn/engine.hpp"
#include "harness/suite.hpp"
#include "harness/trajectory_scenario.hpp"

namespace crossdyn::harness {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kGood = R"(name: t
model: MODEL
engines:
  - analytic:rk4
  - {id: analytic:euler, options: {integrator: rk4}, label: euler-as-rk4}
scenarios:
  - name: swing
    type: free_swing
    q0: [0.1, 0.2, 0.3]
    dt: 1.0e-3
    thresholds:
      trajectory_max_error: {default: 1.0e-3, analytic: 1.0e-6, euler-as-rk4: 2.0e-6}
)";

class SuiteFile : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-suite-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string dir_path(const std::string& name) const { return (dir / name).string(); }
  std::string write(std::string text) {
    const std::string model = std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml";
    text.replace(text.find("MODEL"), 5, model);
    const fs::path p = dir / "s.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string error_of(const std::string& text) {
    try {
      load_suite(write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::string good_with(const std::string& from, const std::string& to) {
    std::string s = kGood;
    s.replace(s.find(from), from.size(), to);
    return s;
  }
};

TEST_F(SuiteFile, LoadsAndResolvesThresholds) {
  const Suite s = load_suite(write(kGood));
  ASSERT_EQ(s.engines.size(), 2u);
  EXPECT_EQ(s.engines[1].label, "euler-as-rk4");
  EXPECT_EQ(s.engines[1].options.at("integrator"), "rk4");
  EXPECT_EQ(s.fingerprint.size(), 40u);
  const ScenarioSpec& sc = s.scenarios[0];
  EXPECT_EQ(*threshold_for(sc, "trajectory_max_error", s.engines[0], "arm3"), 1e-6);  // by engine name
  EXPECT_EQ(*threshold_for(sc, "trajectory_max_error", s.engines[1], "arm3"), 2e-6);  // by label
  EXPECT_FALSE(threshold_for(sc, "energy_drift_max", s.engines[0], "arm3"));
}

TEST_F(SuiteFile, NoneMeansReportWithoutChecking) {
  const Suite s = load_suite(write(good_with("analytic: 1.0e-6", "analytic: none")));
  EXPECT_FALSE(threshold_for(s.scenarios[0], "trajectory_max_error", s.engines[0], "arm3"));
  EXPECT_EQ(*threshold_for(s.scenarios[0], "trajectory_max_error", s.engines[1], "arm3"), 2e-6);
}

// "MODEL/KEY" bounds one model only; the plain key still bounds the others,
// and a model the scenario does not run on is an error naming the line.
TEST_F(SuiteFile, PerModelThresholds) {
  const std::string models = std::string(CROSSDYN_SOURCE_DIR) + "/models/";
  const std::string text = "models: [" + models + "arm3.yaml, " + models + "arm3d.yaml]\n" +
                           R"(engines: [analytic:rk4, analytic:euler]
scenarios:
  - type: free_swing
    q0: [0.1, 0.2, 0.3]
    thresholds:
      trajectory_max_error: {default: 1.0e-3, arm3d/default: 4.0e-3, analytic: 1.0e-6, arm3d/analytic:euler: none}
)";
  std::ofstream(dir_path("pm.yaml")) << text;
  const Suite s = load_suite(dir_path("pm.yaml"));
  const ScenarioSpec& sc = s.scenarios[0];
  // analytic:rk4 by name on both models (arm3d/default comes after the name).
  EXPECT_EQ(*threshold_for(sc, "trajectory_max_error", s.engines[0], "arm3"), 1e-6);
  EXPECT_EQ(*threshold_for(sc, "trajectory_max_error", s.engines[0], "arm3d"), 1e-6);
  // analytic:euler: by name on arm3, `none` by id on arm3d.
  EXPECT_EQ(*threshold_for(sc, "trajectory_max_error", s.engines[1], "arm3"), 1e-6);
  EXPECT_FALSE(threshold_for(sc, "trajectory_max_error", s.engines[1], "arm3d"));
  const Thresholds on3d = thresholds_on(sc, "arm3d");
  EXPECT_EQ(on3d.at("trajectory_max_error").at("default"), 4e-3);
  EXPECT_EQ(thresholds_on(sc, "arm3").at("trajectory_max_error").at("default"), 1e-3);
  EXPECT_EQ(thresholds_on(sc, "arm3").at("trajectory_max_error").count("analytic:euler"), 0u);

  std::string bad = text;
  bad.replace(bad.find("arm3d/default"), 13, "arm2/default");
  std::ofstream(dir_path("bad.yaml")) << bad;
  try {
    load_suite(dir_path("bad.yaml"));
    ADD_FAILURE() << "arm2/default accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("bad.yaml:7: scenarios.free_swing.thresholds.trajectory_max_error.arm2/default: "
                          "'arm2' is not a model of this scenario (arm3, arm3d)"));
  }
}

TEST_F(SuiteFile, UnknownKeyNamesTheLine) {
  EXPECT_THAT(error_of(good_with("    dt: 1.0e-3", "    dtt: 1.0e-3")),
              HasSubstr("s.yaml:10: scenarios[0].dtt: unknown key"));
}
TEST_F(SuiteFile, UnknownEngine) {
  EXPECT_THAT(error_of(good_with("analytic:rk4", "analytik:rk4")),
              HasSubstr("s.yaml:4: engines[0]: unknown engine 'analytik'"));
}
TEST_F(SuiteFile, UnknownVariant) {
  EXPECT_THAT(error_of(good_with("analytic:rk4", "analytic:rk5")),
              HasSubstr("s.yaml:4: engines[0]: engine 'analytic' has no variant 'rk5'"));
}
TEST_F(SuiteFile, UnknownMetric) {
  EXPECT_THAT(
      error_of(good_with("trajectory_max_error", "trajectory_error")),
      HasSubstr("s.yaml:12: scenarios.swing.thresholds.trajectory_error: not a metric of free_swing"));
}
TEST_F(SuiteFile, WrongVectorLength) {
  EXPECT_THAT(error_of(good_with("[0.1, 0.2, 0.3]", "[0.1, 0.2]")),
              HasSubstr("s.yaml:9: scenarios.swing.q0: 2 values, the arm has 3 joints"));
}
TEST_F(SuiteFile, NonPositiveStep) {
  EXPECT_THAT(error_of(good_with("dt: 1.0e-3", "dt: 0")),
              HasSubstr("s.yaml:10: scenarios.swing.dt: must be > 0"));
}
TEST_F(SuiteFile, UnknownScenarioType) {
  EXPECT_THAT(error_of(good_with("type: free_swing", "type: free_fall")),
              HasSubstr("s.yaml:8: scenarios[0].type: unknown scenario type 'free_fall'"));
}
TEST_F(SuiteFile, DuplicateEngine) {
  EXPECT_THAT(error_of(good_with("label: euler-as-rk4", "label: analytic:rk4")), HasSubstr("listed twice"));
}
TEST_F(SuiteFile, MissingModel) {
  EXPECT_THAT(error_of(good_with("model: ", "modl: ")), HasSubstr("s.yaml:2: modl: unknown key"));
}
TEST_F(SuiteFile, OptionalEngines) {
  // An unknown engine is a typo (exit 2) unless the suite marks it optional.
  const Suite s = load_suite(
      write(good_with("  - analytic:rk4\n", "  - analytic:rk4\n  - {id: myengine:fast, optional: true}\n")));
  ASSERT_EQ(s.engines.size(), 3u);
  EXPECT_TRUE(s.engines[1].optional);
  EXPECT_EQ(s.engines[1].id, "myengine:fast");
  EXPECT_FALSE(s.engines[0].optional);
  EXPECT_THAT(error_of(good_with("  - analytic:rk4\n", "  - {id: analytic:rk4, optional: maybe}\n")),
              HasSubstr("s.yaml:4: engines[0].optional: must be true or false"));
}
// Whole-number fields are range-checked as doubles before the cast: the suite
// fuzzer found `jobs: 2e12` (a float-to-int cast out of range, undefined
// behaviour; tests/fuzz/regressions/suite_file/jobs-2e12.yaml).
TEST_F(SuiteFile, WholeNumbersOutOfRange) {
  for (const char* jobs : {"2e12", "-1", "1.5", "4097"})
    EXPECT_THAT(error_of(good_with("engines:", std::string("jobs: ") + jobs + "\nengines:")),
                HasSubstr("s.yaml:3: jobs: must be a whole number from 0 to 4096"))
        << jobs;
  EXPECT_THAT(error_of(good_with("engines:", "jobs: .inf\nengines:")),
              HasSubstr("s.yaml:3: jobs: must be finite"));
  EXPECT_EQ(load_suite(write(good_with("engines:", "jobs: 4096\nengines:"))).jobs, 4096);
  EXPECT_EQ(load_suite(write(good_with("engines:", "jobs: 0\nengines:"))).jobs, 0);
  const std::string inverse =
      "model: MODEL\nengines: [analytic:rk4]\nscenarios:\n"
      "  - {name: id, type: inverse_dynamics, states: STATES}\n";
  for (const char* states : {"2e12", "0", "2.5", "-3"}) {
    std::string text = inverse;
    text.replace(text.find("STATES"), 6, states);
    EXPECT_THAT(error_of(text), HasSubstr("s.yaml:4: scenarios.id.states: must be a whole number from 1 to "
                                          "1000000000"))
        << states;
  }
}
TEST_F(SuiteFile, UnreadableFile) { EXPECT_THROW(load_suite("/nonexistent/suite.yaml"), InputError); }

// ---- several models -------------------------------------------------------

// A suite over arm3 and arm2 (3 and 2 joints), the models relative to the suite.
class TwoModels : public SuiteFile {
 protected:
  const std::string models = "models: [" + std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml, " +
                             std::string(CROSSDYN_SOURCE_DIR) + "/models/arm2.yaml]\n";
  std::string with(const std::string& scenario) {
    return "name: t\n" + models + "engines: [analytic:rk4]\nscenarios:\n" + scenario;
  }
  std::string write_raw(const std::string& text) {
    const fs::path p = dir / "s.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string error_of_raw(const std::string& text) {
    try {
      load_suite(write_raw(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
};

TEST_F(TwoModels, LoadsEveryModelAndPerModelVectors) {
  const Suite s =
      load_suite(write_raw(with("  - {type: free_swing, q0: {arm3: [0.1, 0.2, 0.3], arm2: [0.4, 0.5]}}\n"
                                "  - {type: driven, models: [arm2], q0: [0, 0], torque_amplitude: [1, 2], "
                                "torque_frequency: [1, 1]}\n")));
  ASSERT_EQ(s.models.size(), 2u);
  EXPECT_EQ(s.models[0].name, "arm3");
  EXPECT_EQ(s.models[1].name, "arm2");
  EXPECT_EQ(s.models[1].arm.dof(), 2);
  EXPECT_EQ(s.scenarios[0].models, (std::vector<std::string>{"arm3", "arm2"}));
  EXPECT_EQ(s.scenarios[1].models, (std::vector<std::string>{"arm2"}));
  EXPECT_EQ(s.scenarios[0].scenario->params(s.models[1])["q0"], Json({0.4, 0.5}));
  EXPECT_EQ(s.scenarios[0].scenario->params(s.models[0])["q0"], Json({0.1, 0.2, 0.3}));
}

TEST_F(TwoModels, BadModelsEntryNamesItsLine) {
  const std::string bad = "name: t\nmodels:\n  - " + std::string(CROSSDYN_SOURCE_DIR) +
                          "/models/arm3.yaml\n  - nope/missing.yaml\nengines: [analytic:rk4]\n"
                          "scenarios:\n  - {type: inverse_dynamics}\n";
  EXPECT_THAT(error_of_raw(bad), HasSubstr("s.yaml:4: models[1]: "));
  EXPECT_THAT(error_of_raw(bad), HasSubstr("nope/missing.yaml: cannot open model file"));
  const std::string mapping = "name: t\nmodels:\n  - " + std::string(CROSSDYN_SOURCE_DIR) +
                              "/models/arm3.yaml\n  - {file: arm2.yaml}\nengines: [analytic:rk4]\n"
                              "scenarios:\n  - {type: inverse_dynamics}\n";
  EXPECT_THAT(error_of_raw(mapping), HasSubstr("s.yaml:4: models[1]: must be a non-empty string"));
}

TEST_F(TwoModels, ModelAndModelsTogetherOrTwiceTheSameName) {
  EXPECT_THAT(error_of_raw("model: a.yaml\n" + with("  - {type: inverse_dynamics}\n")),
              HasSubstr("s.yaml:3: models: give either model: or models:, not both"));
  const std::string twice = "models: [" + std::string(CROSSDYN_SOURCE_DIR) + "/models/arm2.yaml, " +
                            std::string(CROSSDYN_SOURCE_DIR) + "/models/arm2.yaml]\n";
  EXPECT_THAT(
      error_of_raw("name: t\n" + twice + "engines: [analytic:rk4]\nscenarios: [{type: inverse_dynamics}]\n"),
      HasSubstr("s.yaml:2: models[1]: model name 'arm2' is already"));
}

TEST_F(TwoModels, AListMustFitEveryModel) {
  EXPECT_THAT(
      error_of_raw(with("  - {name: swing, type: free_swing, q0: [0.1, 0.2, 0.3]}\n")),
      HasSubstr("s.yaml:5: scenarios.swing.q0: 3 values, model arm2 has 2 joints (a list must fit every "
                "model; give a mapping keyed by model name)"));
  EXPECT_THAT(error_of_raw(with("  - {name: swing, type: free_swing, q0: {arm3: [0.1, 0.2, 0.3]}}\n")),
              HasSubstr("s.yaml:5: scenarios.swing.q0: no value for model arm2"));
  EXPECT_THAT(error_of_raw(with(
                  "  - {name: swing, type: free_swing, q0: {arm3: [1, 2, 3], arm2: [1, 2], arm9: [1]}}\n")),
              HasSubstr("s.yaml:5: scenarios.swing.q0.arm9: not a model of this scenario (arm3, arm2)"));
  EXPECT_THAT(
      error_of_raw(with("  - {name: swing, type: free_swing, q0: {arm3: [1, 2, 3], arm2: [1, 2, 3]}}\n")),
      HasSubstr("s.yaml:5: scenarios.swing.q0.arm2: 3 values, the arm has 2 joints"));
  EXPECT_THAT(
      error_of_raw(with("  - {name: swing, type: free_swing, models: [arm4], q0: [1, 2]}\n")),
      HasSubstr("s.yaml:5: scenarios.swing.models: 'arm4' is not one of the suite's models (arm3, arm2)"));
}

// Keys belong to a unit: a key another type reads is unknown here, and a
// sweep's base must be a trajectory type.
TEST_F(SuiteFile, KeysOfAnotherTypeAreUnknown) {
  EXPECT_THAT(error_of(good_with("    dt: 1.0e-3", "    dt: 1.0e-3\n    torque_amplitude: [1, 2, 3]")),
              HasSubstr("s.yaml:11: scenarios[0].torque_amplitude: unknown key"));
  EXPECT_THAT(error_of(good_with("type: free_swing", "type: timestep_sweep\n    base: inverse_dynamics")),
              HasSubstr("scenarios.swing.base: must be a trajectory scenario (free_swing, driven, "
                        "zero_gravity_spin)"));
}

}  // namespace
}  // namespace crossdyn::harness
