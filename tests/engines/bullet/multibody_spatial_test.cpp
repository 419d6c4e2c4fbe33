// Engines `bullet` and `bullet-f32` (btMultiBody) on spatial arms, against
// the analytic recursive Newton–Euler, the spatial Lagrangian, the analytic
// adapter's trajectories and the contract's cross-checked torque, through
// the plugins as the harness loads them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/lagrangian.hpp"
#include "spatial_support.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::testing {
namespace {

std::vector<ArmCase> spatial_cases() {
  std::mt19937_64 rng(20240612);
  return {{"arm3d", model_arm("arm3d")},
          {"arm4_oblique", model_arm("arm4_oblique")},
          {"random5_spatial_damped", random_bullet_spatial_arm(rng, 5, true)},
          {"random8_spatial", random_bullet_spatial_arm(rng, 8, false)}};
}

class BulletSpatial : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(has_engine("bullet")) << registry_problems(); }
};

const Vector kContractQ = (Vector(3) << 0.1, 0.2, 0.3).finished();
const Vector kContractQd = (Vector(3) << 0.5, -0.7, 0.9).finished();
const Vector kContractQdd = (Vector(3) << 1.0, 2.0, 3.0).finished();
const Vector kContractTau =
    (Vector(3) << 8.447160151150133, 19.626820806346117, 0.0012020188654464081).finished();

TEST_F(BulletSpatial, ContractTorqueOnArm3d) {
  auto engine = make_engine("bullet", model_arm("arm3d"));
  const Vector tau = engine->inverse_dynamics(kContractQ, kContractQd, kContractQdd);
  const Vector err = tau - kContractTau;
  std::printf("bullet arm3d contract torque: %.17g %.17g %.17g; error %.3g %.3g %.3g N m\n", tau[0], tau[1],
              tau[2], err[0], err[1], err[2]);
  // Derived from n + 1 = 4 ABA solves and an LDLT of M^-1: round-off of the
  // ~20 N m terms. The bound is the brief's 1e-13 N m per component.
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(err[i]), 1e-13) << "tau" << i + 1;
}

TEST(BulletF32Spatial, ContractTorqueOnArm3dToSinglePrecision) {
  if (!has_engine("bullet-f32")) GTEST_SKIP() << "bullet-f32 not built" << registry_problems();
  auto engine = make_engine("bullet-f32", model_arm("arm3d"));
  const Vector tau = engine->inverse_dynamics(kContractQ, kContractQd, kContractQdd);
  const Vector err = tau - kContractTau;
  const double worst = err.cwiseAbs().maxCoeff();
  std::printf("bullet-f32 arm3d contract torque: %.9g %.9g %.9g; error %.3g %.3g %.3g N m\n", tau[0], tau[1],
              tau[2], err[0], err[1], err[2]);
  // float round-off: measured 8.0e-7 N m (tau2), 100x.
  EXPECT_LT(worst, 8e-5);
  EXPECT_GT(worst, 1e-12) << "suspiciously exact for float32: is it really the float build?";
}

// Forward dynamics (native ABA), and inverse dynamics, mass matrix and bias
// (derived) against Newton–Euler and the spatial Lagrangian at random
// states, relative to the largest entry of the reference.
TEST_F(BulletSpatial, DynamicsMatchNewtonEulerAndTheLagrangian) {
  for (const std::string variant : {"euler", "rk4"}) {
    for (const ArmCase& c : spatial_cases()) {
      const analytic::NewtonEulerT<double> model(c.arm);
      const analytic::Lagrangian lagrangian(c.arm);
      auto engine = make_engine("bullet:" + variant, c.arm);
      std::mt19937_64 rng(7);
      double fd = 0, id = 0, mm = 0, bias = 0, lag = 0;
      const int n = c.arm.dof();
      for (int k = 0; k < 100; ++k) {
        const Vector q = random_vector(rng, n, M_PI), qd = random_vector(rng, n, 3.0),
                     tau = random_vector(rng, n, 20.0), qdd = random_vector(rng, n, 5.0);
        fd = std::max(fd, relative(engine->forward_dynamics(q, qd, tau), model.forward(q, qd, tau)));
        id = std::max(id, relative(engine->inverse_dynamics(q, qd, qdd), model.inverse(q, qd, qdd)));
        mm = std::max(mm, relative(engine->mass_matrix(q), model.mass_matrix(q)));
        bias = std::max(bias, relative(engine->bias(q, qd), ne_bias(c.arm, q, qd)));
        lag = std::max(
            {lag, relative(engine->forward_dynamics(q, qd, tau), lagrangian.forward_dynamics(q, qd, tau)),
             relative(engine->inverse_dynamics(q, qd, qdd), lagrangian.inverse_dynamics(q, qd, qdd)),
             relative(engine->mass_matrix(q), lagrangian.mass_matrix(q)),
             relative(engine->bias(q, qd), lagrangian.bias(q, qd))});
      }
      std::printf(
          "bullet:%s %s vs Newton-Euler, max relative: forward %.3g, inverse %.3g, M %.3g, bias %.3g; all "
          "four "
          "vs the Lagrangian %.3g\n",
          variant.c_str(), c.name.c_str(), fd, id, mm, bias, lag);
      // Round-off. Measured on the model arms at most 7.0e-15 (forward,
      // arm3d), 100x; the random 8-link arm reaches 4.0e-13 (M is derived by
      // an LDLT of Bullet's M^-1, which amplifies round-off by M's condition
      // number), inside the same bound.
      EXPECT_LT(fd, 1e-12) << c.name;
      EXPECT_LT(id, 1e-12) << c.name;
      EXPECT_LT(mm, 1e-12) << c.name;
      EXPECT_LT(bias, 1e-12) << c.name;
      EXPECT_LT(lag, 1e-12) << c.name;
    }
  }
}

