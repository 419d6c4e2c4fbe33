// The gyroscopic term omega x I omega in both Bullet formulations, measured
// where it matters: arm3d spinning for 10 s without gravity or torque, when
// the contract says energy and the angular momentum about the base axis z_1
// (fixed in the world) are conserved. Users report "momentum not conserved in
// btMultiBody"; these figures say what conserves it and what does not.
//
// Energy is the engine's own (btMultiBody link states; bullet-rigid from the
// bodies), relative to E0. The momentum about z_1 is Newton–Euler's
// angular_momentum at the engine's joint state q(), qd() (exact in reduced
// coordinates; for bullet-rigid the joint state read back from the bodies),
// relative to |L0|. Both are sampled every 1 ms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "spatial_support.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::testing {
namespace {

Arm weightless_arm3d() {
  Arm arm = model_arm("arm3d");
  arm.gravity = {0, 0, 0};
  return arm;
}

// Yaw, pitch and a fast roll of the light last link: every inertia component
// and the gyroscopic coupling take part.
const Vector kSpinQ0 = (Vector(3) << 0.1, 0.2, 0.3).finished();
const Vector kSpinQd0 = (Vector(3) << 1.0, -2.0, 5.0).finished();

struct SpinDrift {
  double energy = 0;    // max |E - E0| / E0
  double momentum = 0;  // max |(L - L0) . z_1| / |L0|
};

SpinDrift spin(const std::string& id, const std::map<std::string, std::string>& options, double dt) {
  const Arm arm = weightless_arm3d();
  const analytic::NewtonEulerT<double> model(arm);
  auto engine = make_engine(id, arm, dt, options);
  engine->set_state(kSpinQ0, kSpinQd0);
  const Vec3 z1(arm.links[0].axis[0], arm.links[0].axis[1], arm.links[0].axis[2]);  // R_1 k_1 = k_1
  const double e0 = engine->energy().total();
  const Vec3 l0 = model.angular_momentum(engine->q(), engine->qd());
  SpinDrift d;
  const long steps = std::lround(10.0 / dt), every = std::max(1L, std::lround(1e-3 / dt));
  for (long k = 1; k <= steps; ++k) {
    engine->step(Vector::Zero(3));
    if (k % every != 0) continue;  // sampled every 1 ms
    d.energy = std::max(d.energy, std::abs(engine->energy().total() - e0) / e0);
    const Vec3 l = model.angular_momentum(engine->q(), engine->qd());
    d.momentum = std::max(d.momentum, std::abs(z1.dot(l - l0)) / l0.norm());
  }
  std::string label = id;
  for (const auto& [key, value] : options) label += " " + key + "=" + value;
  std::printf("arm3d zero-gravity spin, 10 s | %-44s | dt %.0e | energy %.3g | momentum about z_1 %.3g\n",
              label.c_str(), dt, d.energy, d.momentum);
  return d;
}

// Measured figures per dt: the bounds are 3x (truncation) or ~100x
// (round-off) these; "lost" figures must stay above a third of them.
struct MultiBodyFigures {
  double dt;
  double euler_energy, euler_momentum;  // gyroscopic term on
  double euler_off_momentum;            // gyroscopic term off
};

class BulletMultiBodySpin : public ::testing::TestWithParam<MultiBodyFigures> {};

TEST_P(BulletMultiBodySpin, GyroscopicTermKeepsTheMomentumAboutZ1) {
  ASSERT_TRUE(has_engine("bullet")) << registry_problems();
  const MultiBodyFigures& f = GetParam();
  const SpinDrift rk4 = spin("bullet:rk4", {}, f.dt);
  const SpinDrift rk4_off = spin("bullet:rk4", {{"gyroscopic_term", "off"}}, f.dt);
  const SpinDrift euler = spin("bullet:euler", {}, f.dt);
  const SpinDrift euler_off = spin("bullet:euler", {{"gyroscopic_term", "off"}}, f.dt);
  // Bullet's own default link damping (0.04f).
  const SpinDrift damped = spin("bullet:rk4", {{"link_damping", "0.039999999105930328"}}, f.dt);

  // RK4 with the term: both conserved to round-off and RK4 truncation
  // (measured 1.9e-13 and 1.4e-13 at dt 1e-3; 4.1e-14, 1.8e-14 at 1e-4).
  EXPECT_LT(rk4.energy, 2e-11);
  EXPECT_LT(rk4.momentum, 2e-11);
  // Without it: the momentum about z_1 is lost at any dt (measured 1.57e-2),
  // while the energy stays conserved (the term does no work, omega . (omega x
  // I omega) = 0): an energy check cannot see a missing gyroscopic term.
  EXPECT_GT(rk4_off.momentum, 5e-3);
  EXPECT_LT(rk4_off.energy, 2e-11);
  // Semi-implicit Euler: first order in both, with the term.
  EXPECT_LT(euler.energy, 3 * f.euler_energy);
  EXPECT_LT(euler.momentum, 3 * f.euler_momentum);
  EXPECT_GT(euler_off.momentum, f.euler_off_momentum / 3);
  // Bullet's default damping 0.04 drains both (measured 0.856 and 0.473 at
  // either dt): the likeliest "momentum not conserved" in user reports.
  EXPECT_GT(damped.energy, 0.5);
  EXPECT_GT(damped.momentum, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Spin, BulletMultiBodySpin,
                         ::testing::Values(MultiBodyFigures{1e-3, 1.56e-2, 4.69e-3, 1.70e-2},
                                           MultiBodyFigures{1e-4, 1.53e-3, 4.57e-4, 1.56e-2}),
                         [](const ::testing::TestParamInfo<MultiBodyFigures>& param) {
                           return param.param.dt == 1e-3 ? std::string("dt1e_3") : std::string("dt1e_4");
                         });

struct RigidFigures {
  double dt;
  double energy, momentum;            // Bullet's default flag, implicit in the body frame
  double none_energy, none_momentum;  // no gyroscopic term
};

class BulletRigidSpin : public ::testing::TestWithParam<RigidFigures> {};

TEST_P(BulletRigidSpin, GyroscopicFlagKeepsTheMomentumAboutZ1) {
  ASSERT_TRUE(has_engine("bullet-rigid")) << registry_problems();
  const RigidFigures& f = GetParam();
  const SpinDrift body = spin("bullet-rigid", {}, f.dt);  // implicit_body, Bullet's default
  const SpinDrift world = spin("bullet-rigid", {{"gyroscopic", "implicit_world"}}, f.dt);
  const SpinDrift expl = spin("bullet-rigid", {{"gyroscopic", "explicit"}}, f.dt);
  const SpinDrift none = spin("bullet-rigid", {{"gyroscopic", "none"}}, f.dt);
  // With the default flag both drift at first order (truncation, 3x).
  EXPECT_LT(body.energy, 3 * f.energy);
  EXPECT_LT(body.momentum, 3 * f.momentum);
  // The other implicit and the explicit scheme do about as well (measured
  // within 30% of the default's figures).
  for (const SpinDrift& other : {world, expl}) {
    EXPECT_LT(other.energy, 3 * f.energy);
    EXPECT_LT(other.momentum, 3 * f.momentum);
  }
  // Without the term the energy is kept better than with it (the implicit
  // step dissipates), but the momentum about z_1 is lost at any dt.
  EXPECT_LT(none.energy, 3 * f.none_energy);
  EXPECT_LT(none.energy, body.energy);
  EXPECT_GT(none.momentum, f.none_momentum / 3);
  EXPECT_GT(none.momentum, 10 * body.momentum);
}

INSTANTIATE_TEST_SUITE_P(Spin, BulletRigidSpin,
                         ::testing::Values(RigidFigures{1e-3, 1.71e-3, 1.01e-3, 6.09e-5, 1.54e-2},
                                           RigidFigures{1e-4, 1.66e-4, 7.88e-5, 4.63e-7, 1.57e-2}),
                         [](const ::testing::TestParamInfo<RigidFigures>& param) {
                           return param.param.dt == 1e-3 ? std::string("dt1e_3") : std::string("dt1e_4");
                         });

// What the multibody audit says the term changes: the forward dynamics of
// arm3d without it, against Newton–Euler, at random states; and nothing on
// the planar arm3 (omega along a principal axis).
TEST(BulletGyroscopic, MultiBodyAccelerationsNeedTheTermOnSpatialArmsOnly) {
  ASSERT_TRUE(has_engine("bullet")) << registry_problems();
  for (const std::string stem : {"arm3", "arm3d"}) {
    const Arm arm = model_arm(stem);
    const analytic::NewtonEulerT<double> model(arm);
    auto off = make_engine("bullet", arm, 1e-3, {{"gyroscopic_term", "off"}});
    std::mt19937_64 rng(37);
    double worst = 0, worst_relative = 0;
    for (int k = 0; k < 100; ++k) {
      const Vector q = random_vector(rng, 3, M_PI), qd = random_vector(rng, 3, 3.0),
                   tau = random_vector(rng, 3, 20.0);
      const Vector ref = model.forward(q, qd, tau);
      const double err = (off->forward_dynamics(q, qd, tau) - ref).cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      worst_relative = std::max(worst_relative, err / std::max(1.0, ref.cwiseAbs().maxCoeff()));
    }
    std::printf("bullet %s without the gyroscopic term: max |qdd - qdd_ref| %.3g rad/s^2 (relative %.3g)\n",
                stem.c_str(), worst, worst_relative);
    if (stem == "arm3") {
      EXPECT_LT(worst_relative, 1e-12);
    } else {
      EXPECT_GT(worst_relative, 1e-6);
    }
  }
}

// The rigid bodies' flag on the planar arm3: omega stays along a principal
// axis, so the term vanishes; with and without it the swing agrees to
// round-off over 1 s (chaos grows it no further than this here).
TEST(BulletGyroscopic, RigidFlagIsInertOnThePlanarArm) {
  ASSERT_TRUE(has_engine("bullet-rigid")) << registry_problems();
  const Arm arm = model_arm("arm3");
  auto with = make_engine("bullet-rigid", arm, 1e-3);
  auto without = make_engine("bullet-rigid", arm, 1e-3, {{"gyroscopic", "none"}});
  const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), zero = Vector::Zero(3);
  with->set_state(q0, zero);
  without->set_state(q0, zero);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    with->step(zero);
    without->step(zero);
    worst = std::max(worst, (with->q() - without->q()).cwiseAbs().maxCoeff());
  }
  std::printf("bullet-rigid arm3, 1 s at dt 1e-3: gyroscopic flag on vs off: max |dq| %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace crossdyn::testing
