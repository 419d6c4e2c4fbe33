// Shared by the Simbody adapter tests: the plugin through crossdyn's
// registry, the arms they run on, random states.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::test {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

inline std::unique_ptr<Engine> make(const std::string& id, const Arm& arm, double dt = 1e-3,
                                    std::map<std::string, std::string> options = {}) {
  EngineConfig config;
  config.dt = dt;
  config.options = std::move(options);
  return Registry::instance().create(EngineId::parse(id), arm, config);
}

inline Arm model(const std::string& name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}

// models/arm4_oblique.yaml made harder still: joints damped and gravity off
// every axis, so no symmetry is left for a frame or sign mistake to hide
// behind.
inline Arm oblique_damped_arm() {
  Arm arm = model("arm4_oblique");
  arm.name = "arm4_oblique_damped_tilted";
  arm.gravity = {0.3, -9.7, 1.1};
  const double damping[] = {0.2, 0.0, 0.35, 0.1};
  for (int i = 0; i < arm.dof(); ++i) arm.links[i].damping = damping[i];
  validate_arm(arm, arm.name);
  return arm;
}

struct States {
  explicit States(int n, unsigned seed = 7) : n_(n), rng_(seed) {}
  Vector next(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Vector v(n_);
    for (int i = 0; i < n_; ++i) v[i] = u(rng_);
    return v;
  }
  int n_;
  std::mt19937 rng_;
};

inline double max_abs(const Eigen::MatrixXd& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace crossdyn::test
