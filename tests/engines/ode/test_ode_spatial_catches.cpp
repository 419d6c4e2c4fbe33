// The spatial checks can fail: ODE given a link whose width and height are
// swapped (Iyy <-> Izz in its dMassSetBoxTotal; Ixx and the kinematics are
// unchanged) is told apart from the analytic model of the true arm on
// arm3d, whose links have width != height, while on arm3 (width = height)
// the same swap changes nothing, to the last bit.
#include <gtest/gtest.h>

#include <cstdio>

#include "spatial_support.hpp"

namespace crossdyn::ode_test {
namespace {

Arm swapped(const Arm& arm, std::size_t link) {
  Arm a = arm;
  std::swap(a.links[link].width, a.links[link].height);
  return a;
}

// The worst |E_ode - link_energy| / energy_scale over 50 random states,
// ODE built from `engine_arm`, the analytic energy from `truth`.
double posed_energy_residual(const Arm& engine_arm, const Arm& truth) {
  std::mt19937_64 rng(3);
  auto e = make("ode", engine_arm);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const Vector q = testing::random_vector(rng, truth.dof(), 3.14);
    const Vector qd = testing::random_vector(rng, truth.dof(), 3.0);
    e->set_state(q, qd);
    const Energy a = e->energy(), b = analytic::link_energy(truth, q, qd);
    worst = std::max({worst, std::abs(a.kinetic - b.kinetic), std::abs(a.potential - b.potential)});
  }
  return worst / truth.energy_scale();
}

// One step from rest, dWorldStep with cfm = erp = 0 at dt = 1e-5, against
// newton_euler_forward of the true arm: relative max error of qd/dt. A
// torque on every joint, so every link's inertia enters.
double one_step_residual(const Arm& engine_arm, const Arm& truth) {
  const double dt = 1e-5;
  const Vector q0 = start_q(truth), zero = Vector::Zero(truth.dof());
  const Vector tau = Vector{{2.0, -1.0, 0.5}}.head(truth.dof());
  const Vector qdd = analytic::newton_euler_forward(truth, q0, zero, tau);
  auto e = make("ode:step", engine_arm, dt, {{"cfm", "0"}, {"erp", "0"}});
  e->set_state(q0, zero);
  e->step(tau);
  return (e->qd() / dt - qdd).cwiseAbs().maxCoeff() / qdd.cwiseAbs().maxCoeff();
}

// Bounds of the passing checks (test_ode_spatial_state.cpp and
// test_ode_spatial_figures.cpp): posed energy 5e-14 of energy_scale, one
// step from rest (cfm = erp = 0, dt 1e-5) 1e-12.
constexpr double kEnergyBound = 5e-14, kOneStepBound = 1e-12;

TEST(OdeSpatialCatches, SwappedWidthAndHeightShowOnArm3dOnly) {
  const Arm arm3d = model("arm3d"), arm3 = model("arm3");
  const double energy_right = posed_energy_residual(arm3d, arm3d),
               step_right = one_step_residual(arm3d, arm3d);
  std::printf("arm3d right: posed energy %.3g, one step %.3g\n", energy_right, step_right);
  EXPECT_LT(energy_right, kEnergyBound);
  EXPECT_LT(step_right, kOneStepBound);
  for (std::size_t link = 0; link < 3; ++link) {
    const double energy = posed_energy_residual(swapped(arm3d, link), arm3d);
    const double step = one_step_residual(swapped(arm3d, link), arm3d);
    const double energy3 = posed_energy_residual(swapped(arm3, link), arm3);
    const double step3 = one_step_residual(swapped(arm3, link), arm3);
    std::printf(
        "link %zu width<->height: arm3d posed energy %.3g (bound %.1g), one step %.3g (bound %.1g); "
        "arm3 %.3g, %.3g (unswapped %.3g, %.3g)\n",
        link + 1, energy, kEnergyBound, step, kOneStepBound, energy3, step3,
        posed_energy_residual(arm3, arm3), one_step_residual(arm3, arm3));
    // Measured (printed): posed energy 2e-5..1.1e-4 (4e8-2e9 times its
    // bound), one step 3.6e-8..3e-6 (4e4-3e6 times): each check alone
    // catches the swap on every link.
    EXPECT_GT(energy, 100.0 * kEnergyBound) << "link " << link + 1;
    EXPECT_GT(step, 100.0 * kOneStepBound) << "link " << link + 1;
    // arm3's links are square in section: the swap is the identity.
    EXPECT_EQ(energy3, posed_energy_residual(arm3, arm3)) << "link " << link + 1;
    EXPECT_EQ(step3, one_step_residual(arm3, arm3)) << "link " << link + 1;
  }
}

}  // namespace
}  // namespace crossdyn::ode_test