TEST(BulletF32Spatial, ForwardDynamicsToSinglePrecision) {
  if (!has_engine("bullet-f32")) GTEST_SKIP() << "bullet-f32 not built" << registry_problems();
  for (const ArmCase& c : spatial_cases()) {
    const analytic::NewtonEulerT<double> model(c.arm);
    auto engine = make_engine("bullet-f32", c.arm);
    std::mt19937_64 rng(17);
    double worst = 0.0;
    for (int k = 0; k < 100; ++k) {
      const int n = c.arm.dof();
      const Vector q = random_vector(rng, n, M_PI), qd = random_vector(rng, n, 3.0),
                   tau = random_vector(rng, n, 20.0);
      worst = std::max(worst, relative(engine->forward_dynamics(q, qd, tau), model.forward(q, qd, tau)));
    }
    std::printf("bullet-f32 %s forward dynamics vs Newton-Euler: max relative %.3g\n", c.name.c_str(), worst);
    // float round-off: measured 1.5e-7 (arm3d) to 4.0e-6 (random5_spatial_damped), 100x the worst.
    EXPECT_LT(worst, 4e-4) << c.name;
  }
}

// bullet:rk4 against a fine-step reference over 1 s from the contract's
// reference state: the analytic adapter's own reference (`analytic`:
// Lagrangian, adaptive RKF78 at 1e-13) advanced and compared every 1 ms; its
// own error is estimated against the same with two substeps and tolerance
// 1e-15. At dt 2e-4 the error shows RK4's fourth order where it is
// resolved; against analytic:rk4 at the same dt, Bullet's RK4 is the same
// scheme (round-off).
struct Rk4Errors {
  double reference = 0;      // max |q - q_ref| [rad], sampled every 1 ms
  double reference_own = 0;  // max |q_ref - q_ref(2 substeps, 1e-15)| [rad]
  double same_scheme = 0;    // max |q - q_analytic:rk4| [rad], every step
};

// The reference's joint angles every 1 ms over 1 s, and its own error.
struct Reference {
  std::vector<Vector> q;
  double own_error = 0;
};

Reference rkf78_reference(const Arm& arm) {
  const int n = arm.dof();
  const Vector zero = Vector::Zero(n);
  auto reference = make_engine("analytic", arm, 1e-3);
  auto tighter =
      make_engine("analytic", arm, 1e-3, {{"substeps", "2"}, {"abs_tol", "1e-15"}, {"rel_tol", "1e-15"}});
  for (auto* e : {reference.get(), tighter.get()}) e->set_state(reference_q(n), reference_qd(n));
  Reference r;
  for (int s = 0; s < 1000; ++s) {
    reference->step(zero);
    tighter->step(zero);
    r.q.push_back(reference->q());
    r.own_error = std::max(r.own_error, (reference->q() - tighter->q()).cwiseAbs().maxCoeff());
  }
  return r;
}

Rk4Errors rk4_errors(const Arm& arm, const Reference& ref, double dt) {
  const int n = arm.dof();
  const Vector zero = Vector::Zero(n);
  auto bullet = make_engine("bullet:rk4", arm, dt);
  auto same = make_engine("analytic:rk4", arm, dt);
  for (auto* e : {bullet.get(), same.get()}) e->set_state(reference_q(n), reference_qd(n));
  const int per_sample = static_cast<int>(std::lround(1e-3 / dt));
  Rk4Errors e;
  e.reference_own = ref.own_error;
  for (const Vector& q_ref : ref.q) {
    for (int k = 0; k < per_sample; ++k) {
      bullet->step(zero);
      same->step(zero);
      e.same_scheme = std::max(e.same_scheme, (bullet->q() - same->q()).cwiseAbs().maxCoeff());
    }
    e.reference = std::max(e.reference, (bullet->q() - q_ref).cwiseAbs().maxCoeff());
  }
  return e;
}

