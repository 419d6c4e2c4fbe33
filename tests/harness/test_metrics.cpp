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

TEST(Metrics, FirstTimeAbove) {
  EXPECT_EQ(first_time_above({0, 1, 2}, {0, 5, 9}, 4.0), 1.0);
  EXPECT_TRUE(std::isnan(first_time_above({0, 1}, {0, 1}, 4.0)));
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
