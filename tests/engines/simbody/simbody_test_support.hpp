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

// contract.md's spatial headline arm (models/arm3d.yaml once the model
// loader reads axes): base yaw about the vertical y, shoulder about z, roll
// of the last link about its own length x; width != height.
inline Arm arm3d() {
  Arm arm;
  arm.name = "arm3d";
  arm.links = {{1.0, 0.10, 0.05, 2.0, 0.0, {0, 1, 0}},
               {0.8, 0.08, 0.05, 1.5, 0.0, {0, 0, 1}},
               {0.6, 0.06, 0.04, 1.0, 0.0, {1, 0, 0}}};
  validate_arm(arm, "arm3d");
  return arm;
}

// Four links on oblique unit axes, damped, gravity off the axes: no symmetry
// for a frame or sign mistake to hide behind.
inline Arm oblique_arm() {
  Arm arm;
  arm.name = "arm4-oblique";
  arm.gravity = {0.3, -9.7, 1.1};
  auto unit = [](double x, double y, double z) {
    const double n = std::sqrt(x * x + y * y + z * z);
    return std::array<double, 3>{x / n, y / n, z / n};
  };
  arm.links = {{0.9, 0.07, 0.04, 1.7, 0.2, unit(0.2, 1.0, 0.1)},
               {0.7, 0.05, 0.09, 1.2, 0.0, unit(1.0, -0.3, 0.5)},
               {0.5, 0.06, 0.03, 0.8, 0.35, unit(0.0, 0.4, 1.0)},
               {0.4, 0.03, 0.05, 0.5, 0.1, unit(-0.6, 0.2, 0.7)}};
  validate_arm(arm, "arm4-oblique");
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
