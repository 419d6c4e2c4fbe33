#include "harness/scenario.hpp"

#include <stdexcept>

#include "engine/registry.hpp"

namespace crossdyn::harness {

EngineFactory registry_engines() {
  return [](const std::string& id, const std::map<std::string, std::string>& options, const Arm& arm,
            double dt) {
    EngineConfig config;
    config.dt = dt;
    config.options = options;
    return Registry::instance().create(EngineId::parse(id), arm, config);
  };
}

TrajectorySpec Scenario::reference_trajectory(const SuiteModel&, double) const {
  throw std::logic_error("this scenario needs no reference");
}

const MetricInfo* ScenarioType::metric(const std::string& metric_name) const {
  for (const MetricInfo& m : metrics)
    if (m.name == metric_name) return &m;
  return nullptr;
}

const ScenarioType* find_scenario_type(const std::string& name) {
  for (const ScenarioType* t : scenario_types())
    if (t->name == name) return t;
  return nullptr;
}

std::string scenario_type_names(bool trajectory_bases_only) {
  std::string s;
  for (const ScenarioType* t : scenario_types())
    if (!trajectory_bases_only || t->trajectory) s += (s.empty() ? "" : ", ") + t->name;
  return s;
}

}  // namespace crossdyn::harness
