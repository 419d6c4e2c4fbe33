// Small numeric helpers behind the metrics of docs/metrics.md.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "harness/trajectory.hpp"

namespace crossdyn::harness {

// Per sample: max over joints of |remainder(q − q_ref, 2π)| [rad]. Angles are
// compared modulo 2π because maximal-coordinate engines report (−π, π].
std::vector<double> angle_errors(const Trajectory& run, const Trajectory& ref);

double max_of(const std::vector<double>& v);
double max_abs_of(const std::vector<double>& v);
// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y);
// First t[k] with v[k] > threshold, NaN if none.
double first_time_above(const std::vector<double>& t, const std::vector<double>& v, double threshold);

// Running error statistics of an engine quantity against the analytic one:
// max |x − r|, max |r| (for the relative figure), and the RMS of entries.
struct ErrorStats {
  double max_abs = 0.0, max_ref = 0.0, sum_sq = 0.0;
  long count = 0;
  // Returns this sample's max |x − r|.
  double add(const Eigen::MatrixXd& x, const Eigen::MatrixXd& r);
  double max_rel() const { return max_ref > 0 ? max_abs / max_ref : max_abs; }
  double rms_abs() const;
};

}  // namespace crossdyn::harness
