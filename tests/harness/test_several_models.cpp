// A suite over several models (tests/harness/data/two_models.yaml, arm3 and
// arm2): results keyed by model, checks and JUnit naming it, a model column
// in validate's table, a report section per model; the arm3 figures equal
// those of a suite of arm3 alone; and a second run repeats the first, volatile
// fields aside (docs/results-format.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "results/document.hpp"
#include "support/run_command.hpp"

namespace crossdyn::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using Json = results::Json;

const std::string kData = std::string(CROSSDYN_SOURCE_DIR) + "/tests/harness/data/";

struct Validated {
  CommandResult r;
  Json results;
  std::string junit;
};

// `crossdyn validate` of a suite in tests/harness/data, once per process and name.
const Validated& validate(const std::string& suite, const std::string& tag = "") {
  static std::map<std::string, Validated> cache;
  const std::string key = suite + tag;
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  const fs::path dir = fs::temp_directory_path() / ("crossdyn-models-" + std::to_string(::getpid()) + key);
  Validated run;
  run.r = run_crossdyn("validate " + kData + suite + ".yaml --out " + dir.string() + " --junit " +
                       (dir / "junit.xml").string());
  if (fs::exists(dir / "results.json")) run.results = Json::parse(slurp((dir / "results.json").string()));
  run.junit = slurp((dir / "junit.xml").string());
  fs::remove_all(dir);
  return cache[key] = run;
}

const Json& entry(const Json& results, const std::string& name, const std::string& model) {
  for (const Json& sc : results.at("scenarios"))
    if (sc.at("name") == name && sc.at("model") == model) return sc;
  throw std::runtime_error("no entry " + name + " on " + model);
}

TEST(SeveralModels, ResultsAreKeyedByModel) {
  const Validated& run = validate("two_models");
  ASSERT_EQ(run.r.status, 0) << run.r.out << run.r.err;
  const Json& r = run.results;
  EXPECT_EQ(r["format"], results::kResultsFormat);
  ASSERT_EQ(r["models"].size(), 2u);
  EXPECT_EQ(r["models"][0]["name"], "arm3");
  EXPECT_EQ(r["models"][1]["name"], "arm2");
  EXPECT_EQ(r["models"][1]["links"].size(), 2u);
  for (const char* k : {"length", "width", "height", "mass", "damping", "axis", "ixx", "iyy", "izz"})
    EXPECT_TRUE(r["models"][0]["links"][0].contains(k)) << k;
  // One entry per scenario and model it runs on: spin_arm2 on arm2 only.
  std::set<std::pair<std::string, std::string>> entries;
  for (const Json& sc : r["scenarios"]) {
    EXPECT_TRUE(entries.insert({sc["name"].get<std::string>(), sc["model"].get<std::string>()}).second);
  }
  EXPECT_EQ(entries, (std::set<std::pair<std::string, std::string>>{{"inverse_dynamics", "arm3"},
                                                                    {"inverse_dynamics", "arm2"},
                                                                    {"free_swing", "arm3"},
                                                                    {"free_swing", "arm2"},
                                                                    {"spin_arm2", "arm2"}}));
  // Each model's parameters are its own (q0 given per model).
  EXPECT_EQ(entry(r, "free_swing", "arm2")["params"]["q0"], Json({0.3, -0.2}));
  EXPECT_EQ(entry(r, "free_swing", "arm3")["params"]["q0"], Json({0.3, -0.2, 0.1}));
  // Every check names its model; 2 engines x (2 + 2 + 1) runs, and a
  // threshold check per model on the first two scenarios.
  std::map<std::string, int> per_model;
  for (const Json& c : r["checks"]) ++per_model[c.at("model").get<std::string>()];
  EXPECT_EQ(per_model["arm3"], 2 * 2 + 2 * 2);
  EXPECT_EQ(per_model["arm2"], 2 * 3 + 2 * 2);
  // The two arms really ran apart: their swings differ.
  EXPECT_NE(entry(r, "free_swing", "arm2")["runs"][1]["metrics"]["trajectory_max_error"],
            entry(r, "free_swing", "arm3")["runs"][1]["metrics"]["trajectory_max_error"]);
  // Engines were started on each model.
  for (const Json& e : r["engines"]) EXPECT_EQ(e["by_model"].size(), 2u) << e["label"];
}

