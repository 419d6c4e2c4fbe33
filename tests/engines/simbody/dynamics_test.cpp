// Simbody's native dynamics against crossdyn's analytic Lagrangian (planar
// and spatial arms) and, on spatial arms, also against crossdyn's
// world-frame Newton–Euler: the contract's torques, inverse and forward
// dynamics, M, bias, energy, the tip and its Jacobian on random states;
// queries leave the stepping state alone; errors become crossdyn exceptions
// and nothing reaches stdout.
#include <gtest/gtest.h>

#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "simbody_test_support.hpp"

namespace crossdyn::test {
namespace {

// Round-off bounds, ~100x the worst measured over 100 random states each on
// arm3, arm2, arm3_damped, arm3d, arm4_oblique and its damped, tilted-gravity
// copy (torques of order 10-100 N·m): tau 4.3e-14 N·m (arm3d; planar
// 2.8e-14), bias 1.6e-14 N·m, M 2.7e-15 kg·m², energy 1.4e-14 J, tip
// 6.7e-16 m, Jacobian 8.9e-16, qdd 2.7e-12 rad/s² (arm3d: the last link's
// roll inertia, 4.3e-4 kg·m², makes M ill-conditioned, and qdd = M⁻¹(...)
// carries cond(M) in its round-off). Any modelling error is >= 1e-6.
constexpr double kTorqueTol = 5e-12;
constexpr double kAccelerationTol = 3e-10;
constexpr double kMassTol = 3e-13;
constexpr double kEnergyTol = 2e-12;
constexpr double kTipTol = 1e-13;
// The contract's own bar for its two quoted states.
constexpr double kContractTol = 1e-13;

const Vector kQ = (Vector(3) << 0.1, 0.2, 0.3).finished();
const Vector kQd = (Vector(3) << 0.5, -0.7, 0.9).finished();
const Vector kQdd = (Vector(3) << 1, 2, 3).finished();

TEST(SimbodyContract, TorquesOfTheDefaultArm) {
  const Vector want = (Vector(3) << 65.869089899031479, 22.924211349240579, 4.1401236647959951).finished();
  const Vector got = make("simbody", model("arm3"))->inverse_dynamics(kQ, kQd, kQdd);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], kContractTol) << "tau" << i + 1;
  RecordProperty("max_abs", std::to_string(max_abs(got - want)));
}

TEST(SimbodyContract, TorquesOfArm3d) {
  const Vector want = (Vector(3) << 8.447160151150133, 19.626820806346117, 0.0012020188654464081).finished();
  const Vector got = make("simbody", model("arm3d"))->inverse_dynamics(kQ, kQd, kQdd);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], kContractTol) << "tau" << i + 1;
  RecordProperty("max_abs", std::to_string(max_abs(got - want)));
}

// crossdyn's Newton–Euler with the interface of analytic::Lagrangian.
struct NewtonEulerReference {
  explicit NewtonEulerReference(const Arm& a) : arm(a), ne(a) {}
  Vector inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) const {
    return ne.inverse(q, qd, qdd);
  }
  Vector forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) const {
    return ne.forward(q, qd, tau);
  }
  Matrix mass_matrix(const Vector& q) const { return ne.mass_matrix(q); }
  Vector bias(const Vector& q, const Vector& qd) const {
    Vector d(arm.dof());
    for (int i = 0; i < arm.dof(); ++i) d[i] = arm.links[i].damping * qd[i];
    return ne.bias_and_damping(q, qd) - d;
  }
  Energy energy(const Vector& q, const Vector& qd) const { return analytic::link_energy(arm, q, qd); }
  Arm arm;
  analytic::NewtonEulerT<double> ne;
};

