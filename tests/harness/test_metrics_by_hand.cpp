// Every trajectory metric of docs/metrics.md against a value worked out by
// hand. The `prescribed` test engine (tests/harness/prescribed.hpp) reports
// a closed-form motion and energy on an arm whose reference motion is
// exact (a straight arm spinning without gravity turns rigidly); each suite
// under tests/harness/data/prescribed_*.yaml is run end to end through
// `crossdyn validate SUITE --out DIR`, and the figures are read from
// DIR/results.json, so the tests hold whatever the harness's insides become.
//
// Tolerance: every expected figure below is exact in real arithmetic, so
// what is left is floating-point round-off in the engine's formulas and the
// harness's sums. Measured worst deviations: 9.8e-15 relative
// (convergence_order_error, a difference 1.5 − 1 of a fitted slope), 6.8e-15
// absolute in any series; the scalar bound kRel = 1e-12 and the series
// bound kAbs = 1e-12 are 100x that (round-off). A 10x or sign error in any
// metric is off by far more.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "harness/prescribed.hpp"
#include "support/run_command.hpp"

namespace crossdyn::testing {
namespace {

namespace p = prescribed;
namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kRel = 1e-12;  // scalars, relative (round-off: 100x the 9.8e-15 measured)
constexpr double kAbs = 1e-12;  // series entries, absolute, in the series' unit (100x 6.8e-15)

// What every prescribed_*.yaml suite uses (the sweeps aside): qd0 =
// (kOmega, 0) [rad/s], dt [s], duration T [s], samples every 0.01 s, that is
// every kStride steps, at t = k dt counted in steps (docs/metrics.md).
constexpr double kOmega = 2.0;
constexpr double kDt = 1e-3;
constexpr double kDuration = 2.0;
constexpr long kStride = 10;
constexpr long kSamples = 201;  // t = 0, 0.01, ..., 2 s
double sample_time(long k) { return static_cast<double>(k * kStride) * kDt; }

// tests/harness/data/prescribed_arm2_no_gravity.yaml, straight: the moment of
// inertia about the base, Σ (Izz_i + m_i d_i²) with Izz = m (a² + w²) / 12 and
// d_i the distance of link i's centre from the base [kg·m²]:
// 3 (1 + 0.01)/12 + 3 · 0.5² + 1 (0.25 + 0.01)/12 + 1 · 1.25² = 2.58667.
double base_inertia() {
  return 3.0 * (1.0 + 0.01) / 12.0 + 3.0 * 0.5 * 0.5 + 1.0 * (0.25 + 0.01) / 12.0 + 1.0 * 1.25 * 1.25;
}
// The energy scale S: without gravity, the initial kinetic energy
// ½ I ω² = 5.17333 J (docs/metrics.md), not the engine's own E(0) = 2 J.
double energy_scale() { return 0.5 * base_inertia() * kOmega * kOmega; }

// results.json of `crossdyn validate tests/harness/data/<suite>.yaml`, run
// once per test process.
const json& results(const std::string& suite) {
  static std::map<std::string, json> cache;
  if (const auto it = cache.find(suite); it != cache.end()) return it->second;
  const fs::path dir = fs::temp_directory_path() / ("crossdyn-by-hand-" + std::to_string(::getpid()) + suite);
  ::setenv("CROSSDYN_PLUGIN_PATH", CROSSDYN_TEST_PLUGIN_DIR, 1);
  const CommandResult r = run_crossdyn("validate " + std::string(CROSSDYN_SOURCE_DIR) +
                                       "/tests/harness/data/" + suite + ".yaml --out " + dir.string());
  ::unsetenv("CROSSDYN_PLUGIN_PATH");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  json j = fs::exists(dir / "results.json") ? json::parse(slurp((dir / "results.json").string())) : json{};
  fs::remove_all(dir);
  return cache[suite] = j;
}

// The one run (one engine per suite) of `scenario`; its metrics and series.
const json& run_of(const std::string& suite, const std::string& scenario) {
  for (const json& s : results(suite).at("scenarios"))
    if (s.at("name") == scenario) {
      const json& run = s.at("runs").at(0);
      EXPECT_EQ(run.at("status"), "ok") << run.dump();
      return run;
    }
  throw std::runtime_error(suite + ": no scenario " + scenario);
}
double metric(const json& run, const std::string& name) { return run.at("metrics").at(name).get<double>(); }
std::vector<double> series(const json& run, const std::string& name) {
  return run.at("series").at(name).get<std::vector<double>>();
}

void expect_rel(double measured, double expected, const std::string& what) {
  EXPECT_NEAR(measured, expected, kRel * std::abs(expected)) << what;
}
// Each sample k of `name` against f(t_k), and the sample times themselves.
template <class F>
void expect_series(const json& run, const std::string& name, F f) {
  const std::vector<double> t = series(run, "t"), v = series(run, name);
  ASSERT_EQ(t.size(), static_cast<std::size_t>(kSamples));
  ASSERT_EQ(v.size(), t.size()) << name;
  for (long k = 0; k < kSamples; ++k) {
    EXPECT_EQ(t[k], sample_time(k)) << "t = k dt exactly";
    EXPECT_NEAR(v[k], f(sample_time(k)), kAbs) << name << " at t = " << sample_time(k);
  }
}

// The premise: the reference is the rigid rotation q0 + qd0 t. The spin
// engine reports exactly that motion, so its error is the reference's own
// (measured 6.1e-13 rad on joint 1 after 4 rad of turning; joint 2 stays 0
// exactly, as every Coriolis term carries sin q2 = 0). The offsets below are
// on joint 2 and ≥ 1e-3 rad after t = 0, so joint 1's 6e-13 never shows in
// the largest-joint error.
TEST(MetricsByHand, ReferenceIsTheRigidRotation) {
  const json& spin = run_of("prescribed_spin", "zero_gravity_spin");
  EXPECT_LT(metric(spin, "trajectory_max_error"), 1e-11);  // 16x the measured 6.1e-13 (round-off)
  EXPECT_LT(metric(spin, "reference_error"), 1e-11);       // measured 4.4e-13
}

// trajectory_max_error = max_k max_i |remainder(q_i − q_ref,i, 2π)|. Joint 1
// is reported in (−π, π]: from t = 1.32 s (0.5 + 2t > π) it differs from the
// reference by −2π, which is no error. Joint 2 is offset(t) = −α t (2 t_p − t),
// reported in [0, 2π) as 2π + offset(t): |offset| peaks at t_p = 1.25 s (a
// sample) with α t_p² = 0.04 · 1.5625 = 0.0625 rad, and ends at
// α T (2 t_p − T) = 0.04 · 2 · 0.5 = 0.04 rad. (fmod instead of remainder
// reads 2π − |offset|; no wrap at all 2π.)
TEST(MetricsByHand, TrajectoryErrorComparesAnglesModulo2Pi) {
  const json& run = run_of("prescribed_trajectory", "free_swing");
  expect_rel(metric(run, "trajectory_max_error"), p::kAlpha * p::kPeak * p::kPeak,
             "max = α t_p² = 0.0625 rad");
  expect_rel(metric(run, "trajectory_final_error"), p::kAlpha * kDuration * (2 * p::kPeak - kDuration),
             "final = α T (2 t_p − T) = 0.04 rad");
  expect_series(run, "error", [](double t) { return p::kAlpha * t * (2 * p::kPeak - t); });
}

// time_to_divergence: the first sample with error > θ. α t (2 t_p − t) = θ
// at t* = t_p − sqrt(t_p² − θ/α); θ = 0.03 rad: t* = 1.25 − sqrt(0.8125) =
// 0.3486 s, so the first sample above is t = 0.35 s (error 0.0301 rad; at
// 0.34 s it is 0.029376). With θ = 0.1 rad, above the 0.0625 peak: never (null).
TEST(MetricsByHand, TimeToDivergenceIsTheFirstSampleAboveTheThreshold) {
  const double theta = 0.03;
  const double crossing = p::kPeak - std::sqrt(p::kPeak * p::kPeak - theta / p::kAlpha);
  ASSERT_GT(crossing, 0.34);
  ASSERT_LT(crossing, 0.35);
  expect_rel(metric(run_of("prescribed_trajectory", "free_swing"), "time_to_divergence"), 0.35,
             "first sample after t* = 0.3486 s");
  EXPECT_TRUE(
      run_of("prescribed_trajectory", "never_diverges").at("metrics").at("time_to_divergence").is_null());
}

// energy_drift = (E − E0) / S with E − E0 = β t (t − 2 t_p) [J] (the engine's
// T and U both move): signed series β t (t − 2 t_p) / S, and its largest
// magnitude at t_p: β t_p² / S = 0.15625 / 5.17333 = 0.0302030.
TEST(MetricsByHand, EnergyDriftIsTheEnergyChangeOverTheEnergyScale) {
  const json& run = run_of("prescribed_trajectory", "free_swing");
  const double s = energy_scale();
  expect_rel(metric(run, "energy_drift_max"), p::kBeta * p::kPeak * p::kPeak / s, "β t_p² / S");
  expect_series(run, "energy_drift", [s](double t) { return p::kBeta * t * (t - 2 * p::kPeak) / s; });
  EXPECT_EQ(run.at("energy_source"), "engine, from its joint state");
}

// energy_drift_rate: the least-squares slope of the drift against t. On
// samples evenly spread over [0, T], t² − T t is symmetric about T/2, so the
// slope of t² is T and that of β (t² − 2 t_p t) / S is β (T − 2 t_p) / S =
// 0.1 · (2 − 2.5) / 5.17333 = −0.00966495 [1/s].
TEST(MetricsByHand, EnergyDriftRateIsTheLeastSquaresSlope) {
  const json& run = run_of("prescribed_trajectory", "free_swing");
  expect_rel(metric(run, "energy_drift_rate"), p::kBeta * (kDuration - 2 * p::kPeak) / energy_scale(),
             "β (T − 2 t_p) / S");
}

// Without an energy of its own the harness takes the analytic energy of the
// engine's joint state: the spin engine reports q̇ = q̇(0) (1 − μ t), so
// T = ½ I ω² (1 − μ t)² and drift = (1 − μ t)² − 1 (S = ½ I ω²). Largest at
// T: 1 − 0.9² = 0.19; slope (as above, t² has slope T): μ² T − 2 μ = −0.095.
TEST(MetricsByHand, EnergyDriftFromTheJointStateWhenTheEngineOffersNone) {
  const json& run = run_of("prescribed_spin", "zero_gravity_spin");
  EXPECT_EQ(run.at("energy_source"), "analytic energy of the engine's joint state");
  const double mu = p::kMu;
  expect_rel(metric(run, "energy_drift_max"), 1 - (1 - mu * kDuration) * (1 - mu * kDuration),
             "1 − (1 − μ T)² = 0.19");
  expect_rel(metric(run, "energy_drift_rate"), mu * mu * kDuration - 2 * mu, "μ² T − 2 μ = −0.095 /s");
  expect_series(run, "energy_drift", [mu](double t) { return (1 - mu * t) * (1 - mu * t) - 1; });
}

// work_energy_residual = (E − E0 − W) / S, W = Σ τ_kᵀ (q_{k+1} − q_k) from the
// engine's reported (wrapped) angles. The driven engine's energy is E0 plus
// the work done on its motion plus ρ t, so the residual is ρ t / S, largest
// at T: ρ T / S = 0.1 / 5.17333 = 0.0193299.
TEST(MetricsByHand, WorkEnergyResidualSubtractsTheWorkDone) {
  const json& run = run_of("prescribed_driven", "driven");
  const double s = energy_scale();
  expect_rel(metric(run, "work_energy_residual_max"), p::kRho * kDuration / s, "ρ T / S");
  expect_series(run, "work_energy_residual", [s](double t) { return p::kRho * t / s; });
  // The work is not small beside the residual (W/S = drift − residual
  // reaches 0.31 J / S, measured), so adding it instead of subtracting shows.
  const std::vector<double> drift = series(run, "energy_drift"),
                            residual = series(run, "work_energy_residual");
  double work = 0.0;
  for (std::size_t k = 0; k < drift.size(); ++k) work = std::max(work, std::abs(drift[k] - residual[k]));
  EXPECT_GT(work, 2.0 * p::kRho * kDuration / s);
}

// momentum_drift = (L − L0) / |L0|. With q2 = q̇2 = 0 the arm is one rigid
// body turning about the base: L = I q̇1 = I ω (1 − μ t), so the signed drift
// is −μ t and its largest magnitude μ T = 0.1.
TEST(MetricsByHand, MomentumDriftIsRelativeToTheInitialMomentum) {
  const json& run = run_of("prescribed_spin", "zero_gravity_spin");
  expect_rel(metric(run, "momentum_drift_max"), p::kMu * kDuration, "μ T = 0.1");
  expect_series(run, "momentum_drift", [](double t) { return -p::kMu * t; });
}

// timestep_sweep, T = 0.4 s. The error is |q2| = sweep_rate(dt) t, largest
// at T: 200 dt² · 0.4 = 0.128, 0.032, 0.008 rad at dt = 0.04, 0.02, 0.01 s,
// and 200 · 0.005² · 2 · 0.4 = 0.004 rad at 0.005 s (doubled). Through
// dt = 0.02, 0.01, 0.005, evenly spaced in ln dt, the least-squares slope is
// the end-to-end slope: ln(0.032 / 0.004) / ln 4 = ln 8 / ln 4 = 1.5. The
// engine declares order 1: convergence_order_error = |1.5 − 1| = 0.5. Any
// other selection gives another slope: the two coarser points 2, the two
// finer 1, all four 1.7; ln errors against log10 dt 3.45.
constexpr double kSweepHorizon = 0.4;                      // [s]
const double kSweepOrder = std::log(8.0) / std::log(4.0);  // = 1.5

void expect_sweep(const json& run, const std::vector<double>& dts, const json& fitted) {
  ASSERT_EQ(series(run, "dt"), dts);
  const std::vector<double> error = series(run, "error");
  ASSERT_EQ(error.size(), dts.size());
  for (std::size_t i = 0; i < dts.size(); ++i)
    expect_rel(error[i], p::sweep_rate(dts[i]) * kSweepHorizon, "error at dt " + std::to_string(dts[i]));
  EXPECT_EQ(run.at("series").at("fitted"), fitted);
  EXPECT_EQ(run.at("metrics").at("points_fitted"), 3);
  EXPECT_EQ(run.at("metrics").at("expected_order"), p::kDeclaredOrder);
  expect_rel(metric(run, "convergence_order"), kSweepOrder, "ln 8 / ln 4");
  expect_rel(metric(run, "convergence_order_error"), std::abs(kSweepOrder - p::kDeclaredOrder), "|1.5 − 1|");
  expect_rel(metric(run, "finest_error"), 0.004, "2 · 200 · 0.005² · 0.4 rad");
}

// The coarsest step (0.128 rad, above the 0.1 rad cut) is left out.
TEST(MetricsByHand, FittedOrderLeavesOutErrorsAboveTheCut) {
  expect_sweep(run_of("prescribed_sweep", "timestep_sweep"), {0.04, 0.02, 0.01, 0.005},
               json({false, true, true, true}));
}

// Every step fitted: the slope through all of them, first and last included.
TEST(MetricsByHand, FittedOrderIsTheLeastSquaresSlopeOfLogErrorOnLogDt) {
  expect_sweep(run_of("prescribed_sweep", "all_fitted"), {0.02, 0.01, 0.005}, json({true, true, true}));
}

// integrator_matched: the twin (analytic semi-implicit Euler) turns the arm
// rigidly too, so the error is joint 2's offset again (max 0.0625 rad), and
// its energy stays S while the engine's is E0 + β t (t − 2 t_p) with E0 = 2 J:
// max |E − S| / S = (S − 2 + β t_p²) / S = 0.643605.
TEST(MetricsByHand, SameSchemeComparisonAgainstTheTwin) {
  const json& run = run_of("prescribed_trajectory", "matched");
  const double s = energy_scale(), e0 = p::kKinetic0 + p::kPotential0;
  expect_rel(metric(run, "matched_trajectory_max_error"), p::kAlpha * p::kPeak * p::kPeak, "α t_p²");
  expect_rel(metric(run, "matched_energy_max"), (s - e0 + p::kBeta * p::kPeak * p::kPeak) / s,
             "(S − E0 + β t_p²) / S");
  expect_series(run, "energy_difference",
                [s, e0](double t) { return (e0 + p::kBeta * t * (t - 2 * p::kPeak) - s) / s; });
}

// joint_separation_max = max_k separation(t_k) = σ T = 1e-4 · 2 = 2e-4 m.
TEST(MetricsByHand, JointSeparationIsTheLargestGap) {
  const json& run = run_of("prescribed_trajectory", "free_swing");
  expect_rel(metric(run, "joint_separation_max"), p::kSeparationRate * kDuration, "σ T");
  expect_series(run, "joint_separation", [](double t) { return p::kSeparationRate * t; });
}

// steps_per_second = steps / wall, real_time_factor = T / wall: one wall time,
// so their ratio is T / steps = dt whatever the machine's speed.
TEST(MetricsByHand, SpeedFiguresShareOneWallTime) {
  const json& run = run_of("prescribed_trajectory", "free_swing");
  expect_rel(metric(run, "real_time_factor"), metric(run, "steps_per_second") * kDt,
             "T / wall = dt · steps / wall");
}

}  // namespace
}  // namespace crossdyn::testing
