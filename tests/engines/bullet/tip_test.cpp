// Tip position and Jacobian of all three Bullet engines against the
// contract's formula (written out independently in spatial_support.hpp), the
// analytic model's kinematics (src/analytic/kinematics.hpp through
// Lagrangian) and finite differences of each engine's own tip, on the planar
// arm3 and the spatial arm3d and arm4_oblique, at random joint angles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/lagrangian.hpp"
#include "spatial_support.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::testing {
namespace {

struct TipErrors {
  double position = 0;     // max |p - p_contract| [m]
  double jacobian = 0;     // max |J - J_contract| (m/rad linear, 1 angular)
  double analytic = 0;     // max of both against the analytic model's
  double differences = 0;  // max |J_linear - d p / d q by differences| [m/rad]
};

TipErrors tip_errors(Engine& e, double h) {
  const Arm& arm = e.arm();
  const analytic::Lagrangian model(arm);
  std::mt19937_64 rng(23);
  TipErrors err;
  for (int k = 0; k < 50; ++k) {
    const Vector q = random_vector(rng, arm.dof(), M_PI);
    const Vec3 p = e.tip_position(q);
    const Matrix J = e.tip_jacobian(q);
    err.position = std::max(err.position, (p - contract_frames(arm, q).tip).cwiseAbs().maxCoeff());
    err.jacobian = std::max(err.jacobian, (J - contract_jacobian(arm, q)).cwiseAbs().maxCoeff());
    err.analytic = std::max({err.analytic, (p - model.tip_position(q)).cwiseAbs().maxCoeff(),
                             (J - model.tip_jacobian(q)).cwiseAbs().maxCoeff()});
    err.differences = std::max(err.differences,
                               (J.topRows(3) - tip_jacobian_by_differences(e, q, h)).cwiseAbs().maxCoeff());
  }
  return err;
}

struct EngineBounds {
  std::string engine;
  double position, jacobian, differences, h;
};

TEST(BulletTip, MatchesTheContractAndFiniteDifferences) {
  const std::vector<EngineBounds> engines = {
      // float64, round-off of reaches up to 2.5 m: measured at most 8.9e-16 m
      // and 1.3e-15 (Jacobian), 100x. The differences are round-off too
      // (1.5 eps |p| / h = 8e-13 predicted at h = 1e-3; truncation
      // h^4 |p^(5)| / 30 ~ 1e-13): measured 7.4e-13, 100x.
      {"bullet", 1e-13, 1e-13, 7e-11, 1e-3},
      {"bullet-rigid", 1e-13, 1e-13, 7e-11, 1e-3},
      // float32 round-off: measured 4.0e-7 m and 7.4e-7, 100x; differences
      // at h = 3e-2 (round-off 1.5 eps_f |p| / h ~ 7e-6) measured 1.2e-5.
      {"bullet-f32", 4e-5, 7e-5, 1.2e-3, 3e-2},
  };
  for (const EngineBounds& b : engines) {
    if (!has_engine(b.engine)) {
      ADD_FAILURE() << b.engine << " not built" << registry_problems();
      continue;
    }
    for (const std::string stem : {"arm3", "arm3d", "arm4_oblique"}) {
      auto engine = make_engine(b.engine, model_arm(stem));
      const TipErrors err = tip_errors(*engine, b.h);
      std::printf(
          "%s %s tip vs contract: position %.3g m, Jacobian %.3g; vs analytic model %.3g; vs differences (h "
          "%.0e) %.3g m/rad\n",
          b.engine.c_str(), stem.c_str(), err.position, err.jacobian, err.analytic, b.h, err.differences);
      EXPECT_LT(err.position, b.position) << b.engine << " " << stem;
      EXPECT_LT(err.analytic, std::max(b.position, b.jacobian)) << b.engine << " " << stem;
      EXPECT_LT(err.jacobian, b.jacobian) << b.engine << " " << stem;
      EXPECT_LT(err.differences, b.differences) << b.engine << " " << stem;
    }
  }
}

// The planar arm's tip is the handout's end-effector: x = sum a_i cos(phi_i),
// y = sum a_i sin(phi_i), z = 0, with phi_i = q_1 + ... + q_i.
TEST(BulletTip, PlanarTipIsTheHandoutsEndEffector) {
  const Arm arm = model_arm("arm3");
  const Vector q = (Vector(3) << 0.3, -1.2, 2.0).finished();
  Vec3 expected = Vec3::Zero();
  double phi = 0;
  for (int i = 0; i < 3; ++i) {
    phi += q[i];
    expected += arm.links[i].length * Vec3(std::cos(phi), std::sin(phi), 0);
  }
  for (const std::string id : {"bullet", "bullet-rigid"}) {
    const Vec3 p = make_engine(id, arm)->tip_position(q);
    EXPECT_LT((p - expected).cwiseAbs().maxCoeff(), 1e-14) << id << " " << p.transpose();  // round-off
  }
}

// Tip queries leave the stepping state alone, bit for bit.
TEST(BulletTip, QueriesDoNotDisturbTheStepper) {
  const Arm arm = model_arm("arm3d");
  for (const std::string id : {"bullet:euler", "bullet:rk4", "bullet-rigid"}) {
    auto probed = make_engine(id, arm, 1e-3);
    auto quiet = make_engine(id, arm, 1e-3);
    std::mt19937_64 rng(3);
    const Vector q0 = reference_q(3), qd0 = reference_qd(3), tau = random_vector(rng, 3, 2.0);
    probed->set_state(q0, qd0);
    quiet->set_state(q0, qd0);
    for (int k = 0; k < 50; ++k) {
      probed->tip_position(random_vector(rng, 3, 3));
      probed->tip_jacobian(random_vector(rng, 3, 3));
      probed->step(tau);
      quiet->step(tau);
      ASSERT_EQ(probed->q(), quiet->q()) << id << " step " << k;
      ASSERT_EQ(probed->qd(), quiet->qd()) << id << " step " << k;
    }
    EXPECT_EQ(probed->energy().total(), quiet->energy().total()) << id;
  }
}

TEST(BulletTip, CapabilitiesSayHow) {
  const Arm arm = model_arm("arm3d");
  const Capabilities mb = make_engine("bullet", arm)->capabilities();
  EXPECT_EQ(mb.tip_position.support, Support::native);
  EXPECT_EQ(mb.tip_jacobian.support, Support::native);
  EXPECT_NE(mb.tip_jacobian.how.find("fillConstraintJacobianMultiDof"), std::string::npos);
  const Capabilities rigid = make_engine("bullet-rigid", arm)->capabilities();
  EXPECT_EQ(rigid.tip_position.support, Support::derived);
  EXPECT_EQ(rigid.tip_jacobian.support, Support::derived);
}

}  // namespace
}  // namespace crossdyn::testing
