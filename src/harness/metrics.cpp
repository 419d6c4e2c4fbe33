#include "harness/metrics.hpp"

#include <cmath>
#include <stdexcept>

namespace crossdyn::harness {

std::vector<double> angle_errors(const Trajectory& run, const Trajectory& ref) {
  if (run.t.size() != ref.t.size()) throw std::logic_error("trajectories sampled differently");
  std::vector<double> e(run.t.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    double m = 0.0;
    for (Eigen::Index i = 0; i < run.q[k].size() && !std::isnan(m); ++i) {
      const double d = std::abs(std::remainder(run.q[k][i] - ref.q[k][i], 2 * M_PI));
      m = std::isnan(d) ? d : std::max(m, d);  // a NaN angle is a NaN error, not skipped
    }
    e[k] = m;
  }
  return e;
}

// A NaN anywhere makes the maximum NaN (std::max would drop it and report
// the largest finite value, so a non-finite sample could pass a check); a
// NaN metric is written null and fails its check (docs/reliability.md).
double max_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) {
    if (std::isnan(x)) return x;
    m = std::max(m, x);
  }
  return m;
}

double max_abs_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) {
    if (std::isnan(x)) return x;
    m = std::max(m, std::abs(x));
  }
  return m;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double d = n * sxx - sx * sx;
  return d != 0.0 ? (n * sxy - sx * sy) / d : 0.0;
}

double first_time_above(const std::vector<double>& t, const std::vector<double>& v, double threshold) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (v[k] > threshold) return t[k];
  return std::nan("");
}

double ErrorStats::add(const Eigen::MatrixXd& x, const Eigen::MatrixXd& r) {
  // Eigen's maxCoeff and std::max both may skip a NaN: a non-finite entry
  // makes this sample's error, and every statistic from then on, NaN.
  const bool finite = x.allFinite() && r.allFinite();
  const double e = finite ? (x - r).cwiseAbs().maxCoeff() : std::nan("");
  max_abs = std::isnan(max_abs) || std::isnan(e) ? std::nan("") : std::max(max_abs, e);
  max_ref = std::max(max_ref, r.cwiseAbs().maxCoeff());
  sum_sq += (x - r).squaredNorm();
  count += x.size();
  return e;
}

double ErrorStats::rms_abs() const { return count ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0; }

}  // namespace crossdyn::harness
