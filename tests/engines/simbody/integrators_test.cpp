// Simbody's integrators as crossdyn steps them: the declared matches hold
// to round-off (and the undeclared ones do not), every fixed-step variant
// converges at its declared order, the error-controlled ones converge as
// the accuracy tightens, held torques and damping are exact, and the
// defaults audit says what Simbody does when left alone.
#include <gtest/gtest.h>

#include <functional>

#include "simbody_probe.hpp"
#include "simbody_test_support.hpp"

namespace crossdyn::test {
namespace {

const Vector kQ0 = (Vector(3) << 0.3, -0.2, 0.1).finished();  // the ci suite's free swing

using Torque = std::function<Vector(double t)>;
Vector no_torque(double) { return Vector::Zero(3); }

// Joint angles at every `every`-th step over `duration`, from (q0, 0).
std::vector<Vector> run(const std::string& id, const Arm& arm, double dt, double duration, int every,
                        std::map<std::string, std::string> options = {}, const Torque& tau = no_torque) {
  auto engine = make(id, arm, dt, std::move(options));
  engine->set_state(kQ0, Vector::Zero(arm.dof()));
  std::vector<Vector> out{engine->q()};
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) {
    engine->step(tau(static_cast<double>(k) * dt));
    if ((k + 1) % every == 0) out.push_back(engine->q());
  }
  return out;
}

double max_error(const std::vector<Vector>& a, const std::vector<Vector>& b) {
  EXPECT_EQ(a.size(), b.size());
  double e = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) e = std::max(e, max_abs(a[k] - b[k]));
  return e;
}

// crossdyn's reference: analytic:lagrange, RKF78 at 1e-15 with steps of at
// most dt/2 (the harness's own check run).
std::vector<Vector> reference(const Arm& arm, double dt, double duration, int every,
                              const Torque& tau = no_torque) {
  return run("analytic:lagrange", arm, dt, duration, every,
             {{"abs_tol", "1e-15"}, {"rel_tol", "1e-15"}, {"substeps", "2"}}, tau);
}

// simbody:euler is analytic:euler to round-off, damped or not. Measured over
// 1 s at dt 1e-4: 4.1e-15 rad (arm3), at dt 1e-3 1.7e-15; bound 100x.
TEST(SimbodyMatched, EulerIsAnalyticEuler) {
  for (const char* name : {"arm3", "arm3_damped"}) {
    const Arm arm = model(name);
    for (double dt : {1e-4, 1e-3}) {
      const double err =
          max_error(run("simbody:euler", arm, dt, 1.0, 100), run("analytic:euler", arm, dt, 1.0, 100));
      std::printf("%s dt %g: simbody:euler vs analytic:euler %.2e rad\n", name, dt, err);
      EXPECT_LT(err, 5e-13) << name << " dt " << dt;
    }
  }
}

// Merson and Fehlberg are 4th-order but not classic RK4: at dt 4e-3 over
// 1 s they differ from analytic:rk4 by truncation (measured 1.0e-6 and
// 1.3e-6 rad), not round-off, so neither declares a match. RK3 and explicit
// Euler are further off still.
TEST(SimbodyMatched, OnlyEulerDeclaresAMatchAndTheOthersDoNotMatch) {
  const Arm arm = model("arm3");
  const auto rk4 = run("analytic:rk4", arm, 4e-3, 1.0, 25);
  const auto euler = run("analytic:euler", arm, 4e-3, 1.0, 25);
  for (const char* variant :
       {"explicit-euler", "rk2", "rk3", "rkm", "rkf", "verlet", "rkm-adaptive", "rkf-adaptive"}) {
    const std::string id = std::string("simbody:") + variant;
    EXPECT_EQ(make(id, arm)->info().matched_integrator, "") << id;
    const double err =
        std::min(max_error(run(id, arm, 4e-3, 1.0, 25), rk4), max_error(run(id, arm, 4e-3, 1.0, 25), euler));
    EXPECT_GT(err, 1e-8) << id << " is closer to an analytic scheme than its declaration says";
  }
  EXPECT_EQ(make("simbody:euler", arm)->info().matched_integrator, "euler");
}

