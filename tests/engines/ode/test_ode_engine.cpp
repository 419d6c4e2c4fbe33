// Tests of the ODE adapter (adapters/ode), loaded as a plugin through the
// registry exactly as the CLI loads it.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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

TEST(OdeEngine, StateRoundTrip) {
  for (const char* id : {"ode:step", "ode:quickstep"}) {
    auto e = make(id, arm3());
    for (const auto& [q, qd] : {std::pair{Vector{{0.3, -0.2, 0.1}}, Vector{{0.5, -0.7, 0.9}}},
                                std::pair{Vector{{4.0, -3.5, 2.9}}, Vector{{-12.0, 3.0, 25.0}}},
                                std::pair{Vector{{-7.0, 0.0, 3.14159}}, Vector{{0.0, 0.0, 0.0}}}}) {
      e->set_state(q, qd);
      EXPECT_LT((e->q() - q).cwiseAbs().maxCoeff(), 1e-12) << id << " q " << q.transpose();
      EXPECT_LT((e->qd() - qd).cwiseAbs().maxCoeff(), 1e-12) << id << " qd " << qd.transpose();
      EXPECT_LT(e->joint_separation(), 1e-14);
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
  EXPECT_NEAR(a.kinetic, b.kinetic, 1e-12 * arm.energy_scale());
  EXPECT_NEAR(a.potential, b.potential, 1e-12 * arm.energy_scale());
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

// From rest the velocity-level step is v1 = dt * qdd(q0) to first order
// (centripetal terms vanish at qd = 0), so qd/dt after one step is the
// analytic acceleration up to O(dt) and the CFM bias.
TEST(OdeEngine, OneStepFromRestMatchesAnalyticAcceleration) {
  const Arm arm = arm3();
  auto ref = make("analytic", arm);
  const Vector q0{{0.3, -0.2, 0.1}};
  const Vector tau{{2.0, -1.0, 0.5}};
  const Vector qdd = ref->forward_dynamics(q0, Vector::Zero(3), tau);
  for (const char* id : {"ode:step", "ode:quickstep"}) {
    for (double dt : {1e-3, 1e-4}) {
      auto e =
          make(id, arm, dt,
               std::string(id) == "ode:quickstep" ? std::map<std::string, std::string>{{"iterations", "200"}}
                                                  : std::map<std::string, std::string>{});
      e->set_state(q0, Vector::Zero(3));
      e->step(tau);
      const Vector a = e->qd() / dt;
      const double err = (a - qdd).cwiseAbs().maxCoeff() / qdd.cwiseAbs().maxCoeff();
      std::printf("%s dt=%g: one-step qd/dt vs analytic qdd, relative error %.3g\n", id, dt, err);
      EXPECT_LT(err, 1e-3) << id << " dt " << dt << " ode " << a.transpose() << " ref " << qdd.transpose();
      EXPECT_LT((e->q() - q0 - dt * e->qd()).cwiseAbs().maxCoeff(), 1e-6 * dt);  // semi-implicit Euler
    }
  }
  // The error above is CFM's bias (about CFM/dt relative): it grows as dt
  // shrinks. With cfm=0 the exact LCP of dWorldStep leaves rounding only
  // (and ERP acting on rounding-level anchor gaps, amplified by 1/dt^2).
  for (double dt : {1e-3, 1e-4}) {
    auto e = make("ode:step", arm, dt, {{"cfm", "0"}});
    e->set_state(q0, Vector::Zero(3));
    e->step(tau);
    const double err = (e->qd() / dt - qdd).cwiseAbs().maxCoeff() / qdd.cwiseAbs().maxCoeff();
    std::printf("ode:step cfm=0 dt=%g: relative error %.3g\n", dt, err);
    EXPECT_LT(err, 1e-9);
  }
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
  EXPECT_NEAR(e->qd()[0], 1.0 - dt * 0.3 / inertia, 1e-7);
  EXPECT_NE(find_setting(e->info(), "joint_damping")->value.find("-d*qd"), std::string::npos);
}

TEST(OdeEngine, AnglesAreUnwrapped) {
  Arm arm = arm3();
  arm.gravity = {0.0, 0.0, 0.0};
  auto e = make("ode", arm, 1e-3);
  e->set_state(Vector::Zero(3), Vector{{10.0, 0.0, 0.0}});  // rigid spin
  for (int k = 0; k < 1000; ++k) e->step(Vector::Zero(3));
  // Past 3 turns' worth of wrap-around; ODE's rigid spin loses about 5e-4 of
  // its angle over this second (linear position update, ERP correction).
  EXPECT_NEAR(e->q()[0], 10.0, 0.02);
  EXPECT_NEAR(e->q()[1], 0.0, 1e-3);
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
  EXPECT_LT(worst, 1e-3);  // 2.5e-4 m measured
  EXPECT_GT(worst, 0.0);   // maximal coordinates: the gap is real, if small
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
  EXPECT_LT(fine, 1e-3);
  EXPECT_GT(coarse / fine, 5.0);
  EXPECT_LT(coarse / fine, 20.0);
}

TEST(OdeFigures, EnergyDriftAndSeparationOver10s) {
  const Arm arm = arm3();
  const double scale = arm.energy_scale();
  struct Case {
    const char* id;
    int iterations;
  };
  for (const Case& c : {Case{"ode:step", 0}, Case{"ode:quickstep", 20}, Case{"ode:quickstep", 100}}) {
    for (double dt : {1e-3, 1e-4}) {
      std::map<std::string, std::string> options;
      if (c.iterations) options["iterations"] = std::to_string(c.iterations);
      auto e = make(c.id, arm, dt, options);
      e->set_state(Vector{{0.3, -0.2, 0.1}}, Vector::Zero(3));
      const double e0 = e->energy().total();
      double drift = 0.0, gap = 0.0;
      const long steps = std::lround(10.0 / dt);
      for (long k = 1; k <= steps; ++k) {
        e->step(Vector::Zero(3));
        drift = std::max(drift, std::abs(e->energy().total() - e0) / scale);
        gap = std::max(gap, e->joint_separation());
      }
      std::printf("%-14s iterations=%-3d dt=%g: 10 s max |E-E0|/scale %.3g, largest anchor gap %.3g m\n",
                  c.id, c.iterations, dt, drift, gap);
      EXPECT_LT(drift, 0.5);
      EXPECT_LT(gap, 1e-2);
    }
  }
}

}  // namespace
}  // namespace crossdyn
