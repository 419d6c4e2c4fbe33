#include "harness/suite.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <boost/uuid/detail/sha1.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "crossdyn/engine.hpp"
#include "engine/registry.hpp"
#include "harness/suite_reader.hpp"
#include "model/model_file.hpp"

namespace crossdyn::harness {
namespace {

namespace fs = std::filesystem;

// Engines this project has adapters for: one of these missing from the build
// is reported missing (a failure unless allowed); any other unknown name is
// a typo and an input error, unless the entry says `optional: true` (an
// out-of-tree engine this machine may lack).
const std::set<std::string> kProjectEngines = {"analytic", "mujoco", "bullet",  "bullet-rigid", "bullet-f32",
                                               "ode",      "dart",   "simbody", "box2d"};

// The keys of a scenario entry that this parser reads; the rest are its unit's.
const std::set<std::string> kCommonScenarioKeys = {"name", "type", "engines", "models", "thresholds"};

std::string sha1_hex(const std::string& bytes) {
  boost::uuids::detail::sha1 h;
  h.process_bytes(bytes.data(), bytes.size());
  boost::uuids::detail::sha1::digest_type d;
  h.get_digest(d);
  char buf[41];
  for (int i = 0; i < 5; ++i) std::snprintf(buf + 8 * i, 9, "%08x", d[i]);
  return buf;
}

// `model: FILE` or `models: [FILE, ...]`, paths relative to the suite file.
std::vector<SuiteModel> read_models(const Reader& r, const YAML::Node& root, const std::string& path) {
  const YAML::Node one = root["model"], many = root["models"];
  if (one && many) r.fail(many, "models", "give either model: or models:, not both");
  if (!one && !many)
    r.fail(root, "model", "missing (path of a model file relative to the suite, or models: [FILE, ...])");
  std::vector<std::pair<YAML::Node, std::string>> entries;  // node, field
  if (one) {
    entries.push_back({one, "model"});
  } else {
    if (!many.IsSequence() || many.size() == 0)
      r.fail(many, "models", "must be a non-empty list of model files (relative to the suite)");
    for (std::size_t i = 0; i < many.size(); ++i)
      entries.push_back({many[i], "models[" + std::to_string(i) + "]"});
  }
  std::vector<SuiteModel> models;
  for (const auto& [node, field] : entries) {
    SuiteModel m;
    m.file = (fs::path(path).parent_path() / r.text(node, field)).lexically_normal().string();
    try {
      m.arm = load_arm_file(m.file);
    } catch (const InputError& e) {
      r.fail(node, field, e.what());
    }
    m.name = m.arm.name;
    for (const SuiteModel& other : models)
      if (other.name == m.name)
        r.fail(node, field,
               "model name '" + m.name + "' is already " + other.file +
                   "'s (models are told apart by name: set `name:` in the model file)");
    models.push_back(std::move(m));
  }
  return models;
}

EngineSpec read_engine(const Reader& r, const YAML::Node& e, const std::string& where) {
  EngineSpec spec;
  // (yaml-cpp nodes are references: assigning one would overwrite `e`.)
  YAML::Node id_node;
  id_node.reset(e);
  if (e.IsMap()) {
    r.keys(e, where, {"id", "options", "label", "optional"});
    if (const YAML::Node o = e["optional"]) {
      if (!o.IsScalar() || (o.Scalar() != "true" && o.Scalar() != "false"))
        r.fail(o, where + ".optional", "must be true or false");
      spec.optional = o.Scalar() == "true";
    }
    if (!e["id"]) r.fail(e, where + ".id", "missing");
    id_node.reset(e["id"]);
    if (e["options"] && !e["options"].IsMap())
      r.fail(e["options"], where + ".options", "must map option names to values");
  }
  const std::string text = r.text(id_node, where);
  EngineId id;
  try {
    id = EngineId::parse(text);
  } catch (const InputError& ex) {
    r.fail(id_node, where, ex.what());
  }
  if (Registry::instance().find(id.name)) {
    try {
      spec.id = Registry::instance().canonical(id);
    } catch (const InputError& ex) {
      r.fail(id_node, where, ex.what());
    }
  } else if (kProjectEngines.count(id.name) || spec.optional) {
    spec.id = id.str();  // not in this crossdyn: the run reports it missing
  } else {
    r.fail(id_node, where, "unknown engine '" + id.name + "' (see `crossdyn engines`)");
  }
  if (e.IsMap() && e["options"])
    for (const auto& kv : e["options"])
      spec.options[r.text(kv.first, where + ".options key")] =
          r.text(kv.second, where + ".options." + kv.first.Scalar());
  spec.label = spec.id;
  for (const auto& [k, v] : spec.options) spec.label += " " + k + "=" + v;
  if (e.IsMap() && e["label"]) spec.label = r.text(e["label"], where + ".label");
  return spec;
}

// `engines: [label, ...]` of a scenario: labels, ids, or a bare engine name
// (then its one option-less entry).
std::vector<std::string> read_scenario_engines(const Reader& r, const YAML::Node& e, const std::string& field,
                                               const Suite& suite) {
  if (!e.IsSequence()) r.fail(e, field, "must be a list of engine labels");
  std::vector<std::string> out;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const std::string label = r.text(e[k], field);
    std::string resolved;
    for (const EngineSpec& spec : suite.engines)
      if (spec.label == label || spec.id == label ||
          (label.find(':') == std::string::npos && spec.id.rfind(label + ":", 0) == 0 &&
           spec.options.empty()))
        resolved = spec.label;
    if (resolved.empty()) r.fail(e[k], field, "'" + label + "' is not one of the suite's engines");
    out.push_back(resolved);
  }
  return out;
}

std::vector<std::string> read_scenario_models(const Reader& r, const YAML::Node& m, const std::string& field,
                                              const Suite& suite) {
  if (!m.IsSequence() || m.size() == 0) r.fail(m, field, "must be a non-empty list of model names");
  std::string names;
  for (const SuiteModel& sm : suite.models) names += (names.empty() ? "" : ", ") + sm.name;
  std::vector<std::string> out;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const std::string name = r.text(m[k], field);
    bool known = false;
    for (const SuiteModel& sm : suite.models) known |= sm.name == name;
    if (!known) r.fail(m[k], field, "'" + name + "' is not one of the suite's models (" + names + ")");
    if (std::find(out.begin(), out.end(), name) != out.end())
      r.fail(m[k], field, "'" + name + "' listed twice");
    out.push_back(name);
  }
  return out;
}

