// The scaling scenario (src/harness/scenarios/scaling.cpp): what it builds
// and reports, never how fast anything is (timings are volatile and not
// asserted, docs/performance.md). Run through the suite parser on an engine
// built here that records the arm it was given, so the test sees the sizes
// and joint axes of the generated arms, and on engines with and without
// inverse dynamics.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "harness/suite.hpp"

namespace crossdyn::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// What the scenario asked the factory for: one arm per size.
struct Built {
  std::vector<Arm> arms;
};

class RecordingEngine final : public Engine {
 public:
  RecordingEngine(const Arm& arm, const EngineConfig& config, bool inverse)
      : Engine(arm, config), inverse_(inverse), q_(Vector::Zero(arm.dof())), qd_(q_) {}
  EngineInfo info() const override {
    EngineInfo i;
    i.name = "recorder";
    i.variant = "test";
    return i;
  }
  Capabilities capabilities() const override {
    Capabilities c;
    c.inverse_dynamics =
        inverse_ ? Capability{Support::native, ""} : Capability{Support::none, "no RNEA here"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override { q_ = q, qd_ = qd; }
  Vector do_q() const override { return q_; }
  Vector do_qd() const override { return qd_; }
  void do_step(const Vector&) override { q_ += dt() * qd_; }
  Vector do_inverse_dynamics(const Vector& q, const Vector&, const Vector&) override { return q; }

 private:
  bool inverse_;
  Vector q_, qd_;
};

class ScalingScenario : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-scaling-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  // A suite of one scaling entry with `keys` on models/MODEL.yaml.
  Suite suite(const std::string& model, const std::string& keys) {
    std::ofstream(dir / "s.yaml")
        << "name: s\nmodel: " << CROSSDYN_SOURCE_DIR << "/models/" << model
        << ".yaml\nengines: [analytic:rk4]\nscenarios:\n  - {name: cost, type: scaling"
        << (keys.empty() ? "" : ", " + keys) << "}\n";
    return load_suite((dir / "s.yaml").string());
  }
  // Its run on the recording engine.
  Json run(const Suite& s, Built& built, bool inverse = true) {
    const EngineFactory factory = [&built, inverse](const std::string&,
                                                    const std::map<std::string, std::string>&, const Arm& arm,
                                                    double dt) {
      built.arms.push_back(arm);
      EngineConfig c;
      c.dt = dt;
      return std::unique_ptr<Engine>(new RecordingEngine(arm, c, inverse));
    };
    const ReferenceSet none;
    return s.scenarios.at(0).scenario->run(RunContext{s.models[0], s.engines[0], none, factory});
  }
  static std::string axes_of(const Arm& arm) {
    std::string s;
    for (const Link& l : arm.links)
      s += l.axis == std::array<double, 3>{1, 0, 0}   ? 'x'
           : l.axis == std::array<double, 3>{0, 1, 0} ? 'y'
                                                      : 'z';
    return s;
  }
};

TEST_F(ScalingScenario, APlanarModelGivesPlanarArmsOfEverySize) {
  const Suite s = suite("arm3", "links: [2, 4, 8], steps: 5, repetitions: 2");
  Built built;
  const Json out = run(s, built);
  ASSERT_EQ(built.arms.size(), 3u);
  EXPECT_EQ(axes_of(built.arms[0]), "zz");
  EXPECT_EQ(axes_of(built.arms[2]), "zzzzzzzz");
  // As `crossdyn model --links N` writes them: 2 m of arm whatever N.
  for (const Arm& a : built.arms) {
    double reach = 0.0;
    for (const Link& l : a.links) reach += l.length;
    EXPECT_NEAR(reach, 2.0, 1e-12) << a.dof() << " links";
  }
  EXPECT_EQ(out["series"]["links"], Json::parse("[2.0, 4.0, 8.0]"));
  for (const char* series : {"step_seconds", "inverse_seconds"}) {
    ASSERT_EQ(out["series"][series].size(), 3u) << series;
    for (const Json& t : out["series"][series]) EXPECT_GT(t.get<double>(), 0.0) << series;
  }
  for (const char* m :
       {"step_cost_exponent", "inverse_cost_exponent", "step_seconds_largest", "inverse_seconds_largest"})
    EXPECT_TRUE(std::isfinite(out["metrics"][m].get<double>())) << m;
  EXPECT_EQ(out["timing"]["statistic"], "min");
  EXPECT_EQ(s.scenarios[0].scenario->params(s.models[0])["arms"], "planar");
}

TEST_F(ScalingScenario, SpatialArmsCycleTheAxesYZX) {
  for (const std::string& how : {std::string("arm3d"), std::string("arm3")}) {
    const Suite s = suite(how, std::string("links: [2, 5], steps: 2, repetitions: 1") +
                                   (how == "arm3" ? ", arms: spatial" : ""));
    Built built;
    run(s, built);
    ASSERT_EQ(built.arms.size(), 2u) << how;
    EXPECT_EQ(axes_of(built.arms[1]), "yzxyz") << how;
    EXPECT_EQ(s.scenarios[0].scenario->params(s.models[0])["arms"], "spatial") << how;
  }
}

TEST_F(ScalingScenario, WithoutInverseDynamicsOnlyTheStepIsTimed) {
  const Suite s = suite("arm3", "links: [2, 4], steps: 2, repetitions: 1");
  Built built;
  const Json out = run(s, built, /*inverse=*/false);
  EXPECT_TRUE(std::isfinite(out["metrics"]["step_cost_exponent"].get<double>()));
  EXPECT_FALSE(out["metrics"].contains("inverse_cost_exponent"));
  EXPECT_EQ(out["unsupported"]["inverse_cost_exponent"], "no RNEA here");
  EXPECT_EQ(out["series"]["inverse_seconds"], Json::parse("[null, null]"));
}

TEST_F(ScalingScenario, BadKeysAreNamed) {
  auto error = [&](const std::string& keys) {
    try {
      suite("arm3", keys);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_THAT(error("links: [2, 2.5]"), HasSubstr("scenarios.cost.links"));
  EXPECT_THAT(error("links: [2, 2.5]"), HasSubstr("whole number"));
  EXPECT_THAT(error("links: [8, 4]"), HasSubstr("increasing"));
  EXPECT_THAT(error("links: [2, 65]"), HasSubstr("1..64"));
  EXPECT_THAT(error("arms: diagonal"), HasSubstr("scenarios.cost.arms"));
  EXPECT_THAT(error("steps: 0"), HasSubstr("scenarios.cost.steps"));
}

}  // namespace
}  // namespace crossdyn::harness
