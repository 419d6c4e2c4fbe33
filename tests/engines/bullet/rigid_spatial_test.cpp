// Engine `bullet-rigid` (btRigidBody + btHingeConstraint) on spatial arms:
// the joint-to-body map for any axis, torques about z_i, first-order
// convergence to the analytic trajectory, and the 10 s energy drift and joint
// separation per dt.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "conformance/checks.hpp"
#include "spatial_support.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::testing {
namespace {

class BulletRigidSpatial : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(has_engine("bullet-rigid")) << registry_problems(); }
};

// set_state then q(), qd() for any axis: the hinge angle (Bullet's, from the
// two hinge frames) is q_i with the contract's sign, the relative angular
// velocity about the hinge axis is qd_i, the hinge anchors coincide, and the
// bodies' energy is the contract's (Newton–Euler) energy.
TEST_F(BulletRigidSpatial, SetStateRoundTripsForAnyAxis) {
  std::mt19937_64 rng(31);
  std::vector<Arm> arms = {model_arm("arm3d"), model_arm("arm4_oblique")};
  for (int k = 0; k < 4; ++k) arms.push_back(random_bullet_spatial_arm(rng, 5, k % 2 == 1));
  double worst_q = 0, worst_qd = 0, worst_gap = 0, worst_e = 0;
  for (const Arm& arm : arms) {
    auto engine = make_engine("bullet-rigid", arm);
    for (int k = 0; k < 20; ++k) {
      // Angles beyond +-pi too: the accumulated hinge angle keeps them.
      const Vector q = random_vector(rng, arm.dof(), 5.0), qd = random_vector(rng, arm.dof(), 3.0);
      engine->set_state(q, qd);
      worst_q = std::max(worst_q, (engine->q() - q).cwiseAbs().maxCoeff());
      worst_qd = std::max(worst_qd, (engine->qd() - qd).cwiseAbs().maxCoeff());
      worst_gap = std::max(worst_gap, engine->joint_separation());
      const Energy e = engine->energy(), ref = analytic::link_energy(arm, q, qd);
      worst_e = std::max({worst_e, std::abs(e.kinetic - ref.kinetic) / (1 + ref.kinetic),
                          std::abs(e.potential - ref.potential) / (1 + std::abs(ref.potential))});
    }
  }
  std::printf(
      "bullet-rigid set_state round trip, spatial arms: q %.3g rad, qd %.3g rad/s, anchor gap %.3g m, "
      "energy %.3g relative\n",
      worst_q, worst_qd, worst_gap, worst_e);
  // Round-off: measured q 1.8e-15 rad, qd 2.7e-15 rad/s (the brief's bound
  // 1e-12 is ~500x), gap 5.0e-16 m and energy 1.0e-14 (bounds ~100x).
  EXPECT_LT(worst_q, 1e-12);
  EXPECT_LT(worst_qd, 1e-12);
  EXPECT_LT(worst_gap, 5e-14);
  EXPECT_LT(worst_e, 1e-12);
}

// Without gravity, a torque on each joint in turn: 0.01 s of Bullet's rigid
// bodies against analytic:euler. A wrong sign or a torque about the wrong
// axis would be 100% off.
TEST_F(BulletRigidSpatial, TorquesActAboutTheJointAxesWithTheContractsSigns) {
  for (const std::string stem : {"arm3d", "arm4_oblique"}) {
    Arm arm = model_arm(stem);
    arm.gravity = {0, 0, 0};
    const int n = arm.dof();
    double worst = 0;
    for (int j = 0; j < n; ++j) {
      const Vector tau = Vector::Unit(n, j) * 0.1, q0 = reference_q(n), zero = Vector::Zero(n);
      auto rigid = make_engine("bullet-rigid", arm, 1e-4);
      auto model = make_engine("analytic:euler", arm, 1e-4);
      rigid->set_state(q0, zero);
      model->set_state(q0, zero);
      for (int k = 0; k < 100; ++k) {
        rigid->step(tau);
        model->step(tau);
      }
      worst = std::max(worst, (rigid->qd() - model->qd()).cwiseAbs().maxCoeff() / model->qd().norm());
    }
    std::printf(
        "bullet-rigid %s, 0.01 s of tau_j = 0.1 N m from rest: max |qd - qd_model| / |qd_model| %.3g\n",
        stem.c_str(), worst);
    // O(dt) of Euler on bodies against Euler on joints, and the solver's 10
    // iterations: measured 9.0e-6 (arm3d), 6.5e-5 (arm4_oblique); 3x.
    EXPECT_LT(worst, stem == "arm3d" ? 2.7e-5 : 2e-4) << stem;
  }
}

