// The reference's accuracy is set by its precision and tolerance
// (src/harness/references.hpp): a loosened reference shows up in its own-
// error estimate and stops resolving an engine it resolved; and the own
// error converges down the precision ladder double -> long double -> quad.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/registry.hpp"
#include "harness/metrics.hpp"
#include "harness/references.hpp"
#include "harness/suite.hpp"
#include "model/model_file.hpp"

namespace crossdyn::harness {
namespace {

using analytic::Precision;

// ci.yaml's free swing on arm3: released from rest at q0, 2 s, samples every 10 ms.
TrajectorySpec free_swing(double duration = 2.0) {
  TrajectorySpec s;
  s.arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml");
  s.q0 = Eigen::Vector3d(0.3, -0.2, 0.1);
  s.qd0 = Eigen::Vector3d::Zero();
  s.dt = 1e-4;
  s.duration = duration;
  s.sample_interval = 0.01;
  return s;
}

double error_against(const Trajectory& run, const Trajectory& ref) { return max_of(angle_errors(run, ref)); }

// The verdict rule of docs/metrics.md: within 3x the reference's own error
// a trajectory error cannot be told from zero.
bool resolved(double error, const Reference& ref) { return error > 3 * ref.self_error; }

TEST(ReferencePrecision, LoosenedToleranceShowsInOwnErrorAndStopsResolvingRk4) {
  const TrajectorySpec spec = free_swing();
  const Reference good = compute_reference(spec, {Precision::long_double, 1e-18});
  const Reference loose = compute_reference(spec, {Precision::long_double, 1e-6});
  std::printf("own error: tolerance 1e-18 %.3g rad, 1e-6 %.3g rad\n", good.self_error, loose.self_error);
  // Measured 1e-18: see the printout and docs/metrics.md; the goal is 1e-15.
  EXPECT_LE(good.self_error, 1e-15);
  // At 1e-6 RKF78 takes one step per 10 ms sample, and its truncation over
  // the chaotic swing is ~5e-10 rad (measured: the printout): the estimate
  // must see it, far above the good reference's and above RK4's true error.
  EXPECT_GT(loose.self_error, 1e5 * good.self_error);
  EXPECT_GT(loose.self_error, 1e-10);

  EngineConfig config;
  config.dt = spec.dt;
  auto rk4 = Registry::instance().create(EngineId::parse("analytic:rk4"), spec.arm, config);
  const Trajectory run = run_trajectory(*rk4, spec);
  const double against_good = error_against(run, good.trajectory);
  const double against_loose = error_against(run, loose.trajectory);
  std::printf("analytic:rk4 at dt 1e-4: %.3g rad against the good reference, %.3g against the loose one\n",
              against_good, against_loose);
  EXPECT_TRUE(resolved(against_good, good)) << "the good reference resolves RK4's true error";
  // Against the loose one the check is unresolved (within 3x its own error)
  // or, where the loose reference's error dominates, fails its bound.
  constexpr double kRk4Bound = 1e-10;  // suites/ci.yaml's bound before this change
  EXPECT_TRUE(!resolved(against_loose, loose) || against_loose > kRk4Bound);
}

// The precision ladder on 0.5 s of the free swing: each rung's error against
// quad at 1e-26 (far below every rung: quad's truncation at 1e-26 and its
// round-off, ~1e-30, are invisible in the doubles the samples are kept in).
// Measured (printed): double at 1e-13 ~1e-14, long double at 1e-17 and
// quad at 1e-22 at the doubles' own rounding (~1e-16).
TEST(ReferencePrecision, LadderConvergesFromDoubleToLongDoubleToQuad) {
  const TrajectorySpec spec = free_swing(0.5);
  const Trajectory truth = reference_trajectory(spec, {Precision::quad, 1e-26}, nullptr);
  const double e_double =
      error_against(reference_trajectory(spec, {Precision::double_precision, 1e-13}, nullptr), truth);
  const double e_long =
      error_against(reference_trajectory(spec, {Precision::long_double, 1e-17}, nullptr), truth);
  const double e_quad = error_against(reference_trajectory(spec, {Precision::quad, 1e-22}, nullptr), truth);
  std::printf(
      "ladder (0.5 s free swing, max joint error against quad at 1e-26): double 1e-13 %.3g rad, "
      "long double 1e-17 %.3g, quad 1e-22 %.3g\n",
      e_double, e_long, e_quad);
  EXPECT_GT(e_double, 10 * e_long) << "long double must gain on double";
  EXPECT_LE(e_long, 1e-15);
  // Quad reaches the rounding of the stored doubles: 2 ulps of q ~ 4.4e-16.
  EXPECT_LE(e_quad, 4.5e-16);
  EXPECT_LE(e_quad, e_long);
}

// The suite key: what it sets, and bad values named by file:line.
std::string load_with(const std::string& reference_line, ReferenceSettings* out = nullptr) {
  namespace fs = std::filesystem;
  const fs::path path =
      fs::temp_directory_path() / ("crossdyn-reference-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << "name: r\nmodel: " << CROSSDYN_SOURCE_DIR << "/models/arm3.yaml\n"
                      << reference_line << "\nengines: [analytic:rk4]\nscenarios:\n"
                      << "  - {name: swing, type: free_swing, q0: [0.1, 0.2, 0.3], dt: 1.0e-3}\n";
  std::string error = "(no error)";
  try {
    const Suite s = load_suite(path.string());
    if (out) *out = s.reference;
  } catch (const InputError& e) {
    error = e.what();
  }
  fs::remove(path);
  return error;
}

TEST(ReferencePrecision, SuiteKeyChoosesPrecisionAndToleranceAndNamesBadValues) {
  ReferenceSettings s;
  EXPECT_EQ(load_with("reference: {precision: quad, tolerance: 1.0e-24}", &s), "(no error)");
  EXPECT_EQ(s.precision, Precision::quad);
  EXPECT_EQ(s.tolerance, 1e-24);
  EXPECT_EQ(load_with("timeout: 60", &s), "(no error)");
  EXPECT_EQ(s.precision, Precision::long_double);  // the default
  EXPECT_EQ(s.tolerance, 1e-18);
  EXPECT_NE(load_with("reference: {precision: float}")
                .find(".yaml:3: reference.precision: 'float' is not a precision"),
            std::string::npos);
  EXPECT_NE(load_with("reference: {precision: double, tolerance: 1.0e-18}")
                .find(".yaml:3: reference.tolerance: 1e-18 is below what double can meet"),
            std::string::npos);
  EXPECT_NE(load_with("reference: {tolerance: -1}").find(".yaml:3: reference.tolerance: must be > 0"),
            std::string::npos);
  EXPECT_NE(load_with("reference: {precission: quad}").find(".yaml:3: reference.precission: unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace crossdyn::harness
