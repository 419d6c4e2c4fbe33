// The kinematics scenario (src/harness/scenarios/kinematics.cpp): the tip
// position and 6 x N tip Jacobian of an engine against the analytic forward
// kinematics, at seeded random states. Run through the registry and the suite
// parser on engines built here: one that computes the tip its own way (sums
// of joint positions and cross products, not the harness's code), the same
// on a deliberately wrong arm or with a deliberate offset, and one that
// offers no tip at all; and on the analytic adapter.
//
// Tolerances: round-off. Tips of this arm are within 2.4 m of the base, so
// float64 rounding is about 2.4 · 2.2e-16 = 5e-16 m. Measured over the 20
// states: same arm, positions equal exactly and Jacobian entries to 2.2e-16;
// the longer link, 1.7e-16 m off 0.1 m and 9.7e-17 off the expected Jacobian
// error. The bound kRoundOff = 1e-14 is 45x the worst of these; every
// deliberate error below is 1e-3 or more.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "harness/random_states.hpp"
#include "harness/suite.hpp"

namespace crossdyn::harness {
namespace {

namespace fs = std::filesystem;

constexpr double kRoundOff = 1e-14;  // [m] and [m/rad]: 45x the 2.2e-16 measured
constexpr int kStates = 20;
constexpr std::uint64_t kSeed = 4;

// An engine whose tip comes from `geometry` (not the arm it was built on),
// shifted by `tip_offset` [m], with `jacobian_offset` added to J(0, 0).
struct TipSettings {
  Arm geometry;
  Eigen::Vector3d tip_offset = Eigen::Vector3d::Zero();
  double jacobian_offset = 0.0;
  bool offers = true;
};

class TipEngine final : public Engine {
 public:
  TipEngine(const Arm& arm, const EngineConfig& config, TipSettings s)
      : Engine(arm, config), s_(std::move(s)) {}
  EngineInfo info() const override {
    EngineInfo i;
    i.name = "tipper";
    i.variant = "test";
    return i;
  }
  Capabilities capabilities() const override {
    Capabilities c;
    c.tip_position = c.tip_jacobian =
        s_.offers ? Capability{Support::native, ""} : Capability{Support::none, "declines on purpose"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override { q_ = q, qd_ = qd; }
  Vector do_q() const override { return q_; }
  Vector do_qd() const override { return qd_; }
  void do_step(const Vector&) override {}
  // Joint j at p_j = Σ_{i<j} a_i (cos φ_i, sin φ_i, 0); p_{N+1} the tip.
  std::vector<Eigen::Vector3d> joints(const Vector& q) const {
    std::vector<Eigen::Vector3d> p{Eigen::Vector3d::Zero()};
    double phi = 0.0;
    for (int i = 0; i < dof(); ++i) {
      phi += q[i];
      p.push_back(p.back() +
                  s_.geometry.links[i].length * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0));
    }
    return p;
  }
  Eigen::Vector3d do_tip_position(const Vector& q) override { return joints(q).back() + s_.tip_offset; }
  Matrix do_tip_jacobian(const Vector& q) override {
    const std::vector<Eigen::Vector3d> p = joints(q);
    Matrix J(6, dof());
    for (int j = 0; j < dof(); ++j) {
      J.col(j).head<3>() = Eigen::Vector3d::UnitZ().cross(p.back() - p[j]);
      J.col(j).tail<3>() = Eigen::Vector3d::UnitZ();
    }
    J(0, 0) += s_.jacobian_offset;
    return J;
  }

 private:
  TipSettings s_;
  Vector q_, qd_;
};

class KinematicsScenario : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-kinematics-" + std::to_string(::getpid()));
  Suite suite;
  void SetUp() override {
    fs::create_directories(dir);
    std::ofstream(dir / "s.yaml") << "name: k\nmodel: " << CROSSDYN_SOURCE_DIR << "/models/arm3.yaml\n"
                                  << "engines: [analytic:rk4]\nscenarios:\n  - {type: kinematics, states: "
                                  << kStates << ", seed: " << kSeed << "}\n";
    suite = load_suite((dir / "s.yaml").string());
  }
  void TearDown() override { fs::remove_all(dir); }
  // The scenario run on `factory`'s engine, as the job runner runs it.
  Json run(const EngineFactory& factory) {
    const ReferenceSet none;
    return suite.scenarios.at(0).scenario->run(RunContext{suite.models[0], suite.engines[0], none, factory});
  }
  Json run_tip(const TipSettings& s) {
    return run([s](const std::string&, const std::map<std::string, std::string>&, const Arm& arm, double dt) {
      EngineConfig c;
      c.dt = dt;
      return std::unique_ptr<Engine>(new TipEngine(arm, c, s));
    });
  }
  const Arm& arm3() const { return suite.models[0].arm; }
  // arm3 with link 2 longer by 0.1 m.
  Arm wrong_arm() const {
    Arm a = arm3();
    a.links[1].length += 0.1;
    return a;
  }
  // 0.1 · max over the states of max(|sin φ2|, |cos φ2|), φ2 = q1 + q2: the
  // largest Jacobian entry error of the longer link 2 (columns 1 and 2,
  // linear x and y rows).
  static double wrong_arm_jacobian_error() {
    RandomStates draw(kSeed, 3);
    double e = 0.0;
    for (int k = 0; k < kStates; ++k) {
      const Eigen::VectorXd q = draw.angles();
      e = std::max({e, 0.1 * std::abs(std::sin(q[0] + q[1])), 0.1 * std::abs(std::cos(q[0] + q[1]))});
    }
    return e;
  }
};

TEST_F(KinematicsScenario, AnIndependentTipOfTheSameArmAgreesToRoundOff) {
  const Json out = run_tip({arm3()});
  EXPECT_LT(out["metrics"]["tip_jacobian_max_abs"].get<double>(), kRoundOff);
  EXPECT_TRUE(out["unsupported"].empty());
  EXPECT_EQ(out["series"]["state"].size(), static_cast<std::size_t>(kStates));
  EXPECT_EQ(out["series"]["tip_position"].size(), static_cast<std::size_t>(kStates));
}

// Link 2 longer by 0.1 m moves the tip by exactly 0.1 m, in every state.
TEST_F(KinematicsScenario, AWrongArmIsOffByWhatTheGeometrySays) {
  const Json out = run_tip({wrong_arm()});
  for (const Json& d : out["series"]["tip_position"]) EXPECT_NEAR(d.get<double>(), 0.1, kRoundOff);
  EXPECT_NEAR(out["metrics"]["tip_jacobian_max_abs"].get<double>(), wrong_arm_jacobian_error(), kRoundOff);
}

TEST_F(KinematicsScenario, OffsetsShowAsThemselves) {
  TipSettings s{arm3()};
  s.tip_offset = {0.0, 0.0, 0.01};
  s.jacobian_offset = 1e-3;
  const Json out = run_tip(s);
  EXPECT_NEAR(out["metrics"]["tip_position_max_abs"].get<double>(), 0.01, kRoundOff);
  EXPECT_NEAR(out["metrics"]["tip_jacobian_max_abs"].get<double>(), 1e-3, kRoundOff);
  // Relative: over the largest |J_ref| entry, the reach of the arm from joint 1 (< 2.4 m).
  EXPECT_GT(out["metrics"]["tip_jacobian_max_rel"].get<double>(), 1e-3 / 2.4);
}

TEST_F(KinematicsScenario, AnEngineWithoutTipsIsUnsupportedWithItsReason) {
  TipSettings s{arm3()};
  s.offers = false;
  const Json out = run_tip(s);
  EXPECT_TRUE(out["metrics"].empty());
  for (const char* m : {"tip_position_max_abs", "tip_jacobian_max_abs", "tip_jacobian_max_rel"})
    EXPECT_EQ(out["unsupported"][m], "declines on purpose") << m;
}

// The analytic adapter: against its own model, and given a longer link 2. Until
// it offers tips (ABI 3), the scenario reports its reason instead.
TEST_F(KinematicsScenario, TheAnalyticAdapter) {
  const EngineFactory registry = registry_engines();
  const Json same = run(registry);
  const Arm wrong = wrong_arm();
  const Json off = run([&](const std::string& id, const std::map<std::string, std::string>& options,
                           const Arm&, double dt) { return registry(id, options, wrong, dt); });
  if (same["unsupported"].contains("tip_position_max_abs")) {
    EXPECT_FALSE(same["unsupported"]["tip_position_max_abs"].get<std::string>().empty());
    GTEST_SKIP() << "analytic offers no tip yet: " << same["unsupported"]["tip_position_max_abs"];
  }
  EXPECT_LT(same["metrics"]["tip_position_max_abs"].get<double>(), kRoundOff);
  EXPECT_LT(same["metrics"]["tip_jacobian_max_abs"].get<double>(), kRoundOff);
  EXPECT_NEAR(off["metrics"]["tip_position_max_abs"].get<double>(), 0.1, kRoundOff);
  EXPECT_NEAR(off["metrics"]["tip_jacobian_max_abs"].get<double>(), wrong_arm_jacobian_error(), kRoundOff);
}

}  // namespace
}  // namespace crossdyn::harness
