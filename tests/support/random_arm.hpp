// Seeded random arms and states for property tests. Every test that uses
// them prints its seed on failure through the test name.
#pragma once

#include <Eigen/Core>
#include <random>

#include "crossdyn/arm.hpp"

namespace crossdyn::testing {

// Links 0.2-1.5 m long, 0.02-0.3 m thick, 0.3-5 kg; damping zero or up to
// 2 N·m·s/rad when `damped`; gravity anywhere in the plane up to 12 m/s².
inline Arm random_arm(std::mt19937_64& rng, int n, bool damped = false) {
  std::uniform_real_distribution<double> len(0.2, 1.5), thick(0.02, 0.3), mass(0.3, 5.0), damp(0.0, 2.0),
      g(-12.0, 12.0);
  Arm arm;
  arm.name = "random";
  arm.gravity = {g(rng), g(rng), 0.0};
  for (int i = 0; i < n; ++i)
    arm.links.push_back({len(rng), thick(rng), thick(rng), mass(rng), damped ? damp(rng) : 0.0});
  return arm;
}

// Uniform in [-scale, scale] per entry.
inline Eigen::VectorXd random_vector(std::mt19937_64& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace crossdyn::testing
