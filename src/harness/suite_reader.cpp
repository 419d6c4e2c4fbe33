#include "harness/suite_reader.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "crossdyn/engine.hpp"

namespace crossdyn::harness {

void Reader::fail(const YAML::Node& at, const std::string& field, const std::string& what) const {
  std::ostringstream msg;
  msg << source;
  if (at.IsDefined() && at.Mark().line >= 0) msg << ":" << at.Mark().line + 1;
  msg << ": " << field << ": " << what;
  throw InputError(msg.str());
}

void Reader::keys(const YAML::Node& map, const std::string& where,
                  const std::set<std::string>& allowed) const {
  if (!map.IsMap()) fail(map, where, "must be a mapping");
  for (const auto& kv : map) {
    // A key that is a list or a mapping is an error, not a yaml-cpp exception.
    const std::string key = text(kv.first, where.empty() ? "key" : where + " key");
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, where.empty() ? key : where + "." + key, "unknown key (allowed: " + list + ")");
    }
  }
}

double Reader::number(const YAML::Node& n, const std::string& field) const {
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

double Reader::positive(const YAML::Node& n, const std::string& field) const {
  const double v = number(n, field);
  if (!(v > 0)) fail(n, field, "must be > 0");
  return v;
}

int Reader::whole(const YAML::Node& n, const std::string& field, int lo, int hi) const {
  const double v = number(n, field);
  // Checked as a double first: casting one outside int's range (2e12, inf)
  // to int is undefined behaviour (the suite fuzzer's find).
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    fail(n, field, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(v);
}

std::vector<double> Reader::numbers(const YAML::Node& n, const std::string& field) const {
  if (!n.IsSequence()) fail(n, field, "must be a list of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
  return v;
}

ReferenceSettings read_reference_settings(const Reader& r, const YAML::Node& n) {
  r.keys(n, "reference", {"precision", "tolerance"});
  ReferenceSettings s;
  if (const YAML::Node p = n["precision"]) {
    const std::string name = r.text(p, "reference.precision");
    const auto parsed = analytic::parse_precision(name);
    if (!parsed)
      r.fail(p, "reference.precision", "'" + name + "' is not a precision (use double, long double or quad)");
    s.precision = *parsed;
  }
  const YAML::Node t = n["tolerance"];
  if (t) s.tolerance = r.positive(t, "reference.tolerance");
  const double floor = 16 * analytic::unit_roundoff(s.precision);
  if (s.tolerance < floor) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.3g is below what %s can meet (at least 16 unit roundoffs, %.3g)",
                  s.tolerance, analytic::to_string(s.precision).c_str(), floor);
    r.fail(t ? t : n, "reference.tolerance", buf);
  }
  return s;
}

std::string Reader::text(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar() || n.Scalar().empty()) fail(n, field, "must be a non-empty string");
  return n.Scalar();
}

const std::vector<double>& JointValues::of(const SuiteModel& m) const {
  const auto it = by_model.find(m.name);
  if (it == by_model.end()) throw std::logic_error("no joint values for model " + m.name);
  return it->second;
}

Eigen::VectorXd JointValues::vector(const SuiteModel& m) const {
  const std::vector<double>& v = of(m);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

ScenarioInput::ScenarioInput(const Reader& reader, const YAML::Node& entry, std::string where, std::string at,
                             std::vector<const SuiteModel*> models)
    : reader_(reader),
      entry_(entry),
      where_(std::move(where)),
      at_(std::move(at)),
      models_(std::move(models)) {}

YAML::Node ScenarioInput::node(const std::string& key) {
  asked_.insert(key);
  return entry_[key];
}

bool ScenarioInput::has(const std::string& key) { return static_cast<bool>(node(key)); }

double ScenarioInput::number(const std::string& key, double fallback) {
  const YAML::Node n = node(key);
  return n ? reader_.number(n, field(key)) : fallback;
}

double ScenarioInput::positive(const std::string& key, double fallback) {
  const YAML::Node n = node(key);
  return n ? reader_.positive(n, field(key)) : fallback;
}

int ScenarioInput::count(const std::string& key, int fallback) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  return reader_.whole(n, field(key), 1, 1000000000);
}