// Everything Simbody computes natively, against one reference, on random
// states: angles anywhere, rates to 3 rad/s, accelerations to 10 rad/s².
template <class Reference>
void compare_everything(const Arm& arm, const Reference& ref) {
  const analytic::Lagrangian kinematics(arm);
  auto engine = make("simbody", arm);
  States states(arm.dof());
  double tau_err = 0, tau_rel = 0, qdd_err = 0, m_err = 0, b_err = 0, e_err = 0, tip_err = 0, j_err = 0;
  for (int k = 0; k < 100; ++k) {
    const Vector q = states.next(3.14), qd = states.next(3.0), qdd = states.next(10.0);
    const Vector tau = ref.inverse_dynamics(q, qd, qdd);
    const double d = max_abs(engine->inverse_dynamics(q, qd, qdd) - tau);
    tau_err = std::max(tau_err, d);
    tau_rel = std::max(tau_rel, d / std::max(1.0, max_abs(tau)));
    qdd_err = std::max(qdd_err, max_abs(engine->forward_dynamics(q, qd, tau) - qdd));
    m_err = std::max(m_err, max_abs(engine->mass_matrix(q) - ref.mass_matrix(q)));
    b_err = std::max(b_err, max_abs(engine->bias(q, qd) - ref.bias(q, qd)));
    engine->set_state(q, qd);
    const Energy e = engine->energy(), r = ref.energy(q, qd);
    e_err = std::max({e_err, std::abs(e.kinetic - r.kinetic), std::abs(e.potential - r.potential)});
    tip_err = std::max(tip_err, max_abs(engine->tip_position(q) - kinematics.tip_position(q)));
    j_err = std::max(j_err, max_abs(engine->tip_jacobian(q) - kinematics.tip_jacobian(q)));
  }
  EXPECT_LT(tau_err, kTorqueTol);
  EXPECT_LT(qdd_err, kAccelerationTol);
  EXPECT_LT(m_err, kMassTol);
  EXPECT_LT(b_err, kTorqueTol);
  EXPECT_LT(e_err, kEnergyTol);
  EXPECT_LT(tip_err, kTipTol);
  EXPECT_LT(j_err, kTipTol);
  ::testing::Test::RecordProperty("tau_max_abs", std::to_string(tau_err));
  ::testing::Test::RecordProperty("qdd_max_abs", std::to_string(qdd_err));
  std::printf("%s: tau %.2e (%.1e relative) qdd %.2e M %.2e bias %.2e energy %.2e tip %.2e J %.2e\n",
              arm.name.c_str(), tau_err, tau_rel, qdd_err, m_err, b_err, e_err, tip_err, j_err);
}

TEST(SimbodyVsAnalytic, PlanarArms) {
  for (const char* name : {"arm3", "arm2", "arm3_damped"}) {
    SCOPED_TRACE(name);
    const Arm arm = model(name);
    compare_everything(arm, analytic::Lagrangian(arm));
  }
}

TEST(SimbodyVsAnalytic, SpatialArms) {
  for (const Arm& arm : {model("arm3d"), model("arm4_oblique"), oblique_damped_arm()}) {
    SCOPED_TRACE(arm.name);
    compare_everything(arm, analytic::Lagrangian(arm));
  }
}

TEST(SimbodyVsNewtonEuler, SpatialArms) {
  for (const Arm& arm : {model("arm3d"), model("arm4_oblique"), oblique_damped_arm()}) {
    SCOPED_TRACE(arm.name);
    compare_everything(arm, NewtonEulerReference(arm));
  }
}

// Simbody's gravitational potential has the contract's zero and sign:
// U = 0 with the arm level at the base height, U = energy_scale pointing
// straight up, -energy_scale straight down.
TEST(SimbodyEnergy, PotentialZeroAndSign) {
  const Arm arm = model("arm3");
  auto engine = make("simbody", arm);
  const Vector zero = Vector::Zero(3);
  engine->set_state(zero, zero);
  EXPECT_NEAR(engine->energy().potential, 0.0, 1e-15);
  EXPECT_EQ(engine->energy().kinetic, 0.0);
  engine->set_state((Vector(3) << M_PI / 2, 0, 0).finished(), zero);
  EXPECT_NEAR(engine->energy().potential, arm.energy_scale(), 1e-12);
  engine->set_state((Vector(3) << -M_PI / 2, 0, 0).finished(), zero);
  EXPECT_NEAR(engine->energy().potential, -arm.energy_scale(), 1e-12);
}

