// Tests of the ODE adapter (adapters/ode), loaded as a plugin through the
// registry exactly as the CLI loads it.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "analytic/lagrangian.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn {
namespace {

using Vector = Eigen::VectorXd;

Arm arm3() { return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml"); }

std::unique_ptr<Engine> make(const std::string& id, const Arm& arm, double dt = 1e-3,
                             std::map<std::string, std::string> options = {}) {
  EngineConfig config;
  config.dt = dt;
  config.options = std::move(options);
  return Registry::instance().create(EngineId::parse(id), arm, config);
}

const Setting* find_setting(const EngineInfo& info, const std::string& name) {
  for (const Setting& s : info.settings)
    if (s.name == name) return &s;
  return nullptr;
}

TEST(OdeEngine, InfoAndCapabilities) {
  auto e = make("ode", arm3());
  const EngineInfo i = e->info();
  EXPECT_EQ(i.id(), "ode:step");
  EXPECT_EQ(i.version, dODE_VERSION);
  EXPECT_EQ(i.precision, "float64");
  EXPECT_EQ(i.coordinates, "maximal");
  EXPECT_EQ(i.integrator_order, 1);
  const Setting* erp = find_setting(i, "erp");
  const Setting* cfm = find_setting(i, "cfm");
  ASSERT_TRUE(erp && cfm);
  EXPECT_EQ(erp->value, "0.2");
  EXPECT_EQ(erp->engine_default, "0.2");
  EXPECT_EQ(cfm->value, "1e-10");
  EXPECT_EQ(cfm->engine_default, "1e-10");
  EXPECT_EQ(find_setting(i, "iterations"), nullptr);  // step has no iterations
  const Setting* gravity = find_setting(i, "gravity");
  ASSERT_TRUE(gravity);
  EXPECT_TRUE(gravity->overridden());  // ODE's default gravity is zero

  const Capabilities c = e->capabilities();
  EXPECT_FALSE(c.inverse_dynamics.offered());
  EXPECT_FALSE(c.forward_dynamics.offered());
  EXPECT_FALSE(c.mass_matrix.offered());
  EXPECT_FALSE(c.bias.offered());
  EXPECT_NE(c.inverse_dynamics.how.find("velocity level"), std::string::npos);
  EXPECT_EQ(c.energy.support, Support::native);
  EXPECT_NE(c.energy.how.find("body states"), std::string::npos);
  EXPECT_EQ(c.joint_separation.support, Support::native);
  EXPECT_THROW(e->inverse_dynamics(Vector::Zero(3), Vector::Zero(3), Vector::Zero(3)), Unsupported);

  auto quick = make("ode:quickstep", arm3(), 1e-3, {{"iterations", "100"}, {"erp", "0.5"}});
  const EngineInfo qi = quick->info();
  const Setting* it = find_setting(qi, "iterations");
  ASSERT_TRUE(it);
  EXPECT_EQ(it->value, "100");
  EXPECT_EQ(it->engine_default, "20");
  const Setting* w = find_setting(qi, "sor_w");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->engine_default, "1.3");
  EXPECT_TRUE(find_setting(qi, "erp")->overridden());
}

TEST(OdeEngine, RejectsBadOptions) {
  EXPECT_THROW(make("ode", arm3(), 1e-3, {{"erp_typo", "0.1"}}), InputError);
  EXPECT_THROW(make("ode:step", arm3(), 1e-3, {{"iterations", "50"}}), InputError);
  EXPECT_THROW(make("ode:quickstep", arm3(), 1e-3, {{"iterations", "0"}}), InputError);
  EXPECT_THROW(make("ode", arm3(), 1e-3, {{"erp", "1.5"}}), InputError);
  EXPECT_THROW(make("ode", arm3(), 1e-3, {{"cfm", "-1"}}), InputError);
  EXPECT_THROW(make("ode:rk4", arm3()), InputError);
}

// Poses written and read back: round-off of a few trigonometric round trips
// per link (measured: q 4.4e-16 rad, qd 0, anchor gap 2.5e-16 m).
TEST(OdeEngine, StateRoundTrip) {
  for (const char* id : {"ode:step", "ode:quickstep"}) {
    auto e = make(id, arm3());
    for (const auto& [q, qd] : {std::pair{Vector{{0.3, -0.2, 0.1}}, Vector{{0.5, -0.7, 0.9}}},
                                std::pair{Vector{{4.0, -3.5, 2.9}}, Vector{{-12.0, 3.0, 25.0}}},
                                std::pair{Vector{{-7.0, 0.0, 3.14159}}, Vector{{0.0, 0.0, 0.0}}}}) {
      e->set_state(q, qd);
      EXPECT_LT((e->q() - q).cwiseAbs().maxCoeff(), 5e-14) << id << " q " << q.transpose();  // 110x
      EXPECT_LT((e->qd() - qd).cwiseAbs().maxCoeff(), 5e-14)
          << id << " qd " << qd.transpose();    // 14 ulp of 25
      EXPECT_LT(e->joint_separation(), 1e-14);  // 40x
    }
  }
}

// Energy from the posed bodies equals the analytic energy of the same joint
// state: a check that set_state places and moves every body consistently.
TEST(OdeEngine, PosedEnergyMatchesAnalytic) {
  const Arm arm = arm3();
  auto ode = make("ode", arm);
  auto ref = make("analytic", arm);
  const Vector q{{0.4, -1.1, 2.0}}, qd{{1.5, -0.5, 3.0}};
  ode->set_state(q, qd);
  ref->set_state(q, qd);
  const Energy a = ode->energy(), b = ref->energy();
  // Round-off: measured 0 here, 4.4e-16 of energy_scale on the conformance
  // suite's random states.
  EXPECT_NEAR(a.kinetic, b.kinetic, 5e-14 * arm.energy_scale());
  EXPECT_NEAR(a.potential, b.potential, 5e-14 * arm.energy_scale());
}

TEST(OdeEngine, SignConventions) {
  Arm arm = arm3();
  arm.gravity = {0.0, 0.0, 0.0};
  for (int j = 0; j < 3; ++j) {
    auto e = make("ode", arm);
    e->set_state(Vector::Zero(3), Vector::Zero(3));
    Vector tau = Vector::Zero(3);
    tau[j] = 1.0;
    for (int k = 0; k < 10; ++k) e->step(tau);
    EXPECT_GT(e->qd()[j], 0.0) << "joint " << j + 1;
    EXPECT_GT(e->q()[j], 0.0) << "joint " << j + 1;
  }
  // Gravity pulls a horizontal arm down: clockwise, negative qd1.
  auto e = make("ode", arm3());
  e->set_state(Vector::Zero(3), Vector::Zero(3));
  e->step(Vector::Zero(3));
  EXPECT_LT(e->qd()[0], 0.0);
}

// From rest the velocity-level step is v1 = dt * qdd(q0) (centripetal
// terms vanish at qd = 0), so qd/dt after one step is the analytic
// acceleration up to CFM's bias: the constraint forces come out too small
// by a relative ~CFM/dt (measured 0.684 CFM/dt at dt = 1e-3 and 1e-4, both
// steppers; quickstep with 200 iterations).
double one_step_error(const std::string& id, const Arm& arm, double dt,
                      std::map<std::string, std::string> options = {}) {
  const analytic::Lagrangian nominal(arm3());
  const Vector q0{{0.3, -0.2, 0.1}}, tau{{2.0, -1.0, 0.5}};
  const Vector qdd = nominal.forward_dynamics(q0, Vector::Zero(3), tau);
  if (id == "ode:quickstep") options["iterations"] = "200";
  auto e = make(id, arm, dt, options);
  e->set_state(q0, Vector::Zero(3));
  e->step(tau);
  // Semi-implicit Euler: q1 = q0 + dt qd1, up to reading the angle back
  // from the body rotations (measured 1.0e-15 rad; 1e-13 is 100x).
  EXPECT_LT((e->q() - q0 - dt * e->qd()).cwiseAbs().maxCoeff(), 1e-13) << id << " dt " << dt;
  return (e->qd() / dt - qdd).cwiseAbs().maxCoeff() / qdd.cwiseAbs().maxCoeff();
}

constexpr double kOdeCfm = 1e-10;  // dWorldSetCFM default

TEST(OdeEngine, OneStepFromRestMatchesAnalyticAcceleration) {
  const Arm arm = arm3();
  for (const char* id : {"ode:step", "ode:quickstep"}) {
    for (double dt : {1e-3, 1e-4}) {
      const double err = one_step_error(id, arm, dt);
      std::printf("%s dt=%g: one-step qd/dt vs analytic qdd, relative error %.3g = %.3g CFM/dt\n", id, dt,
                  err, err * dt / kOdeCfm);
      EXPECT_LT(err, 2.0 * kOdeCfm / dt) << id << " dt " << dt;  // CFM's bias: 2.9x measured
    }
  }
  // With cfm=0 the exact LCP of dWorldStep leaves ERP acting on the
  // rounding-level anchor gaps of the posed bodies, a velocity correction
  // amplified by 1/dt² (measured 6.5e-19/dt²: 6.5e-13 at 1e-3, 6.5e-11 at
  // 1e-4); with erp=0 too, round-off only (measured 8.2e-16).
  for (double dt : {1e-3, 1e-4}) {
    const double err = one_step_error("ode:step", arm, dt, {{"cfm", "0"}});
    const double exact = one_step_error("ode:step", arm, dt, {{"cfm", "0"}, {"erp", "0"}});
    std::printf("ode:step dt=%g: cfm=0 relative error %.3g (%.3g /dt^2), cfm=erp=0 %.3g\n", dt, err,
                err * dt * dt, exact);
    EXPECT_LT(err, 1e-17 / (dt * dt));  // 15x the measured 1/dt² coefficient
    EXPECT_LT(exact, 1e-13);            // round-off: 120x
  }
}

// What those bounds can see: a gravity error in the engine's arm alone.
// 1e-6 of g moves qdd by 4.1e-7 relative here, twice the default-CFM bound
// at dt = 1e-3; with cfm = erp = 0, 1e-9 of g (4e-10) is 4000x the bound.
TEST(OdeEngine, OneStepFromRestSeesSmallGravityErrors) {
  auto scaled = [](double eps) {
    Arm a = arm3();
    for (double& g : a.gravity) g *= 1.0 + eps;
    return a;
  };
  const double dt = 1e-3;
  const double with_cfm = one_step_error("ode:step", scaled(1e-6), dt);
  const double exact = one_step_error("ode:step", scaled(1e-9), dt, {{"cfm", "0"}, {"erp", "0"}});
  std::printf(
      "ode:step dt=1e-3, g off by 1e-6: %.3g (bound %.3g); cfm=erp=0, g off by 1e-9: %.3g (bound 1e-13)\n",
      with_cfm, 2.0 * kOdeCfm / dt, exact);
  EXPECT_GT(with_cfm, 2.0 * kOdeCfm / dt);
  EXPECT_GT(exact, 1e-13);
}

TEST(OdeEngine, JointDampingIsAppliedAsHingeTorque) {
  Arm arm;
  arm.name = "one";
  arm.gravity = {0.0, 0.0, 0.0};
  arm.links = {Link{1.0, 0.05, 0.05, 2.0, 0.3}};
  const double inertia = arm.links[0].izz() + 2.0 * 0.25;  // about the joint
  const double dt = 1e-3;
  auto e = make("ode", arm, dt);
  e->set_state(Vector{{0.0}}, Vector{{1.0}});
  e->step(Vector::Zero(1));
  // Explicit: qd1 = qd0 - dt d qd0 / I. Measured -6.7e-11 off (CFM's bias on
  // the hinge's reaction); an implicit treatment, qd0 / (1 + dt d / I), would
  // be 2.0e-7 away.
  EXPECT_NEAR(e->qd()[0], 1.0 - dt * 0.3 / inertia, 2e-10);
  EXPECT_NE(find_setting(e->info(), "joint_damping")->value.find("-d*qd"), std::string::npos);
}

TEST(OdeEngine, AnglesAreUnwrapped) {
  Arm arm = arm3();
  arm.gravity = {0.0, 0.0, 0.0};
  auto e = make("ode", arm, 1e-3);
  e->set_state(Vector::Zero(3), Vector{{10.0, 0.0, 0.0}});  // rigid spin
  for (int k = 0; k < 1000; ++k) e->step(Vector::Zero(3));
  // Past 3 turns' worth of wrap-around; ODE's rigid spin loses 5.2e-4 of
  // its angle over this second (linear position update, ERP correction),
  // and the other joints open by 5.5e-7 and 1.1e-5 rad: bounds 3x those.
  std::printf("ode:step spinning at 10 rad/s for 1 s: q = %.10g %.3g %.3g\n", e->q()[0], e->q()[1],
              e->q()[2]);
  EXPECT_NEAR(e->q()[0], 10.0, 0.015);
  EXPECT_NEAR(e->q()[1], 0.0, 2e-6);
  EXPECT_NEAR(e->q()[2], 0.0, 3.5e-5);
}

// dWorldQuickStep shuffles constraints with ODE's process-wide generator;
// the adapter gives each engine its own seed, reset by set_state.
TEST(OdeEngine, QuickstepIsReproducible) {
  const Vector q0{{0.3, -0.2, 0.1}};
  auto a = make("ode:quickstep", arm3());
  auto b = make("ode:quickstep", arm3());
  a->set_state(q0, Vector::Zero(3));
  b->set_state(q0, Vector::Zero(3));
  for (int k = 0; k < 3000; ++k) {
    a->step(Vector::Zero(3));
    if (k % 3 == 0) dRandInt(1000);  // someone else uses the generator
    b->step(Vector::Zero(3));
  }
  EXPECT_EQ(a->q(), b->q());
  const Vector end = a->q();
  a->set_state(q0, Vector::Zero(3));
  for (int k = 0; k < 3000; ++k) a->step(Vector::Zero(3));
  EXPECT_EQ(a->q(), end);
}

TEST(OdeEngine, JointSeparationStaysSmall) {
  auto e = make("ode", arm3(), 1e-3);
  e->set_state(Vector{{0.3, -0.2, 0.1}}, Vector::Zero(3));
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    e->step(Vector::Zero(3));
    worst = std::max(worst, e->joint_separation());
  }
  std::printf("ode:step dt=1e-3, 2 s: largest anchor separation %.3g m\n", worst);
  EXPECT_LT(worst, 7.5e-4);  // 2.46e-4 m measured: 3x
  EXPECT_GT(worst, 0.0);     // maximal coordinates: the gap is real, if small
}