Thresholds read_thresholds(const Reader& r, const YAML::Node& t, const std::string& at,
                           const ScenarioType& type, const std::vector<std::string>& models) {
  if (!t.IsMap()) r.fail(t, at + ".thresholds", "must map metric names to bounds");
  Thresholds out;
  for (const auto& kv : t) {
    const std::string metric = r.text(kv.first, at + ".thresholds key");
    const std::string field = at + ".thresholds." + metric;
    const MetricInfo* info = type.metric(metric);
    if (!info || !info->checkable) {
      std::string list;
      for (const MetricInfo& m : type.metrics)
        if (m.checkable) list += (list.empty() ? "" : ", ") + m.name;
      r.fail(kv.first, field, "not a metric of " + type.name + " (" + list + ")");
    }
    // A bound is a number, or `none`: measured and reported, not checked.
    auto bound = [&](const YAML::Node& v, const std::string& f) {
      if (v.IsScalar() && v.Scalar() == "none") return std::numeric_limits<double>::quiet_NaN();
      return r.number(v, f);
    };
    if (kv.second.IsMap()) {
      for (const auto& ev : kv.second) {
        const std::string key = r.text(ev.first, field + " key");
        // "MODEL/KEY": a bound for one of this scenario's models only.
        if (const auto slash = key.find('/'); slash != std::string::npos) {
          const std::string model = key.substr(0, slash);
          if (std::find(models.begin(), models.end(), model) == models.end()) {
            std::string list;
            for (const std::string& m : models) list += (list.empty() ? "" : ", ") + m;
            r.fail(ev.first, field + "." + key,
                   "'" + model + "' is not a model of this scenario (" + list + ")");
          }
          if (slash + 1 == key.size()) r.fail(ev.first, field + "." + key, "an engine key must follow '/'");
        }
        out[metric][key] = bound(ev.second, field + "." + key);
      }
    } else {
      out[metric]["default"] = bound(kv.second, field);
    }
  }
  return out;
}

}  // namespace

const SuiteModel& Suite::model(const std::string& model_name) const {
  for (const SuiteModel& m : models)
    if (m.name == model_name) return m;
  throw std::logic_error("no model " + model_name + " in suite " + name);
}

