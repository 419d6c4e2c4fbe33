// The ODE adapter on spatial arms, state by state: poses written and read
// back, the signs of q, qd and tau for any axis, energy of the posed bodies,
// tip position and Jacobian. Each figure is printed; each bound says whether
// it is round-off (about 100x measured) and what was measured.
#include <gtest/gtest.h>

#include <cstdio>

#include "spatial_support.hpp"

namespace crossdyn::ode_test {
namespace {

constexpr const char* kVariants[] = {"ode:step", "ode:quickstep"};

// set_state then q(), qd(): ODE's hinge angle (body 1 relative to body 2
// about the hinge axis) and rate read back what the adapter posed.
TEST(OdeSpatial, StateRoundTrip) {
  std::mt19937_64 rng(11);
  std::vector<Arm> arms = {model("arm3d"), model("arm4_oblique")};
  for (int n : {2, 3, 5}) arms.push_back(random_spatial_arm(rng, n));
  double worst_q = 0.0, worst_qd = 0.0, worst_gap = 0.0;
  for (const Arm& arm : arms)
    for (const char* id : kVariants) {
      auto e = make(id, arm);
      for (int k = 0; k < 20; ++k) {
        const Vector q = testing::random_vector(rng, arm.dof(), 7.0);
        const Vector qd = testing::random_vector(rng, arm.dof(), 10.0);
        e->set_state(q, qd);
        const double dq = (e->q() - q).cwiseAbs().maxCoeff(), dqd = (e->qd() - qd).cwiseAbs().maxCoeff();
        worst_q = std::max(worst_q, dq);
        worst_qd = std::max(worst_qd, dqd);
        worst_gap = std::max(worst_gap, e->joint_separation());
        // Round-off of composing and reading back a few rotations: measured
        // below (printed); 1e-12 is the contract's round-trip bound and more
        // than 100x the worst measured.
        EXPECT_LT(dq, 1e-12) << arm.name << " " << id << " q " << q.transpose();
        EXPECT_LT(dqd, 1e-12) << arm.name << " " << id << " qd " << qd.transpose();
        EXPECT_LT(e->joint_separation(), 1e-14) << arm.name << " " << id;
      }
    }
  std::printf(
      "spatial round trip, %zu arms x 2 variants x 20 states: |dq| %.3g rad, |dqd| %.3g rad/s, gap %.3g m\n",
      arms.size(), worst_q, worst_qd, worst_gap);
}

// One step from rest with every joint torqued, zero gravity, cfm = erp = 0
// (dWorldStep's exact LCP, nothing else moving the bodies): qd/dt is the
// analytic acceleration M^-1 tau to round-off, joint by joint, so the sign
// of each of tau, qd and q agrees with the contract for any axis, including
// negative and oblique components, and each axis flipped.
//
// dt = 1e-5: ODE reads qd_i = z_i.(w_i - w_{i-1}) with the axis z_i of the
// stepped pose, while the velocity constraint held it along the axis before
// the step; the two differ by the body's rotation over the step, a relative
// O((dt |w|)^2) in qd (zero for planar arms, whose axes never turn). With
// these arms' light rolling links (|qdd| up to ~5e3 rad/s^2) that is 1e-12
// at dt = 1e-3, 1e-15 at dt = 1e-4 (measured on arm3d, seed 5).
TEST(OdeSpatial, SignsForAnyAxis) {
  std::mt19937_64 rng(5);
  std::vector<Arm> arms = {model("arm3d"), model("arm4_oblique")};
  for (int n : {2, 3, 4}) arms.push_back(random_spatial_arm(rng, n));
  const std::size_t named = arms.size();
  for (std::size_t a = 0; a < named; ++a) {  // every axis reversed
    Arm flipped = arms[a];
    for (Link& l : flipped.links)
      for (double& c : l.axis) c = -c;
    flipped.name += "-flipped";
    arms.push_back(flipped);
  }
  const double dt = 1e-5;
  double worst = 0.0;
  for (Arm arm : arms) {
    arm.gravity = {0.0, 0.0, 0.0};
    const Vector q0 = testing::random_vector(rng, arm.dof(), 2.0);
    const Vector tau = testing::random_vector(rng, arm.dof(), 3.0);
    const Vector qdd = analytic::newton_euler_forward(arm, q0, Vector::Zero(arm.dof()), tau);
    auto e = make("ode:step", arm, dt, {{"cfm", "0"}, {"erp", "0"}});
    e->set_state(q0, Vector::Zero(arm.dof()));
    e->step(tau);
    const double err = (e->qd() / dt - qdd).cwiseAbs().maxCoeff() / qdd.cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    EXPECT_LT(err, 5e-12) << arm.name << ": qd/dt " << (e->qd() / dt).transpose() << " vs "
                          << qdd.transpose();
    // Semi-implicit Euler: q1 = q0 + dt qd1 (round-off of the angle read back).
    EXPECT_LT((e->q() - q0 - dt * e->qd()).cwiseAbs().maxCoeff(), 1e-13) << arm.name;
    // A torque on joint j alone accelerates joint j positively
    // ((M^-1)_jj > 0): q_j and qd_j come out positive.
    for (int j = 0; j < arm.dof(); ++j) {
      Vector t = Vector::Zero(arm.dof());
      t[j] = 1.0;
      e->set_state(q0, Vector::Zero(arm.dof()));
      for (int k = 0; k < 10; ++k) e->step(t);
      EXPECT_GT(e->qd()[j], 0.0) << arm.name << " joint " << j + 1;
      EXPECT_GT(e->q()[j] - q0[j], 0.0) << arm.name << " joint " << j + 1;
    }
  }
  // Round-off: measured (printed) 4.2e-14 at worst; the bound is 120x.
  std::printf("signs: one step from rest, cfm=erp=0, %zu arms: worst |qd/dt - qdd|/|qdd| %.3g\n", arms.size(),
              worst);
}

// Energy of the posed bodies (T with the world inertia R I R^T and ODE's
// world-frame angular velocity) equals the analytic energy of the same
// joint state: analytic::link_energy (Newton–Euler link velocities) and the
// analytic adapter's (the Lagrangian's).
TEST(OdeSpatial, PosedEnergyMatchesAnalytic) {
  for (const char* name : {"arm3", "arm3d", "arm4_oblique"}) {
    std::mt19937_64 rng(3);
    const Arm arm = model(name);
    auto e = make("ode", arm);
    auto lagrangian = make("analytic", arm);
    double links = 0.0, adapter = 0.0;
    for (int k = 0; k < 50; ++k) {
      const Vector q = testing::random_vector(rng, arm.dof(), 3.14);
      const Vector qd = testing::random_vector(rng, arm.dof(), 3.0);
      e->set_state(q, qd);
      lagrangian->set_state(q, qd);
      const Energy a = e->energy(), b = analytic::link_energy(arm, q, qd), c = lagrangian->energy();
      links = std::max({links, std::abs(a.kinetic - b.kinetic), std::abs(a.potential - b.potential)});
      adapter = std::max({adapter, std::abs(a.kinetic - c.kinetic), std::abs(a.potential - c.potential)});
    }
    links /= arm.energy_scale();
    adapter /= arm.energy_scale();
    std::printf(
        "%s: posed energy, 50 random states: vs link_energy %.3g, vs analytic adapter %.3g of "
        "energy_scale\n",
        name, links, adapter);
    EXPECT_LT(links, 5e-14) << name;    // round-off: measured (printed) <= 4.2e-16, ~100x
    EXPECT_LT(adapter, 5e-14) << name;  // round-off, as above
  }
}

// Tip position and Jacobian against the contract's formula computed here
// with rotation matrices and against the analytic adapter's kinematics, and
// the Jacobian's linear rows against central differences of the engine's
// own tip position.
TEST(OdeSpatial, TipPositionAndJacobian) {
  std::mt19937_64 rng(17);
  for (const char* name : {"arm3", "arm3d", "arm4_oblique"}) {
    const Arm arm = model(name);
    auto e = make("ode", arm);
    const Capabilities c = e->capabilities();
    EXPECT_EQ(c.tip_position.support, Support::derived);
    EXPECT_EQ(c.tip_jacobian.support, Support::derived);
    EXPECT_NE(c.tip_jacobian.how.find("dJointGetHingeAxis"), std::string::npos);
    auto lagrangian = make("analytic", arm);  // the Lagrangian's forward kinematics
    double worst_p = 0.0, worst_J = 0.0, worst_fd = 0.0, worst_analytic = 0.0;
    for (int k = 0; k < 20; ++k) {
      const Vector q = testing::random_vector(rng, arm.dof(), 3.14);
      const ContractKinematics ref(arm, q);
      worst_p = std::max(worst_p, (e->tip_position(q) - ref.tip()).cwiseAbs().maxCoeff());
      const Matrix J = e->tip_jacobian(q);
      worst_J = std::max(worst_J, (J - ref.jacobian()).cwiseAbs().maxCoeff());
      worst_analytic =
          std::max(worst_analytic, (e->tip_position(q) - lagrangian->tip_position(q)).cwiseAbs().maxCoeff());
      worst_analytic = std::max(worst_analytic, (J - lagrangian->tip_jacobian(q)).cwiseAbs().maxCoeff());
      const double h =
          1e-5;  // central differences: truncation h^2 |p'''|/6 ~ 4e-11, round-off eps |p|/h ~ 5e-11
      for (int j = 0; j < arm.dof(); ++j) {
        Vector up = q, down = q;
        up[j] += h;
        down[j] -= h;
        const Eigen::Vector3d fd = (e->tip_position(up) - e->tip_position(down)) / (2.0 * h);
        worst_fd = std::max(worst_fd, (fd - J.col(j).head<3>()).cwiseAbs().maxCoeff());
      }
    }
    std::printf(
        "%s, 20 random q: tip vs contract %.3g m, Jacobian vs contract %.3g, linear rows vs central "
        "differences %.3g m/rad, both vs the analytic adapter %.3g\n",
        name, worst_p, worst_J, worst_fd, worst_analytic);
    EXPECT_LT(worst_p, 1e-13) << name;         // round-off: measured (printed) ~1e-15, ~100x
    EXPECT_LT(worst_analytic, 1e-13) << name;  // round-off, as the position
    EXPECT_LT(worst_J, 1e-13) << name;         // round-off, as the position
    EXPECT_LT(worst_fd, 2e-10) << name;  // truncation + cancellation of the quotient: 3x measured 6.6e-11
  }
}

// Queries pose a second world: they never move the stepping state.
TEST(OdeSpatial, TipQueriesLeaveTheStateAlone) {
  const Arm arm = model("arm3d");
  auto e = make("ode", arm, 1e-3);
  const Vector q0 = start_q(arm), qd0 = start_qd(arm);
  auto twin = make("ode", arm, 1e-3);
  e->set_state(q0, qd0);
  twin->set_state(q0, qd0);
  for (int k = 0; k < 100; ++k) {
    e->step(Vector::Zero(3));
    twin->step(Vector::Zero(3));
    e->tip_position(Vector::Constant(3, 0.1 * k));
    e->tip_jacobian(Vector::Constant(3, -0.1 * k));
  }
  EXPECT_EQ(e->q(), twin->q());
  EXPECT_EQ(e->qd(), twin->qd());
}

}  // namespace
}  // namespace crossdyn::ode_test