TEST_F(BulletRigidSpatial, SettingsAndVersionAreAudited) {
  const EngineInfo info = make_engine("bullet-rigid", model_arm("arm3d"))->info();
  EXPECT_EQ(info.version_source, "build") << "btGetVersion is inline in 3.24's headers";
  const Setting* gyro = find_setting(info, "gyroscopic");
  ASSERT_NE(gyro, nullptr);
  EXPECT_EQ(gyro->value, "BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY");
  EXPECT_FALSE(gyro->overridden()) << "Bullet's default flag is kept";
  EXPECT_NE(find_setting(info, "hinge_frames"), nullptr);
  EXPECT_NE(find_setting(info, "max_gyroscopic_force"), nullptr);
  const EngineInfo none =
      make_engine("bullet-rigid", model_arm("arm3d"), 1e-3, {{"gyroscopic", "none"}})->info();
  EXPECT_TRUE(find_setting(none, "gyroscopic")->overridden());
  EXPECT_THROW(make_engine("bullet-rigid", model_arm("arm3d"), 1e-3, {{"gyroscopic", "on"}}), InputError);
}

// The conformance suite's one-step check on spatial arms (its function,
// its states: one step from rest under a random torque, qd1 / dt against
// the analytic acceleration). Bullet's 10 sequential-impulse iterations
// start every joint row from zero impulse (joints are not warm started), and
// on spatial arms they converge far less than on the planar arm (6.7e-4
// there). Converged (10000 iterations, erp 0 so that the round-off gaps of
// the posed anchors are not fed back as velocity) what is left is O(dt^4):
// the relative angular velocity is solved about the hinge axes at the
// step's start, but qd is read about the axes after the position update,
// which have turned by O(dt^2) (cos of that angle: dt^4). It falls 123x
// (= 3.33^4) from dt 1e-3 to 3e-4 and reaches round-off at 1e-4. Neither
// is an adapter error; the planar arm's axes never turn.
double one_step(const Arm& arm, double dt, const std::map<std::string, std::string>& options) {
  const analytic::Lagrangian model(arm);
  const conformance::OneStepPlan plan{dt, "", 0.0, "solver convergence"};
  auto make = [&](double h) { return make_engine("bullet-rigid", arm, h, options); };
  return conformance::one_step_residual(make, model, plan).worst;
}

TEST_F(BulletRigidSpatial, OneStepResidualIsTheSolversNotTheAdapters) {
  const std::map<std::string, std::string> converged = {{"iterations", "10000"}, {"erp", "0"}};
  for (const std::string stem : {"arm3", "arm3d", "arm4_oblique"}) {
    const Arm arm = model_arm(stem);
    const double by_default = one_step(arm, 1e-3, {});
    const double more = one_step(arm, 1e-3, {{"iterations", "100"}, {"erp", "0"}});
    const double at_1e3 = one_step(arm, 1e-3, converged), at_3e4 = one_step(arm, 3e-4, converged),
                 at_1e4 = one_step(arm, 1e-4, converged);
    std::printf(
        "bullet-rigid %s one step from rest vs qdd (conformance states): dt 1e-3: 10 iterations %.3g, 100 "
        "(erp 0) %.3g, 10000 (erp 0) %.3g; 10000 at dt 3e-4 %.3g (ratio %.0f), at 1e-4 %.3g\n",
        stem.c_str(), by_default, more, at_1e3, at_3e4, at_1e3 / at_3e4, at_1e4);
    // Round-off once converged at dt 1e-4: measured 1.6e-15 (arm3), 6.7e-15 (arm3d),
    // 1.6e-13 (arm4_oblique: its light thin last link conditions the
    // solve worst), ~100x.
    EXPECT_LT(at_1e4, 2e-11) << stem;
    if (stem == "arm3") {
      EXPECT_LT(at_1e3, 1e-13) << "planar: the axes do not turn";  // measured 6.7e-15
    } else {
      EXPECT_GT(at_1e3 / at_3e4, 80.0) << stem << ": O(dt^4) (measured 123)";
      EXPECT_LT(at_1e3 / at_3e4, 190.0) << stem << ": O(dt^4) (measured 123)";
    }
  }
}

// First-order convergence to the analytic trajectory (the `analytic`
// reference, RKF78 over the Lagrangian) over 0.5 s from the reference state, errors sampled every
// 4 ms, at dt 4e-3 .. 5e-4; the order is the least-squares slope of
// log(error) against log(dt). With Bullet's 10 solver iterations the
// unconverged impulses add an error of their own on arm4_oblique; with 100
// iterations the error is Euler's.
std::vector<double> convergence_errors(const Arm& arm, const std::vector<double>& dts, int iterations) {
  const int n = arm.dof();
  const Vector q0 = reference_q(n), qd0 = reference_qd(n), zero = Vector::Zero(n);
  std::vector<Vector> reference;
  auto path = make_engine("analytic", arm, 4e-3);
  path->set_state(q0, qd0);
  for (int s = 0; s < 125; ++s) {
    path->step(zero);
    reference.push_back(path->q());
  }
  std::vector<double> errors;
  for (const double dt : dts) {
    auto rigid = make_engine("bullet-rigid", arm, dt, {{"iterations", std::to_string(iterations)}});
    rigid->set_state(q0, qd0);
    const int per_sample = static_cast<int>(std::lround(4e-3 / dt));
    double worst = 0;
    for (const Vector& q_ref : reference) {
      for (int k = 0; k < per_sample; ++k) rigid->step(zero);
      worst = std::max(worst, (rigid->q() - q_ref).cwiseAbs().maxCoeff());
    }
    errors.push_back(worst);
  }
  return errors;
}