Suite load_suite(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open suite file");
  std::stringstream bytes;
  bytes << in.rdbuf();
  const Reader r{path};
  YAML::Node root;
  try {
    root = YAML::Load(bytes.str());
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  r.keys(
      root, "",
      {"name", "model", "models", "engines", "scenarios", "timeout", "jobs", "reference", "baseline_factor"});

  Suite suite;
  suite.path = path;
  suite.fingerprint = sha1_hex(bytes.str());
  suite.name = root["name"] ? r.text(root["name"], "name") : fs::path(path).stem().string();
  suite.models = read_models(r, root, path);
  if (root["timeout"]) suite.timeout = r.positive(root["timeout"], "timeout");
  // 0: one per core. 4096 is far past any machine this runs on, and keeps a
  // typo from forking thousands of processes.
  if (root["jobs"]) suite.jobs = r.whole(root["jobs"], "jobs", 0, 4096);
  if (root["reference"]) suite.reference = read_reference_settings(r, root["reference"]);
  if (root["baseline_factor"]) {
    suite.baseline_factor = r.number(root["baseline_factor"], "baseline_factor");
    if (!(suite.baseline_factor >= 1.0))
      r.fail(root["baseline_factor"], "baseline_factor", "must be at least 1");
  }

  // engines: a list of ids, or of {id, options, label, optional}
  const YAML::Node engines = root["engines"];
  if (!engines || !engines.IsSequence() || engines.size() == 0)
    r.fail(engines ? engines : root, "engines", "must be a non-empty list of engine ids");
  for (std::size_t i = 0; i < engines.size(); ++i) {
    const std::string where = "engines[" + std::to_string(i) + "]";
    EngineSpec spec = read_engine(r, engines[i], where);
    for (const EngineSpec& other : suite.engines)
      if (other.label == spec.label)
        r.fail(engines[i].IsMap() && engines[i]["id"] ? engines[i]["id"] : engines[i], where,
               "engine '" + spec.label + "' listed twice");
    suite.engines.push_back(spec);
  }

  const YAML::Node scenarios = root["scenarios"];
  if (!scenarios || !scenarios.IsSequence() || scenarios.size() == 0)
    r.fail(scenarios ? scenarios : root, "scenarios", "must be a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const YAML::Node s = scenarios[i];
    const std::string where = "scenarios[" + std::to_string(i) + "]";
    if (!s.IsMap()) r.fail(s, where, "must be a mapping");
    ScenarioSpec sc;
    if (!s["type"]) r.fail(s, where + ".type", "missing");
    const std::string type = r.text(s["type"], where + ".type");
    sc.type = find_scenario_type(type);
    if (!sc.type)
      r.fail(s["type"], where + ".type",
             "unknown scenario type '" + type + "' (" + scenario_type_names() + ")");
    sc.name = s["name"] ? r.text(s["name"], where + ".name") : sc.type->name;
    if (!names.insert(sc.name).second) r.fail(s, where + ".name", "scenario '" + sc.name + "' defined twice");
    const std::string at = "scenarios." + sc.name;
    if (const YAML::Node e = s["engines"]) sc.engines = read_scenario_engines(r, e, at + ".engines", suite);
    if (const YAML::Node m = s["models"]) sc.models = read_scenario_models(r, m, at + ".models", suite);
    if (sc.models.empty())
      for (const SuiteModel& m : suite.models) sc.models.push_back(m.name);
    std::vector<const SuiteModel*> models;
    for (const std::string& m : sc.models) models.push_back(&suite.model(m));

    ScenarioInput input(r, s, where, at, models);
    input.allow(kCommonScenarioKeys);
    sc.scenario = sc.type->parse(input);
    input.finish();
    if (const YAML::Node t = s["thresholds"]) sc.thresholds = read_thresholds(r, t, at, *sc.type, sc.models);
    suite.scenarios.push_back(std::move(sc));
  }
  return suite;
}

Thresholds thresholds_on(const ScenarioSpec& s, const std::string& model) {
  Thresholds out;
  const std::string prefix = model + "/";
  for (const auto& [metric, by_key] : s.thresholds) {
    std::map<std::string, double>& m = out[metric];
    for (const auto& [key, bound] : by_key)
      if (key.find('/') == std::string::npos) m.emplace(key, bound);
    for (const auto& [key, bound] : by_key)
      if (key.rfind(prefix, 0) == 0) m[key.substr(prefix.size())] = bound;
  }
  return out;
}

std::optional<double> threshold_for(const ScenarioSpec& s, const std::string& metric, const EngineSpec& e,
                                    const std::string& model) {
  const Thresholds on = thresholds_on(s, model);
  const auto it = on.find(metric);
  if (it == on.end()) return std::nullopt;
  const std::string name = e.id.substr(0, e.id.find(':'));
  for (const std::string& key : {e.label, e.id, name, std::string("default")}) {
    const auto b = it->second.find(key);
    if (b != it->second.end()) return std::isnan(b->second) ? std::nullopt : std::optional<double>(b->second);
  }
  return std::nullopt;
}

}  // namespace crossdyn::harness
