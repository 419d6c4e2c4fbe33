// The ODE adapter's figures on spatial arms (models/arm3d.yaml,
// models/arm4_oblique.yaml): one step from rest against the analytic
// acceleration, first-order convergence of both steppers, energy drift and
// joint separation over 10 s, and what ODE's gyroscopic mode changes. Every
// figure is printed by the test that bounds it (docs/engines.md quotes
// them); truncation-type bounds are 2-3x the measured figure.
#include <gtest/gtest.h>

#include <cstdio>

#include "spatial_support.hpp"

namespace crossdyn::ode_test {
namespace {

constexpr double kOdeCfm = 1e-10;  // dWorldSetCFM default

// From rest the velocity-level step gives qd1 = dt qdd(q0) (no velocity, so
// no gyroscopic or centripetal terms), up to CFM's bias: the constraint
// forces come out too small by c CFM/dt relative, as on the planar arm
// (test_ode_engine.cpp: c = 0.684 on arm3). c depends on the arm.
double one_step_error(const std::string& id, const Arm& arm, double dt,
                      std::map<std::string, std::string> options = {}) {
  const Vector q0 = start_q(arm), zero = Vector::Zero(arm.dof());
  const Vector tau = Vector{{2.0, -1.0, 0.5, 0.3}}.head(arm.dof());
  const Vector qdd = analytic::newton_euler_forward(arm, q0, zero, tau);
  auto e = make(id, arm, dt, std::move(options));
  e->set_state(q0, zero);
  e->step(tau);
  return (e->qd() / dt - qdd).cwiseAbs().maxCoeff() / qdd.cwiseAbs().maxCoeff();
}

TEST(OdeSpatialFigures, OneStepFromRestMatchesAnalyticAcceleration) {
  struct Case {
    const char* model;
    // Measured relative error x dt / CFM, the same at dt 1e-3 and 1e-4:
    // 0.0526 on arm3d (whose max |qdd| is the light roll link's
    // 1154 rad/s²), 5.15 on arm4_oblique.
    double cfm_coefficient;
  };
  for (const Case& c : {Case{"arm3d", 0.0526}, Case{"arm4_oblique", 5.15}}) {
    const Arm arm = model(c.model);
    for (double dt : {1e-3, 1e-4}) {
      const double err = one_step_error("ode:step", arm, dt);
      std::printf(
          "%s ode:step dt=%g: one-step qd/dt vs newton_euler_forward, relative error %.3g = %.3g CFM/dt\n",
          c.model, dt, err, err * dt / kOdeCfm);
      // CFM's bias, within 2x of the measured coefficient either way: that
      // it scales as 1/dt shows it is the bias and nothing else.
      EXPECT_LT(err, 2.0 * c.cfm_coefficient * kOdeCfm / dt) << c.model << " dt " << dt;
      EXPECT_GT(err, 0.5 * c.cfm_coefficient * kOdeCfm / dt) << c.model << " dt " << dt;
      // dWorldQuickStep reaches the same answer once its SOR has converged
      // (2000 iterations). At its default 20 iterations and at 200, these
      // chains' light links leave it far off (measured 2.2e-2 and 2.2e-4 on
      // arm3d, 0.38 and 5.8e-2 on arm4_oblique; on arm3 20 already give the
      // CFM bias, 6.9e-8).
      const double converged = one_step_error("ode:quickstep", arm, dt, {{"iterations", "2000"}});
      const double fast = one_step_error("ode:quickstep", arm, dt);
      const double mid = one_step_error("ode:quickstep", arm, dt, {{"iterations", "200"}});
      std::printf("%s ode:quickstep dt=%g: iterations 20 %.3g, 200 %.3g, 2000 %.3g\n", c.model, dt, fast, mid,
                  converged);
      EXPECT_NEAR(converged, err, 1e-3 * err) << c.model << " dt " << dt;
      EXPECT_GT(fast, 1e-3) << c.model << " dt " << dt;  // a fact the docs state, checked
    }
    // Without CFM and ERP, dWorldStep leaves the O((dt |w|)^2) of reading qd
    // at the stepped axes (test_ode_spatial_state.cpp, SignsForAnyAxis):
    // measured 6.2e-11 / 9.6e-11 at dt 1e-3, 3.9e-15 / 1.9e-14 at 1e-4, and
    // round-off, 2.8e-15 / 9.1e-15, at 1e-5 (arm3d / arm4_oblique).
    for (double dt : {1e-3, 1e-4, 1e-5}) {
      const double exact = one_step_error("ode:step", arm, dt, {{"cfm", "0"}, {"erp", "0"}});
      std::printf("%s ode:step cfm=erp=0 dt=%g: relative error %.3g\n", c.model, dt, exact);
      if (dt == 1e-5) {
        EXPECT_LT(exact, 1e-12) << c.model;  // round-off: 100x arm4_oblique's
      }
    }
  }
}

// Errors against the fine reference: max over joints and over the samples
// every 0.02 s of |q - q_ref| up to 0.5 s, from start_q/start_qd.
constexpr double kEvery = 0.02;
constexpr int kSamples = 25;

double path_error(const std::string& id, const Arm& arm, double dt, const std::vector<Sample>& ref,
                  std::map<std::string, std::string> options = {}) {
  auto e = make(id, arm, dt, std::move(options));
  e->set_state(start_q(arm), start_qd(arm));
  const long per_sample = std::lround(kEvery / dt);
  double worst = 0.0;
  for (const Sample& s : ref) {
    for (long k = 0; k < per_sample; ++k) e->step(Vector::Zero(arm.dof()));
    worst = std::max(worst, (e->q() - s.q).cwiseAbs().maxCoeff());
  }
  return worst;
}

// The reference is the analytic adapter (analytic:lagrange, RKF78 at
// 1e-13 per step). Checked against two others: crossdyn's RKF78 at 1e-14
// over newton_euler_forward (another formulation of the dynamics) and
// classic RK4 at dt = 1e-5 over the same. Measured (printed): 2.1e-14 and
// 1.3e-14 rad between the formulations over the 25 samples, 1.1e-14 and
// 9.2e-15 rad for RK4 at 0.5 s (arm3d, arm4_oblique): ten orders of
// magnitude below ODE's errors.
TEST(OdeSpatialFigures, ReferenceIsFine) {
  for (const char* name : {"arm3d", "arm4_oblique"}) {
    const Arm arm = model(name);
    const std::vector<Sample> ref = reference_path(arm, start_q(arm), start_qd(arm), kEvery, kSamples);
    const std::vector<Sample> ne = newton_euler_path(arm, start_q(arm), start_qd(arm), kEvery, kSamples);
    double formulations = 0.0;
    for (std::size_t k = 0; k < ref.size(); ++k)
      formulations = std::max(formulations, (ref[k].q - ne[k].q).cwiseAbs().maxCoeff());
    const analytic::NewtonEulerT<double> rnea(arm);
    const Vector tau = Vector::Zero(arm.dof());
    const analytic::Acceleration f = [&](const Vector& q, const Vector& qd) {
      return rnea.forward(q, qd, tau);
    };
    Vector q = start_q(arm), qd = start_qd(arm);
    for (long k = 0; k < 50000; ++k) analytic::rk4_step(f, q, qd, 1e-5);
    const double rk4 = (q - ref.back().q).cwiseAbs().maxCoeff();
    std::printf(
        "%s: analytic adapter vs RKF78 over newton_euler_forward, max |dq| %.3g rad; vs RK4 at dt 1e-5 "
        "(q at 0.5 s) %.3g rad\n",
        name, formulations, rk4);
    EXPECT_LT(formulations, 2e-12) << name;  // RKF78 at 1e-13 per step and round-off: ~100x measured
    EXPECT_LT(rk4, 2e-12) << name;           // RK4's truncation at 1e-5 and round-off: ~100x measured
  }
}

// Observed order over dt 4e-3..5e-4 (fitted to the four points), and the
// local order between the last two. Measured (printed): step 0.876 on arm3d,
// 0.974 on arm4_oblique. arm3d's error is its rolling link 3 (thin,
// spinning about its length), whose error ratio per halving climbs 1.73,
// 1.86, 1.92 (1.96 from 5e-4 to 2.5e-4): the largest step is not yet
// asymptotic. quickstep at 200 iterations follows step (0.878, 0.873); at
// its default 20 the SOR error does not scale with dt (arm4_oblique:
// 0.0356, 0.0100, 0.00167, 0.00119 rad, "order" 1.73): it converges, at no
// clean order, so only convergence is checked for it.
TEST(OdeSpatialFigures, FirstOrderConvergence) {
  const std::vector<double> dts = {4e-3, 2e-3, 1e-3, 5e-4};
  struct Case {
    const char* id;
    const char* iterations;  // empty: the variant's default
    bool clean_order;
  };
  for (const char* name : {"arm3d", "arm4_oblique"}) {
    const Arm arm = model(name);
    const std::vector<Sample> ref = reference_path(arm, start_q(arm), start_qd(arm), kEvery, kSamples);
    for (const Case& c :
         {Case{"ode:step", "", true}, Case{"ode:quickstep", "200", true}, Case{"ode:quickstep", "", false}}) {
      std::map<std::string, std::string> options;
      if (*c.iterations) options["iterations"] = c.iterations;
      std::vector<double> errs;
      for (double dt : dts) errs.push_back(path_error(c.id, arm, dt, ref, options));
      const double order = fitted_order(dts, errs), last = std::log2(errs[2] / errs[3]);
      std::printf(
          "%s %s iterations %s: max |q - q_ref| over 0.5 s: dt 4e-3 %.3g, 2e-3 %.3g, 1e-3 %.3g, "
          "5e-4 %.3g rad; fitted order %.3f, last %.3f\n",
          name, c.id, *c.iterations ? c.iterations : "default", errs[0], errs[1], errs[2], errs[3], order,
          last);
      if (c.clean_order) {
        EXPECT_GT(order, 0.85) << name << " " << c.id;  // first order, pre-asymptotic at 4e-3 (see above)
        EXPECT_LT(order, 1.15) << name << " " << c.id;
        EXPECT_GT(last, 0.9) << name << " " << c.id;  // measured 0.94-0.99
        EXPECT_LT(last, 1.1) << name << " " << c.id;
      } else {
        EXPECT_LT(errs[3], errs[0] / 4.0) << name << " " << c.id;  // measured 6.3x (arm3d), 30x
      }
    }
  }
}

// Energy drift and joint separation over 10 s of free motion from
// start_q/start_qd: the table of docs/engines.md. Truncation and constraint
// drift, bounded at 3x the measured figures.
TEST(OdeSpatialFigures, EnergyDriftAndSeparationOver10s) {
  struct Case {
    const char* model;
    const char* id;
    double dt;
    double drift;  // measured max |E - E0| / energy_scale over 10 s
    double gap;    // measured largest anchor gap [m]
  };
  for (const Case& c :
       {Case{"arm3d", "ode:step", 1e-3, 5.74e-4, 1.87e-5}, Case{"arm3d", "ode:step", 1e-4, 5.47e-5, 1.79e-7},
        Case{"arm3d", "ode:quickstep", 1e-3, 3.24e-3, 3.47e-5},
        Case{"arm3d", "ode:quickstep", 1e-4, 7.44e-5, 4.20e-7},
        Case{"arm4_oblique", "ode:step", 1e-3, 5.09e-3, 3.69e-4},
        Case{"arm4_oblique", "ode:step", 1e-4, 4.15e-4, 3.79e-6},
        Case{"arm4_oblique", "ode:quickstep", 1e-3, 2.77e-2, 3.78e-4},
        Case{"arm4_oblique", "ode:quickstep", 1e-4, 4.92e-4, 3.97e-6}}) {
    const Arm arm = model(c.model);
    auto e = make(c.id, arm, c.dt);
    e->set_state(start_q(arm), start_qd(arm));
    const double e0 = e->energy().total();
    double drift = 0.0, gap = 0.0;
    const long steps = std::lround(10.0 / c.dt);
    for (long k = 1; k <= steps; ++k) {
      e->step(Vector::Zero(arm.dof()));
      drift = std::max(drift, std::abs(e->energy().total() - e0) / arm.energy_scale());
      gap = std::max(gap, e->joint_separation());
    }
    std::printf("| %s | %s | %g | %.3g | %.3g |\n", c.model, c.id, c.dt, drift, gap);
    EXPECT_LT(drift, 3.0 * c.drift) << c.model << " " << c.id << " dt " << c.dt;
    EXPECT_LT(gap, 3.0 * c.gap) << c.model << " " << c.id << " dt " << c.dt;
    EXPECT_GT(gap, 0.0);  // maximal coordinates: the gap is real, if small
  }
}

// ODE's gyroscopic mode on the zero-gravity spin of arm3d (start_q,
// start_qd, 2 s). The exact motion conserves the energy and the angular
// momentum about z_1 (world y, the base axis); the momentum is the
// analytic model's (NewtonEulerT::angular_momentum) of the engine's joint
// state, the energy the engine's own from the body states.
struct SpinFigures {
  double energy = 0.0;    // max |E - E0| / E0
  double momentum = 0.0;  // max |L.z1 - L0.z1| / |L0.z1|
  double joints = 0.0;    // max |q - q_ref| at the samples every 0.1 s [rad]
};

SpinFigures spin(const std::string& id, const std::string& gyroscopic, double dt) {
  Arm arm = model("arm3d");
  arm.gravity = {0.0, 0.0, 0.0};
  const Vector q0 = start_q(arm), qd0 = start_qd(arm);
  const analytic::NewtonEulerT<double> ne(arm);
  const Eigen::Vector3d z1(arm.links[0].axis[0], arm.links[0].axis[1], arm.links[0].axis[2]);
  const std::vector<Sample> ref = reference_path(arm, q0, qd0, 0.1, 20);
  auto e = make(id, arm, dt, {{"gyroscopic", gyroscopic}});
  e->set_state(q0, qd0);
  const double e0 = e->energy().total(), l0 = ne.angular_momentum(q0, qd0).dot(z1);
  SpinFigures f;
  const long per_sample = std::lround(0.1 / dt);
  for (const Sample& s : ref) {
    for (long k = 0; k < per_sample; ++k) {
      e->step(Vector::Zero(3));
      f.energy = std::max(f.energy, std::abs(e->energy().total() - e0) / e0);
      f.momentum =
          std::max(f.momentum, std::abs(ne.angular_momentum(e->q(), e->qd()).dot(z1) - l0) / std::abs(l0));
    }
    f.joints = std::max(f.joints, (e->q() - s.q).cwiseAbs().maxCoeff());
  }
  return f;
}

// Measured (step / quickstep):
//   on,  dt 1e-3: energy 5.3e-5 / 5.1e-5, L.z1 8.3e-5 / 9.5e-4, joints 0.81 / 0.81 rad
//   on,  dt 1e-4: energy 5.7e-6 / 5.6e-6, L.z1 8.3e-6 / 1.2e-4, joints 0.088 / 0.088 rad
//   off, dt 1e-3: energy 1.1e-5 / 2.0e-5, L.z1 3.9e-3 / 4.2e-3, joints 0.18 / 0.18 rad
//   off, dt 1e-4: energy 1.1e-7 / 2.1e-7, L.z1 3.9e-3 / 3.9e-3, joints 0.18 / 0.18 rad
// On, everything converges at first order. Off, the motion converges to
// another one (0.18 rad away at any dt) whose momentum about z_1 is not
// conserved, while its energy is, better than with the term on: without
// -w x Iw, d/dt (1/2 w.Iw) = w.tau still (w.(dI/dt)w = 0), so an energy
// check alone cannot see the term missing.
TEST(OdeSpatialFigures, GyroscopicModeOnTheZeroGravitySpin) {
  for (const char* id : {"ode:step", "ode:quickstep"}) {
    SpinFigures on[2], off[2];
    const double dts[2] = {1e-3, 1e-4};
    for (int i = 0; i < 2; ++i) {
      on[i] = spin(id, "1", dts[i]);
      off[i] = spin(id, "0", dts[i]);
      std::printf(
          "arm3d zero-g spin %s dt=%g, 2 s: gyroscopic on: energy %.3g, L.z1 %.3g, |q-q_ref| %.3g rad; "
          "off: %.3g, %.3g, %.3g rad\n",
          id, dts[i], on[i].energy, on[i].momentum, on[i].joints, off[i].energy, off[i].momentum,
          off[i].joints);
    }
    const bool step = std::string(id) == "ode:step";
    // On: first order (10x smaller dt, 8-10x smaller figures; quickstep's
    // momentum 8x), and within 3x of the measured figures at dt 1e-4.
    EXPECT_LT(on[1].joints, on[0].joints / 5.0) << id;
    EXPECT_LT(on[1].momentum, on[0].momentum / 5.0) << id;
    EXPECT_LT(on[1].energy, 3.0 * 5.7e-6) << id;
    EXPECT_LT(on[1].momentum, 3.0 * (step ? 8.3e-6 : 1.2e-4)) << id;
    EXPECT_LT(on[1].joints, 3.0 * 0.088) << id;
    // Off: the wrong motion, whatever the step.
    for (const SpinFigures& f : off) {
      EXPECT_GT(f.joints, 0.1) << id;
      EXPECT_GT(f.momentum, 1e-3) << id;
    }
    EXPECT_LT(off[1].energy, on[1].energy) << id;
  }
}

TEST(OdeSpatialFigures, GyroscopicModeIsAudited) {
  const Arm arm = model("arm3d");
  for (const char* value : {"", "0", "1"}) {
    std::map<std::string, std::string> options;
    if (*value) options["gyroscopic"] = value;
    const EngineInfo info = make("ode", arm, 1e-3, options)->info();
    const Setting* s = nullptr;
    for (const Setting& x : info.settings)
      if (x.name == "gyroscopic_mode") s = &x;
    ASSERT_TRUE(s);
    EXPECT_EQ(s->engine_default, "1");  // ODE 0.16: on for every new body (the flag, read as 0/1)
    EXPECT_EQ(s->value, std::string(value) == "0" ? "0" : "1");
    EXPECT_EQ(s->overridden(), std::string(value) == "0") << value;
  }
  EXPECT_THROW(make("ode", arm, 1e-3, {{"gyroscopic", "2"}}), InputError);
  EXPECT_THROW(make("ode", arm, 1e-3, {{"gyroscopic", "yes"}}), InputError);
}

}  // namespace
}  // namespace crossdyn::ode_test
