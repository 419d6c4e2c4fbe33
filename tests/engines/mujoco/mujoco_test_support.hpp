// Helpers shared by the mujoco engine tests.
#pragma once

#include <memory>
#include <string>

#include "crossdyn/engine.hpp"
#include "engine/registry.hpp"

namespace crossdyn::testing {

// Engine `id` on `arm` at step dt [s], with the mujoco and analytic plugins
// loaded from this build (the tests run before they are installed).
inline std::unique_ptr<Engine> make_engine(const std::string& id, const Arm& arm, double dt = 1e-3) {
  Registry& r = Registry::instance();
  if (!r.find("mujoco")) r.load_plugin(CROSSDYN_MUJOCO_PLUGIN);
  if (!r.find("analytic")) r.load_plugin(CROSSDYN_ANALYTIC_PLUGIN);
  EngineConfig config;
  config.dt = dt;
  return r.create(EngineId::parse(id), arm, config);
}

}  // namespace crossdyn::testing
