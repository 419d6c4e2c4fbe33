// Seeded random joint states for the scenarios that sample states
// (docs/metrics.md): q ∈ [−π, π] rad, q̇ ∈ [−3, 3] rad/s, q̈ ∈ [−10, 10]
// rad/s², uniform, each vector drawn joint by joint from one generator.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <random>

namespace crossdyn::harness {

class RandomStates {
 public:
  RandomStates(std::uint64_t seed, int dof) : rng_(seed), n_(dof) {}
  Eigen::VectorXd angles() { return draw(angle_); }         // [rad]
  Eigen::VectorXd rates() { return draw(rate_); }           // [rad/s]
  Eigen::VectorXd accelerations() { return draw(accel_); }  // [rad/s²]

 private:
  Eigen::VectorXd draw(std::uniform_real_distribution<double>& d) {
    Eigen::VectorXd v(n_);
    for (auto& x : v) x = d(rng_);
    return v;
  }
  std::mt19937_64 rng_;
  int n_;
  std::uniform_real_distribution<double> angle_{-M_PI, M_PI}, rate_{-3.0, 3.0}, accel_{-10.0, 10.0};
};

}  // namespace crossdyn::harness
