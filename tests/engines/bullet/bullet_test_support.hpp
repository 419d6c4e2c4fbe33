// Helpers shared by the Bullet engine tests.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <memory>
#include <string>

#include "crossdyn/engine.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::testing {

inline Arm arm3() { return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml"); }

inline std::unique_ptr<Engine> make_engine(const std::string& id, const Arm& arm, double dt = 1e-3,
                                           std::map<std::string, std::string> options = {}) {
  EngineConfig config;
  config.dt = dt;
  config.options = std::move(options);
  return Registry::instance().create(EngineId::parse(id), arm, config);
}

// max |x - ref| over max(1, max |ref|): relative on random arms (qdd up to
// ~1e3 rad/s^2), absolute on small entries.
inline double relative(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) {
  return (x - ref).cwiseAbs().maxCoeff() / std::max(1.0, ref.cwiseAbs().maxCoeff());
}

// A named arm for a parameterised check.
struct ArmCase {
  std::string name;
  Arm arm;
};

inline bool has_engine(const std::string& name) { return Registry::instance().find(name) != nullptr; }

inline std::string registry_problems() {
  std::string all;
  for (const auto& p : Registry::instance().problems()) all += p + "\n";
  return all;
}

inline const Setting* find_setting(const EngineInfo& info, const std::string& name) {
  for (const Setting& s : info.settings)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace crossdyn::testing