// ODE's checks reach crossdyn's handlers and come back as EngineError; the
// process survives and later engines work.
TEST(OdeEngine, OdeErrorsBecomeExceptions) {
  // Through the adapter: a negative mass trips ODE's dMassCheck (a debug
  // check, dUASSERT) inside dBodySetMass while the arm is built.
  Arm bad = arm3();
  bad.links[1].mass = -1.0;
  try {
    make("ode", bad);
    ADD_FAILURE() << "no exception";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("mass must be > 0"), std::string::npos) << e.what();
  }

  // Directly: the handlers are process-wide in libode, installed by the
  // first engine, and catch ODE's argument checks from any caller.
  auto ok = make("ode", arm3());
  dWorldID w = dWorldCreate();
  dBodyID b = dBodyCreate(w);
  dJointID j = dJointCreateHinge(w, nullptr);
  EXPECT_THROW(dJointAttach(j, b, b), EngineError);               // dUASSERT: body1 == body2
  EXPECT_THROW(dBodySetPosition(nullptr, 0, 0, 0), EngineError);  // dAASSERT
  EXPECT_THROW(dWorldStep(w, -1.0), EngineError);                 // dUASSERT: stepsize
  EXPECT_THROW(dError(42, "raised by the test %d", 7), EngineError);
  dWorldDestroy(w);

  // The earlier engine still steps.
  ok->set_state(Vector{{0.3, -0.2, 0.1}}, Vector::Zero(3));
  ok->step(Vector::Zero(3));
  EXPECT_TRUE(ok->q().allFinite());
}

