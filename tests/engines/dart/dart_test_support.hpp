// Helpers shared by the DART engine tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include "crossdyn/engine.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::testing {

inline Arm model(const std::string& name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}
inline Arm arm3() { return model("arm3"); }
inline Arm arm3_damped() { return model("arm3_damped"); }
inline Arm arm3d() { return model("arm3d"); }  // the contract's spatial headline arm

// models/arm4_oblique.yaml (two oblique axes) with joint damping and gravity
// off every axis, so that every term of the dynamics shows.
inline Arm arm4_oblique_damped() {
  Arm arm = model("arm4_oblique");
  arm.name = "arm4_oblique_damped";
  arm.gravity = {0.3, -9.81, 1.2};
  const double damping[] = {0.4, 0.1, 0.0, 0.7};  // [N·m·s/rad]
  for (int i = 0; i < 4; ++i) arm.links[i].damping = damping[i];
  return arm;
}

inline Eigen::Vector3d gravity(const Arm& arm) { return {arm.gravity[0], arm.gravity[1], arm.gravity[2]}; }

// Any engine by id; the dart plugin is loaded from this build's plugin
// directory if the registry's scan did not find it.
inline std::unique_ptr<Engine> make_engine(const std::string& id, const Arm& arm, double dt = 1e-3,
                                           std::map<std::string, std::string> options = {}) {
  Registry& r = Registry::instance();
  if (!r.find("dart")) r.load_plugin(CROSSDYN_DART_PLUGIN);
  EngineConfig config;
  config.dt = dt;
  config.options = std::move(options);
  return r.create(EngineId::parse(id), arm, config);
}
inline std::unique_ptr<Engine> make_dart(const Arm& arm, double dt = 1e-3) {
  return make_engine("dart", arm, dt);
}

inline const Setting* find_setting(const EngineInfo& info, const std::string& name) {
  for (const Setting& s : info.settings)
    if (s.name == name) return &s;
  return nullptr;
}

// max |got - want| / max(1, max |want|), normwise as in the conformance suite.
inline double relative(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).cwiseAbs().maxCoeff() / std::max(1.0, want.cwiseAbs().maxCoeff());
}

}  // namespace crossdyn::testing
