// The closed-form motion and energy of the `prescribed` test engine
// (tests/harness/prescribed_plugin.cpp), shared with the tests that check
// every trajectory metric against values worked out by hand
// (tests/harness/test_metrics_by_hand.cpp).
//
// The arm is tests/harness/data/prescribed_arm2_no_gravity.yaml, released
// straight (q2 = 0) and spinning (q̇ = (ω, 0)): without gravity or torque a
// straight chain turns rigidly, so the harness's reference is exactly
// q_ref(t) = (q1(0) + ω t, 0) (every Coriolis term carries sin q2 = 0). The
// engine reports that motion plus the known offsets below, so each metric's
// value follows by hand. t = k dt, counted in steps as the harness does.
//
// Variants:
//  - trajectory: q2 = offset(t) ≤ 0; q1 reported in (−π, π] (as
//    maximal-coordinate engines do) and q2 in [0, 2π), so that both joints'
//    angles differ from the reference's by −2π or +2π at times;
//    T = kKinetic0 + kBeta t², U = kPotential0 − 2 kBeta kPeak t
//    (so E − E0 = energy_change(t)); joint separation kSeparationRate t.
//  - driven: the same motion; T = kKinetic0 + W(t) + kRho t, U = kPotential0,
//    W the work the held torques did on the prescribed motion (the engine
//    sums τ_kᵀ (q_{k+1} − q_k) itself), so E − E0 − W = kRho t.
//  - spin: q = q(0) + q̇(0) t but q̇ reported as q̇(0) (1 − kMu t); no energy
//    of its own (the harness takes the analytic energy of the joint state).
//  - sweep: q2 = −sweep_rate(dt) t, energy constant.
#pragma once

#include <cmath>

namespace crossdyn::testing::prescribed {

// trajectory, driven: q2(t) = offset(t) = −kAlpha t (2 kPeak − t) [rad], a dip
// to −kAlpha kPeak² at t = kPeak and back up towards zero.
constexpr double kAlpha = 0.04;  // [rad/s²]
constexpr double kPeak = 1.25;   // [s]
inline double offset(double t) { return -kAlpha * t * (2.0 * kPeak - t); }
inline double offset_rate(double t) { return -2.0 * kAlpha * (kPeak - t); }

// trajectory: the engine's own energy [J], split so that both T and U move.
constexpr double kKinetic0 = 3.0;     // [J], deliberately not the arm's true T
constexpr double kPotential0 = -1.0;  // [J]
constexpr double kBeta = 0.1;         // [J/s²]
// E(t) − E(0) = kBeta t (t − 2 kPeak) [J]: down to −kBeta kPeak² at kPeak.
inline double energy_change(double t) { return kBeta * t * (t - 2.0 * kPeak); }

constexpr double kSeparationRate = 1e-4;  // trajectory: joint separation [m/s]
constexpr double kRho = 0.05;             // driven: energy gained beyond the work done [J/s]
constexpr double kMu = 0.05;              // spin: joint rates fall as (1 − kMu t) [1/s]

// sweep: q2 = −sweep_rate(dt) t with sweep_rate(dt) = kSweepK dt² [rad/s], a
// second-order error, doubled at steps below kSweepKinkDt so that the fitted
// slope depends on exactly which steps are fitted.
constexpr double kSweepK = 200.0;        // [1/s³]
constexpr double kSweepKinkDt = 0.0075;  // [s]
inline double sweep_rate(double dt) { return kSweepK * dt * dt * (dt < kSweepKinkDt ? 2.0 : 1.0); }

// The adapter's declared stepper (what convergence_order_error compares with).
constexpr int kDeclaredOrder = 1;

}  // namespace crossdyn::testing::prescribed