// The figures of the adapter's report: joint error against the analytic
// reference at 0.5 s, energy drift over 10 s and the largest anchor gap.
double max_joint_error(const std::string& id, double dt) {
  const Arm arm = arm3();
  const Vector q0{{0.3, -0.2, 0.1}};
  auto e = make(id, arm, dt);
  auto ref = make("analytic", arm, 0.5);
  e->set_state(q0, Vector::Zero(3));
  ref->set_state(q0, Vector::Zero(3));
  const long steps = std::lround(0.5 / dt);
  for (long k = 0; k < steps; ++k) e->step(Vector::Zero(3));
  ref->step(Vector::Zero(3));
  return (e->q() - ref->q()).cwiseAbs().maxCoeff();
}

TEST(OdeFigures, JointErrorConvergesFirstOrder) {
  const double coarse = max_joint_error("ode:step", 1e-3);
  const double fine = max_joint_error("ode:step", 1e-4);
  std::printf("ode:step max |q - q_ref| at 0.5 s: dt=1e-3 %.3g rad, dt=1e-4 %.3g rad, ratio %.2f\n", coarse,
              fine, coarse / fine);
  EXPECT_LT(fine, 7.5e-4);  // truncation: 2.54e-4 rad measured, 3x
  // First order: 10x smaller dt, 10x smaller error (measured 9.89).
  EXPECT_GT(coarse / fine, 8.0);
  EXPECT_LT(coarse / fine, 12.5);
}