TEST(SeveralModels, TableAndJunitNameTheModel) {
  const Validated& run = validate("two_models");
  EXPECT_TRUE(std::regex_search(run.r.out, std::regex(R"(engine +model +scenario +check)"))) << run.r.out;
  EXPECT_TRUE(
      std::regex_search(run.r.out, std::regex(R"(analytic:euler +arm2 +free_swing +trajectory_max_error)")))
      << run.r.out;
  EXPECT_THAT(run.junit, HasSubstr("name=\"arm2/free_swing.trajectory_max_error\""));
  EXPECT_THAT(run.junit, HasSubstr("name=\"arm3/free_swing.trajectory_max_error\""));
  EXPECT_THAT(run.junit, HasSubstr("name=\"arm2/spin_arm2.completed\""));
  // One model: no model column, names as before.
  const Validated& one = validate("one_model");
  ASSERT_EQ(one.r.status, 0) << one.r.out << one.r.err;
  EXPECT_FALSE(std::regex_search(one.r.out, std::regex(R"(engine +model +scenario)")));
  EXPECT_THAT(one.junit, HasSubstr("name=\"free_swing.trajectory_max_error\""));
}

// The arm3 entries of the two-model run measure what a run of arm3 alone does.
TEST(SeveralModels, EachModelMeasuresWhatItWouldAlone) {
  const Json two = results::strip_volatile(validate("two_models").results);
  const Json one = results::strip_volatile(validate("one_model").results);
  for (const char* name : {"inverse_dynamics", "free_swing"}) {
    const Json& a = entry(two, name, "arm3");
    const Json& b = entry(one, name, "arm3");
    EXPECT_EQ(a["runs"], b["runs"]) << name;
    EXPECT_EQ(a["params"], b["params"]) << name;
    EXPECT_EQ(a["figures"], b["figures"]) << name;
  }
}

// docs/contract "Results that must repeat": the same suite twice gives the
// same document once the volatile fields are stripped.
TEST(SeveralModels, ASecondRunRepeatsTheFirst) {
  const Json a = validate("two_models").results, b = validate("two_models", "again").results;
  ASSERT_FALSE(a.is_null());
  EXPECT_NE(a["provenance"]["date"], nullptr);
  EXPECT_EQ(results::strip_volatile(a).dump(1), results::strip_volatile(b).dump(1));
}

TEST(SeveralModels, ReportHasASectionPerModel) {
  const fs::path dir = fs::temp_directory_path() / ("crossdyn-models-report-" + std::to_string(::getpid()));
  const CommandResult r = run_crossdyn("report " + kData + "two_models.yaml --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = slurp((dir / "report.md").string());
  const auto arm3 = md.find("\n## Model arm3\n"), arm2 = md.find("\n## Model arm2\n");
  ASSERT_NE(arm3, std::string::npos) << md;
  ASSERT_NE(arm2, std::string::npos);
  EXPECT_LT(arm3, arm2);
  // Each section has its own arm table (every axis), checks and scenarios.
  const std::string s3 = md.substr(arm3, arm2 - arm3), s2 = md.substr(arm2);
  EXPECT_THAT(
      s3,
      HasSubstr("| joint axis k | Ixx about COM (kg·m²) | Iyy about COM (kg·m²) | Izz about COM (kg·m²) |"));
  EXPECT_THAT(s3, HasSubstr("### Checks on arm3"));
  EXPECT_THAT(s3, HasSubstr("### free_swing on arm3 (free_swing)"));
  EXPECT_THAT(s2, HasSubstr("### free_swing on arm2 (free_swing)"));
  EXPECT_THAT(s2, HasSubstr("### spin_arm2 on arm2 (zero_gravity_spin)"));
  EXPECT_EQ(s3.find("spin_arm2"), std::string::npos);
  // Each model's trajectory-error plot is drawn, in the overview at the top
  // (the headline plots) or in the model's own section.
  EXPECT_THAT(md, HasSubstr("](plots/free_swing_on_arm2__error.svg)"));
  EXPECT_THAT(md, HasSubstr("](plots/free_swing_on_arm3__error.svg)"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "spin_arm2_on_arm2__momentum_drift.svg"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crossdyn::testing