TEST_F(BulletSpatial, Rk4FollowsTheReference) {
  for (const std::string stem : {"arm3d", "arm4_oblique"}) {
    const Arm arm = model_arm(stem);
    const Reference ref = rkf78_reference(arm);
    const Rk4Errors fine = rk4_errors(arm, ref, 1e-4), coarse = rk4_errors(arm, ref, 2e-4);
    std::printf(
        "bullet:rk4 %s, 1 s: vs analytic RKF78 reference %.3g rad at dt 1e-4, %.3g at 2e-4 (ratio %.1f); "
        "reference's own %.3g; vs analytic:rk4 %.3g, %.3g rad\n",
        stem.c_str(), fine.reference, coarse.reference, coarse.reference / fine.reference, fine.reference_own,
        fine.same_scheme, coarse.same_scheme);
    // RK4 truncation on arm4_oblique: measured 9.7e-14 rad at dt 1e-4
    // (1.53e-12 at 2e-4: fourth order), 3x. arm3d's 1.6e-14 is at the
    // reference's own error (2.0e-14): unresolved, inside the same bound.
    EXPECT_LT(fine.reference, 3e-13) << stem;
    // Same scheme, round-off: measured 1.3e-15, 4.3e-15 at 2e-4; 100x.
    EXPECT_LT(fine.same_scheme, 2e-13) << stem;
    EXPECT_LT(coarse.same_scheme, 5e-13) << stem;
    if (stem == "arm4_oblique") {
      EXPECT_GT(coarse.reference / fine.reference, 12.0) << "RK4 is fourth order where resolved";
    }
  }
}

// bullet:euler against analytic:euler (the Lagrangian stepped by
// semi-implicit Euler): the same scheme, so they agree to round-off. 0.5 s
// at dt 1e-4 from the reference state, with a constant random torque.
TEST_F(BulletSpatial, EulerMatchesAnalyticEulerToRoundOff) {
  for (const ArmCase& c : spatial_cases()) {
    const int n = c.arm.dof();
    const double dt = 1e-4;
    std::mt19937_64 rng(5);
    const Vector tau = random_vector(rng, n, 1.0);
    auto bullet = make_engine("bullet:euler", c.arm, dt);
    auto euler = make_engine("analytic:euler", c.arm, dt);
    for (auto* e : {bullet.get(), euler.get()}) e->set_state(reference_q(n), reference_qd(n));
    double worst = 0.0, worst_abs = 0.0;
    for (int k = 0; k < 5000; ++k) {
      bullet->step(tau);
      euler->step(tau);
      // Relative to max(1, |q|): arm3d's light roll link spins up to 157
      // rad (630 rad/s, far past Bullet's default 100 rad/s clamp, which
      // the adapter lifts), where one ulp of q is 2.8e-14 rad.
      const double dq = (bullet->q() - euler->q()).cwiseAbs().maxCoeff();
      worst_abs = std::max(worst_abs, dq);
      worst = std::max(worst, dq / std::max(1.0, euler->q().cwiseAbs().maxCoeff()));
    }
    std::printf("bullet:euler vs analytic:euler %s, 0.5 s at dt 1e-4: %.3g rad, relative %.3g\n",
                c.name.c_str(), worst_abs, worst);
    // Round-off: measured 6.1e-15 (random5_spatial_damped) relative, 100x.
    EXPECT_LT(worst, 6e-13) << c.name;
  }
}

// Energy from Bullet's link states (T from link frames' omega and the
// diagonal inertia) against the contract's energy from Newton–Euler.
TEST_F(BulletSpatial, EnergyFromLinkStatesMatchesTheContract) {
  for (const ArmCase& c : spatial_cases()) {
    const int n = c.arm.dof();
    auto engine = make_engine("bullet:rk4", c.arm, 1e-3);
    std::mt19937_64 rng(9);
    engine->set_state(random_vector(rng, n, 2.0), random_vector(rng, n, 2.0));
    double worst = 0;
    for (int k = 0; k < 100; ++k) {
      engine->step(Vector::Zero(n));
      const Energy e = engine->energy(), ref = analytic::link_energy(c.arm, engine->q(), engine->qd());
      worst = std::max({worst, std::abs(e.kinetic - ref.kinetic) / (1 + std::abs(ref.kinetic)),
                        std::abs(e.potential - ref.potential) / (1 + std::abs(ref.potential))});
    }
    std::printf("bullet %s energy from link states vs Newton-Euler: max relative %.3g\n", c.name.c_str(),
                worst);
    // Round-off: measured 1.5e-15 (random5_spatial_damped), ~70x.
    EXPECT_LT(worst, 1e-13) << c.name;
  }
}

