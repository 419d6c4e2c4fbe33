// The divergence scenario (src/harness/scenarios/divergence.cpp) locates a
// blow-up, whichever way the engine shows it, and fails an engine that
// returns bounded numbers as if nothing had happened. Engines here are
// scripted: each misbehaves in one known way at a known step.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "harness/suite.hpp"

namespace crossdyn::harness {
namespace {

namespace fs = std::filesystem;
using Vector = Eigen::VectorXd;

// How the scripted engine behaves from step `at` on.
enum class Way { bounded, nan_silently, throws, grows };

class Scripted final : public Engine {
 public:
  Scripted(const Arm& arm, Way way, int at) : Engine(arm, config()), way_(way), at_(at) {
    q_ = qd_ = Vector::Zero(arm.dof());
  }
  EngineInfo info() const override {
    EngineInfo i;
    i.name = "scripted";
    i.variant = "x";
    return i;
  }
  Capabilities capabilities() const override { return {}; }

 private:
  static EngineConfig config() {
    EngineConfig c;
    c.dt = 1e-3;
    return c;
  }
  void do_set_state(const Vector& q, const Vector& qd) override { q_ = q, qd_ = qd; }
  Vector do_q() const override { return q_; }
  Vector do_qd() const override { return qd_; }
  void do_step(const Vector&) override {
    ++k_;
    switch (way_) {
      case Way::bounded: qd_.setConstant(100.0); break;  // clamped, as if nothing happened
      case Way::nan_silently:
        if (k_ >= at_) qd_[1] = std::numeric_limits<double>::quiet_NaN();
        break;
      case Way::throws:
        qd_[2] = 1.0 + k_;  // qd3 the largest, so it is named
        if (k_ >= at_) throw EngineError("scripted: the state diverged");
        break;
      case Way::grows: qd_[0] = std::pow(10.0, k_); break;  // 1e7 > 1e6 at step 7
    }
  }
  Way way_;
  int at_, k_ = 0;
  Vector q_, qd_;
};

class Divergence : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-divergence-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  Json run(Way way, int at) {
    const fs::path p = dir / "s.yaml";
    std::ofstream(p) << "model: " << CROSSDYN_SOURCE_DIR << "/models/arm3.yaml\n"
                     << "engines: [analytic:rk4]\nscenarios:\n"
                     << "  - {type: divergence, torque: [1.0e9, 1.0e9, 1.0e9], steps: 50}\n";
    const Suite suite = load_suite(p.string());
    const ReferenceSet refs;
    const RunContext ctx{
        suite.models[0], suite.engines[0], refs,
        [&](const std::string&, const std::map<std::string, std::string>&, const Arm& arm,
            double) -> std::unique_ptr<Engine> { return std::make_unique<Scripted>(arm, way, at); }};
    return suite.scenarios[0].scenario->run(ctx);
  }
};

TEST_F(Divergence, BoundedNumbersAsIfNothingHappenedAreAMissedBlowup) {
  const Json r = run(Way::bounded, 0);
  EXPECT_EQ(r["metrics"]["blowup_missed"], 1);
  EXPECT_TRUE(r["metrics"]["blowup_step"].is_null());
  EXPECT_FALSE(r.contains("blowup"));
  EXPECT_THAT(r["notes"][0].get<std::string>(), ::testing::HasSubstr("as if nothing happened"));
}

TEST_F(Divergence, ASilentNaNIsLocatedAtItsStepAndQuantity) {
  const Json r = run(Way::nan_silently, 3);
  EXPECT_EQ(r["metrics"]["blowup_missed"], 0);
  EXPECT_EQ(r["blowup"]["step"], 3);
  EXPECT_DOUBLE_EQ(r["blowup"]["time"].get<double>(), 3e-3);
  EXPECT_EQ(r["blowup"]["quantity"], "qd2");
  EXPECT_EQ(r["blowup"]["how"], "non-finite");
  // The series stop at the last finite state: nothing non-finite is plotted.
  EXPECT_EQ(r["series"]["t"].size(), 3u);  // steps 0, 1, 2
  for (const Json& v : r["series"]["qd_max_abs"])
    EXPECT_TRUE(v.is_number() && std::isfinite(v.get<double>()));
}

TEST_F(Divergence, AnEngineErrorIsLocatedAndNamesTheFastestQuantity) {
  const Json r = run(Way::throws, 5);
  EXPECT_EQ(r["metrics"]["blowup_missed"], 0);
  EXPECT_EQ(r["blowup"]["step"], 5);
  EXPECT_EQ(r["blowup"]["quantity"], "qd3");  // grew by 1 a step, the others not at all
  EXPECT_EQ(r["blowup"]["how"], "engine error");
  EXPECT_THAT(r["notes"][0].get<std::string>(), ::testing::HasSubstr("scripted: the state diverged"));
}

TEST_F(Divergence, AnEngineErrorAtTheFirstStepNamesTheState) {
  const Json r = run(Way::throws, 1);
  EXPECT_EQ(r["blowup"]["step"], 1);
  EXPECT_EQ(r["blowup"]["quantity"], "state");  // no earlier step to see what grew
}

TEST_F(Divergence, ARunawayIsLocatedWhereItPassesTheBound) {
  const Json r = run(Way::grows, 0);
  EXPECT_EQ(r["blowup"]["step"], 7);  // |qd1| = 1e7 > 1e6; 1e6 at step 6 is not beyond
  EXPECT_EQ(r["blowup"]["quantity"], "qd1");
  EXPECT_EQ(r["blowup"]["how"], "ran away");
  EXPECT_EQ(r["metrics"]["blowup_missed"], 0);
}

}  // namespace
}  // namespace crossdyn::harness

#include "harness/metrics.hpp"

namespace crossdyn::harness {
namespace {

// No NaN is averaged into a metric: a non-finite sample makes the metric
// NaN (written null, a failed check), never the largest finite value.
TEST(NoNaNIntoMetrics, MaximaPropagateNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(max_of({1e-3, nan, 2e-3})));
  EXPECT_TRUE(std::isnan(max_abs_of({-1e-3, nan})));
  EXPECT_TRUE(std::isnan(max_abs_of({nan, 1.0})));
  EXPECT_DOUBLE_EQ(max_abs_of({-3.0, 2.0}), 3.0);
}

TEST(NoNaNIntoMetrics, ErrorStatsPropagateNaN) {
  ErrorStats s;
  Eigen::VectorXd ref(2), good(2), bad(2);
  ref << 1.0, 2.0;
  good << 1.0, 2.5;
  bad << std::numeric_limits<double>::quiet_NaN(), 2.0;
  s.add(good, ref);
  EXPECT_DOUBLE_EQ(s.max_abs, 0.5);
  EXPECT_TRUE(std::isnan(s.add(bad, ref)));
  s.add(good, ref);  // a later finite sample does not hide it
  EXPECT_TRUE(std::isnan(s.max_abs));
  EXPECT_TRUE(std::isnan(s.max_rel()));
  EXPECT_TRUE(std::isnan(s.rms_abs()));
}

}  // namespace
}  // namespace crossdyn::harness
