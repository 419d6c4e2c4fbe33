#include "model/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "crossdyn/engine.hpp"

namespace crossdyn {
namespace {

// "file:line: field: what" -- yaml-cpp lines are 0-based, editors 1-based.
[[noreturn]] void fail(const std::string& source, const YAML::Node& at, const std::string& field,
                       const std::string& what) {
  std::ostringstream msg;
  msg << source;
  if (at.IsDefined() && at.Mark().line >= 0) msg << ":" << at.Mark().line + 1;
  msg << ": " << field << ": " << what;
  throw InputError(msg.str());
}

void reject_unknown_keys(const std::string& source, const YAML::Node& map, const std::string& where,
                         const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    // A key that is a list or a mapping is an error, not a yaml-cpp exception
    // (found by tests/fuzz/fuzz_model_file.cpp).
    if (!kv.first.IsScalar())
      fail(source, kv.first, where.empty() ? "key" : where, "keys must be plain names");
    const std::string key = kv.first.Scalar();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(source, kv.first, where.empty() ? key : where + "." + key, "unknown key (allowed: " + list + ")");
    }
  }
}

double read_number(const std::string& source, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail(source, node, field, "must be a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(source, node, field, "'" + node.Scalar() + "' is not a number");
  }
  if (!std::isfinite(v)) fail(source, node, field, "must be finite (got " + node.Scalar() + ")");
  return v;
}

// Joint axis k_i in link i's frame: a name (stored exactly) or a unit vector.
// A vector is accepted when its length is within kAxisUnitTolerance of 1 and
// is then scaled to length 1, so every engine is handed the same unit axis
// (Rodrigues' formula and the engines' hinge definitions assume one).
std::array<double, 3> read_axis(const std::string& source, const YAML::Node& node, const std::string& field) {
  const char* usage = "x, y, z or a unit vector [kx, ky, kz] in the link's frame";
  if (node.IsScalar()) {
    const std::string name = node.Scalar();
    if (name == "x") return {1.0, 0.0, 0.0};
    if (name == "y") return {0.0, 1.0, 0.0};
    if (name == "z") return {0.0, 0.0, 1.0};
    fail(source, node, field, "unknown axis '" + name + "' (use " + usage + ")");
  }
  if (!node.IsSequence()) fail(source, node, field, std::string("must be ") + usage);
  if (node.size() != 3)
    fail(source, node, field,
         "a vector needs 3 numbers [kx, ky, kz], got " + std::to_string(node.size()) + " (or use x, y, z)");
  std::array<double, 3> k{};
  for (std::size_t c = 0; c < 3; ++c) {
    const YAML::Node v = node[c];
    if (!v.IsScalar()) fail(source, v, field, "component " + std::to_string(c + 1) + " must be a number");
    try {
      k[c] = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(source, v, field, "component " + std::to_string(c + 1) + " '" + v.Scalar() + "' is not a number");
    }
    if (!std::isfinite(k[c]))
      fail(source, v, field,
           "component " + std::to_string(c + 1) + " must be finite (got " + v.Scalar() + ")");
  }
  const double norm = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
  if (norm == 0.0)
    fail(source, node, field, "the zero vector has no direction (use " + std::string(usage) + ")");
  if (std::abs(norm - 1.0) > kAxisUnitTolerance) {
    char len[32];
    std::snprintf(len, sizeof len, "%.17g", norm);
    fail(source, node, field,
         std::string("must be a unit vector: its length is ") + len +
             ", which differs from 1 by more than 1e-9");
  }
  for (double& c : k) c /= norm;
  return k;
}

}  // namespace

