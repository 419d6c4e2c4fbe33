// The numeric helpers behind the metrics.
#include <gtest/gtest.h>

#include <cmath>

#include "harness/metrics.hpp"

namespace crossdyn::harness {
namespace {

TEST(Metrics, SlopeOfALine) {
  EXPECT_NEAR(slope({1, 2, 3, 4}, {3, 5, 7, 9}), 2.0, 1e-15);
  // log-log of e = C dt^4 gives order 4
  std::vector<double> x, y;
  for (double dt : {4e-3, 2e-3, 1e-3})
    x.push_back(std::log(dt)), y.push_back(std::log(3.0 * std::pow(dt, 4)));
  EXPECT_NEAR(slope(x, y), 4.0, 1e-12);
}

TEST(Metrics, AngleErrorsWrapAround2Pi) {
  Trajectory a, b;
  a.t = b.t = {0.0};
  a.q = {(Eigen::VectorXd(2) << M_PI - 1e-3, 0.0).finished()};
  b.q = {(Eigen::VectorXd(2) << -M_PI + 1e-3, 1e-5).finished()};
  EXPECT_NEAR(angle_errors(a, b)[0], 2e-3, 1e-12);  // not 2π − 2e-3
}

// Differences of ±6 rad (just short of ±2π) are −(2π − 6) and +(2π − 6)
// modulo 2π, a difference of two turns and 0.1 rad is 0.1, and the largest
// joint counts. fmod instead of remainder gets the first two wrong, no wrap
// the first three.
TEST(Metrics, AngleErrorsWrapBothWaysAndTakeTheLargestJoint) {
  auto v = [](double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); };
  Trajectory run, ref;
  run.t = ref.t = {0.0, 1.0, 2.0, 3.0};
  run.q = {v(3.0, 0.0), v(-3.0, 0.0), v(4 * M_PI + 0.2, 0.0), v(1.0, -0.3)};
  ref.q = {v(-3.0, 0.25), v(3.0, 0.1), v(0.1, 0.05), v(1.0, 0.0)};
  const std::vector<double> e = angle_errors(run, ref);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_NEAR(e[0], 2 * M_PI - 6.0, 1e-15);  // joint 1: 0.2832 > joint 2: 0.25
  EXPECT_NEAR(e[1], 2 * M_PI - 6.0, 1e-15);  // −6 rad is +0.2832 rad
  EXPECT_NEAR(e[2], 0.1, 1e-14);             // two turns and 0.1 rad (rounding of 4π + 0.2: 1.8e-15)
  EXPECT_NEAR(e[3], 0.3, 1e-15);             // joint 2, negative
}

// Three points off a line: (n Σxy − Σx Σy) / (n Σx² − (Σx)²) = (21 − 12) / (15 − 9).
TEST(Metrics, SlopeIsTheLeastSquaresFit) { EXPECT_NEAR(slope({0, 1, 2}, {0, 1, 3}), 1.5, 1e-15); }

TEST(Metrics, MaxAbsOfTakesMagnitudes) { EXPECT_EQ(max_abs_of({-3.0, 2.0}), 3.0); }

TEST(Metrics, FirstTimeAbove) {
  EXPECT_EQ(first_time_above({0, 1, 2}, {0, 5, 9}, 4.0), 1.0);
  EXPECT_TRUE(std::isnan(first_time_above({0, 1}, {0, 1}, 4.0)));
  EXPECT_EQ(first_time_above({0, 1, 2}, {0, 4, 5}, 4.0), 2.0);  // strictly above
}

TEST(Metrics, ErrorStats) {
  ErrorStats s;
  s.add((Eigen::VectorXd(2) << 1.0, 2.0).finished(), (Eigen::VectorXd(2) << 1.5, 2.0).finished());
  EXPECT_EQ(s.max_abs, 0.5);
  EXPECT_EQ(s.max_rel(), 0.25);
  EXPECT_NEAR(s.rms_abs(), std::sqrt(0.125), 1e-15);
}

}  // namespace
}  // namespace crossdyn::harness
