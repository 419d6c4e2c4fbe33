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
#include "harness/scenarios.hpp"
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

struct Reader {
  std::string source;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& what) const {
    std::ostringstream msg;
    msg << source;
    if (at.IsDefined() && at.Mark().line >= 0) msg << ":" << at.Mark().line + 1;
    msg << ": " << field << ": " << what;
    throw InputError(msg.str());
  }
  void keys(const YAML::Node& map, const std::string& where, const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, where, "must be a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, where.empty() ? key : where + "." + key, "unknown key (allowed: " + list + ")");
      }
    }
  }
  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "must be a number");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, field, "'" + n.Scalar() + "' is not a number");
    }
    if (!std::isfinite(v)) fail(n, field, "must be finite");
    return v;
  }
  double positive(const YAML::Node& n, const std::string& field) const {
    const double v = number(n, field);
    if (!(v > 0)) fail(n, field, "must be > 0");
    return v;
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence()) fail(n, field, "must be a list of numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
    return v;
  }
  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, field, "must be a non-empty string");
    return n.Scalar();
  }
};

ScenarioType parse_type(const Reader& r, const YAML::Node& n, const std::string& field) {
  const std::string t = r.text(n, field);
  for (ScenarioType s :
       {ScenarioType::inverse_dynamics, ScenarioType::free_swing, ScenarioType::driven,
        ScenarioType::zero_gravity_spin, ScenarioType::timestep_sweep, ScenarioType::integrator_matched})
    if (t == to_string(s)) return s;
  r.fail(
      n, field,
      "unknown scenario type '" + t +
          "' (inverse_dynamics, free_swing, driven, zero_gravity_spin, timestep_sweep, integrator_matched)");
}

bool is_trajectory(ScenarioType t) {
  return t == ScenarioType::free_swing || t == ScenarioType::driven || t == ScenarioType::zero_gravity_spin;
}

std::string sha1_hex(const std::string& bytes) {
  boost::uuids::detail::sha1 h;
  h.process_bytes(bytes.data(), bytes.size());
  boost::uuids::detail::sha1::digest_type d;
  h.get_digest(d);
  char buf[41];
  for (int i = 0; i < 5; ++i) std::snprintf(buf + 8 * i, 9, "%08x", d[i]);
  return buf;
}

}  // namespace