// Log-log slope of the error against a reference over a dt sweep. Measured
// (0.48 s from the ci suite's q0, dts 4e-3 .. 5e-4): euler 1.003,
// explicit-euler 1.011, rk2 1.995, rk3 3.006, rkm 4.011, rkf 3.980,
// verlet 2.000; 0.15 fails an order off by a sixth (the suite's bound).
TEST(SimbodyOrders, FixedStepVariantsConvergeAtTheirDeclaredOrder) {
  const Arm arm = model("arm3");
  const std::vector<double> dts{4e-3, 2e-3, 1e-3, 5e-4};
  const double duration = 0.48;  // a multiple of every dt's 0.02 s sample interval
  for (const char* variant : {"euler", "explicit-euler", "rk2", "rk3", "rkm", "rkf", "verlet"}) {
    const std::string id = std::string("simbody:") + variant;
    std::vector<double> x, y;
    for (double dt : dts) {
      const int every = static_cast<int>(std::lround(0.02 / dt));
      x.push_back(std::log(dt));
      y.push_back(
          std::log(max_error(run(id, arm, dt, duration, every), reference(arm, dt, duration, every))));
    }
    const double mx = (x[0] + x[1] + x[2] + x[3]) / 4, my = (y[0] + y[1] + y[2] + y[3]) / 4;
    double sxy = 0, sxx = 0;
    for (int k = 0; k < 4; ++k) sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx);
    const double order = sxy / sxx;
    std::printf("%s: fitted order %.3f (declared %d)\n", id.c_str(), order,
                make(id, arm)->info().integrator_order);
    EXPECT_NEAR(order, make(id, arm)->info().integrator_order, 0.15) << id;
  }
}

// The error-controlled variants, reporting every 0.05 s (so that Simbody's
// error control, not the report interval, picks the steps) over the 2 s
// free swing, against crossdyn's reference: each 100x tighter accuracy cuts
// the error by more than 10x. Measured, accuracy 1e-4 .. 1e-12:
// rkm-adaptive 6.8e-5, 8.5e-7, 1.2e-8, 1.3e-10, 1.4e-12 rad;
// rkf-adaptive 7.2e-4, 1.3e-5, 3.1e-7, 1.0e-8, 2.6e-10 rad (its global
// error runs 100-300x its accuracy; Merson's about 1x).
TEST(SimbodyAdaptive, ConvergesAsTheAccuracyTightens) {
  const Arm arm = model("arm3");
  const auto ref = reference(arm, 0.05, 2.0, 1);
  for (const char* variant : {"rkm-adaptive", "rkf-adaptive"}) {
    double previous = INFINITY;
    for (const char* accuracy : {"1e-4", "1e-6", "1e-8", "1e-10", "1e-12"}) {
      const std::string id = std::string("simbody:") + variant;
      const double err = max_error(run(id, arm, 0.05, 2.0, 1, {{"accuracy", accuracy}}), ref);
      std::printf("%s accuracy %s: %.2e rad\n", id.c_str(), accuracy, err);
      EXPECT_LT(err, previous / 10) << id << " accuracy " << accuracy;
      previous = err;
    }
  }
}

// With the default accuracy (1e-14) rkm-adaptive is a second reference:
// measured 1.0e-13 rad from crossdyn's over 2 s reporting every 0.05 s
// (Simbody picks its own steps), bound 3x.
TEST(SimbodyAdaptive, DefaultAccuracyIsReferenceGrade) {
  const Arm arm = model("arm3");
  const double err = max_error(run("simbody", arm, 0.05, 2.0, 1), reference(arm, 0.05, 2.0, 1));
  std::printf("rkm-adaptive, default accuracy, dt 0.05: %.2e rad\n", err);
  EXPECT_LT(err, 3e-13);
}