TEST(OdeFigures, EnergyDriftAndSeparationOver10s) {
  const Arm arm = arm3();
  const double scale = arm.energy_scale();
  // Truncation and constraint drift, bounded at 3x the measured figures.
  struct Case {
    const char* id;
    int iterations;
    double dt;
    double drift;  // measured max |E - E0| / energy_scale over 10 s
    double gap;    // measured largest anchor gap [m]
  };
  for (const Case& c :
       {Case{"ode:step", 0, 1e-3, 8.58e-3, 1.01e-3}, Case{"ode:step", 0, 1e-4, 1.52e-4, 9.27e-6},
        Case{"ode:quickstep", 20, 1e-3, 6.31e-3, 1.01e-3}, Case{"ode:quickstep", 20, 1e-4, 1.52e-4, 1.70e-5},
        Case{"ode:quickstep", 100, 1e-3, 8.58e-3, 1.01e-3},
        Case{"ode:quickstep", 100, 1e-4, 1.52e-4, 9.27e-6}}) {
    std::map<std::string, std::string> options;
    if (c.iterations) options["iterations"] = std::to_string(c.iterations);
    auto e = make(c.id, arm, c.dt, options);
    e->set_state(Vector{{0.3, -0.2, 0.1}}, Vector::Zero(3));
    const double e0 = e->energy().total();
    double drift = 0.0, gap = 0.0;
    const long steps = std::lround(10.0 / c.dt);
    for (long k = 1; k <= steps; ++k) {
      e->step(Vector::Zero(3));
      drift = std::max(drift, std::abs(e->energy().total() - e0) / scale);
      gap = std::max(gap, e->joint_separation());
    }
    std::printf("%-14s iterations=%-3d dt=%g: 10 s max |E-E0|/scale %.3g, largest anchor gap %.3g m\n", c.id,
                c.iterations, c.dt, drift, gap);
    EXPECT_LT(drift, 3.0 * c.drift) << c.id << " dt " << c.dt;
    EXPECT_LT(gap, 3.0 * c.gap) << c.id << " dt " << c.dt;
  }
}