double fitted_order(const std::vector<double>& dts, const std::vector<double>& errors) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(dts.size());
  for (std::size_t i = 0; i < dts.size(); ++i) {
    const double x = std::log(dts[i]), y = std::log(errors[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

TEST_F(BulletRigidSpatial, ConvergesAtFirstOrder) {
  const std::vector<double> dts = {4e-3, 2e-3, 1e-3, 5e-4};
  for (const std::string stem : {"arm3d", "arm4_oblique"}) {
    for (const int iterations : {10, 100}) {
      const std::vector<double> err = convergence_errors(model_arm(stem), dts, iterations);
      const double order = fitted_order(dts, err);
      std::printf(
          "bullet-rigid %s, %d iterations, max |q - q_ref| over 0.5 s at dt 4e-3, 2e-3, 1e-3, 5e-4: %.3g, "
          "%.3g, %.3g, %.3g rad; fitted order %.2f\n",
          stem.c_str(), iterations, err[0], err[1], err[2], err[3], order);
      if (stem == "arm4_oblique" && iterations == 10) {
        // The solver's own error shrinks faster than dt here (measured order
        // 1.83): at least first order.
        EXPECT_GT(order, 0.85);
      } else {
        EXPECT_GT(order, 0.85) << stem << " " << iterations;
        EXPECT_LT(order, 1.2) << stem << " " << iterations;
      }
    }
  }
}

// The figures for the report: energy drift (from the bodies, relative to
// energy_scale) and the largest joint separation over 10 s with gravity,
// from the reference state, default solver, one row per arm and dt.
// Truncation and constraint drift: bounds 3x the measured figures.
struct DriftCase {
  std::string arm;
  double dt;
  double drift;       // measured max |E - E0| / energy_scale
  double separation;  // measured largest joint separation [m]
};

class BulletRigidDrift : public ::testing::TestWithParam<DriftCase> {};

TEST_P(BulletRigidDrift, EnergyDriftAndJointSeparationOver10s) {
  ASSERT_TRUE(has_engine("bullet-rigid")) << registry_problems();
  const DriftCase& c = GetParam();
  const Arm arm = model_arm(c.arm);
  const int n = arm.dof();
  auto engine = make_engine("bullet-rigid", arm, c.dt);
  engine->set_state(reference_q(n), reference_qd(n));
  const double e0 = engine->energy().total();
  double drift = 0.0, separation = 0.0;
  const long steps = std::lround(10.0 / c.dt);
  for (long k = 0; k < steps; ++k) {
    engine->step(Vector::Zero(n));
    drift = std::max(drift, std::abs(engine->energy().total() - e0) / arm.energy_scale());
    separation = std::max(separation, engine->joint_separation());
  }
  std::printf("bullet-rigid %s, 10 s from the reference state | dt %.0e | drift %.3g | separation %.3g m\n",
              c.arm.c_str(), c.dt, drift, separation);
  EXPECT_LT(drift, 3.0 * c.drift);
  EXPECT_LT(separation, 3.0 * c.separation);
}

INSTANTIATE_TEST_SUITE_P(Table, BulletRigidDrift,
                         ::testing::Values(DriftCase{"arm3d", 2e-3, 8.48e-3, 3.33e-4},
                                           DriftCase{"arm3d", 1e-3, 1.76e-3, 7.47e-5},
                                           DriftCase{"arm3d", 5e-4, 5.93e-4, 1.85e-5},
                                           DriftCase{"arm3d", 2e-4, 1.96e-4, 2.95e-6},
                                           DriftCase{"arm3d", 1e-4, 9.77e-5, 7.38e-7},
                                           DriftCase{"arm4_oblique", 2e-3, 2.56e-1, 1.74e-3},
                                           DriftCase{"arm4_oblique", 1e-3, 1.50e-1, 6.33e-4},
                                           DriftCase{"arm4_oblique", 5e-4, 2.63e-2, 1.81e-4},
                                           DriftCase{"arm4_oblique", 2e-4, 1.05e-2, 3.37e-5},
                                           DriftCase{"arm4_oblique", 1e-4, 3.63e-3, 9.34e-6}),
                         [](const ::testing::TestParamInfo<DriftCase>& param) {
                           char dt[16];
                           std::snprintf(dt, sizeof dt, "%.0e", param.param.dt);
                           std::string name = param.param.arm + "_dt" + dt;
                           for (char& ch : name)
                             if (ch == '-' || ch == '.') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace crossdyn::testing