// A torque that changes every step is held exactly over [t, t + dt]
// (the ci suite's driven profile). With the matched scheme, simbody:euler
// and analytic:euler apply the same torque over the same step, so they stay
// equal to round-off (a torque one step late would move q by ~1e-2 rad):
// measured 3.9e-15 rad over 1 s at dt 1e-3, bound ~250x. The
// error-controlled run follows crossdyn's reference under the same torques:
// measured 1.3e-13 rad (the reference's own error is 3.4e-14), bound 3x.
TEST(SimbodyHeldTorque, IsExactOverEveryStep) {
  const Arm arm = model("arm3");
  const Torque driven = [](double t) {
    return (Vector(3) << 20 * std::sin(2 * M_PI * 0.7 * t), 8 * std::sin(2 * M_PI * 1.3 * t),
            3 * std::sin(2 * M_PI * 2.1 * t))
        .finished();
  };
  const double euler = max_error(run("simbody:euler", arm, 1e-3, 1.0, 10, {}, driven),
                                 run("analytic:euler", arm, 1e-3, 1.0, 10, {}, driven));
  const double adaptive =
      max_error(run("simbody", arm, 1e-3, 1.0, 10, {}, driven), reference(arm, 1e-3, 1.0, 10, driven));
  const double ref_self = max_error(run("analytic:lagrange", arm, 1e-3, 1.0, 10, {}, driven),
                                    reference(arm, 1e-3, 1.0, 10, driven));
  std::printf(
      "driven, dt 1e-3, 1 s: euler vs analytic:euler %.2e, rkm-adaptive vs reference %.2e (reference's "
      "own %.2e) rad\n",
      euler, adaptive, ref_self);
  EXPECT_LT(euler, 1e-12);
  EXPECT_LT(adaptive, 4e-13);
}

// Joint damping is the model's: the damped arm follows the damped reference
// (measured 3.9e-14 rad over 2 s at dt 1e-3, bound 3x) and loses energy at
// every step: 6.96 J in 2 s.
TEST(SimbodyDamping, FollowsTheDampedReferenceAndDissipates) {
  const Arm arm = model("arm3_damped");
  const double err = max_error(run("simbody", arm, 1e-3, 2.0, 10), reference(arm, 1e-3, 2.0, 10));
  auto engine = make("simbody", arm, 1e-3);
  engine->set_state(kQ0, Vector::Zero(3));
  const double e0 = engine->energy().total();
  double e_prev = e0;
  for (int k = 0; k < 2000; ++k) {
    engine->step(Vector::Zero(3));
    const double e = engine->energy().total();
    ASSERT_LE(e, e_prev + 1e-12) << "step " << k;  // J: round-off where qd ~ 0
    e_prev = e;
  }
  std::printf("damped: %.2e rad from the reference; %.4f J dissipated in 2 s\n", err, e0 - e_prev);
  EXPECT_LT(err, 1.2e-13);
  EXPECT_GT(e0 - e_prev, 1.0);  // J
}

// Verlet's velocity iteration and its accuracy (simbody_integrators.hpp):
// at Simbody's default (1e-3) the iteration's error over the 2 s free swing
// (measured 5.4e-6 rad against a 1e-12 run) exceeds Verlet's truncation
// (1.1e-6 against the reference); at crossdyn's default (1e-9) it is
// 1.9e-10. A step whose iteration does not converge is refused, not passed
// off: at accuracy 1e-12, dt 4e-3 and rates of 3 rad/s it fails.
TEST(SimbodyVerlet, IterationAccuracyAndUnconvergedStepsRefused) {
  const Arm arm = model("arm3");
  const auto tight = run("simbody:verlet", arm, 1e-4, 2.0, 100, {{"accuracy", "1e-12"}});
  const double at_default = max_error(run("simbody:verlet", arm, 1e-4, 2.0, 100), tight);
  const double at_simbodys =
      max_error(run("simbody:verlet", arm, 1e-4, 2.0, 100, {{"accuracy", "1e-3"}}), tight);
  const double truncation = max_error(tight, reference(arm, 1e-4, 2.0, 100));
  std::printf("verlet iteration error: %.2e (accuracy 1e-9), %.2e (1e-3); truncation %.2e rad\n", at_default,
              at_simbodys, truncation);
  EXPECT_LT(at_default, 1e-3 * truncation);
  EXPECT_GT(at_simbodys, truncation);
  auto fast = make("simbody:verlet", arm, 4e-3, {{"accuracy", "1e-12"}});
  const Vector fast_rates = (Vector(3) << 3.0, -3.0, 3.0).finished();  // rad/s
  fast->set_state(kQ0, fast_rates);
  EXPECT_THROW(for (int k = 0; k < 500; ++k) fast->step(Vector::Zero(3)), EngineError);
  auto fine = make("simbody:verlet", arm, 4e-3);
  fine->set_state(kQ0, fast_rates);
  EXPECT_NO_THROW(for (int k = 0; k < 500; ++k) fine->step(Vector::Zero(3)));
}