// The conformance suite's one-step bound for maximal coordinates is set by
// Bullet's unconverged solver and cannot see a 0.1% gravity error
// (tests/conformance/tolerances.hpp). A trajectory does: 0.5 s from
// q0 = (0.3, -0.2, 0.1) at rest, dt = 1e-4, against analytic:euler on the
// nominal arm. The right arm stays within 8.54e-5 rad (the O(dt) difference
// between Euler on bodies and Euler on joints; bound 3x); g off by 0.1% puts
// it 1.3e-3 rad away. The analytic energy of the nominal arm along ODE's
// path drifts by 1.28e-4 of energy_scale (ODE's own Euler error; bound 3x)
// against 7.0e-4 with g off by +0.1% and 9.1e-4 with -0.1%.
struct PathError {
  double joints = 0.0;  // max |q - q_ref| [rad]
  double energy = 0.0;  // max |E_nominal(q, qd) - E_nominal(q0, 0)| / energy_scale
};

// energy = false skips the energy (the finer-step runs only need joints).
PathError path_error(const std::string& id, const Arm& arm, double dt, double duration, bool energy = true) {
  const Arm nominal = arm3();
  const analytic::Lagrangian model(nominal);
  const Vector q0{{0.3, -0.2, 0.1}}, zero = Vector::Zero(3);
  auto e = make(id, arm, dt);
  auto ref = make("analytic:euler", nominal, dt);
  e->set_state(q0, zero);
  ref->set_state(q0, zero);
  const double e0 = model.energy(q0, zero).total();
  PathError err;
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) {
    e->step(zero);
    ref->step(zero);
    err.joints = std::max(err.joints, (e->q() - ref->q()).cwiseAbs().maxCoeff());
    if (!energy) continue;
    err.energy =
        std::max(err.energy, std::abs(model.energy(e->q(), e->qd()).total() - e0) / nominal.energy_scale());
  }
  return err;
}