std::uint64_t ScenarioInput::seed(const std::string& key, std::uint64_t fallback) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  const double v = reader_.number(n, field(key));
  // Exact in a double up to 2^53; larger seeds would be rounded silently.
  if (v < 0 || v != std::floor(v) || v > 9007199254740992.0)
    reader_.fail(n, field(key), "must be a whole number from 0 to 2^53");
  return static_cast<std::uint64_t>(v);
}

std::vector<double> ScenarioInput::positives(const std::string& key, std::size_t at_least) {
  const YAML::Node n = node(key);
  if (!n) fail(key, "missing");
  std::vector<double> v = reader_.numbers(n, field(key));
  for (double x : v)
    if (!(x > 0)) reader_.fail(n, field(key), "every value must be > 0");
  if (v.size() < at_least)
    reader_.fail(n, field(key), "needs at least " + std::to_string(at_least) + " values");
  return v;
}

std::string ScenarioInput::text(const std::string& key, const std::string& fallback) {
  const YAML::Node n = node(key);
  return n ? reader_.text(n, field(key)) : fallback;
}

JointValues ScenarioInput::joints(const std::string& key, const double* fill) {
  const YAML::Node n = node(key);
  JointValues out;
  if (!n) {
    if (!fill) fail(key, "missing");
    for (const SuiteModel* m : models_) out.by_model[m->name].assign(m->arm.links.size(), *fill);
    return out;
  }
  auto fits = [&](const YAML::Node& at, const std::string& f, const std::vector<double>& v,
                  const SuiteModel& m, bool several) {
    if (v.size() == m.arm.links.size()) return;
    std::string what = std::to_string(v.size()) + " values, ";
    what += several ? "model " + m.name + " has " : "the arm has ";
    what += std::to_string(m.arm.links.size()) + " joints";
    if (several) what += " (a list must fit every model; give a mapping keyed by model name)";
    reader_.fail(at, f, what);
  };
  if (n.IsMap()) {
    std::string names;
    for (const SuiteModel* m : models_) names += (names.empty() ? "" : ", ") + m->name;
    for (const auto& kv : n) {
      const std::string model = reader_.text(kv.first, field(key) + " key");
      bool known = false;
      for (const SuiteModel* m : models_) known |= m->name == model;
      if (!known)
        reader_.fail(kv.first, field(key) + "." + model, "not a model of this scenario (" + names + ")");
    }
    for (const SuiteModel* m : models_) {
      const YAML::Node v = n[m->name];
      if (!v) reader_.fail(n, field(key), "no value for model " + m->name);
      const std::string f = field(key) + "." + m->name;
      out.by_model[m->name] = reader_.numbers(v, f);
      fits(v, f, out.by_model[m->name], *m, false);
    }
    return out;
  }
  const std::vector<double> v = reader_.numbers(n, field(key));
  for (const SuiteModel* m : models_) {
    fits(n, field(key), v, *m, models_.size() > 1);
    out.by_model[m->name] = v;
  }
  return out;
}

void ScenarioInput::fail(const std::string& key, const std::string& what) const {
  const YAML::Node n = entry_[key];
  reader_.fail(n ? n : entry_, field(key), what);
}

void ScenarioInput::finish() const {
  for (const auto& kv : entry_) {
    const std::string key = reader_.text(kv.first, where_ + " key");
    if (asked_.count(key)) continue;
    std::string list;
    for (const auto& a : asked_) list += (list.empty() ? "" : ", ") + a;
    reader_.fail(kv.first, where_ + "." + key, "unknown key (allowed: " + list + ")");
  }
}

}  // namespace crossdyn::harness
