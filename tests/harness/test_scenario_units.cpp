// Every registered scenario type is a complete unit (harness/scenario.hpp):
// it has a name, metrics with units, a headline among them, and an example
// entry that parses and runs; its runs report only metrics it declares, every
// checkable metric it declares is measured or said unsupported, and every
// figure it offers names series its runs write. A new type is held to this
// by being registered, with nothing else to edit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "harness/run_suite.hpp"
#include "harness/scenario.hpp"
#include "harness/suite.hpp"

namespace crossdyn::harness {
namespace {

namespace fs = std::filesystem;

class ScenarioUnits : public ::testing::TestWithParam<const ScenarioType*> {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-units-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  // A suite of the type's example alone, on arm3, over analytic:rk4.
  Suite example_suite() {
    const ScenarioType& t = *GetParam();
    const fs::path p = dir / "s.yaml";
    std::ofstream(p) << "name: unit\nmodel: " << CROSSDYN_SOURCE_DIR << "/models/arm3.yaml\n"
                     << "engines: [analytic:rk4]\nscenarios:\n  - {type: " << t.name << ", "
                     << t.example.substr(1) << "\n";
    return load_suite(p.string());
  }
};

TEST_P(ScenarioUnits, DeclaresItself) {
  const ScenarioType& t = *GetParam();
  EXPECT_FALSE(t.summary.empty());
  ASSERT_FALSE(t.metrics.empty());
  ASSERT_TRUE(t.example.starts_with("{") && t.example.ends_with("}")) << t.example;
  std::set<std::string> names;
  for (const MetricInfo& m : t.metrics) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name << " declared twice";
    EXPECT_FALSE(m.unit.empty()) << m.name << ": no unit";
    EXPECT_FALSE(m.what.empty()) << m.name;
    // Timing metrics are volatile (docs/results-format.md): never checked.
    if (m.timing) {
      EXPECT_FALSE(m.checkable) << m.name;
    }
    if (!m.resolved_by.empty()) {
      EXPECT_NE(t.metric(m.resolved_by), nullptr) << m.resolved_by;
    }
  }
  EXPECT_NE(t.metric(t.headline), nullptr) << "headline " << t.headline;
  EXPECT_EQ(find_scenario_type(t.name), &t);
}

TEST_P(ScenarioUnits, ExampleParsesRunsAndOffersFigures) {
  const ScenarioType& t = *GetParam();
  const Suite suite = example_suite();
  ASSERT_EQ(suite.scenarios.size(), 1u);
  EXPECT_EQ(suite.scenarios[0].type, &t);
  RunOptions options;
  options.jobs = 1;
  const Json results = run_suite(suite, options);
  const Json& sc = results["scenarios"].at(0);
  EXPECT_EQ(sc["params"]["type"], t.name);
  EXPECT_EQ(sc["model"], "arm3");
  const Json& run = sc["runs"].at(0);
  ASSERT_EQ(run["status"], "ok") << run.dump();

  // Only declared metrics, and every checkable one measured or unsupported.
  for (const auto& part : {"metrics", "unsupported"})
    for (auto it = run[part].begin(); it != run[part].end(); ++it)
      EXPECT_NE(t.metric(it.key()), nullptr) << t.name << " reports undeclared " << it.key();
  for (const MetricInfo& m : t.metrics) {
    if (!m.checkable) continue;
    EXPECT_TRUE(run["metrics"].contains(m.name) || run["unsupported"].contains(m.name))
        << t.name << ": " << m.name;
  }

  // Figures: each names its axes with units and draws series or metrics the run has.
  ASSERT_TRUE(sc["figures"].is_array());
  ASSERT_FALSE(sc["figures"].empty()) << t.name << " offers no figure";
  for (const Json& f : sc["figures"]) {
    const std::string name = f.value("name", "");
    EXPECT_FALSE(name.empty());
    EXPECT_FALSE(f.value("title", "").empty()) << name;
    EXPECT_FALSE(f.value("caption", "").empty()) << name;
    for (const char* axis : {"xlabel", "ylabel"})
      EXPECT_THAT(f.value(axis, ""), ::testing::MatchesRegex(".*\\(.+\\).*"))
          << name << " " << axis << " unit";
    const std::string kind = f.value("kind", "");
    if (kind == "curves") {
      // Optional series (joint separation, ...) may be absent from this run;
      // the rest must be there.
      for (const char* key : {"x", "y"}) EXPECT_TRUE(f.contains(key)) << name;
      if (name != "joint_separation") {
        EXPECT_TRUE(run["series"].contains(f["x"].get<std::string>())) << t.name << "/" << name;
        EXPECT_TRUE(run["series"].contains(f["y"].get<std::string>())) << t.name << "/" << name;
      }
    } else {
      ASSERT_EQ(kind, "bars") << name;
      for (const Json& b : f["bars"]) EXPECT_NE(t.metric(b["metric"].get<std::string>()), nullptr) << name;
    }
  }
  // Units of every parameter the entry writes.
  for (auto it = sc["params"].begin(); it != sc["params"].end(); ++it) {
    if (it.key() == "type" || it.key() == "base") continue;
    EXPECT_TRUE(sc["param_units"].contains(it.key())) << it.key();
  }
}

std::string type_name(const ::testing::TestParamInfo<const ScenarioType*>& info) { return info.param->name; }

INSTANTIATE_TEST_SUITE_P(Registered, ScenarioUnits, ::testing::ValuesIn(scenario_types()), type_name);

// Every trajectory type is a base the sweep and the same-scheme types run.
TEST(ScenarioRegistry, EveryTrajectoryTypeIsABaseOfTheSweep) {
  int bases = 0;
  for (const ScenarioType* t : scenario_types()) {
    if (!t->trajectory) continue;
    ++bases;
    EXPECT_THAT(scenario_type_names(true), ::testing::HasSubstr(t->name));
  }
  EXPECT_GE(bases, 3) << "free_swing, driven, zero_gravity_spin";
  EXPECT_THAT(scenario_type_names(), ::testing::HasSubstr("timestep_sweep"));
}

}  // namespace
}  // namespace crossdyn::harness