Arm with_gravity_scaled(double factor) {
  Arm a = arm3();
  for (double& g : a.gravity) g *= factor;
  return a;
}

TEST(OdeFigures, TrajectoryAndEnergyCatchATenthOfAPercentOfGravity) {
  const double joint_bound = 3.0 * 8.54e-5, energy_bound = 3.0 * 1.28e-4;
  for (const char* id : {"ode:step", "ode:quickstep"}) {
    const PathError right = path_error(id, arm3(), 1e-4, 0.5);
    const PathError heavy = path_error(id, with_gravity_scaled(1.001), 1e-4, 0.5);
    const PathError light = path_error(id, with_gravity_scaled(0.999), 1e-4, 0.5);
    std::printf(
        "%s, 0.5 s at dt 1e-4 vs analytic:euler: max |dq| %.3g rad (g +0.1%%: %.3g, -0.1%%: %.3g); "
        "energy drift %.3g (%.3g, %.3g)\n",
        id, right.joints, heavy.joints, light.joints, right.energy, heavy.energy, light.energy);
    EXPECT_LT(right.joints, joint_bound) << id;
    EXPECT_LT(right.energy, energy_bound) << id;
    for (const PathError& wrong : {heavy, light}) {
      EXPECT_GT(wrong.joints, joint_bound) << id;
      EXPECT_GT(wrong.energy, energy_bound) << id;
    }
  }
}

// A 0.1% mass error of link 2 moves the dt = 1e-4 path by only 2.4e-4 rad,
// inside the bound above; at dt = 1e-5 the right arm stays within 8.56e-6
// rad (bound 3x) and the wrong one is 1.6e-4 rad away.
TEST(OdeFigures, TrajectoryAtFinerStepCatchesATenthOfAPercentOfALinkMass) {
  Arm heavy = arm3();
  heavy.links[1].mass *= 1.001;
  const double right = path_error("ode:step", arm3(), 1e-5, 0.5, false).joints;
  const double wrong = path_error("ode:step", heavy, 1e-5, 0.5, false).joints;
  std::printf(
      "ode:step, 0.5 s at dt 1e-5 vs analytic:euler: max |dq| %.3g rad, link 2 mass +0.1%%: %.3g rad\n",
      right, wrong);
  EXPECT_LT(right, 3.0 * 8.56e-6);
  EXPECT_GT(wrong, 3.0 * 8.56e-6);
}

}  // namespace
}  // namespace crossdyn