// Queries on a moving engine change neither its state nor its next steps.
TEST(SimbodyQueries, LeaveTheSteppingStateAlone) {
  for (const char* variant : {"euler", "rkm", "rkm-adaptive"}) {
    SCOPED_TRACE(variant);
    const Arm arm = model("arm3_damped");
    auto quiet = make(std::string("simbody:") + variant, arm, 1e-3);
    auto asked = make(std::string("simbody:") + variant, arm, 1e-3);
    const Vector q0 = (Vector(3) << 0.3, -0.2, 0.1).finished(), qd0 = (Vector(3) << 0.5, 0, -1).finished();
    const Vector tau = (Vector(3) << 1.0, -0.5, 0.25).finished();
    quiet->set_state(q0, qd0);
    asked->set_state(q0, qd0);
    States states(3, 5);
    for (int k = 0; k < 50; ++k) {
      quiet->step(tau);
      asked->step(tau);
      const Vector x = states.next(3), v = states.next(3), a = states.next(5);
      asked->inverse_dynamics(x, v, a);
      asked->forward_dynamics(x, v, a);
      asked->mass_matrix(x);
      asked->bias(x, v);
      asked->energy();
      asked->tip_position(x);
      asked->tip_jacobian(x);
      ASSERT_EQ(asked->q(), quiet->q()) << "step " << k;
      ASSERT_EQ(asked->qd(), quiet->qd()) << "step " << k;
    }
  }
}

TEST(SimbodyErrors, BadVariantsAndOptionsAreInputErrors) {
  const Arm arm = model("arm3");
  EXPECT_THROW(make("simbody:rk45", arm), InputError);
  EXPECT_THROW(make("simbody:rkm-adaptive", arm, 1e-3, {{"accuracy", "0"}}), InputError);
  EXPECT_THROW(make("simbody:rkm-adaptive", arm, 1e-3, {{"accuracy", "2"}}), InputError);
  EXPECT_THROW(make("simbody:rkm-adaptive", arm, 1e-3, {{"accuracy", "tight"}}), InputError);
  EXPECT_THROW(make("simbody:rkm-adaptive", arm, 1e-3, {{"substeps", "0"}}), InputError);
  EXPECT_THROW(make("simbody:rkm-adaptive", arm, 1e-3, {{"acuracy", "1e-9"}}), InputError);
  // A fixed-step Runge-Kutta ignores accuracy, so it is refused, not ignored.
  EXPECT_THROW(make("simbody:rkm", arm, 1e-3, {{"accuracy", "1e-9"}}), InputError);
  EXPECT_NO_THROW(make("simbody:verlet", arm, 1e-3, {{"accuracy", "1e-9"}}));
}

// A step that blows up is an EngineError naming Simbody, never a crash, a
// NaN passed off as a state, or text on stdout.
TEST(SimbodyErrors, ADivergingStepIsAnEngineError) {
  for (const char* variant : {"euler", "rk3", "rkm-adaptive"}) {
    SCOPED_TRACE(variant);
    ::testing::internal::CaptureStdout();
    auto engine = make(std::string("simbody:") + variant, model("arm3"), 1e-2);
    engine->set_state(Vector::Zero(3), Vector::Zero(3));
    bool threw = false;
    try {
      for (int k = 0; k < 100; ++k) engine->step(Vector::Constant(3, 1e300));
    } catch (const EngineError& e) {
      threw = true;
      EXPECT_EQ(std::string(e.what()).rfind("simbody: ", 0), 0u) << e.what();
    }
    EXPECT_TRUE(threw);
    EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  }
}

TEST(SimbodyInfo, VersionFromTheLibrary) {
  const EngineInfo i = make("simbody", model("arm3"))->info();
  EXPECT_EQ(i.version_source, "library");
  EXPECT_EQ(i.version.rfind("3.7", 0), 0u) << i.version;
  EXPECT_EQ(i.precision, "float64");
  EXPECT_EQ(i.coordinates, "reduced");
  EXPECT_EQ(i.id(), "simbody:rkm-adaptive");  // the documented default
}

}  // namespace
}  // namespace crossdyn::test
