#include "results/engine_json.hpp"

namespace crossdyn::results {

Json to_json(const Capability& c) {
  Json j{{"support", to_string(c.support)}};
  if (!c.how.empty()) j["how"] = c.how;
  return j;
}

Json to_json(const Capabilities& c) {
  return {{"inverse_dynamics", to_json(c.inverse_dynamics)},
          {"forward_dynamics", to_json(c.forward_dynamics)},
          {"mass_matrix", to_json(c.mass_matrix)},
          {"bias", to_json(c.bias)},
          {"energy", to_json(c.energy)},
          {"joint_separation", to_json(c.joint_separation)},
          {"tip_position", to_json(c.tip_position)},
          {"tip_jacobian", to_json(c.tip_jacobian)}};
}

Json to_json(const EngineInfo& info) {
  Json settings = Json::array();
  for (const Setting& s : info.settings)
    settings.push_back({{"name", s.name},
                        {"value", s.value},
                        {"engine_default", s.engine_default},
                        {"overridden", s.overridden()},
                        {"note", s.note}});
  return {{"id", info.id()},
          {"library", info.library},
          {"version", info.version},
          {"version_source", info.version_source},
          {"precision", info.precision},
          {"coordinates", info.coordinates},
          {"integrator", info.integrator},
          {"integrator_order", info.integrator_order},
          {"matched_integrator", info.matched_integrator},
          {"settings", settings}};
}

}  // namespace crossdyn::results