const Setting& setting(const EngineInfo& info, const std::string& name) {
  for (const Setting& s : info.settings)
    if (s.name == name) return s;
  throw std::runtime_error("no setting " + name);
}

// Every physics-changing setting is listed against what Simbody does when
// left alone, read from a fresh integrator; what crossdyn changes is
// flagged overridden.
TEST(SimbodyDefaultsAudit, ListsEverySettingAgainstTheLibrarysOwn) {
  const simbody::IntegratorDefaults d = simbody::integrator_defaults(model("arm3"));
  EXPECT_EQ(d.accuracy, 1e-3);  // Simbody 3.7's documented default
  EXPECT_EQ(d.constraint_tolerance, 1e-4);
  EXPECT_TRUE(d.interpolates) << "a fresh integrator interpolates report times";
  for (const char* variant : {"euler", "rkm", "verlet", "rkm-adaptive"}) {
    SCOPED_TRACE(variant);
    const EngineInfo info = make(std::string("simbody:") + variant, model("arm3_damped"))->info();
    for (const char* name :
         {"integrator", "step", "accuracy", "allow_interpolation", "constraint_tolerance", "error_norm",
          "project_every_step", "time_scale", "gravity", "gravity_zero_height", "joint_damping",
          "applied_torque", "contacts", "constraints", "inertia_reference"})
      EXPECT_NO_THROW(setting(info, name)) << name;
    EXPECT_EQ(setting(info, "accuracy").engine_default, "0.001");
    EXPECT_EQ(setting(info, "allow_interpolation").engine_default, "true");
    EXPECT_TRUE(setting(info, "allow_interpolation").overridden());
    EXPECT_TRUE(setting(info, "joint_damping").overridden());
    EXPECT_EQ(setting(info, "joint_damping").value, "0.3 0.1 0.05");
    EXPECT_FALSE(setting(info, "constraint_tolerance").overridden());
    EXPECT_FALSE(setting(info, "gravity_zero_height").overridden());
  }
  const EngineInfo adaptive = make("simbody:rkm-adaptive", model("arm3"))->info();
  EXPECT_EQ(setting(adaptive, "accuracy").value, "1e-14");
  EXPECT_TRUE(setting(adaptive, "accuracy").overridden());
  // A fixed-step Runge-Kutta leaves accuracy alone (it has no effect there).
  EXPECT_FALSE(setting(make("simbody:rkm", model("arm3"))->info(), "accuracy").overridden());
}

// Why interpolation is off: left on, a report time inside a longer step is
// a cubic interpolant, not a step. Asking for 1e-4 s with Simbody's first
// trial step (0.01 s) would return one.
TEST(SimbodyDefaultsAudit, InterpolationIsWhyReportTimesWouldNotBeSteps) {
  const simbody::IntegratorDefaults d = simbody::integrator_defaults(model("arm3"));
  EXPECT_EQ(d.initial_step, d.time_scale / 10);
  EXPECT_GT(d.initial_step, 1e-4);
  EXPECT_TRUE(d.interpolates);
}

}  // namespace
}  // namespace crossdyn::test
