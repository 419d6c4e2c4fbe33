// Engine info and capabilities as JSON: one description, used by
// `crossdyn engines --json`, results.json and the reports' defaults audit.
#pragma once

#include <nlohmann/json.hpp>

#include "crossdyn/engine.hpp"

namespace crossdyn::results {

using Json = nlohmann::ordered_json;

Json to_json(const Capability& c);
Json to_json(const Capabilities& c);
Json to_json(const EngineInfo& info);  // settings included, with the engine default beside each

}  // namespace crossdyn::results
