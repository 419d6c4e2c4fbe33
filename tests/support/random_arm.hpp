// Seeded random arms and states for property tests. Every test that uses
// them prints its seed on failure through the test name.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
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

// A joint axis: x, y or z exactly, or an oblique unit vector uniform on the
// sphere, each with probability 1/4.
inline std::array<double, 3> random_axis(std::mt19937_64& rng) {
  const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
  if (kind < 3) {
    std::array<double, 3> k{0.0, 0.0, 0.0};
    k[kind] = 1.0;
    return k;
  }
  std::normal_distribution<double> n(0.0, 1.0);
  const double x = n(rng), y = n(rng), z = n(rng), r = std::sqrt(x * x + y * y + z * z);
  return {x / r, y / r, z / r};
}

// A spatial arm: random_arm's links, every joint axis from random_axis, and
// gravity anywhere in space up to 12 m/s² per component.
inline Arm random_spatial_arm(std::mt19937_64& rng, int n, bool damped = false) {
  Arm arm = random_arm(rng, n, damped);
  arm.name = "random_spatial";
  arm.gravity[2] = std::uniform_real_distribution<double>(-12.0, 12.0)(rng);
  for (Link& l : arm.links) l.axis = random_axis(rng);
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