// The must-show of the issue: Iyy and Izz swapped on one link. Giving the
// engine the arm with that link's width and height swapped is exactly that
// adapter bug (Ixx = m (w^2 + h^2)/12 is unchanged; Iyy and Izz trade
// places). arm3's links have w = h, so a planar check cannot see it; arm3d's
// spatial checks must.
struct SwapResiduals {
  double forward = 0, inverse = 0, mass = 0, energy = 0;
};

SwapResiduals swapped_inertia_residuals(const Arm& arm, int link) {
  Arm swapped = arm;
  std::swap(swapped.links[link].width, swapped.links[link].height);
  const analytic::NewtonEulerT<double> model(arm);  // the true arm
  auto engine = make_engine("bullet", swapped);
  std::mt19937_64 rng(29);
  SwapResiduals r;
  const int n = arm.dof();
  for (int k = 0; k < 20; ++k) {
    const Vector q = random_vector(rng, n, M_PI), qd = random_vector(rng, n, 3.0),
                 tau = random_vector(rng, n, 20.0), qdd = random_vector(rng, n, 5.0);
    r.forward =
        std::max(r.forward, relative(engine->forward_dynamics(q, qd, tau), model.forward(q, qd, tau)));
    r.inverse =
        std::max(r.inverse, relative(engine->inverse_dynamics(q, qd, qdd), model.inverse(q, qd, qdd)));
    r.mass = std::max(r.mass, relative(engine->mass_matrix(q), model.mass_matrix(q)));
    engine->set_state(q, qd);
    const Energy e = engine->energy(), ref = analytic::link_energy(arm, q, qd);
    r.energy = std::max(r.energy, std::abs(e.kinetic - ref.kinetic) / (1 + std::abs(ref.kinetic)));
  }
  return r;
}

TEST_F(BulletSpatial, SwappedIyyIzzFailsOnArm3dAndPassesOnArm3) {
  // The spatial checks' bound above is 1e-12. Measured on arm3: 1.8e-15 at
  // most (the swap changes nothing); on arm3d at least 9.7e-7 (forward,
  // link 2), and 8.3e-5 to 1.1e-3 for inverse dynamics, M and T.
  for (const std::string stem : {"arm3", "arm3d"}) {
    for (int link = 0; link < 3; ++link) {
      const SwapResiduals r = swapped_inertia_residuals(model_arm(stem), link);
      std::printf(
          "bullet %s with Iyy <-> Izz on link %d: max relative residual forward %.3g, inverse %.3g, M %.3g, "
          "T %.3g\n",
          stem.c_str(), link + 1, r.forward, r.inverse, r.mass, r.energy);
      if (stem == "arm3") {
        EXPECT_LT(std::max({r.forward, r.inverse, r.mass, r.energy}), 1e-12) << "w = h: no change";
      } else {
        EXPECT_GT(r.forward, 1e-12) << stem << " link " << link + 1;
        EXPECT_GT(r.inverse, 1e-12) << stem << " link " << link + 1;
        EXPECT_GT(r.mass, 1e-12) << stem << " link " << link + 1;
        EXPECT_GT(r.energy, 1e-12) << stem << " link " << link + 1;
      }
    }
  }
}

TEST_F(BulletSpatial, SettingsAndVersionAreAudited) {
  auto engine = make_engine("bullet", model_arm("arm3d"));
  const EngineInfo info = engine->info();
  EXPECT_EQ(info.version, "3.24");
  EXPECT_EQ(info.version_source, "build") << "btGetVersion is inline in 3.24's headers";
  const Setting* gyro = find_setting(info, "gyroscopic_term");
  ASSERT_NE(gyro, nullptr);
  EXPECT_EQ(gyro->value, "on");
  EXPECT_FALSE(gyro->overridden());
  EXPECT_NE(find_setting(info, "joint_axes"), nullptr);
  const EngineInfo off =
      make_engine("bullet", model_arm("arm3d"), 1e-3, {{"gyroscopic_term", "off"}})->info();
  EXPECT_TRUE(find_setting(off, "gyroscopic_term")->overridden());
  EXPECT_THROW(make_engine("bullet", model_arm("arm3d"), 1e-3, {{"gyroscopic_term", "1"}}), InputError);
}

}  // namespace
}  // namespace crossdyn::testing