void validate_arm(const Arm& arm, const std::string& source) {
  if (arm.links.empty()) throw InputError(source + ": links: the arm needs at least 1 link");
  if (arm.dof() > Arm::kMaxLinks)
    throw InputError(source + ": links: " + std::to_string(arm.dof()) + " links, at most " +
                     std::to_string(Arm::kMaxLinks) + " allowed");
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(arm.gravity[k]))
      throw InputError(source + ": gravity[" + std::to_string(k) + "]: must be finite");
  for (int i = 0; i < arm.dof(); ++i) {
    const Link& l = arm.links[i];
    const std::string at = source + ": links[" + std::to_string(i) + "].";
    const std::pair<const char*, double> positive[] = {
        {"length", l.length}, {"width", l.width}, {"height", l.height}, {"mass", l.mass}};
    for (const auto& [name, v] : positive)
      if (!std::isfinite(v) || !(v > 0.0)) throw InputError(at + name + ": must be finite and > 0");
    if (!std::isfinite(l.damping) || l.damping < 0.0)
      throw InputError(at + "damping: must be finite and >= 0");
    const auto& k = l.axis;
    if (!std::isfinite(k[0]) || !std::isfinite(k[1]) || !std::isfinite(k[2]))
      throw InputError(at + "axis: must be finite");
    if (std::abs(std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]) - 1.0) > kAxisUnitTolerance)
      throw InputError(at + "axis: must be a unit vector (length within 1e-9 of 1)");
  }
}

Arm parse_arm_yaml(const std::string& text, const std::string& source, const std::string& default_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream msg;
    msg << source << ":" << e.mark.line + 1 << ": not valid YAML: " << e.msg;
    throw InputError(msg.str());
  }
  if (!root.IsMap()) fail(source, root, "(top level)", "must be a mapping with a 'links' list");
  reject_unknown_keys(source, root, "", {"name", "gravity", "links"});

  Arm arm;
  arm.name = default_name;
  if (const YAML::Node name = root["name"]) {
    if (!name.IsScalar() || name.Scalar().empty()) fail(source, name, "name", "must be a non-empty string");
    arm.name = name.Scalar();
  }
  if (const YAML::Node g = root["gravity"]) {
    if (!g.IsSequence() || g.size() != 3) fail(source, g, "gravity", "must be a list of 3 numbers [m/s²]");
    for (std::size_t k = 0; k < 3; ++k)
      arm.gravity[k] = read_number(source, g[k], "gravity[" + std::to_string(k) + "]");
  }
  const YAML::Node links = root["links"];
  if (!links) fail(source, root, "links", "missing (a list of 1 to 64 links)");
  if (!links.IsSequence()) fail(source, links, "links", "must be a list of links");
  if (links.size() == 0) fail(source, links, "links", "the arm needs at least 1 link");
  if (links.size() > static_cast<std::size_t>(Arm::kMaxLinks))
    fail(source, links, "links",
         std::to_string(links.size()) + " links, at most " + std::to_string(Arm::kMaxLinks) + " allowed");

  for (std::size_t i = 0; i < links.size(); ++i) {
    const YAML::Node node = links[i];
    const std::string where = "links[" + std::to_string(i) + "]";
    if (!node.IsMap())
      fail(source, node, where, "must be a mapping {length, width, height, mass[, damping, axis]}");
    reject_unknown_keys(source, node, where, {"length", "width", "height", "mass", "damping", "axis"});
    Link link;
    const std::pair<const char*, double*> required[] = {
        {"length", &link.length}, {"width", &link.width}, {"height", &link.height}, {"mass", &link.mass}};
    for (const auto& [key, slot] : required) {
      const YAML::Node v = node[key];
      if (!v) fail(source, node, where + "." + key, "missing");
      *slot = read_number(source, v, where + "." + key);
      if (!(*slot > 0.0)) fail(source, v, where + "." + key, "must be > 0 (got " + v.Scalar() + ")");
    }
    if (const YAML::Node d = node["damping"]) {
      link.damping = read_number(source, d, where + ".damping");
      if (link.damping < 0.0)
        fail(source, d, where + ".damping", "must be >= 0 N·m·s/rad (got " + d.Scalar() + ")");
    }
    if (const YAML::Node k = node["axis"]) link.axis = read_axis(source, k, where + ".axis");
    arm.links.push_back(link);
  }
  return arm;
}

Arm load_arm_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open model file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_arm_yaml(text.str(), path, std::filesystem::path(path).stem().string());
}

}  // namespace crossdyn

namespace crossdyn {
Arm default_arm() {
  Arm arm;
  arm.name = "arm3";
  arm.links = {{1.0, 0.05, 0.05, 2.0, 0.0}, {0.8, 0.05, 0.05, 1.5, 0.0}, {0.6, 0.05, 0.05, 1.0, 0.0}};
  return arm;
}
}  // namespace crossdyn