const char* to_string(ScenarioType t) {
  switch (t) {
    case ScenarioType::inverse_dynamics: return "inverse_dynamics";
    case ScenarioType::free_swing: return "free_swing";
    case ScenarioType::driven: return "driven";
    case ScenarioType::zero_gravity_spin: return "zero_gravity_spin";
    case ScenarioType::timestep_sweep: return "timestep_sweep";
    case ScenarioType::integrator_matched: return "integrator_matched";
  }
  return "?";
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
  r.keys(root, "", {"name", "model", "engines", "scenarios", "timeout", "jobs"});

  Suite suite;
  suite.path = path;
  suite.fingerprint = sha1_hex(bytes.str());
  suite.name = root["name"] ? r.text(root["name"], "name") : fs::path(path).stem().string();
  if (!root["model"]) r.fail(root, "model", "missing (path of a model file, relative to the suite)");
  suite.model_path =
      (fs::path(path).parent_path() / r.text(root["model"], "model")).lexically_normal().string();
  suite.arm = load_arm_file(suite.model_path);
  if (root["timeout"]) suite.timeout = r.positive(root["timeout"], "timeout");
  if (root["jobs"]) suite.jobs = static_cast<int>(r.number(root["jobs"], "jobs"));

  // engines: a list of ids, or of {id, options, label}
  const YAML::Node engines = root["engines"];
  if (!engines || !engines.IsSequence() || engines.size() == 0)
    r.fail(engines ? engines : root, "engines", "must be a non-empty list of engine ids");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < engines.size(); ++i) {
    const YAML::Node e = engines[i];
    const std::string where = "engines[" + std::to_string(i) + "]";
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
        spec.options[kv.first.as<std::string>()] = kv.second.as<std::string>();
    spec.label = spec.id;
    for (const auto& [k, v] : spec.options) spec.label += " " + k + "=" + v;
    if (e.IsMap() && e["label"]) spec.label = r.text(e["label"], where + ".label");
    if (!labels.insert(spec.label).second) r.fail(id_node, where, "engine '" + spec.label + "' listed twice");
    suite.engines.push_back(spec);
  }

  const YAML::Node scenarios = root["scenarios"];
  if (!scenarios || !scenarios.IsSequence() || scenarios.size() == 0)
    r.fail(scenarios ? scenarios : root, "scenarios", "must be a non-empty list");
  std::set<std::string> names;
  const int n = suite.arm.dof();
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const YAML::Node s = scenarios[i];
    const std::string where = "scenarios[" + std::to_string(i) + "]";
    r.keys(s, where,
           {"name", "type", "base", "q0", "qd0", "dt", "dts", "duration", "sample_interval",
            "divergence_threshold", "torque_amplitude", "torque_frequency", "torque_phase", "states", "seed",
            "engines", "thresholds"});
    ScenarioSpec sc;
    if (!s["type"]) r.fail(s, where + ".type", "missing");
    sc.type = parse_type(r, s["type"], where + ".type");
    sc.name = s["name"] ? r.text(s["name"], where + ".name") : to_string(sc.type);
    if (!names.insert(sc.name).second) r.fail(s, where + ".name", "scenario '" + sc.name + "' defined twice");
    const std::string at = "scenarios." + sc.name;
    sc.base = sc.type;
    if (s["base"]) sc.base = parse_type(r, s["base"], at + ".base");
    if ((sc.type == ScenarioType::timestep_sweep || sc.type == ScenarioType::integrator_matched)) {
      if (!s["base"]) sc.base = ScenarioType::free_swing;
      if (!is_trajectory(sc.base))
        r.fail(s["base"], at + ".base", "must be free_swing, driven or zero_gravity_spin");
    }
    auto vec = [&](const char* key, std::vector<double>& out, bool required) {
      if (!s[key]) {
        if (required) r.fail(s, at + "." + key, "missing");
        return;
      }
      out = r.numbers(s[key], at + "." + key);
      if (static_cast<int>(out.size()) != n)
        r.fail(s[key], at + "." + key,
               std::to_string(out.size()) + " values, the arm has " + std::to_string(n) + " joints");
    };
    const bool trajectory = sc.type != ScenarioType::inverse_dynamics;
    vec("q0", sc.q0, trajectory);
    vec("qd0", sc.qd0, false);
    if (trajectory && sc.qd0.empty()) sc.qd0.assign(n, 0.0);
    if (sc.base == ScenarioType::driven) {
      vec("torque_amplitude", sc.torque_amplitude, true);
      vec("torque_frequency", sc.torque_frequency, true);
      vec("torque_phase", sc.torque_phase, false);
      if (sc.torque_phase.empty()) sc.torque_phase.assign(n, 0.0);
    }
    if (s["dt"]) sc.dt = r.positive(s["dt"], at + ".dt");
    if (s["dts"]) {
      sc.dts = r.numbers(s["dts"], at + ".dts");
      for (double d : sc.dts)
        if (!(d > 0)) r.fail(s["dts"], at + ".dts", "every step must be > 0");
    }
    if (sc.type == ScenarioType::timestep_sweep && sc.dts.size() < 2)
      r.fail(s, at + ".dts", "a sweep needs at least 2 time steps");
    if (s["duration"]) sc.duration = r.positive(s["duration"], at + ".duration");
    for (double step : sc.dts.empty() ? std::vector<double>{sc.dt} : sc.dts)
      if (sc.duration / step > 1e9) r.fail(s, at + ".duration", "more than 1e9 steps of dt");
    if (s["sample_interval"]) sc.sample_interval = r.positive(s["sample_interval"], at + ".sample_interval");
    if (s["divergence_threshold"])
      sc.divergence_threshold = r.positive(s["divergence_threshold"], at + ".divergence_threshold");
    if (s["states"]) sc.states = static_cast<int>(r.positive(s["states"], at + ".states"));
    if (s["seed"]) sc.seed = static_cast<std::uint64_t>(r.number(s["seed"], at + ".seed"));
    if (const YAML::Node e = s["engines"]) {
      if (!e.IsSequence()) r.fail(e, at + ".engines", "must be a list of engine labels");
      for (std::size_t k = 0; k < e.size(); ++k) {
        const std::string label = r.text(e[k], at + ".engines");
        std::string resolved;
        for (const EngineSpec& spec : suite.engines)
          if (spec.label == label || spec.id == label ||
              (label.find(':') == std::string::npos && spec.id.rfind(label + ":", 0) == 0 &&
               spec.options.empty()))
            resolved = spec.label;
        if (resolved.empty())
          r.fail(e[k], at + ".engines", "'" + label + "' is not one of the suite's engines");
        sc.engines.push_back(resolved);
      }
    }
    if (const YAML::Node t = s["thresholds"]) {
      if (!t.IsMap()) r.fail(t, at + ".thresholds", "must map metric names to bounds");
      for (const auto& kv : t) {
        const std::string metric = kv.first.as<std::string>();
        const std::string field = at + ".thresholds." + metric;
        const auto& known = known_metrics(sc.type);
        if (std::find(known.begin(), known.end(), metric) == known.end()) {
          std::string list;
          for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
          r.fail(kv.first, field, std::string("not a metric of ") + to_string(sc.type) + " (" + list + ")");
        }
        // A bound is a number, or `none`: measured and reported, not checked.
        auto bound = [&](const YAML::Node& v, const std::string& f) {
          if (v.IsScalar() && v.Scalar() == "none") return std::numeric_limits<double>::quiet_NaN();
          return r.number(v, f);
        };
        if (kv.second.IsMap()) {
          for (const auto& ev : kv.second)
            sc.thresholds[metric][ev.first.as<std::string>()] =
                bound(ev.second, field + "." + ev.first.as<std::string>());
        } else {
          sc.thresholds[metric]["default"] = bound(kv.second, field);
        }
      }
    }
    suite.scenarios.push_back(sc);
  }
  return suite;
}

std::optional<double> threshold_for(const ScenarioSpec& s, const std::string& metric, const EngineSpec& e) {
  const auto it = s.thresholds.find(metric);
  if (it == s.thresholds.end()) return std::nullopt;
  const std::string name = e.id.substr(0, e.id.find(':'));
  for (const std::string& key : {e.label, e.id, name, std::string("default")}) {
    const auto b = it->second.find(key);
    if (b != it->second.end()) return std::isnan(b->second) ? std::nullopt : std::optional<double>(b->second);
  }
  return std::nullopt;
}

}  // namespace crossdyn::harness
