// Simbody's error-controlled integrator as a second, independent
// high-accuracy reference, on the ci suite's free swing and driven runs
// (suites/ci.yaml) of the planar arm3 and the spatial arm3d, through the
// harness's own trajectory code:
//   A  crossdyn's reference: analytic:lagrange, RKF78 at 1e-13 (as the harness runs it)
//   B  its check run: RKF78 at 1e-15, steps at most dt/2; |A - B| is
//      crossdyn's estimate of its reference's error
//   C  simbody:rkm-adaptive at its default accuracy, 1e-14
//   D  the same at accuracy 1e-16, internal steps at most dt/2; |C - D| is
//      Simbody's own error estimated the same way (100x tighter, half steps)
// The two references must agree within the sum of their estimated errors
// (3x, for the estimates being estimates).
#include <gtest/gtest.h>

#include "harness/metrics.hpp"
#include "harness/trajectory.hpp"
#include "simbody_test_support.hpp"

namespace crossdyn::test {
namespace {

using harness::Trajectory;
using harness::TrajectorySpec;

double distance(const Trajectory& a, const Trajectory& b) {
  return harness::max_of(harness::angle_errors(a, b));
}

Trajectory run(const std::string& id, const TrajectorySpec& spec,
               std::map<std::string, std::string> options) {
  auto engine = make(id, spec.arm, spec.dt, std::move(options));
  return harness::run_trajectory(*engine, spec);
}

void compare_references(const TrajectorySpec& spec, const char* what) {
  const Trajectory a = run("analytic:lagrange", spec, {{"abs_tol", "1e-13"}, {"rel_tol", "1e-13"}});
  const Trajectory b =
      run("analytic:lagrange", spec, {{"abs_tol", "1e-15"}, {"rel_tol", "1e-15"}, {"substeps", "2"}});
  const Trajectory c = run("simbody:rkm-adaptive", spec, {});
  const Trajectory d = run("simbody:rkm-adaptive", spec, {{"accuracy", "1e-16"}, {"substeps", "2"}});
  const double crossdyn_own = distance(a, b), simbody_own = distance(c, d), apart = distance(a, c);
  std::printf(
      "%s: crossdyn's reference's own error %.2e, Simbody's own %.2e, apart %.2e rad "
      "(tight runs apart %.2e; A-D %.2e, B-C %.2e)\n",
      what, crossdyn_own, simbody_own, apart, distance(b, d), distance(a, d), distance(b, c));
  ::testing::Test::RecordProperty(std::string(what) + "_apart", std::to_string(apart));
  EXPECT_LT(apart, 3 * (crossdyn_own + simbody_own));
  EXPECT_LT(apart, 1e-10);  // the ci suite's bar for RK4 engines
}

TrajectorySpec ci_spec(const Arm& arm, const Vector& q0, double duration) {
  TrajectorySpec s;
  s.arm = arm;
  s.q0 = q0;
  s.qd0 = Vector::Zero(arm.dof());
  s.dt = 1e-4;
  s.duration = duration;
  s.sample_interval = 0.01;
  return s;
}

class SimbodySecondReference : public ::testing::TestWithParam<std::string> {};

TEST_P(SimbodySecondReference, FreeSwing) {
  compare_references(ci_spec(model(GetParam()), (Vector(3) << 0.3, -0.2, 0.1).finished(), 2.0),
                     (GetParam() + " free swing").c_str());
}

TEST_P(SimbodySecondReference, Driven) {
  TrajectorySpec s = ci_spec(model(GetParam()), (Vector(3) << 0.0, 0.5, -0.5).finished(), 1.0);
  s.torque = {{20.0, 8.0, 3.0}, {0.7, 1.3, 2.1}, {0.0, 0.0, 0.0}};  // N·m, Hz, rad
  compare_references(s, (GetParam() + " driven").c_str());
}

INSTANTIATE_TEST_SUITE_P(Arms, SimbodySecondReference, ::testing::Values("arm3", "arm3d"));

}  // namespace
}  // namespace crossdyn::test
